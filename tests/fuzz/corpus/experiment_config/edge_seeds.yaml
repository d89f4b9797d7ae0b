name: [1, 2]
seeds: {first: 9223372036854775807, count: 2}
