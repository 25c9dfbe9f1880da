#!/usr/bin/python3
"""./wheelchair demo: the stack's main job in about 2 minutes of real time, headless.

1. One 2 x 2 m CCW square loop, online (real time, both Kinects at 30 Hz), the controller
   steering on the ICP-updated pose (paper IV-B); the same run evaluates the encoder-only
   odometry against the motion-capture truth beside it, so the improvement (encoder-only
   error / ICP-updated error, position and heading) is measured on one motion. Target: x10.
2. The paper's obstacle-avoidance scenario (V-C/D) with the ICP-updated scheme, one seed: the
   chair turns towards the goal, its obstacle Kinect maps the obstacle on the straight line,
   the planner replans around it, the chair drives to the goal. One seed is the whole scenario;
   it cannot run faster than real time, as the ICP runs online.

Prints a table of both with the wall time of each part, writes results/summary.json and the
plots results/demo_square_trajectory.png, demo_square_errors.png (Figs. 6/7 style) and
results/demo_avoid.png (Fig. 9 style); each run's own files stay in its directory.

results/summary.json:
  demo                 "quick"
  square               loops, seed, direction, scheme ("fused": the controller's pose), mode
                       ("online"), distance_m, rotation_deg, frames_received, frames_registered,
                       icp_ms_p95, wall_s, run_dir, ok (the run gave figures), and per
                       estimate ("encoder", "fused"):
                       final_pos_err_m, pos_err_pct, heading_err_deg, heading_err_pct, ate_rmse_m
  square.improvement   position, heading (encoder-only error / ICP-updated error)
  avoid                scheme ("fused"), seed, reached, collided, goal_err_m, min_clearance_m,
                       obstacle_map_err_m, plan_ms, replans, wall_s, run_dir, ok
  targets              improvement_min, avoid_goal_err_max_m, avoid_map_err_max_m
  checks               name -> true/false (each target; a failed run is false)
  wall_s               square, avoid, total (seconds, this script; the build is not counted)
  plots                the PNG paths written under results/
Exit status 0 when every check holds.

./wheelchair demo --full [ARGS] runs the paper's tables instead (about 90 min; --full --help).
"""
import pathlib
import shutil
import sys
import time

from wheelchair_nav.figures import fmt
from wheelchair_nav.json_file import write_json
from wheelchair_nav.options import results_parser

sys.path.insert(0, str(pathlib.Path(__file__).resolve().parent))
from bench_avoid import run_avoid  # noqa: E402
from bench_square import run_square  # noqa: E402

# The bar for one online loop, and bench avoid's targets for the fused scheme (README).
TARGETS = {"improvement_min": 10.0, "avoid_goal_err_max_m": 0.10, "avoid_map_err_max_m": 0.05}
ERROR_KEYS = ["final_pos_err_m", "pos_err_pct", "heading_err_deg", "heading_err_pct", "ate_rmse_m"]
AVOID_TIMEOUT_S = 240
AVOID_KEYS = ["reached", "collided", "goal_err_m", "min_clearance_m", "obstacle_map_err_m", "plan_ms", "replans"]


def square_part(results, loops, seed):
    start = time.monotonic()
    figures, run_dir = run_square(results, loops, seed, "ccw", scheme="fused", mode="online", plots=True)
    out = {"loops": loops, "seed": seed, "direction": "ccw", "scheme": "fused", "mode": "online",
           "run_dir": str(run_dir), "ok": figures is not None and "fused" in figures}
    plots = []
    if out["ok"]:
        out.update({k: figures.get(k) for k in ["distance_m", "rotation_deg", "frames_received", "frames_registered"]})
        out["icp_ms_p95"] = figures["icp"]["ms_p95"]
        for estimate in ["encoder", "fused"]:
            out[estimate] = {k: figures[estimate].get(k) for k in ERROR_KEYS}
        out["improvement"] = figures["improvement"]
        for kind in ["trajectory", "errors"]:
            png = run_dir / f"square_{kind}.png"
            if png.exists():
                plots.append(str(shutil.copy(png, results / f"demo_square_{kind}.png")))
    out["wall_s"] = round(time.monotonic() - start, 1)
    return out, plots


def avoid_part(results, seed):
    start = time.monotonic()
    # A run takes about a minute; a stack that died at start-up should not hold the demo 400 s.
    figures, run_dir = run_avoid(results, "fused", seed, timeout_s=AVOID_TIMEOUT_S)
    out = {"scheme": "fused", "seed": seed, "run_dir": str(run_dir), "ok": figures is not None}
    plots = []
    if figures is not None:
        out.update({k: figures.get(k) for k in AVOID_KEYS})
        png = run_dir / "avoid_fig9.png"
        if png.exists():
            plots.append(str(shutil.copy(png, results / "demo_avoid.png")))
    out["wall_s"] = round(time.monotonic() - start, 1)
    return out, plots


