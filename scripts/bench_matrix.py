#!/usr/bin/python3
"""./wheelchair bench matrix: the robustness matrix (issue 12), online CCW square loops over
worlds x chairs x seeds, one run after another.

Each run is `bench square --mode online --scheme fused` (ICP + EKF online, the controller on
the ICP-updated pose, so that the chair really drives the loop: under encoder control it would
drift 8-11 % into a corridor's walls) in one world with one true platform (the simulator's) and
the matching chair profile (what the stack is told). --scheme encoder gives the paper's setup.
Prints one row per cell (the median over its seeds), a "worst" and a "median" row, PASS/FAIL
per cell and overall against issue 12's targets, and writes the JSON (default
results/matrix.json) after every run, so that an interrupted matrix keeps what it has.
With --mount-error / --mount-error-draw every run tells the stack its chair's Kinect mounts off
by that error from the true ones (a draw: per run, seeded by its seed; wheelchair_nav.mount_error);
each run's entry gains "mount_error".
"""
import argparse
import math
import pathlib
import re
import sys

from wheelchair_nav.figures import fmt, median
from wheelchair_nav.json_file import write_json
from wheelchair_nav.launch import package_root
from wheelchair_nav.mount_error import add_mount_error_arguments, spec_from_args
from wheelchair_nav.options import json_output, results_parser, seeds_arg

sys.path.insert(0, str(pathlib.Path(__file__).resolve().parent))
from bench_square import run_square  # noqa: E402

ROOT = package_root()
WORLDS = {"mocap_lab": 2.0, "sparse_room": 2.0, "corridor_loop": 4.0, "cluttered_room": 2.0}  # loop side, m
CHAIRS = {"paper": "platform_paper.yaml", "opposite_bias": "platform_opposite_bias.yaml",
          "low_camera": "platform_low_camera.yaml"}  # true platform; the profile is config/chairs/<name>.yaml
# key: (how to read it from a run's square.json, "worst" direction)
KEYS = {"fused_pos_err_pct": (("fused", "pos_err_pct"), "max"),
        "fused_heading_err_pct": (("fused", "heading_err_pct"), "max"),
        "improvement_position": (("improvement", "position"), "min"),
        "improvement_heading": (("improvement", "heading"), "min"),
        "frames_ratio": (("frames_ratio",), "min"),
        "nis_per_dof": (("nis_per_dof",), "nis")}
# Issue 12's targets: every cell, and the median cell.
CELL_MAX = {"fused_pos_err_pct": 0.5, "fused_heading_err_pct": 0.4}
MEDIAN_MAX = {"fused_pos_err_pct": 0.3, "fused_heading_err_pct": 0.25}
MIN_FRAMES_RATIO, NIS_RANGE = 0.9, (0.5, 2.0)


def dig(d, path):
    for k in path:
        d = d.get(k) if isinstance(d, dict) else None
    return d if isinstance(d, (int, float)) and math.isfinite(d) else None


def worst(values, how):
    values = [v for v in values if v is not None]
    if not values:
        return None
    if how == "nis":  # the farthest from 1 in log ratio
        return max(values, key=lambda v: abs(math.log(v)) if v > 0 else math.inf)
    return max(values) if how == "max" else min(values)


def summarize(runs):
    """The median over a cell's runs of each key (a failed run has none)."""
    return {k: median([r.get(k) for r in runs]) for k in KEYS}


def cell_problems(cell):
    """Why a cell misses the targets ([] when it meets them)."""
    failed = sum(bool(r.get("failed")) for r in cell["runs"])
    why = [f"{failed} run(s) failed"] if failed else []
    checks = [(k, lambda v, m=m: v <= m, f"> {m}") for k, m in CELL_MAX.items()]
    checks += [("frames_ratio", lambda v: v >= MIN_FRAMES_RATIO, f"< {MIN_FRAMES_RATIO}"),
               ("nis_per_dof", lambda v: NIS_RANGE[0] <= v <= NIS_RANGE[1], "outside {}-{}".format(*NIS_RANGE))]
    for k, ok, miss in checks:
        if cell[k] is None:
            why.append(f"no {k}")
        elif not ok(cell[k]):
            why.append(f"{k} {fmt(cell[k])} {miss}")
    return why


def names_arg(known):
    def parse(text):
        names = [n for n in text.split(",") if n]
        unknown = [n for n in names if n not in known]
        if unknown:
            raise argparse.ArgumentTypeError(f"unknown {', '.join(unknown)} (known: {', '.join(known)})")
        return names
    return parse


