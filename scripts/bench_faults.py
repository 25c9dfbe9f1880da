#!/usr/bin/python3
"""./wheelchair bench faults: every injected fault of issue 6, one square loop each.

Each row is one CCW 2 x 2 m loop, online (real time), encoder-only control, with both
estimates evaluated against the truth: the encoder-only odometry and the ICP-updated one. The
fault starts 8 s into the loop (on the first side, before the first turn) and lasts 5 s unless
the row says otherwise. A row records whether any process died (roslaunch's "process has
died"), whether a non-finite pose was published (the evaluator counts them), and both final
position errors. It also records /diagnostics and /rosout_agg and lists what the stack itself
said while the fault lasted (and 10 s after): the non-OK diagnostics statuses and the WARN or
worse log lines, the simulator's own announcements left out. A report counts for the fault
when the baseline run (always run first) has nothing like it, numbers aside: every fault row
must have such a diagnostics status and such a log line.
Writes results/faults.json: {"rows": [{"fault", "crashed", "nan_published",
"fused_final_pos_err_m", "encoder_final_pos_err_m", ...}]} and prints the README's table.
"""
import contextlib
import os
import pathlib
import re
import signal
import sys

from wheelchair_nav.figures import fmt
from wheelchair_nav.json_file import read_json, write_json
from wheelchair_nav.launch import processes_died
from wheelchair_nav.options import json_output, results_parser
from wheelchair_nav.processes import process_group

sys.path.insert(0, str(pathlib.Path(__file__).resolve().parent))
import bench_square  # noqa: E402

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
    "encoder_future_stamp": ({"faults": f"[encoder_future_stamp:{START}:{LENGTH}]"},
                             "encoder readings stamped 5 s ahead for 5 s"),
    # The obstacle stop holds the chair 0.65 m before anything ahead of its footprint; the lab's
    # furniture stands 0.45 m past the loop's corners, so with the stop on the loop cannot be
    # driven: the run ends 6 s after the fault, the verdict is what the chair did until then.
    "obstacle_camera_blind": ({"faults": f"[obstacle_camera_blind:{START}:{LENGTH}]",
                               "obstacle_points": "obstacle_camera/depth/points",
                               "end_at": 1.0 + START + LENGTH + 6.0},
                              "the obstacle Kinect alone sees no return for 5 s; obstacle stop on; the run ends 6 s after"),
    "manager_crash": ({"sim_manager": "simulated_chair_manager", "crash_manager_at": 1.0 + START},
                      "the stack's nodelet manager killed (SIGKILL) while driving; the simulated chair runs apart"),
}
# Rows whose fault must stop the chair while it lasts: (s after the fault's start by which it
# is at rest: the timeout plus braking from 0.3 m/s; the controller's reason for the stop, which
# must be gone 3 s after the fault ends).
STOPS_THE_CHAIR = {"encoder_future_stamp": (0.5 + 1.5, "stale pose"),
                   "obstacle_camera_blind": (0.5 + 1.5, "stale obstacle camera")}
RESUME_S = 3.0
# Rows whose run ends before the loop does (end_at): no figures, by design.
NO_FIGURES = {"obstacle_camera_blind"}
def watchdog_limit_s():
    """Zero must reach the drive after a crash within the watchdog's timeout + one of its periods
    + delivery (config/drive_watchdog.yaml, as the launched watchdog reads it)."""
    import yaml
    from wheelchair_nav.launch import package_root
    config = yaml.safe_load((package_root() / "config" / "drive_watchdog.yaml").read_text())
    return float(config["timeout"]) + 1.0 / float(config["rate"]) + 0.05
# Rows that are not faults of the stack's input: nothing has to be reported for them.
NOT_FAULTS = {"none", "encoder_wrap", "cpu_load"}
REPORT_AFTER_S = 10.0  # reports counted until this long after the fault ends
SIM_T0 = 1.0  # the simulator's clock starts at 1 s
CLOCK_LAG_S = 0.1  # a reading stamped at the fault's start is handled before /clock (200 Hz) gets there


def fault_window(name):
    """(start, end) in sim-time stamps of the reports that count for this row."""
    if name == "extrinsic_late":
        return SIM_T0, SIM_T0 + 10.0 + REPORT_AFTER_S
    if name in NOT_FAULTS:
        return SIM_T0 + START - CLOCK_LAG_S, float("inf")
    duration = 3.0 if name == "clock_pause" else (0.0 if name in ("encoder_jump", "clock_back") else LENGTH)
    return SIM_T0 + START - CLOCK_LAG_S, SIM_T0 + START + duration + REPORT_AFTER_S


