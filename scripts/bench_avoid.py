#!/usr/bin/python3
"""./wheelchair bench avoid: the paper's obstacle-avoidance experiment (V-C/D), headless.

One run: the chair starts at (0, 0) heading 0 in worlds/paper_avoidance.yaml, the goal is
(-2.5, 2.5) with an obstacle on the way; the planner replans once the obstacle Kinect maps it.
Writes one JSON object (default results/avoid.json): goal_err_m, min_clearance_m, collided,
obstacle_map_err_m, plan_ms, replans, reached, and a Fig. 9-style PNG (truth, the controller's
pose estimate, the mapped obstacle, the commanded path).

With --seeds A-B (and --schemes encoder,fused) it runs every seed of every scheme one after the
other and writes results/avoid_seeds.json: every run's figures and, per scheme, the medians,
the collision and reached counts; it prints the README's side-by-side table.

--chair F tells the stack that chair profile (default config/chairs/paper.yaml; the platform is
the truth). --mount-error / --mount-error-draw tell it the Kinect mounts off by that error from
the true ones (a draw: per run, seeded by its seed; wheelchair_nav.mount_error): the run's
<run dir>/chair_told.yaml, and its JSON gains "mount_error".
"""
import pathlib
import shutil
import subprocess
import sys

from wheelchair_nav.figures import fmt, median
from wheelchair_nav.json_file import read_json, write_json
from wheelchair_nav.launch import package_root, path_args, run_launch
from wheelchair_nav.mount_error import add_mount_error_arguments, describe, spec_from_args, write_told_profile
from wheelchair_nav.options import json_output, results_parser, seeds_arg

PLOT = pathlib.Path(__file__).resolve().parent / "plot_avoid.py"  # scripts/, or lib/wheelchair_nav/


def run_avoid(results, scheme, seed, world=None, platform=None, json_path=None, plots=True, trace=False, timeout_s=400,
              chair=None, mount_error=None):
    """One run; returns (figures dict or None, run directory). timeout_s: wall limit of the launch.
    chair: the profile the stack is told (default the launch file's); mount_error: a MountErrorSpec."""
    run_dir = pathlib.Path(results) / f"avoid_{scheme}_seed{seed}"
    shutil.rmtree(run_dir, ignore_errors=True)
    run_dir.mkdir(parents=True)
    json_path = pathlib.Path(json_path) if json_path else run_dir / "avoid.json"
    json_path.parent.mkdir(parents=True, exist_ok=True)
    json_path.unlink(missing_ok=True)
    told = None
    if mount_error is not None and mount_error.active:
        root = package_root()
        told = write_told_profile(chair or root / "config" / "chairs" / "paper.yaml",
                                  platform or root / "config" / "platform_paper.yaml", mount_error, seed,
                                  run_dir.resolve() / "chair_told.yaml")
        chair = told["profile"]
    args = {"scheme": scheme, "seed": seed, "json": json_path.resolve(), "output_prefix": run_dir / "avoid"}
    args.update(path_args(world=world, platform_file=platform, chair=chair))
    if trace:
        args["trace_bag"] = (run_dir / "trace.bag").resolve()
    code, wall = run_launch("bench_avoid.launch", args, run_dir / "roslaunch.log", timeout_s)
    if not json_path.exists():
        print(f"avoid: run failed (roslaunch exit {code}); see {run_dir / 'roslaunch.log'}", file=sys.stderr)
        return None, run_dir
    figures = read_json(json_path)
    figures.update({"scheme": scheme, "seed": seed, "wall_time_s": round(wall, 1)})
    if told is not None:
        figures["mount_error"] = told
    write_json(json_path, figures)
    if plots:
        subprocess.run([sys.executable, str(PLOT), str(run_dir / "avoid"), str(json_path),
                        f"obstacle avoidance, {scheme} scheme, seed {seed}"], stdout=subprocess.DEVNULL)
    return figures, run_dir


def summarise(runs, seeds):
    """Per scheme: medians over the seeds that produced figures, and the counts the issue asks for."""
    return {
        "seeds": len(seeds),
        "runs_with_figures": len(runs),
        "collided": sum(1 for r in runs if r["collided"]),
        "reached": sum(1 for r in runs if r["reached"]),
        "median": {k: median([r.get(k) for r in runs])
                   for k in ("goal_err_m", "obstacle_map_err_m", "min_clearance_m", "plan_ms", "replans")},
        "max_goal_err_m": max((r["goal_err_m"] for r in runs), default=None),
        "min_clearance_m": min((r["min_clearance_m"] for r in runs), default=None),
    }


