#!/usr/bin/python3
"""Writes papers/hipbot/REPRODUCTION.md: our Table 1 and Table 2 rows next to the paper's.

    /usr/bin/python3 scripts/reproduction.py --table1 results/table1_static \
        --table2 results/table2_dynamic

Reads papers/hipbot/paper_tables.yaml (the paper's numbers) and each folder's results.jsonl and
meta.json (written by `hipbot experiment`). A folder that is missing leaves its table out.
"""
import argparse
import json
import os
import statistics

import yaml

from provenance import folder_commits, header_line, record
from results_rows import history, standing_rows

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))


def load_rows(folder):
    return standing_rows(folder), history(folder)


def ours(rows, env, method, horizon, asynchronous):
    picked = []
    # The metrics row names the cell in every config layout (the params' keys moved in issue 12).
    for r in rows:
        m = r.get("metrics", {})
        if r.get("status") != "ok" or m["env"] != env or m["method"] != method:
            continue
        if horizon is not None and m.get("horizon") != horizon:
            continue
        if (m.get("mode") == "async-sim") != asynchronous:
            continue
        picked.append(r["metrics"])
    if not picked:
        return None
    def mean_std(key):
        x = [m[key] for m in picked]
        return (statistics.mean(x), statistics.stdev(x) if len(x) > 1 else 0.0)
    return {"n": len(picked), "suc": 100.0 * sum(m["success"] for m in picked) / len(picked),
            "safe": 100.0 * sum(m["safe"] for m in picked) / len(picked),
            "d2g": mean_std("d2g"), "ts": mean_std("steps")}


def fmt(pair):
    return f"{pair[0]:.1f} +- {pair[1]:.1f}"


def table(paper_rows, rows, title):
    out = [f"### {title}", "",
           "| row | world | SUC paper | SUC ours | SAFE paper | SAFE ours | D2G paper | D2G ours | TS paper | TS ours | n |",
           "|---|---|---|---|---|---|---|---|---|---|---|"]
    for p in paper_rows:
        mode = p.get("mode")
        label = p["method"] + ("" if p["horizon"] is None else f" h={p['horizon']}") + (f" {mode}" if mode else "")
        for env in ("box", "maze"):
            horizon = p.get("likely_horizon", p["horizon"])
            o = ours(rows, env, p["method"], horizon, mode == "A")
            paper = p[env]
            if o is None:
                ours_cells = ["-"] * 4 + ["0"]
            else:
                ours_cells = [f"{o['suc']:.0f}", f"{o['safe']:.0f}", fmt(o["d2g"]), fmt(o["ts"]), str(o["n"])]
            note = f" (as h={p['likely_horizon']})" if "likely_horizon" in p else ""
            out.append(f"| {label}{note} | {env} | {paper['suc']} | {ours_cells[0]} | {paper['safe']} | "
                       f"{ours_cells[1]} | {fmt(paper['d2g'])} | {ours_cells[2]} | {fmt(paper['ts'])} | "
                       f"{ours_cells[3]} | {ours_cells[4]} |")
    return out


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--table1")
    parser.add_argument("--table2")
    parser.add_argument("--out", default=os.path.join(ROOT, "papers", "hipbot", "REPRODUCTION.md"))
    args = parser.parse_args()
    with open(os.path.join(ROOT, "papers", "hipbot", "paper_tables.yaml")) as f:
        paper = yaml.safe_load(f)
    folders = [f for f in (args.table1, args.table2) if f and os.path.exists(os.path.join(f, "results.jsonl"))]
    entry = record(args.out, folders, set().union(*map(folder_commits, folders)) if folders else set())
    lines = ["# Reproduction of the HiPBOT paper's planar tables", "", header_line(entry), "",
             "From the experiment folders named below; the paper's numbers are in `paper_tables.yaml` "
             "(transcribed as printed).", ""]
    for folder, key, title, config in ((args.table1, "table1_static", "Table 1 (static)", "table1_static"),
                                       (args.table2, "table2_dynamic", "Table 2 (dynamic, 10 px/s)", "table2_dynamic")):
        if not folder or not os.path.exists(os.path.join(folder, "results.jsonl")):
            continue
        rows, runs = load_rows(folder)
        commits = ", ".join(sorted({str(r.get("commit")) for r in runs if r.get("commit")})) or "unknown"
        cpu = (runs[-1].get("machine") or {}).get("cpu", "unknown CPU") if runs else "unknown CPU"
        lines += [f"Made with `build/experiments/hipbot experiment experiments/configs/{config}.yaml "
                  f"--out {folder}` (any `--jobs`: the deterministic columns do not depend on it) at commit `{commits}` on "
                  f"{cpu}.", ""]
        lines += table(paper[key], rows, title) + [""]
    with open(args.out, "w") as f:
        f.write("\n".join(lines) + "\n")
    print(args.out)


if __name__ == "__main__":
    main()