def motion(bag_path):
    """([(t, speed)] of the ground truth, [(t, linear, angular)] of drive/cmd_vel, [(t, reason)]
    of controller_state), by bag time (sim)."""
    import rosbag
    truth, drive, reasons = [], [], []
    with rosbag.Bag(str(bag_path)) as bag:
        for topic, msg, t in bag.read_messages(topics=["/ground_truth", "/drive/cmd_vel", "/controller_state"]):
            if topic == "/ground_truth":
                truth.append((t.to_sec(), abs(msg.twist.twist.linear.x) + abs(msg.twist.twist.angular.z)))
            elif topic == "/drive/cmd_vel":
                drive.append((t.to_sec(), msg.linear.x, msg.angular.z))
            else:
                reasons.append((t.to_sec(), msg.reason))
    return truth, drive, reasons


def stop_figures(row, bag_path, killed_at=None):
    """What the chair did under a fault that must stop it: the fastest speed while it should be
    at rest; after a crash, how soon the drive got zero and whether it stayed zero."""
    if not bag_path.exists():
        return
    truth, drive, reasons = motion(bag_path)
    name = row["fault"]
    if name in STOPS_THE_CHAIR:
        start, (rest_after_s, reason) = SIM_T0 + START, STOPS_THE_CHAIR[name]
        at_rest = [v for t, v in truth if start + rest_after_s <= t <= start + LENGTH]
        row["speed_while_stopped_max"] = max(at_rest) if at_rest else None
        during = [r for t, r in reasons if start <= t <= start + LENGTH]
        row["stop_reason"] = next((r for r in during if r.startswith(reason)), None)
        before_end = [r for t, r in reasons if t <= start + LENGTH + RESUME_S]
        row["reason_after_fault"] = before_end[-1] if before_end else None
    if killed_at is not None:
        after = [(t, v, w) for t, v, w in drive if t >= killed_at]
        first_zero = next((t for t, v, w in after if v == 0.0 and w == 0.0), None)
        row["drive_zero_after_s"] = None if first_zero is None else round(first_zero - killed_at, 3)
        row["drive_nonzero_after_zero"] = sum(1 for t, v, w in after if first_zero is not None and t > first_zero
                                              and (v != 0.0 or w != 0.0))
        rest = [v for t, v in truth if t >= killed_at + 3.0]
        row["speed_3s_after_crash_max"] = max(rest) if rest else None


def reports(bag_path, window):
    """What the stack said in the window: ([diagnostics 'name: LEVEL message'], [log 'LEVEL message']).

    Bag order, not stamps, bounds the window once it has opened: after clock_back the stamps
    start again from the beginning."""
    import rosbag  # Debian's python3-rosbag (the bench runs with /usr/bin/python3)
    levels = {1: "WARN", 2: "ERROR", 3: "STALE"}
    log_levels = {4: "WARN", 8: "ERROR", 16: "FATAL"}
    diagnostics, log = [], []
    opened, last_stamp = False, None
    if not bag_path.exists():
        return None, None
    with rosbag.Bag(str(bag_path)) as bag:
        for topic, msg, _ in bag.read_messages(topics=["/diagnostics", "/rosout_agg"]):
            stamp = msg.header.stamp.to_sec()
            if not opened:
                opened = stamp >= window[0]
                if not opened:
                    continue
            elif last_stamp is not None and stamp < last_stamp - 1.0:
                window = (window[0], window[1] - last_stamp + stamp)  # the clock went back: follow it
            last_stamp = stamp
            if stamp > window[1]:
                break
            if topic == "/diagnostics":
                for status in msg.status:
                    if status.level in levels:
                        text = f"{status.name}: {levels[status.level]} {status.message}"
                        if text not in diagnostics:
                            diagnostics.append(text)
            elif msg.level in log_levels and not msg.msg.startswith(("simulator: fault", "crash_node:")):
                text = f"{log_levels[msg.level]} {msg.msg}"
                if text not in log:
                    log.append(text)
    return diagnostics, log


def busy_core():
    """A process spinning on core 0 (the 'other process' of the load fault) for the with block."""
    return process_group([sys.executable, "-c", "while True: pass"], first_signal=signal.SIGKILL,
                         preexec_fn=lambda: os.sched_setaffinity(0, {0}))


def pattern(text):
    """A report with its numbers blanked: '... for 1.1 s' and '... for 2.1 s' are one report."""
    return re.sub(r"[-+]?\d+(\.\d+)?(e[-+]?\d+)?", "#", text)


def fault_specific(row, baseline):
    """The row's reports that the baseline run does not have."""
    seen = {pattern(t) for t in (baseline.get("diagnostics") or []) + (baseline.get("log") or [])}
    for key in ("diagnostics", "log"):
        row[f"{key}_fault_specific"] = [t for t in (row.get(key) or []) if pattern(t) not in seen]


