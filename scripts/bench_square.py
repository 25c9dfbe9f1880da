#!/usr/bin/python3
"""./wheelchair bench square: one square-loop experiment (paper V-A), headless.

Runs launch/bench_square.launch (simulator, encoder odometry, encoder-only controller,
evaluator, square driver), writes its figures as one JSON object (default
results/square.json) plus TUM trajectories, error CSVs and Fig. 6/7-style plots beside it.
"""
import argparse
import pathlib
import shutil
import sys

sys.path.insert(0, str(pathlib.Path(__file__).resolve().parent))
import wheelchair_bench as wb  # noqa: E402


def run_square(results, loops, seed, direction, world=None, platform=None, rate=5.0, json_path=None, tag=None,
               plots=True):
    """Runs one experiment; returns (figures dict or None, run directory)."""
    tag = tag or f"square_{direction}_seed{seed}_loops{loops}"
    run_dir = pathlib.Path(results) / tag
    shutil.rmtree(run_dir, ignore_errors=True)
    run_dir.mkdir(parents=True)
    json_path = pathlib.Path(json_path) if json_path else run_dir / "square.json"
    json_path.parent.mkdir(parents=True, exist_ok=True)
    json_path.unlink(missing_ok=True)
    args = {"loops": loops, "seed": seed, "direction": direction, "rate": rate,
            "output_dir": run_dir, "prefix": "square", "json": json_path.resolve()}
    if world:
        args["world"] = pathlib.Path(world).resolve()
    if platform:
        args["platform_file"] = pathlib.Path(platform).resolve()
    # Sim time per loop is about 50 s; allow generously for a loaded machine.
    code, wall = wb.run_launch("bench_square.launch", args, run_dir / "roslaunch.log", 120 + 60 * loops / rate * 3)
    if not json_path.exists():
        print(f"square: run failed (roslaunch exit {code}); see {run_dir / 'roslaunch.log'}", file=sys.stderr)
        return None, run_dir
    figures = wb.read_json(json_path)
    figures["wall_time_s"] = round(wall, 1)
    if plots:
        done = wb.plot(run_dir / "square", ["encoder"],
                       f"{loops} {direction.upper()} square loop(s), seed {seed}: encoder-only odometry vs ground truth")
        if done.returncode != 0:
            print(f"square: plotting failed: {done.stderr.strip()}", file=sys.stderr)
    return figures, run_dir


def main():
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("--results", default="results")
    parser.add_argument("--loops", type=int, default=1)
    parser.add_argument("--seed", type=int, default=1)
    parser.add_argument("--direction", choices=["cw", "ccw"], default="ccw")
    parser.add_argument("--world", help="world YAML file (default worlds/mocap_lab.yaml)")
    parser.add_argument("--platform", help="platform YAML file (default config/platform_paper.yaml)")
    parser.add_argument("--rate", type=float, default=5.0, help="real-time factor of the simulation")
    parser.add_argument("--json", help="where to write the figures (default results/square.json)")
    a = parser.parse_args()
    json_path = a.json or str(pathlib.Path(a.results) / "square.json")
    figures, run_dir = run_square(a.results, a.loops, a.seed, a.direction, a.world, a.platform, a.rate, json_path)
    if figures is None:
        return 1
    e = figures["encoder"]
    print(f"square: {a.loops} {a.direction.upper()} loop(s), seed {a.seed}: distance {figures['distance_m']:.2f} m, "
          f"rotation {figures['rotation_deg']:.0f} deg")
    print(f"  encoder-only: final position error {e['final_pos_err_m']:.3f} m ({wb.fmt(e['pos_err_pct'])} % of distance), "
          f"heading error {e['heading_err_deg']:.1f} deg ({wb.fmt(e['heading_err_pct'])} % of rotation), "
          f"ATE {e['ate_rmse_m']:.3f} m")
    print(f"  figures: {json_path}; trajectories and plots: {run_dir}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
