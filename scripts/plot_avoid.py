#!/usr/bin/python3
"""Fig. 9-style plot of one avoidance run: truth, the controller's estimate, the commanded
path, the mapped obstacle cells and the true obstacle. Usage: plot_avoid.py PREFIX JSON TITLE"""
import csv
import pathlib
import sys

import matplotlib
matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
from wheelchair_nav.json_file import read_json  # noqa: E402


def read(path):
    with open(path) as f:
        rows = list(csv.DictReader(f))
    return [float(r["x"]) for r in rows], [float(r["y"]) for r in rows]


def main():
    prefix, json_path, title = sys.argv[1], pathlib.Path(sys.argv[2]), sys.argv[3]
    figures = read_json(json_path) if json_path.exists() else None
    fig, ax = plt.subplots(figsize=(6, 6))
    for name, style, label in [("truth", "k-", "ground truth"), ("estimate", "b--", "controller's pose"),
                               ("path", "g:", "commanded path")]:
        p = pathlib.Path(f"{prefix}_{name}.csv")
        if p.exists():
            x, y = read(p)
            ax.plot(x, y, style, label=label)
    p = pathlib.Path(f"{prefix}_obstacle_cells.csv")
    if p.exists():
        x, y = read(p)
        ax.plot(x, y, "s", color="tab:orange", markersize=3, label="mapped obstacle cells")
    if figures:
        ox, oy, r = figures["obstacle"]
        ax.add_patch(plt.Circle((ox, oy), r, fill=False, color="r", label="true obstacle"))
        ax.plot(*figures["goal"], "r*", markersize=12, label="goal")
    ax.set_aspect("equal")
    ax.set_xlabel("x [m]")
    ax.set_ylabel("y [m]")
    ax.set_title(title)
    ax.grid(True, alpha=0.3)
    ax.legend(loc="lower left", fontsize=8)
    fig.savefig(f"{prefix}_fig9.png", dpi=110, bbox_inches="tight")


if __name__ == "__main__":
    main()