def run_row(results, name, seed):
    launch_args, _ = ROWS[name]
    tag = f"faults_{name}_seed{seed}"
    bag = (pathlib.Path(results) / tag).resolve() / "diagnostics.bag"  # run_square empties run_dir before it starts
    launch_args = dict(launch_args, diagnostics_bag=bag)
    crash_report = None
    if "crash_manager_at" in launch_args:
        crash_report = bag.parent / "crash.json"
        launch_args["crash_report"] = crash_report
    with busy_core() if name == "cpu_load" else contextlib.nullcontext():
        figures, run_dir = bench_square.run_square(results, 1, seed, "ccw", mode="online", scheme="encoder",
                                                   tag=tag, plots=False, launch_args=launch_args)
    died = processes_died(run_dir / "roslaunch.log")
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
    row["diagnostics"], row["log"] = reports(bag, fault_window(name))
    killed_at = None
    if crash_report is not None:
        row["crash"] = read_json(crash_report) if crash_report.exists() else None
        killed_at = row["crash"]["killed_at"] if row["crash"] else None
        # The injected crash is the fault; any other process dying is a crash of the stack.
        row["crashed"] = bool([d for d in (died or []) if "wheelchair_nav_manager" not in d])
    if name in NO_FIGURES:
        row["crashed"] = bool(died)
    stop_figures(row, bag, killed_at)
    return row


def crash_verdict(row):
    """manager_crash: the crash itself is the fault; the drive must get zero in time and keep it."""
    if not row.get("crash"):
        return "no crash"
    if row["crashed"]:
        return "CRASH"
    zero = row.get("drive_zero_after_s")
    if zero is None or zero > watchdog_limit_s():
        return "drive not zeroed"
    if row.get("drive_nonzero_after_zero") or (row.get("speed_3s_after_crash_max") or 1.0) > 0.01:
        return "moved after the crash"
    if not (row.get("diagnostics_fault_specific") and row.get("log_fault_specific")):
        return "not reported"
    return "ok"


def verdict(row):
    if row["fault"] == "manager_crash":
        return crash_verdict(row)
    if row["fault"] in STOPS_THE_CHAIR:
        if row.get("speed_while_stopped_max") is None or row["speed_while_stopped_max"] > 0.01:
            return "kept moving"
        if not row.get("stop_reason"):
            return "stopped without saying why"
        if (row.get("reason_after_fault") or "").startswith(STOPS_THE_CHAIR[row["fault"]][1]):
            return "still stopped after the fault"
    if row["crashed"]:
        return "CRASH"
    if row["nan_published"]:
        return "NaN"
    f, e = row["fused_final_pos_err_m"], row["encoder_final_pos_err_m"]
    if row["fault"] not in NO_FIGURES:
        if f is None or e is None:
            return "no figures"
        if f > e:
            return "fused worse"
    if row["fault"] not in NOT_FAULTS and not (row.get("diagnostics_fault_specific") and row.get("log_fault_specific")):
        return "not reported"
    return "ok"


def first(items, width=90):
    if not items:
        return "-"
    text = items[0].replace("|", "/")
    return (text[:width - 3] + "...") if len(text) > width else text


def main():
    parser = results_parser(__doc__)
    parser.add_argument("--seed", type=int, default=1)
    parser.add_argument("--faults", default=",".join(ROWS), help="comma-separated subset of: " + ", ".join(ROWS))
    parser.add_argument("--json", help="default: results/faults.json")
    a = parser.parse_args()
    names = a.faults.split(",")
    unknown = [n for n in names if n not in ROWS]
    if unknown:
        parser.error(f"unknown faults: {', '.join(unknown)}")
    if "none" not in names:
        names.insert(0, "none")  # what the stack says without a fault: the reference for the reports
    rows = []
    baseline = {}
    for name in names:
        row = run_row(a.results, name, a.seed)
        if name == "none":
            baseline = row
        fault_specific(row, baseline)
        rows.append(row)
        print(f"{name}: {verdict(row)}; fused {fmt(row['fused_final_pos_err_m'], 3)} m, "
              f"encoder {fmt(row['encoder_final_pos_err_m'], 3)} m", flush=True)
        for text in row["diagnostics_fault_specific"][:3]:
            print(f"    diagnostics {text}")
        for text in row["log_fault_specific"][:3]:
            print(f"    log {text}")
    out = json_output(a, "faults.json")
    out.parent.mkdir(parents=True, exist_ok=True)
    write_json(out, {"seed": a.seed, "rows": rows})
    print("\n| fault | injected | crashed | NaN published | ICP-updated final error | encoder-only final error | verdict |")
    print("|---|---|---|---|---|---|---|")
    for row in rows:
        print(f"| {row['fault']} | {ROWS[row['fault']][1]} | {'yes' if row['crashed'] else 'no'} | "
              f"{'yes' if row['nan_published'] else 'no'} | {fmt(row['fused_final_pos_err_m'], 3)} m | "
              f"{fmt(row['encoder_final_pos_err_m'], 3)} m | {verdict(row)} |")
    print("\n| fault | first non-OK diagnostics status the baseline does not have | first such warning logged |")
    print("|---|---|---|")
    for row in rows:
        print(f"| {row['fault']} | {first(row['diagnostics_fault_specific'])} | {first(row['log_fault_specific'])} |")
    print(f"  rows: {out}")
    return 0 if all(verdict(r) == "ok" for r in rows) else 1


if __name__ == "__main__":
    sys.exit(main())
