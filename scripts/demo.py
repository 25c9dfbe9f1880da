#!/usr/bin/python3
"""./wheelchair demo: the paper's experiments that exist so far, headless.

Today: the uncalibrated platform's encoder-only drift over one 2 x 2 m square loop
(paper V-A/B), UMBmark style (CW and CCW separately), seeds 1-5, beside the paper's figures;
and the depth-rendering cost of the simulated Kinect. Writes results/summary.json, the
per-run trajectories and Fig. 6/7-style plots under results/.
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
from bench_square import run_square  # noqa: E402

PAPER = {"encoder": {"pos_err_pct": 10.0, "heading_err_pct": 7.5, "final_pos_err_m": 0.8, "heading_err_deg": 27.0}}
KEYS = ["final_pos_err_m", "pos_err_pct", "heading_err_deg", "heading_err_pct", "ate_rmse_m"]


def median_of(runs, estimate, key):
    values = [r[estimate][key] for r in runs if r[estimate].get(key) is not None]
    return statistics.median(values) if values else None


def main():
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("--results", default="results")
    parser.add_argument("--seeds", type=int, default=5)
    parser.add_argument("--rate", type=float, default=5.0)
    a = parser.parse_args()
    results = pathlib.Path(a.results)
    results.mkdir(parents=True, exist_ok=True)

    summary = {"square_loop": {}, "paper": PAPER}
    print(f"Encoder-only odometry after one 2 x 2 m square loop, seeds 1-{a.seeds} (paper V-A/B)")
    for direction in ["ccw", "cw"]:
        runs = []
        for seed in range(1, a.seeds + 1):
            figures, run_dir = run_square(results, 1, seed, direction, rate=a.rate, plots=(seed == 1))
            if figures is None:
                print(f"  {direction} seed {seed}: FAILED (see {run_dir}/roslaunch.log)")
                continue
            e = figures["encoder"]
            print(f"  {direction.upper():3s} seed {seed}: {e['final_pos_err_m']:.3f} m ({wb.fmt(e['pos_err_pct'])} %), "
                  f"{e['heading_err_deg']:.1f} deg ({wb.fmt(e['heading_err_pct'])} %)")
            runs.append(figures)
            if seed == 1:
                for png in run_dir.glob("*.png"):
                    shutil.copy(png, results / f"square_{direction}_{png.name.replace('square_', '')}")
        summary["square_loop"][direction] = {
            "runs": len(runs),
            "median": {"encoder": {k: median_of(runs, "encoder", k) for k in KEYS},
                       "distance_m": statistics.median(r["distance_m"] for r in runs) if runs else None,
                       "rotation_deg": statistics.median(r["rotation_deg"] for r in runs) if runs else None},
            "seeds": [r["experiment"]["seed"] for r in runs],
        }

    render_json = results / "render.json"
    render = subprocess.run([str(pathlib.Path(sys.argv[0]).resolve().parent.parent / ".ws/devel/lib/wheelchair_nav/bench_render"),
                             "--frames", "200", "--json", str(render_json)], capture_output=True, text=True)
    if render.returncode == 0 and render_json.exists():
        summary["render"] = wb.read_json(render_json)

    print()
    print("| square loop, encoder-only (median of seeds) | position error | % of distance | heading error | % of rotation |")
    print("|---|---|---|---|---|")
    p = PAPER["encoder"]
    print(f"| paper (one loop, ~8 m, ~360 deg) | {p['final_pos_err_m']:.2f} m | {p['pos_err_pct']:.1f} % | "
          f"{p['heading_err_deg']:.0f} deg | {p['heading_err_pct']:.1f} % |")
    for direction in ["ccw", "cw"]:
        m = summary["square_loop"][direction]["median"]["encoder"]
        print(f"| this simulator, {direction.upper()} | {wb.fmt(m['final_pos_err_m'])} m | {wb.fmt(m['pos_err_pct'], 1)} % | "
              f"{wb.fmt(m['heading_err_deg'], 1)} deg | {wb.fmt(m['heading_err_pct'], 1)} % |")
    if "render" in summary:
        r = summary["render"]
        print(f"\nKinect depth render + noise, 640 x 480: median {r['total_ms_p50']:.2f} ms, p95 {r['total_ms_p95']:.2f} ms")
    (results / "summary.json").write_text(json.dumps(summary, indent=2) + "\n")
    print(f"\nwrote {results / 'summary.json'} and plots {results}/square_*_trajectory.png, square_*_errors.png")
    ok = all(summary["square_loop"][d]["runs"] == a.seeds for d in ["ccw", "cw"])
    return 0 if ok else 1


if __name__ == "__main__":
    sys.exit(main())
