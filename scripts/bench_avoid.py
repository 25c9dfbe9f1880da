#!/usr/bin/python3
"""./wheelchair bench avoid: the paper's obstacle-avoidance experiment (V-C/D), headless.

One run: the chair starts at (0, 0) heading 0 in worlds/paper_avoidance.yaml, the goal is
(-2.5, 2.5) with an obstacle on the way; the planner replans once the obstacle Kinect maps it.
Writes one JSON object (default results/avoid.json): goal_err_m, min_clearance_m, collided,
obstacle_map_err_m, plan_ms, replans, reached, and a Fig. 9-style PNG (truth, the controller's
pose estimate, the mapped obstacle, the commanded path).
"""
import argparse
import json
import pathlib
import shutil
import subprocess
import sys

sys.path.insert(0, str(pathlib.Path(__file__).resolve().parent))
import wheelchair_bench as wb  # noqa: E402


def run_avoid(results, scheme, seed, world=None, platform=None, json_path=None, plots=True):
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
    code, wall = wb.run_launch("bench_avoid.launch", args, run_dir / "roslaunch.log", 400)
    if not json_path.exists():
        print(f"avoid: run failed (roslaunch exit {code}); see {run_dir / 'roslaunch.log'}", file=sys.stderr)
        return None, run_dir
    figures = wb.read_json(json_path)
    figures.update({"scheme": scheme, "seed": seed, "wall_time_s": round(wall, 1)})
    json_path.write_text(json.dumps(figures, indent=2) + "\n")
    if plots:
        subprocess.run([sys.executable, str(wb.ROOT / "scripts" / "plot_avoid.py"), str(run_dir / "avoid"), str(json_path),
                        f"obstacle avoidance, {scheme} scheme, seed {seed}"], stdout=subprocess.DEVNULL)
    return figures, run_dir


def main():
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("--results", default="results")
    parser.add_argument("--scheme", choices=["encoder", "fused"], default="fused")
    parser.add_argument("--seed", type=int, default=1)
    parser.add_argument("--world")
    parser.add_argument("--platform")
    parser.add_argument("--json", help="default: results/avoid.json")
    a = parser.parse_args()
    json_path = pathlib.Path(a.json) if a.json else pathlib.Path(a.results) / "avoid.json"
    f, run_dir = run_avoid(a.results, a.scheme, a.seed, a.world, a.platform, json_path)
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
