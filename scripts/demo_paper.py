"""./wheelchair demo --full: the paper's experiments that exist so far, headless (about 90 min).

1. The uncalibrated platform's encoder-only drift over one 2 x 2 m square loop (paper V-A/B),
   UMBmark style (CW and CCW separately), seeds 1-5, beside the paper's figures.
2. Encoder-only vs ICP-updated odometry over 5 CCW loops, seeds 1-5, offline (lockstep: every
   frame registered) and online (real time, frames dropped when late), beside the paper's
   15x / 13x offline and 4x online (paper V-B).
3. The depth-rendering cost of the simulated Kinect.
Writes results/summary.json, the per-run trajectories and Fig. 6/7-style plots under results/.
"""
import pathlib
import shutil
import subprocess
import sys

from wheelchair_nav.figures import fmt, median
from wheelchair_nav.json_file import read_json, write_json
from wheelchair_nav.launch import program
from wheelchair_nav.options import results_parser

sys.path.insert(0, str(pathlib.Path(__file__).resolve().parent))
from bench_square import run_square  # noqa: E402

PAPER = {"encoder": {"pos_err_pct": 10.0, "heading_err_pct": 7.5, "final_pos_err_m": 0.8, "heading_err_deg": 27.0},
         # ICP-updated odometry's improvement over encoder-only (paper V-B)
         "offline": {"position": 15.0, "heading": 13.0}, "online": {"position": 4.0, "heading": 4.0}}
KEYS = ["final_pos_err_m", "pos_err_pct", "heading_err_deg", "heading_err_pct", "ate_rmse_m"]


def median_of(runs, estimate, key):
    return median([r[estimate].get(key) for r in runs])


def square(reuse, results, loops, seed, direction, **kwargs):
    """run_square, or with --reuse the figures of an earlier identical run (same loops, seed,
    direction and mode) left in its run directory by ./wheelchair bench square."""
    mode = kwargs.get("mode")
    tag = f"square_{direction}_seed{seed}_loops{loops}" + (f"_encoder_{mode}" if mode else "")
    run_dir = pathlib.Path(results) / tag
    if reuse and (run_dir / "square.json").exists():
        figures = read_json(run_dir / "square.json")
        if not mode or "improvement" in figures:
            return figures, run_dir
    return run_square(results, loops, seed, direction, **kwargs)


def run_icp_updated(results, loops, seeds, modes, reuse=False):
    """Encoder-only control, both estimates evaluated against truth, per mode: the medians."""
    out = {}
    for mode in modes:
        print(f"\nEncoder-only vs ICP-updated odometry, {loops} CCW loops, {mode}, seeds 1-{seeds} (paper V-B)")
        runs = []
        for seed in range(1, seeds + 1):
            figures, run_dir = square(reuse, results, loops, seed, "ccw", mode=mode, plots=(seed == 1))
            if figures is None or "fused" not in figures:
                print(f"  seed {seed}: FAILED (see {run_dir}/roslaunch.log)")
                continue
            e, f, imp = figures["encoder"], figures["fused"], figures["improvement"]
            print(f"  seed {seed}: encoder {e['final_pos_err_m']:.3f} m {e['heading_err_deg']:.1f} deg, "
                  f"ICP-updated {f['final_pos_err_m']:.3f} m {f['heading_err_deg']:.2f} deg: "
                  f"x{imp['position']:.1f} / x{imp['heading']:.1f}; frames {figures['frames_registered']} / "
                  f"{figures['frames_received']} registered; ICP p95 {figures['icp']['ms_p95']:.1f} ms")
            runs.append(figures)
            if seed == 1:
                for png in run_dir.glob("*.png"):
                    shutil.copy(png, results / f"icp_{mode}_{png.name.replace('square_', '')}")
        out[mode] = {
            "runs": len(runs), "loops": loops, "seeds": [r["experiment"]["seed"] for r in runs],
            "median": {
                "encoder": {k: median_of(runs, "encoder", k) for k in KEYS},
                "fused": {k: median_of(runs, "fused", k) for k in KEYS},
                "improvement": {k: median([r["improvement"][k] for r in runs]) for k in ["position", "heading"]},
                "registered_ratio": median([r["frames_registered"] / r["frames_received"] for r in runs]),
                "icp_ms_p95": median([r["icp"]["ms_p95"] for r in runs]),
            },
            "per_seed": [{"seed": r["experiment"]["seed"], "improvement": r["improvement"],
                          "registered_ratio": r["frames_registered"] / r["frames_received"]} for r in runs],
        }
    return out


