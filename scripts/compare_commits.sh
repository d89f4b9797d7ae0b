#!/usr/bin/env bash
# Shows that two commits give the same episodes: builds each in its own git worktree, runs the
# same slices of the shipped experiments with --jobs 2, and prints per experiment
# "N rows, M differ" (scripts/compare_rows.py: episodes matched by world, method, seed and the
# fields that name a cell; every other field compared except the timings). Not for CI: the
# slices take tens of minutes.
#   scripts/compare_commits.sh A B [WORKDIR [SLICE...]]   (SLICE: e.g. panda_obstacles:0:10)
# Every slice runs even when an earlier one differs; the exit code is 1 when any differs.
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
a="$1"; b="$2"
work="${3:-$(mktemp -d)}"
shift $(( $# < 3 ? $# : 3 ))
# experiment:first_seed:seed_count
slices=(quick:0:10 table1_static:0:20 table2_dynamic:0:20 panda_obstacles:0:10 mema:0:10)
if [ $# -gt 0 ]; then slices=("$@"); fi
status=0

build() {  # commit -> its worktree, built
  local commit="$1" tree="$work/tree-$1"
  if [ ! -d "$tree" ]; then git -C "$root" worktree add --detach "$tree" "$commit" >/dev/null; fi
  cmake -S "$tree" -B "$tree/build" -DCMAKE_BUILD_TYPE=Release -DHIPBOT_BUILD_TESTS=OFF \
        -DHIPBOT_BUILD_BENCHMARKS=OFF >/dev/null
  cmake --build "$tree/build" -j2 --target hipbot >/dev/null
}

for commit in "$a" "$b"; do build "$commit"; done
for slice in "${slices[@]}"; do
  IFS=: read -r name first count <<<"$slice"
  for commit in "$a" "$b"; do
    tree="$work/tree-$commit"
    config="$work/$name-$commit.yaml"
    sed -E "s/^seeds:.*/seeds: {first: $first, count: $count}/" "$tree/experiments/configs/$name.yaml" >"$config"
    "$tree/build/experiments/hipbot" experiment "$config" --out "$work/out-$name-$commit" --jobs 2 2>/dev/null
  done
  printf '%s: ' "$name"
  /usr/bin/python3 "$root/scripts/compare_rows.py" "$work/out-$name-$a/results.jsonl" "$work/out-$name-$b/results.jsonl" || status=1
done
exit "$status"