def launch_has_arg(name):
    text = (ROOT / "launch" / "bench_square.launch").read_text()
    return re.search(rf'<arg\s+name="{name}"', text) is not None


def print_table(cells, rows):
    heads = ["pos %", "heading %", "improv. pos", "improv. head", "frames", "NIS/dof"]
    print(f"{'world':<15} {'chair':<14} {'seeds':>5} " + " ".join(f"{h:>12}" for h in heads))
    for c in cells + rows:
        print(f"{c['world']:<15} {c['chair']:<14} {c['seeds']:>5} " + " ".join(f"{fmt(c[k], 3):>12}" for k in KEYS))


def main():
    parser = results_parser(__doc__)
    parser.add_argument("--scheme", choices=["fused", "encoder"], default="fused",
                        help="the pose the controller closes on (default fused: the chair drives the loop)")
    parser.add_argument("--seeds", type=seeds_arg, default=seeds_arg("1-2"), help="e.g. 1-3 or 1,4 (default 1-2)")
    parser.add_argument("--loops", type=int, default=3)
    parser.add_argument("--worlds", type=names_arg(WORLDS), default=list(WORLDS))
    parser.add_argument("--chairs", type=names_arg(CHAIRS), default=list(CHAIRS))
    parser.add_argument("--json", help="default: <results>/matrix.json")
    add_mount_error_arguments(parser)
    a = parser.parse_args()
    mount_error = spec_from_args(a)
    json_path = json_output(a, "matrix.json")
    json_path.parent.mkdir(parents=True, exist_ok=True)
    chair_arg = launch_has_arg("chair")
    if not chair_arg:
        print("matrix: bench_square.launch has no 'chair' arg yet: the stack runs with its default chair profile",
              file=sys.stderr)

    cells = [{"world": w, "chair": c, "seeds": len(a.seeds), "runs": []} for w in a.worlds for c in a.chairs]

    def report():
        """The cells' figures and the worst and median rows; written after every run."""
        for cell in cells:
            cell.update(summarize(cell["runs"]))
        done = [c for c in cells if c["runs"]]
        rows = {"worst": {k: worst([c[k] for c in done], how) for k, (_, how) in KEYS.items()},
                "median": {k: median([c[k] for c in done]) for k in KEYS}}
        write_json(json_path, {"cells": cells, **rows})
        return rows

    for cell in cells:
        world, chair = cell["world"], cell["chair"]
        side = WORLDS[world]
        launch_args = {"side": side}
        profile = ROOT / "config" / "chairs" / f"{chair}.yaml" if chair_arg else None
        for seed in a.seeds:
            print(f"matrix: {world} x {chair}, seed {seed}, {a.loops} loop(s) of {side:g} m ...", flush=True)
            figures, run_dir = run_square(a.results, a.loops, seed, "ccw", world=ROOT / "worlds" / f"{world}.yaml",
                                          platform=ROOT / "config" / CHAIRS[chair], plots=False, scheme=a.scheme,
                                          mode="online", launch_args=launch_args, chair=profile,
                                          mount_error=mount_error,
                                          tag=f"matrix/{world}_{chair}_seed{seed}_loops{a.loops}")
            run = ({"seed": seed, "failed": True, "log": str(run_dir / "roslaunch.log")} if figures is None
                   else {"seed": seed, **{k: dig(figures, p) for k, (p, _) in KEYS.items()}})
            if figures is not None and "mount_error" in figures:
                run["mount_error"] = figures["mount_error"]["cameras"]
            cell["runs"].append(run)
            report()

    rows = report()
    print_table(cells, [{"world": name, "chair": "", "seeds": "", **rows[name]} for name in ("worst", "median")])
    failed = 0
    for cell in cells:
        why = cell_problems(cell)
        failed += bool(why)
        print(f"{'FAIL' if why else 'PASS'} {cell['world']} x {cell['chair']}" + (": " + "; ".join(why) if why else ""))
    med = rows["median"]
    median_why = [f"median {k} {fmt(med[k])} > {limit}" for k, limit in MEDIAN_MAX.items()
                  if med[k] is None or med[k] > limit]
    ok = not failed and not median_why
    print(f"{'PASS' if ok else 'FAIL'} overall: {len(cells) - failed}/{len(cells)} cells pass"
          + ("; " + "; ".join(median_why) if median_why else "") + f" (JSON: {json_path})")
    return 0 if ok else 1


if __name__ == "__main__":
    sys.exit(main())
