# The MEMA comparison at the defaults (`hipbot run --env mema --method hipbot|rmpflow`: a plan
# every step), on seeds 100-129, held out from the tuning seeds 0-29 (mema.yaml).
name: mema_report
base:
  env: mema
variants:
  - {method: rmpflow}
  - {method: hipbot}
seeds: {first: 100, count: 30}
