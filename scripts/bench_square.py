#!/usr/bin/python3
"""./wheelchair bench square: one square-loop experiment (paper V-A), headless.

Runs launch/bench_square.launch (simulator, encoder odometry, encoder-only controller,
evaluator, square driver), writes its figures as one JSON object (default
results/square.json) plus TUM trajectories, error CSVs and Fig. 6/7-style plots beside it.
"""
import pathlib
import shutil
import subprocess
import sys

from wheelchair_nav.figures import fmt
from wheelchair_nav.json_file import read_json, write_json
from wheelchair_nav.launch import package_root, path_args, run_launch
from wheelchair_nav.mount_error import add_mount_error_arguments, describe, spec_from_args, write_told_profile
from wheelchair_nav.options import json_output, results_parser
from wheelchair_nav.sensor_timing import add_timing_arguments, timing_launch_args, timing_record

PLOT = pathlib.Path(__file__).resolve().parent / "plot_trajectories.py"  # scripts/, or lib/wheelchair_nav/


def plot(prefix_path, estimates, title):
    """Fig. 6/7-style PNGs from the evaluator's TUM and CSV files."""
    truth = f"{prefix_path}_truth.tum"
    cmd = [sys.executable, str(PLOT), "--truth", truth, "--out-prefix", str(prefix_path), "--title", title]
    for name in estimates:
        cmd += ["--estimate", f"{name}={prefix_path}_{name}.tum", "--errors", f"{name}={prefix_path}_{name}_errors.csv"]
    return subprocess.run(cmd, stdout=subprocess.DEVNULL, stderr=subprocess.PIPE, text=True)


def run_square(results, loops, seed, direction, world=None, platform=None, rate=None, json_path=None, tag=None,
               plots=True, scheme="encoder", mode=None, calibration=None, calibrate_to=None, record=None,
               launch_args=None, chair=None, mount_error=None):
    """Runs one experiment; returns (figures dict or None, run directory).

    mode None: encoder odometry only. mode online|offline: the ICP odometry and the EKF run
    too and the ICP-updated estimate is evaluated ("fused"); scheme picks the controller's pose.
    launch_args: more bench_square.launch arguments (bench faults: faults, encoder_counter_bits).
    platform: the simulated truth (config/platform_*.yaml); chair: the chair profile the
    software is told (config/chairs/*.yaml; default the launch file's, the paper chair).
    mount_error: a MountErrorSpec (wheelchair_nav.mount_error); when active the stack is told
    <run dir>/chair_told.yaml, the chair's profile with its mounts the true ones (the platform's)
    composed with the errors (drawn with this seed), and the JSON gains "mount_error".
    """
    fused = mode is not None or scheme == "fused"
    mode = mode or "online"
    tag = tag or (f"square_{direction}_seed{seed}_loops{loops}" +
                  (f"_{scheme}_{mode}" if fused else ""))
    run_dir = pathlib.Path(results) / tag
    shutil.rmtree(run_dir, ignore_errors=True)
    run_dir.mkdir(parents=True)
    json_path = pathlib.Path(json_path) if json_path else run_dir / "square.json"
    json_path.parent.mkdir(parents=True, exist_ok=True)
    json_path.unlink(missing_ok=True)
    told = None
    if mount_error is not None and mount_error.active:
        told = told_profile(run_dir, chair, platform, mount_error, seed)
        chair = told["profile"]
    args = {"loops": loops, "seed": seed, "direction": direction, "scheme": scheme, "fused": str(fused).lower(),
            "mode": mode, "output_dir": run_dir, "prefix": "square", "json": json_path.resolve()}
    if rate is not None:
        args["rate"] = rate
    args.update(path_args(calibration=calibration, calibrate_to=calibrate_to, record=record, world=world,
                          platform_file=platform, chair=chair))
    args.update(launch_args or {})
    # Sim time per loop is about 50 s; allow generously for a loaded machine.
    # Offline runs in lockstep at about half real time on 2 cores.
    speed = rate if rate else (5.0 if not fused else (1.0 if mode == "online" else 0.4))
    code, wall = run_launch("bench_square.launch", args, run_dir / "roslaunch.log", 120 + 60 * loops / speed * 2)
    if not json_path.exists():
        print(f"square: run failed (roslaunch exit {code}); see {run_dir / 'roslaunch.log'}", file=sys.stderr)
        return None, run_dir
    figures = read_json(json_path)
    figures["wall_time_s"] = round(wall, 1)
    estimates = ["encoder"]
    if fused and "fused" in figures:
        estimates.append("fused")
        e, f = figures["encoder"], figures["fused"]
        ratio = lambda a, b: (a / b) if (a is not None and b) else None  # noqa: E731
        figures["improvement"] = {"position": ratio(e["final_pos_err_m"], f["final_pos_err_m"]),
                                  "heading": ratio(e["heading_err_deg"], f["heading_err_deg"])}
        write_json(json_path, figures)
    if told is not None:
        figures["mount_error"] = told
        write_json(json_path, figures)
    if json_path != run_dir / "square.json":  # the run directory keeps its own copy (demo --reuse)
        write_json(run_dir / "square.json", figures)
    if plots:
        what = "encoder-only odometry" if len(estimates) == 1 else f"encoder-only vs ICP-updated odometry ({scheme} control, {mode})"
        done = plot(run_dir / "square", estimates,
                       f"{loops} {direction.upper()} square loop(s), seed {seed}: {what} vs ground truth")
        if done.returncode != 0:
            print(f"square: plotting failed: {done.stderr.strip()}", file=sys.stderr)
    return figures, run_dir


