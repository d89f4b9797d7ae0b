#!/usr/bin/env python3
"""One row of scripts/budget_table.sh: `hipbot run --json` lines on stdin (one per seed).
Usage: budget_rows.py WORLD METHOD HORIZON BUDGET_MS"""
import json
import sys

world, method, horizon, budget = sys.argv[1], sys.argv[2], sys.argv[3], float(sys.argv[4])
rows = [json.loads(line) for line in sys.stdin if line.startswith("{")]
p95 = max(r["latency_p95_ms"] for r in rows)
target = 1.2 * budget + 1.0
verdict = "" if p95 <= target else " (over)"
plans = sum(r["plans"] for r in rows)
limited = sum(r["plans_limited"] for r in rows)
fell_back = sum(r["plan_fallbacks"] for r in rows)
print(f"| {world} | {method} h {horizon} | {budget:g} | {p95:.2f}{verdict} | {target:.1f} | {plans} | {limited} | {fell_back} |")