def print_icp_table(icp, loops):
    print()
    print(f"| {loops} square loops, CCW, median of seeds | encoder-only | ICP-updated | improvement (position / heading) "
          "| frames registered | ICP ms p95 |")
    print("|---|---|---|---|---|---|")
    for mode in ["offline", "online"]:
        p = PAPER[mode]
        what = "x15 / x13" if mode == "offline" else "x4"
        print(f"| paper, {mode} | 10 % of distance, 7.5 % of rotation | | {what} | | |")
        if mode not in icp:
            continue
        m = icp[mode]["median"]
        e, f = m["encoder"], m["fused"]
        print(f"| this stack, {mode} | {fmt(e['final_pos_err_m'])} m, {fmt(e['heading_err_deg'], 1)} deg | "
              f"{fmt(f['final_pos_err_m'], 3)} m, {fmt(f['heading_err_deg'], 2)} deg | "
              f"x{fmt(m['improvement']['position'], 1)} / x{fmt(m['improvement']['heading'], 1)} "
              f"(paper x{p['position']:.0f} / x{p['heading']:.0f}) | {fmt(100 * m['registered_ratio'], 1)} % | "
              f"{fmt(m['icp_ms_p95'], 1)} |")


def main(argv=None):
    parser = results_parser(__doc__, prog="./wheelchair demo --full")
    parser.add_argument("--seeds", type=int, default=5)
    parser.add_argument("--rate", type=float, default=5.0)
    parser.add_argument("--icp-loops", type=int, default=5, help="loops of the ICP-updated runs (0: skip them)")
    parser.add_argument("--icp-seeds", type=int, default=5)
    parser.add_argument("--modes", default="offline,online", help="ICP-updated runs: offline, online or both")
    parser.add_argument("--reuse", action="store_true",
                        help="use the figures of runs already in --results (from ./wheelchair bench square with the "
                             "same loops, seed, direction and mode) instead of running them again")
    a = parser.parse_args(argv)
    results = pathlib.Path(a.results)
    results.mkdir(parents=True, exist_ok=True)

    summary = {"square_loop": {}, "paper": PAPER}
    print(f"Encoder-only odometry after one 2 x 2 m square loop, seeds 1-{a.seeds} (paper V-A/B)")
    for direction in ["ccw", "cw"]:
        runs = []
        for seed in range(1, a.seeds + 1):
            figures, run_dir = square(a.reuse, results, 1, seed, direction, rate=a.rate, plots=(seed == 1))
            if figures is None:
                print(f"  {direction} seed {seed}: FAILED (see {run_dir}/roslaunch.log)")
                continue
            e = figures["encoder"]
            print(f"  {direction.upper():3s} seed {seed}: {e['final_pos_err_m']:.3f} m ({fmt(e['pos_err_pct'])} %), "
                  f"{e['heading_err_deg']:.1f} deg ({fmt(e['heading_err_pct'])} %)")
            runs.append(figures)
            if seed == 1:
                for png in run_dir.glob("*.png"):
                    shutil.copy(png, results / f"square_{direction}_{png.name.replace('square_', '')}")
        summary["square_loop"][direction] = {
            "runs": len(runs),
            "median": {"encoder": {k: median_of(runs, "encoder", k) for k in KEYS},
                       "distance_m": median([r["distance_m"] for r in runs]),
                       "rotation_deg": median([r["rotation_deg"] for r in runs])},
            "seeds": [r["experiment"]["seed"] for r in runs],
        }

    if a.icp_loops > 0:
        summary["icp_updated"] = run_icp_updated(results, a.icp_loops, a.icp_seeds, a.modes.split(","), a.reuse)

    render_json = results / "render.json"
    render = subprocess.run([program("bench_render"),
                             "--frames", "200", "--json", str(render_json)], capture_output=True, text=True)
    if render.returncode == 0 and render_json.exists():
        summary["render"] = read_json(render_json)

    print()
    print("| square loop, encoder-only (median of seeds) | position error | % of distance | heading error | % of rotation |")
    print("|---|---|---|---|---|")
    p = PAPER["encoder"]
    print(f"| paper (one loop, ~8 m, ~360 deg) | {p['final_pos_err_m']:.2f} m | {p['pos_err_pct']:.1f} % | "
          f"{p['heading_err_deg']:.0f} deg | {p['heading_err_pct']:.1f} % |")
    for direction in ["ccw", "cw"]:
        m = summary["square_loop"][direction]["median"]["encoder"]
        print(f"| this simulator, {direction.upper()} | {fmt(m['final_pos_err_m'])} m | {fmt(m['pos_err_pct'], 1)} % | "
              f"{fmt(m['heading_err_deg'], 1)} deg | {fmt(m['heading_err_pct'], 1)} % |")
    if "icp_updated" in summary:
        print_icp_table(summary["icp_updated"], a.icp_loops)
    if "render" in summary:
        r = summary["render"]
        print(f"\nKinect depth render + noise, 640 x 480: median {r['total_ms_p50']:.2f} ms, p95 {r['total_ms_p95']:.2f} ms")
    write_json(results / "summary.json", summary)
    print(f"\nwrote {results / 'summary.json'} and plots {results}/square_*_trajectory.png, square_*_errors.png")
    ok = all(summary["square_loop"][d]["runs"] == a.seeds for d in ["ccw", "cw"])
    ok = ok and all(m["runs"] == a.icp_seeds for m in summary.get("icp_updated", {}).values())
    return 0 if ok else 1


if __name__ == "__main__":
    sys.exit(main())
