#!/usr/bin/python3
"""Draws a planar episode written by `hipbot run --trajectory FILE.csv` as a PNG like the paper's
Fig. 2: obstacles (where they started, and where they ended for moving ones), the path, start and
goal. Run with /usr/bin/python3 (Debian's matplotlib)."""
import argparse
import csv

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
from matplotlib.patches import Circle, Rectangle  # noqa: E402

from provenance import csv_commit, save_figure  # noqa: E402


def read(path):
    world = {"obstacles": []}
    rows = []
    with open(path) as f:
        lines = [line for line in f]
    for line in lines:
        if not line.startswith("#"):
            continue
        words = line[1:].split()
        if words[0] in ("start", "goal"):
            world[words[0]] = (float(words[1]), float(words[2]))
        elif words[0] == "robot_radius":
            world["robot_radius"] = float(words[1])
        elif words[0] == "obstacle":
            world["obstacles"].append((words[1], [float(w) for w in words[2:]]))
    for row in csv.DictReader(line for line in lines if not line.startswith("#")):
        centres = [tuple(map(float, c.split())) for c in row["obstacles"].split(";") if c]
        rows.append((float(row["x"]), float(row["y"]), centres))
    return world, rows


def draw_obstacles(ax, world, centres, **style):
    for (shape, size), (cx, cy) in zip(world["obstacles"], centres):
        if shape == "circle":
            ax.add_patch(Circle((cx, cy), size[0], **style))
        else:
            ax.add_patch(Rectangle((cx - size[0] / 2, cy - size[1] / 2), size[0], size[1], **style))


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("csv")
    parser.add_argument("--out", default=None, help="PNG path (default: the CSV's name .png)")
    parser.add_argument("--title", default="")
    args = parser.parse_args()
    world, rows = read(args.csv)
    fig, ax = plt.subplots(figsize=(5, 5))
    draw_obstacles(ax, world, rows[0][2], color="0.35")
    if rows[-1][2] != rows[0][2]:
        draw_obstacles(ax, world, rows[-1][2], color="0.35", alpha=0.3)
    ax.plot([r[0] for r in rows], [r[1] for r in rows], "-", color="tab:blue", lw=1.5, label="robot")
    ax.add_patch(Circle(world["start"], world["robot_radius"], color="tab:red", label="start"))
    ax.add_patch(Circle(world["goal"], world["robot_radius"], color="tab:green", label="goal"))
    ax.set_xlim(0, 500)
    ax.set_ylim(0, 500)
    ax.set_aspect("equal")
    ax.set_xlabel("x [px]")
    ax.set_ylabel("y [px]")
    ax.set_title(args.title)
    ax.legend(loc="upper right", fontsize=8)
    out = args.out or args.csv.rsplit(".", 1)[0] + ".png"
    commit = csv_commit(args.csv)
    save_figure(fig, out, [args.csv], {commit} if commit else set(), dpi=120, bbox_inches="tight")
    print(out)


if __name__ == "__main__":
    main()
