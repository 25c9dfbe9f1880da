#!/usr/bin/python3
"""./wheelchair bench faults: every injected fault of issue 6, one square loop each.

Each row is one CCW 2 x 2 m loop, online (real time), encoder-only control, with both
estimates evaluated against the truth: the encoder-only odometry and the ICP-updated one. The
fault starts 8 s into the loop (on the first side, before the first turn) and lasts 5 s unless
the row says otherwise. A row records whether any process died (roslaunch's "process has
died"), whether a non-finite pose was published (the evaluator counts them), and both final
position errors. Writes results/faults.json: {"rows": [{"fault", "crashed", "nan_published",
"fused_final_pos_err_m", "encoder_final_pos_err_m", ...}]} and prints the README's table.
"""
import argparse
import json
import os
import pathlib
import signal
import subprocess
import sys

sys.path.insert(0, str(pathlib.Path(__file__).resolve().parent))
import bench_square  # noqa: E402
import wheelchair_bench as wb  # noqa: E402

START, LENGTH = 8.0, 5.0
# name -> (launch args, what the fault is); faults: the simulator's schedule (FaultSchedule).
ROWS = {
    "none": ({}, "no fault (the baseline)"),
    "depth_dropout": ({"faults": f"[depth_dropout:{START}:{LENGTH}]"}, "both Kinects return nothing for 5 s"),
    "depth_frozen": ({"faults": f"[depth_frozen:{START}:{LENGTH}]"}, "the same depth image again for 5 s"),
    "depth_nan": ({"faults": f"[depth_nan:{START}:{LENGTH}]"}, "all-NaN depth images (32FC1) for 5 s"),
    "depth_empty": ({"faults": f"[depth_empty:{START}:{LENGTH}]"}, "0 x 0 images, empty clouds, for 5 s"),
    "depth_wrong_frame": ({"faults": f"[depth_wrong_frame:{START}:{LENGTH}]"}, "images in an unknown frame for 5 s"),
    "depth_future_stamp": ({"faults": f"[depth_future_stamp:{START}:{LENGTH}]"}, "images stamped 5 s ahead for 5 s"),
    "depth_past_stamp": ({"faults": f"[depth_past_stamp:{START}:{LENGTH}]"}, "images stamped 30 s behind for 5 s"),
    "depth_burst": ({"faults": f"[depth_burst:{START}:{LENGTH}]"}, "frames at 3x the rate for 5 s"),
    "encoder_dropout": ({"faults": f"[encoder_dropout:{START}:{LENGTH}]"}, "no encoder readings for 5 s"),
    "encoder_stuck_wheel": ({"faults": f"[encoder_stuck_wheel:{START}:{LENGTH}]"}, "the left counter stops for 5 s"),
    "encoder_wrap": ({"encoder_counter_bits": 16, "encoder_initial_ticks": 65536 - 2000},
                     "16-bit counters starting 2000 ticks below the wrap"),
    "encoder_jump": ({"faults": f"[encoder_jump:{START}:0]"}, "one absurd jump (100000 ticks) on the left counter"),
    "encoder_out_of_order": ({"faults": f"[encoder_out_of_order:{START}:{LENGTH}]"}, "readings in swapped pairs for 5 s"),
    "extrinsic_late": ({"faults": "[extrinsic_late:0:10]"}, "the camera extrinsics appear 10 s after the start"),
    "clock_back": ({"faults": f"[clock_back:{START}:0]"}, "sim time jumps back 8 s (a looping bag)"),
    "clock_pause": ({"faults": f"[clock_pause:{START}:3]"}, "the simulation stops for 3 s of wall time"),
    "cpu_load": ({}, "another process keeps one of the two cores busy all along"),
}


def busy_core():
    """A process spinning on core 0 (the 'other process' of the load fault)."""
    return subprocess.Popen([sys.executable, "-c", "while True: pass"], start_new_session=True,
                            preexec_fn=lambda: os.sched_setaffinity(0, {0}))


def run_row(results, name, seed):
    launch_args, _ = ROWS[name]
    load = busy_core() if name == "cpu_load" else None
    try:
        figures, run_dir = bench_square.run_square(results, 1, seed, "ccw", mode="online", scheme="encoder",
                                                   tag=f"faults_{name}_seed{seed}", plots=False, launch_args=launch_args)
    finally:
        if load:
            os.killpg(load.pid, signal.SIGKILL)
    log = (run_dir / "roslaunch.log").read_text(errors="replace")
    died = [line for line in log.splitlines() if "process has died" in line]
    row = {"fault": name, "crashed": bool(died) or figures is None, "nan_published": None,
           "fused_final_pos_err_m": None, "encoder_final_pos_err_m": None}
    if figures:
        nonfinite = figures.get("nonfinite_samples", {})
        row["nan_published"] = any(v > 0 for v in nonfinite.values())
        row["fused_final_pos_err_m"] = figures.get("fused", {}).get("final_pos_err_m")
        row["encoder_final_pos_err_m"] = figures.get("encoder", {}).get("final_pos_err_m")
        row["fused_heading_err_deg"] = figures.get("fused", {}).get("heading_err_deg")
        row["encoder_heading_err_deg"] = figures.get("encoder", {}).get("heading_err_deg")
        row["frames_registered"] = figures.get("frames_registered")
        row["frames_received"] = figures.get("frames_received")
    if died:
        row["died"] = died[:3]
    return row


def verdict(row):
    if row["crashed"]:
        return "CRASH"
    if row["nan_published"]:
        return "NaN"
    f, e = row["fused_final_pos_err_m"], row["encoder_final_pos_err_m"]
    if f is None or e is None:
        return "no figures"
    return "ok" if f <= e else "fused worse"


def main():
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("--results", default="results")
    parser.add_argument("--seed", type=int, default=1)
    parser.add_argument("--faults", default=",".join(ROWS), help="comma-separated subset of: " + ", ".join(ROWS))
    parser.add_argument("--json", help="default: results/faults.json")
    a = parser.parse_args()
    names = a.faults.split(",")
    unknown = [n for n in names if n not in ROWS]
    if unknown:
        parser.error(f"unknown faults: {', '.join(unknown)}")
    rows = []
    for name in names:
        row = run_row(a.results, name, a.seed)
        rows.append(row)
        print(f"{name}: {verdict(row)}; fused {wb.fmt(row['fused_final_pos_err_m'], 3)} m, "
              f"encoder {wb.fmt(row['encoder_final_pos_err_m'], 3)} m", flush=True)
    out = pathlib.Path(a.json) if a.json else pathlib.Path(a.results) / "faults.json"
    out.parent.mkdir(parents=True, exist_ok=True)
    out.write_text(json.dumps({"seed": a.seed, "rows": rows}, indent=2) + "\n")
    print("\n| fault | injected | crashed | NaN published | ICP-updated final error | encoder-only final error | verdict |")
    print("|---|---|---|---|---|---|---|")
    for row in rows:
        print(f"| {row['fault']} | {ROWS[row['fault']][1]} | {'yes' if row['crashed'] else 'no'} | "
              f"{'yes' if row['nan_published'] else 'no'} | {wb.fmt(row['fused_final_pos_err_m'], 3)} m | "
              f"{wb.fmt(row['encoder_final_pos_err_m'], 3)} m | {verdict(row)} |")
    print(f"  rows: {out}")
    return 0 if all(verdict(r) == "ok" for r in rows) else 1


if __name__ == "__main__":
    sys.exit(main())
