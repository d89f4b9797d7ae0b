#!/usr/bin/python3
"""scripts/compare_rows.py tells MEMA episodes apart by every field that names a cell, the agents'
column mass included (mema.yaml runs HiPBOT with agent_mass per_agent and plan on the same seeds),
and reports a changed metric as a difference.

  compare_rows_test.py SCRIPTS_DIR"""
import json
import os
import subprocess
import sys
import tempfile

scripts = sys.argv[1]


def row(agent_mass, d2g):
    metrics = {"env": "mema", "method": "hipbot", "seed": 0, "mode": "sync", "horizon": 10,
               "combination": "argmin", "agent_mass": agent_mass, "d2g": d2g, "planning_hz": 20.0}
    return {"key": json.dumps({"method": "hipbot", "mema": {"agent_mass": agent_mass}, "seed": 0}),
            "status": "ok", "metrics": metrics}


def folder(root, name, rows):
    path = os.path.join(root, name)
    os.makedirs(path)
    with open(os.path.join(path, "results.jsonl"), "w") as f:
        f.writelines(json.dumps(r) + "\n" for r in rows)
    return os.path.join(path, "results.jsonl")


def compare(a, b):
    done = subprocess.run(["/usr/bin/python3", os.path.join(scripts, "compare_rows.py"), a, b],
                          capture_output=True, text=True)
    return done.returncode, (done.stdout + done.stderr).strip()


with tempfile.TemporaryDirectory() as root:
    a = folder(root, "a", [row("per_agent", 0.04), row("plan", 0.06)])
    same = folder(root, "same", [row("per_agent", 0.04), row("plan", 0.06)])
    moved = folder(root, "moved", [row("per_agent", 0.04), row("plan", 0.07)])
    results = [compare(a, same), compare(a, moved)]
print(results)
ok = results[0] == (0, "2 rows, 0 differ") and results[1][0] == 1 and results[1][1].startswith("2 rows, 1 differ (fields ['d2g'])")
print("PASS" if ok else "FAIL")
sys.exit(0 if ok else 1)
