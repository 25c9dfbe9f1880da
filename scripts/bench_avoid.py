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
"""
import argparse
import json
import pathlib
import shutil
import statistics
import subprocess
import sys

sys.path.insert(0, str(pathlib.Path(__file__).resolve().parent))
import wheelchair_bench as wb  # noqa: E402


def run_avoid(results, scheme, seed, world=None, platform=None, json_path=None, plots=True, trace=False, timeout_s=400):
    """One run; returns (figures dict or None, run directory). timeout_s: wall limit of the launch."""
    run_dir = pathlib.Path(results) / f"avoid_{scheme}_seed{seed}"
    shutil.rmtree(run_dir, ignore_errors=True)
    run_dir.mkdir(parents=True)
    json_path = pathlib.Path(json_path) if json_path else run_dir / "avoid.json"
    json_path.parent.mkdir(parents=True, exist_ok=True)
    json_path.unlink(missing_ok=True)
    args = {"scheme": scheme, "seed": seed, "json": json_path.resolve(), "output_prefix": run_dir / "avoid"}
    if world:
        args["world"] = pathlib.Path(world).resolve()
    if platform:
        args["platform_file"] = pathlib.Path(platform).resolve()
    if trace:
        args["trace_bag"] = (run_dir / "trace.bag").resolve()
    code, wall = wb.run_launch("bench_avoid.launch", args, run_dir / "roslaunch.log", timeout_s)
    if not json_path.exists():
        print(f"avoid: run failed (roslaunch exit {code}); see {run_dir / 'roslaunch.log'}", file=sys.stderr)
        return None, run_dir
    figures = wb.read_json(json_path)
    figures.update({"scheme": scheme, "seed": seed, "wall_time_s": round(wall, 1)})
    json_path.write_text(json.dumps(figures, indent=2) + "\n")
    if plots:
        subprocess.run([sys.executable, str(wb.SCRIPTS / "plot_avoid.py"), str(run_dir / "avoid"), str(json_path),
                        f"obstacle avoidance, {scheme} scheme, seed {seed}"], stdout=subprocess.DEVNULL)
    return figures, run_dir


def parse_seeds(text):
    """'1-20' or '1,4,7' or '3'."""
    seeds = []
    for part in text.split(","):
        lo, _, hi = part.partition("-")
        seeds.extend(range(int(lo), int(hi or lo) + 1))
    return seeds


def summarise(runs, seeds):
    """Per scheme: medians over the seeds that produced figures, and the counts the issue asks for."""
    def med(key):
        values = [r[key] for r in runs if r.get(key) is not None]
        return statistics.median(values) if values else None
    return {
        "seeds": len(seeds),
        "runs_with_figures": len(runs),
        "collided": sum(1 for r in runs if r["collided"]),
        "reached": sum(1 for r in runs if r["reached"]),
        "median": {k: med(k) for k in ("goal_err_m", "obstacle_map_err_m", "min_clearance_m", "plan_ms", "replans")},
        "max_goal_err_m": max((r["goal_err_m"] for r in runs), default=None),
        "min_clearance_m": min((r["min_clearance_m"] for r in runs), default=None),
    }


def print_table(summary):
    schemes = [s for s in ("encoder", "fused") if s in summary]
    print(f"| seeds {summary['seeds_text']} | " + " | ".join(f"{s} scheme" for s in schemes) + " |")
    print("|---|" + "---|" * len(schemes))
    rows = [("collisions", lambda m: f"{m['collided']} / {m['seeds']}"),
            ("goal reached", lambda m: f"{m['reached']} / {m['seeds']}"),
            ("median goal error", lambda m: f"{wb.fmt(m['median']['goal_err_m'], 3)} m"),
            ("worst goal error", lambda m: f"{wb.fmt(m['max_goal_err_m'], 3)} m"),
            ("median obstacle map error", lambda m: f"{wb.fmt(m['median']['obstacle_map_err_m'], 3)} m"),
            ("median / least clearance", lambda m: f"{wb.fmt(m['median']['min_clearance_m'], 3)} / "
                                                   f"{wb.fmt(m['min_clearance_m'], 3)} m"),
            ("median plan time", lambda m: f"{wb.fmt(m['median']['plan_ms'], 1)} ms"),
            ("median replans", lambda m: f"{wb.fmt(m['median']['replans'], 1)}")]
    for name, cell in rows:
        print(f"| {name} | " + " | ".join(cell(summary[s]) for s in schemes) + " |")


def run_seeds(results, schemes, seeds_text, world, platform):
    seeds = parse_seeds(seeds_text)
    out_path = pathlib.Path(results) / "avoid_seeds.json"
    runs = {s: [] for s in schemes}
    failed = []
    for seed in seeds:
        for scheme in schemes:
            f, run_dir = run_avoid(results, scheme, seed, world, platform)
            if f is None:
                failed.append({"scheme": scheme, "seed": seed})
                continue
            runs[scheme].append(f)
            print(f"{scheme} seed {seed}: {'reached' if f['reached'] else 'NOT reached'}, goal {wb.fmt(f['goal_err_m'], 3)} m, "
                  f"map {wb.fmt(f['obstacle_map_err_m'], 3)} m, clearance {wb.fmt(f['min_clearance_m'], 3)} m"
                  f"{' COLLIDED' if f['collided'] else ''}", flush=True)
    summary = {"seeds_text": seeds_text, "seeds": len(seeds), "failed_runs": failed}
    summary.update({s: summarise(runs[s], seeds) for s in schemes})
    out_path.write_text(json.dumps({"summary": summary, "runs": runs}, indent=2) + "\n")
    print_table(summary)
    print(f"  all runs: {out_path}")
    return 0 if not failed else 1


def main():
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("--results", default="results")
    parser.add_argument("--scheme", choices=["encoder", "fused"], default="fused")
    parser.add_argument("--seed", type=int, default=1)
    parser.add_argument("--world")
    parser.add_argument("--platform")
    parser.add_argument("--json", help="default: results/avoid.json")
    parser.add_argument("--trace", action="store_true",
                        help="also record the fusion verdicts, ICP results and controller states into the run's trace.bag")
    parser.add_argument("--seeds", help="a sweep, e.g. 1-20: writes results/avoid_seeds.json and prints the table")
    parser.add_argument("--schemes", default="encoder,fused", help="with --seeds (default encoder,fused)")
    a = parser.parse_args()
    if a.seeds:
        return run_seeds(a.results, a.schemes.split(","), a.seeds, a.world, a.platform)
    json_path = pathlib.Path(a.json) if a.json else pathlib.Path(a.results) / "avoid.json"
    f, run_dir = run_avoid(a.results, a.scheme, a.seed, a.world, a.platform, json_path, trace=a.trace)
    if f is None:
        return 1
    print(f"avoid, {a.scheme} scheme, seed {a.seed}: {'reached' if f['reached'] else 'NOT reached'}; "
          f"goal error {wb.fmt(f['goal_err_m'], 3)} m, min clearance {wb.fmt(f['min_clearance_m'], 3)} m"
          f"{' COLLIDED' if f['collided'] else ''}, obstacle map error {wb.fmt(f['obstacle_map_err_m'], 3)} m, "
          f"plan {wb.fmt(f['plan_ms'], 1)} ms, {f['replans']} replans")
    print(f"  figures: {json_path}; plot and CSVs: {run_dir}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
