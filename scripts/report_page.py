#!/usr/bin/python3
"""Joins the report tables of experiment folders into one page of papers/hipbot/ (mema.md,
panda_obstacles.md, solver_ablation.md), under a header line that names the command, the commits
of the episodes and the checkout (scripts/provenance.py), with a sidecar <page>.json:

    /usr/bin/python3 scripts/report_page.py OUT.md --title TITLE [--note TEXT] \\
        --section HEADING DIR [--section HEADING DIR ...]

Each DIR must hold the report.md that `hipbot report DIR` wrote; its table, the line naming the
commands that made its episodes and the table's legend are copied under ## HEADING."""
import argparse
import os

from provenance import folder_commits, header_line, record


def report_parts(folder):
    path = os.path.join(folder, "report.md")
    if not os.path.exists(path):
        raise SystemExit(f"{path}: missing (run `hipbot report {folder}` first)")
    with open(path) as f:
        lines = f.read().splitlines()
    made = [line for line in lines if line.startswith("Made by ")]
    incomplete = [line for line in lines if "INCOMPLETE" in line]
    table = [line for line in lines if line.startswith("|")]
    legend = [line for line in lines if line.startswith("SUC and SAFE over")]
    if not table:
        raise SystemExit(f"{path}: no table")
    return incomplete + made, table, legend


def main():
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("out")
    parser.add_argument("--title", required=True)
    parser.add_argument("--note", default="")
    parser.add_argument("--section", nargs=2, action="append", metavar=("HEADING", "DIR"), required=True)
    args = parser.parse_args()
    folders = [folder for _, folder in args.section]
    parts = [report_parts(folder) for folder in folders]
    entry = record(args.out, folders, set().union(*map(folder_commits, folders)))
    lines = [f"# {args.title}", "", header_line(entry), ""]
    if args.note:
        lines += [args.note, ""]
    legend = []
    for (heading, _), (made, table, legend) in zip(args.section, parts):
        lines += [f"## {heading}", ""] + [line for m in made for line in (m, "")] + table + [""]
    lines += legend
    with open(args.out, "w") as f:
        f.write("\n".join(lines) + "\n")
    print(args.out)


if __name__ == "__main__":
    main()