def told_profile(run_dir, chair, platform, spec, seed):
    """Writes <run_dir>/chair_told.yaml (see run_square); returns the record of its mounts."""
    root = package_root()
    return write_told_profile(chair or root / "config" / "chairs" / "paper.yaml",
                              platform or root / "config" / "platform_paper.yaml", spec, seed,
                              pathlib.Path(run_dir).resolve() / "chair_told.yaml")


def print_errors(label, e):
    """One estimate's final errors, as a line of the summary."""
    print(f"  {label} final position error {e['final_pos_err_m']:.3f} m ({fmt(e['pos_err_pct'])} % of distance), "
          f"heading error {e['heading_err_deg']:.1f} deg ({fmt(e['heading_err_pct'])} % of rotation), "
          f"ATE {e['ate_rmse_m']:.3f} m")


def main():
    parser = results_parser(__doc__)
    parser.add_argument("--loops", type=int, default=1)
    parser.add_argument("--seed", type=int, default=1)
    parser.add_argument("--direction", choices=["cw", "ccw"], default="ccw")
    parser.add_argument("--world", help="world YAML file (default worlds/mocap_lab.yaml)")
    parser.add_argument("--platform", help="the simulated truth: platform YAML file (default config/platform_paper.yaml)")
    parser.add_argument("--chair", help="the chair profile the software is told (default config/chairs/paper.yaml)")
    parser.add_argument("--rate", type=float, help="real-time factor (default: 5 encoder-only, 1 online, 3 offline)")
    parser.add_argument("--scheme", choices=["encoder", "fused"], default="encoder",
                        help="pose the controller closes on: odom (encoder) or map (ICP-updated)")
    parser.add_argument("--mode", choices=["online", "offline"],
                        help="run the ICP odometry and EKF: online in real time, offline in lockstep")
    parser.add_argument("--calibration", help="covariance YAML for the EKF (default: built-in)")
    parser.add_argument("--record", help="also record the run into this bag (encoders, depth images, camera info, "
                        "tf_static, ground truth, cmd_vel; lz4), for calibrate_from_bag and replay")
    parser.add_argument("--calibrate-to", help="also estimate the EKF's covariances from this run (paper V-A/B), write them here")
    parser.add_argument("--json", help="where to write the figures (default results/square.json)")
    add_mount_error_arguments(parser)
    add_timing_arguments(parser)
    a = parser.parse_args()
    json_path = json_output(a, "square.json")
    figures, run_dir = run_square(a.results, a.loops, a.seed, a.direction, a.world, a.platform, a.rate, json_path,
                                  scheme=a.scheme, mode=a.mode, calibration=a.calibration, calibrate_to=a.calibrate_to,
                                  record=a.record, chair=a.chair, mount_error=spec_from_args(a),
                                  launch_args=timing_launch_args(a))
    if figures is None:
        return 1
    if timing_record(a):
        figures["sensor_timing"] = timing_record(a)
        for path in {json_path, run_dir / "square.json"}:
            write_json(path, figures)
    print(f"square: {a.loops} {a.direction.upper()} loop(s), seed {a.seed}: distance {figures['distance_m']:.2f} m, "
          f"rotation {figures['rotation_deg']:.0f} deg")
    for line in describe(figures["mount_error"]) if "mount_error" in figures else []:
        print(line)
    if "sensor_timing" in figures:
        print("  sensor timing: " + ", ".join(f"{k} {v:g}" for k, v in figures["sensor_timing"].items()))
    print_errors("encoder-only:", figures["encoder"])
    if "fused" in figures:
        print_errors("ICP-updated: ", figures["fused"])
        imp = figures["improvement"]
        print(f"  improvement: position x{fmt(imp['position'], 1)}, heading x{fmt(imp['heading'], 1)}; "
              f"frames received {figures.get('frames_received')}, registered {figures.get('frames_registered')}, "
              f"rejected {figures.get('frames_rejected')}; ICP {fmt(figures['icp']['ms_p50'])} ms p50, "
              f"{fmt(figures['icp']['ms_p95'])} ms p95")
    print(f"  figures: {json_path}; trajectories and plots: {run_dir}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
