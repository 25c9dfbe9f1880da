#!/usr/bin/python3
"""Plots estimated trajectories against ground truth, like Figs. 6 and 7 of the paper.

  plot_trajectories.py --truth truth.tum --estimate NAME=file.tum [--estimate ...]
                       --errors NAME=errors.csv [--errors ...] --out-prefix results/square
                       [--title "..."]

writes <prefix>_trajectory.png (ground truth red dashed, one colour per estimate, equal axes,
start marked) and <prefix>_errors.png (position and heading error against distance travelled).
The estimates must already be aligned into the truth frame (evaluateTrajectory's
aligned_estimate); the error CSVs are writeErrorSeriesCsv output. Exits 2 on bad input.
"""

import argparse
import csv
import os
import sys

try:
    import matplotlib
    matplotlib.use("Agg")  # no display on the robot or in CI
    import matplotlib.pyplot as plt
    import numpy as np
except ImportError as exc:
    sys.stderr.write("plot_trajectories.py: needs numpy and matplotlib (%s); "
                     "run it with /usr/bin/python3\n" % exc)
    sys.exit(2)

from wheelchair_nav.tum import TumFormatError, read_tum  # noqa: E402 (needs the devel or install space)

TRUTH_COLOUR = "tab:red"
# Red is reserved for the ground truth, so estimates cycle through the other tab10 colours.
ESTIMATE_COLOURS = ["tab:blue", "tab:green", "tab:orange", "tab:purple", "tab:brown",
                    "tab:pink", "tab:gray", "tab:olive", "tab:cyan"]
ERROR_COLUMNS = ("distance_m", "pos_err_m", "heading_err_deg")


class InputError(Exception):
    """Bad command-line input or an unreadable/malformed data file."""


def parse_named_path(text, option):
    """'NAME=path' -> (NAME, path); a bare path is named after its file stem."""
    if "=" in text:
        name, path = text.split("=", 1)
        if not name or not path:
            raise InputError("%s expects NAME=file, got '%s'" % (option, text))
        return name, path
    return os.path.splitext(os.path.basename(text))[0], text


def require_file(path, what):
    if not os.path.isfile(path):
        raise InputError("%s file not found: %s" % (what, path))


def read_xy(path, what):
    """Returns an (N, 2) array of x, y from a TUM trajectory file."""
    require_file(path, what)
    rows = [(x, y) for _, x, y, _ in read_tum(path)]
    if not rows:
        raise InputError("%s file has no poses: %s" % (what, path))
    return np.array(rows)


def read_error_series(path, what):
    """Returns a dict of column arrays from a t,distance_m,pos_err_m,heading_err_deg CSV."""
    require_file(path, what)
    with open(path, newline="") as f:
        reader = csv.DictReader(f)
        missing = [c for c in ERROR_COLUMNS if c not in (reader.fieldnames or [])]
        if missing:
            raise InputError("%s: missing column(s) %s in header %s"
                             % (path, ", ".join(missing), reader.fieldnames))
        columns = {c: [] for c in ERROR_COLUMNS}
        for row in reader:
            try:
                for c in ERROR_COLUMNS:
                    columns[c].append(float(row[c]))
            except (TypeError, ValueError):
                raise InputError("%s:%d: malformed row" % (path, reader.line_num))
    if not columns["distance_m"]:
        raise InputError("%s file has no rows: %s" % (what, path))
    return {c: np.array(v) for c, v in columns.items()}


def colour_for(name, names):
    return ESTIMATE_COLOURS[names.index(name) % len(ESTIMATE_COLOURS)]


def plot_trajectory(truth, estimates, names, title, out_path):
    fig, ax = plt.subplots(figsize=(7, 6.5))
    ax.plot(truth[:, 0], truth[:, 1], linestyle="--", color=TRUTH_COLOUR, linewidth=2.0,
            label="Ground truth", zorder=3)
    for name, xy in estimates:
        ax.plot(xy[:, 0], xy[:, 1], color=colour_for(name, names), linewidth=1.5, label=name)
        ax.plot(xy[-1, 0], xy[-1, 1], marker="x", markersize=8, color=colour_for(name, names))
    if estimates:
        ax.plot([], [], marker="x", markersize=8, color="black", linestyle="none",
                label="End of estimate")
    ax.plot(truth[0, 0], truth[0, 1], marker="o", markersize=9, color="black", linestyle="none",
            label="Start", zorder=4)
    ax.set_xlabel("x [m]")
    ax.set_ylabel("y [m]")
    ax.set_aspect("equal", adjustable="datalim")
    ax.grid(True, alpha=0.4)
    ax.legend(loc="best", framealpha=0.9)
    ax.set_title(title or "Trajectories")
    fig.tight_layout()
    fig.savefig(out_path, dpi=150)
    plt.close(fig)


def plot_errors(series, names, title, out_path):
    fig, (ax_pos, ax_head) = plt.subplots(2, 1, sharex=True, figsize=(8, 6.5))
    for name, s in series:
        colour = colour_for(name, names)
        ax_pos.plot(s["distance_m"], s["pos_err_m"], color=colour, linewidth=1.5, label=name)
        ax_head.plot(s["distance_m"], s["heading_err_deg"], color=colour, linewidth=1.5,
                     label=name)
    ax_pos.set_ylabel("Position error [m]")
    ax_head.set_ylabel("Heading error [deg]")
    ax_head.set_xlabel("Distance travelled [m]")
    for ax in (ax_pos, ax_head):
        ax.grid(True, alpha=0.4)
        ax.set_ylim(bottom=0.0)
    ax_head.set_xlim(left=0.0)
    ax_pos.legend(loc="upper left", framealpha=0.9)
    ax_pos.set_title(title or "Errors")
    fig.tight_layout()
    fig.savefig(out_path, dpi=150)
    plt.close(fig)


def main(argv):
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("--truth", required=True, help="ground-truth TUM file")
    parser.add_argument("--estimate", action="append", default=[], metavar="NAME=FILE",
                        help="aligned estimate TUM file (repeatable)")
    parser.add_argument("--errors", action="append", default=[], metavar="NAME=FILE",
                        help="error series CSV (repeatable)")
    parser.add_argument("--out-prefix", required=True, help="output path prefix")
    parser.add_argument("--title", default="", help="figure title")
    args = parser.parse_args(argv)  # exits 2 itself on bad options

    try:
        named_estimates = [parse_named_path(e, "--estimate") for e in args.estimate]
        named_errors = [parse_named_path(e, "--errors") for e in args.errors]
        # One colour per name across both figures, in the order first given.
        names = []
        for name, _ in named_estimates + named_errors:
            if name not in names:
                names.append(name)
        truth = read_xy(args.truth, "truth")
        estimates = [(n, read_xy(p, "estimate '%s'" % n)) for n, p in named_estimates]
        series = [(n, read_error_series(p, "errors '%s'" % n)) for n, p in named_errors]
    except (InputError, TumFormatError, OSError) as exc:
        sys.stderr.write("plot_trajectories.py: error: %s\n" % exc)
        return 2

    out_dir = os.path.dirname(args.out_prefix)
    if out_dir:
        os.makedirs(out_dir, exist_ok=True)
    trajectory_png = args.out_prefix + "_trajectory.png"
    plot_trajectory(truth, estimates, names, args.title, trajectory_png)
    print("wrote " + trajectory_png)
    if series:
        errors_png = args.out_prefix + "_errors.png"
        plot_errors(series, names, args.title, errors_png)
        print("wrote " + errors_png)
    else:
        print("no --errors given; skipped the error plot")
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