def print_table(summary):
    schemes = [s for s in ("encoder", "fused") if s in summary]
    print(f"| seeds {summary['seeds_text']} | " + " | ".join(f"{s} scheme" for s in schemes) + " |")
    print("|---|" + "---|" * len(schemes))
    rows = [("collisions", lambda m: f"{m['collided']} / {m['seeds']}"),
            ("goal reached", lambda m: f"{m['reached']} / {m['seeds']}"),
            ("median goal error", lambda m: f"{fmt(m['median']['goal_err_m'], 3)} m"),
            ("worst goal error", lambda m: f"{fmt(m['max_goal_err_m'], 3)} m"),
            ("median obstacle map error", lambda m: f"{fmt(m['median']['obstacle_map_err_m'], 3)} m"),
            ("median / least clearance", lambda m: f"{fmt(m['median']['min_clearance_m'], 3)} / "
                                                   f"{fmt(m['min_clearance_m'], 3)} m"),
            ("median plan time", lambda m: f"{fmt(m['median']['plan_ms'], 1)} ms"),
            ("median replans", lambda m: f"{fmt(m['median']['replans'], 1)}")]
    for name, cell in rows:
        print(f"| {name} | " + " | ".join(cell(summary[s]) for s in schemes) + " |")


def run_seeds(results, schemes, seeds_text, world, platform, chair=None, mount_error=None):
    seeds = seeds_arg(seeds_text)
    out_path = pathlib.Path(results) / "avoid_seeds.json"
    runs = {s: [] for s in schemes}
    failed = []
    for seed in seeds:
        for scheme in schemes:
            f, run_dir = run_avoid(results, scheme, seed, world, platform, chair=chair, mount_error=mount_error)
            if f is None:
                failed.append({"scheme": scheme, "seed": seed})
                continue
            runs[scheme].append(f)
            print(f"{scheme} seed {seed}: {'reached' if f['reached'] else 'NOT reached'}, goal {fmt(f['goal_err_m'], 3)} m, "
                  f"map {fmt(f['obstacle_map_err_m'], 3)} m, clearance {fmt(f['min_clearance_m'], 3)} m"
                  f"{' COLLIDED' if f['collided'] else ''}", flush=True)
    summary = {"seeds_text": seeds_text, "seeds": len(seeds), "failed_runs": failed}
    summary.update({s: summarise(runs[s], seeds) for s in schemes})
    write_json(out_path, {"summary": summary, "runs": runs})
    print_table(summary)
    print(f"  all runs: {out_path}")
    return 0 if not failed else 1


def print_run(scheme, seed, f):
    """One run's figures, as a line."""
    print(f"avoid, {scheme} scheme, seed {seed}: {'reached' if f['reached'] else 'NOT reached'}; "
          f"goal error {fmt(f['goal_err_m'], 3)} m, min clearance {fmt(f['min_clearance_m'], 3)} m"
          f"{' COLLIDED' if f['collided'] else ''}, obstacle map error {fmt(f['obstacle_map_err_m'], 3)} m, "
          f"plan {fmt(f['plan_ms'], 1)} ms, {f['replans']} replans")


def main():
    parser = results_parser(__doc__)
    parser.add_argument("--scheme", choices=["encoder", "fused"], default="fused")
    parser.add_argument("--seed", type=int, default=1)
    parser.add_argument("--world")
    parser.add_argument("--platform", help="the simulated truth: platform YAML file (default config/platform_paper.yaml)")
    parser.add_argument("--chair", help="the chair profile the software is told (default config/chairs/paper.yaml)")
    parser.add_argument("--json", help="default: results/avoid.json")
    parser.add_argument("--trace", action="store_true",
                        help="also record the fusion verdicts, ICP results and controller states into the run's trace.bag")
    parser.add_argument("--seeds", help="a sweep, e.g. 1-20: writes results/avoid_seeds.json and prints the table")
    parser.add_argument("--schemes", default="encoder,fused", help="with --seeds (default encoder,fused)")
    add_mount_error_arguments(parser)
    a = parser.parse_args()
    mount_error = spec_from_args(a)
    if a.seeds:
        return run_seeds(a.results, a.schemes.split(","), a.seeds, a.world, a.platform, a.chair, mount_error)
    json_path = json_output(a, "avoid.json")
    f, run_dir = run_avoid(a.results, a.scheme, a.seed, a.world, a.platform, json_path, trace=a.trace,
                           chair=a.chair, mount_error=mount_error)
    if f is None:
        return 1
    print_run(a.scheme, a.seed, f)
    for line in describe(f["mount_error"]) if "mount_error" in f else []:
        print(line)
    print(f"  figures: {json_path}; plot and CSVs: {run_dir}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