def checks_of(square, avoid):
    def at_most(value, limit):
        return value is not None and value <= limit
    imp = square.get("improvement", {})
    return {
        "square_position_improvement": (imp.get("position") or 0.0) >= TARGETS["improvement_min"],
        "square_heading_improvement": (imp.get("heading") or 0.0) >= TARGETS["improvement_min"],
        "avoid_reached": bool(avoid.get("reached")),
        "avoid_no_collision": avoid.get("ok", False) and not avoid.get("collided", True),
        "avoid_goal_error": at_most(avoid.get("goal_err_m"), TARGETS["avoid_goal_err_max_m"]),
        "avoid_map_error": at_most(avoid.get("obstacle_map_err_m"), TARGETS["avoid_map_err_max_m"]),
    }


def mark(ok):
    return "ok" if ok else "FAILED"


def print_tables(square, avoid, checks, wall):
    print()
    print(f"| {square['loops']} CCW square loop, online, ICP-updated control, seed {square['seed']} "
          "| position error | heading error | % of distance / rotation |")
    print("|---|---|---|---|")
    if square["ok"]:
        for estimate, name in [("encoder", "encoder-only odometry"), ("fused", "ICP-updated odometry")]:
            e = square[estimate]
            print(f"| {name} | {fmt(e['final_pos_err_m'], 3)} m | {fmt(e['heading_err_deg'], 2)} deg | "
                  f"{fmt(e['pos_err_pct'])} % / {fmt(e['heading_err_pct'])} % |")
        imp = square["improvement"]
        print(f"| **improvement** (target x{TARGETS['improvement_min']:.0f}) | **x{fmt(imp['position'], 1)}** "
              f"{mark(checks['square_position_improvement'])} | **x{fmt(imp['heading'], 1)}** "
              f"{mark(checks['square_heading_improvement'])} | |")
        print(f"frames registered {square['frames_registered']} / {square['frames_received']}, "
              f"ICP p95 {fmt(square['icp_ms_p95'], 1)} ms, distance {fmt(square['distance_m'])} m; "
              f"wall {square['wall_s']:.0f} s")
    else:
        print(f"| run FAILED (see {square['run_dir']}/roslaunch.log) | | | |")
    print()
    print(f"| obstacle avoidance, ICP-updated scheme, seed {avoid['seed']} | this run | target |")
    print("|---|---|---|")
    if avoid["ok"]:
        print(f"| goal reached / collision | {'yes' if avoid['reached'] else 'NO'} / "
              f"{'YES' if avoid['collided'] else 'no'} | yes / no |")
        print(f"| goal error | {fmt(avoid['goal_err_m'], 3)} m {mark(checks['avoid_goal_error'])} | "
              f"<= {TARGETS['avoid_goal_err_max_m']:.2f} m |")
        print(f"| obstacle map error | {fmt(avoid['obstacle_map_err_m'], 3)} m {mark(checks['avoid_map_error'])} | "
              f"<= {TARGETS['avoid_map_err_max_m']:.2f} m |")
        print(f"| least clearance to the obstacle | {fmt(avoid['min_clearance_m'], 3)} m | > 0 |")
        print(f"| replans / plan time | {avoid['replans']} / {fmt(avoid['plan_ms'], 1)} ms | |")
        print(f"wall {avoid['wall_s']:.0f} s")
    else:
        print(f"| run FAILED (see {avoid['run_dir']}/roslaunch.log) | | |")
    print()
    print(f"wall time: square loop {wall['square']:.0f} s, obstacle avoidance {wall['avoid']:.0f} s, "
          f"total {wall['total']:.0f} s")


def main(argv):
    if "--full" in argv:
        import demo_paper
        return demo_paper.main([a for a in argv if a != "--full"])
    parser = results_parser(__doc__, prog="./wheelchair demo")
    parser.add_argument("--seed", type=int, default=1, help="the simulator's seed of both runs")
    parser.add_argument("--loops", type=int, default=1, help="square loops (each about a minute)")
    parser.add_argument("--full", action="store_true", help="the paper's tables instead (about 90 min)")
    a = parser.parse_args(argv)
    results = pathlib.Path(a.results)
    results.mkdir(parents=True, exist_ok=True)
    start = time.monotonic()

    print(f"1/2 {a.loops} CCW square loop, online, controller on the ICP-updated pose, seed {a.seed} ...", flush=True)
    square, square_plots = square_part(results, a.loops, a.seed)
    print(f"2/2 obstacle avoidance, ICP-updated scheme, seed {a.seed} ...", flush=True)
    avoid, avoid_plots = avoid_part(results, a.seed)

    wall = {"square": square["wall_s"], "avoid": avoid["wall_s"], "total": round(time.monotonic() - start, 1)}
    checks = checks_of(square, avoid)
    print_tables(square, avoid, checks, wall)
    summary = {"demo": "quick", "square": square, "avoid": avoid, "targets": TARGETS, "checks": checks,
               "wall_s": wall, "plots": square_plots + avoid_plots}
    write_json(results / "summary.json", summary)
    print(f"wrote {results / 'summary.json'}; plots: {', '.join(summary['plots']) or 'none'}")
    failed = [name for name, ok in checks.items() if not ok]
    if failed:
        print(f"checks failed: {', '.join(failed)}")
    return 0 if not failed else 1


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
