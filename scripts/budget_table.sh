#!/usr/bin/env bash
# The planning budget as a wall-time budget: p95 plan latency of `hipbot run --json` (sync, one
# job) for planner_time_limit_ms in {1, 5, 20} x blenders {hipbot h 10, hipbi h 50,
# nlopt_blackbox h 10} x worlds {maze, panda, mema}, seeds 0-4. Prints a Markdown table: the
# largest p95 over the seeds beside the target 1.2 x budget + 1 ms, and the plans cut short or
# fallen back. Run on an idle machine (the figures are wall times).
#   scripts/budget_table.sh [HIPBOT_BINARY]
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
hipbot="${1:-$root/build/experiments/hipbot}"
echo "| world | blender | budget [ms] | p95 max over seeds [ms] | target [ms] | plans | cut short | fell back |"
echo "|---|---|---|---|---|---|---|---|"
for env in maze panda mema; do
  for blender in "hipbot 10" "hipbi 50" "nlopt_blackbox 10"; do
    read -r method horizon <<<"$blender"
    for budget in 1 5 20; do
      for seed in 0 1 2 3 4; do
        "$hipbot" run --env "$env" --method "$method" --horizon "$horizon" --seed "$seed" \
          --planner-time-limit-ms "$budget" --json
      done | /usr/bin/python3 "$root/scripts/budget_rows.py" "$env" "$method" "$horizon" "$budget"
    done
  done
done
