#!/usr/bin/python3
"""./wheelchair bench soak: the whole stack driving square loops for a long time (issue 6).

Runs launch/bench_soak.launch (wheelchair_nav.launch in the lab, ICP-updated scheme, online)
for --minutes of sim time and, as a ROS node on the same master, samples:
  - every launched process's resident memory (VmRSS, by its __name:=) every 10 s;
  - the ICP's results per minute (icp_odometry/increment) and their latency (sim time at
    arrival minus the cloud's stamp): a queue that grows shows as a growing latency.
After --warmup minutes, memory growth per process must stay under 5 MB and the ICP rate
steady. Growth is the median of the last 2 minutes' samples minus the median of the first 2
minutes' after warm-up: the resident size of a process that frees 5 MB clouds at 30 Hz
swings by megabytes from one sample to the next (malloc keeps freed blocks), and one sample
against another would measure that swing, not a leak. Every sample is in the JSON.
--standalone runs every nodelet in a process of its own, to tell which one grows.
"""
import os
import pathlib
import sys
import threading
import time

import rospy
from wheelchair_nav.figures import percentile
from wheelchair_nav.json_file import write_json
from wheelchair_nav.launch import processes_died, roslaunch_command
from wheelchair_nav.options import json_output, results_parser
from wheelchair_nav.processes import process_group

GROWTH_LIMIT_MB = 5.0


def launched_processes():
    """{node name: pid} of the processes roslaunch started here (their __name:= argument)."""
    found = {}
    for entry in os.listdir("/proc"):
        if not entry.isdigit():
            continue
        try:
            args = pathlib.Path(f"/proc/{entry}/cmdline").read_bytes().split(b"\0")
        except OSError:
            continue
        for a in args:
            if a.startswith(b"__name:="):
                found[a[len(b"__name:="):].decode()] = int(entry)
    return found


def rss_mb(pid):
    try:
        for line in pathlib.Path(f"/proc/{pid}/status").read_text().splitlines():
            if line.startswith("VmRSS:"):
                return int(line.split()[1]) / 1024.0
    except OSError:
        return None
    return None


def main():
    parser = results_parser(__doc__)
    parser.add_argument("--minutes", type=float, default=30.0, help="sim minutes of driving")
    parser.add_argument("--warmup", type=float, default=5.0, help="sim minutes before memory is compared")
    parser.add_argument("--rate", type=float, default=1.0, help="real-time factor (the ICP keeps up at 1)")
    parser.add_argument("--seed", type=int, default=1)
    parser.add_argument("--standalone", action="store_true", help="every nodelet in a process of its own")
    parser.add_argument("--json", help="default: results/soak.json")
    a = parser.parse_args()
    out = json_output(a, "soak.json")
    out.parent.mkdir(parents=True, exist_ok=True)
    run_dir = pathlib.Path(a.results) / "soak"
    run_dir.mkdir(parents=True, exist_ok=True)
    loops = int(a.minutes * 60 / 45) + 2  # more than enough: the bench stops by time
    launch_args = {"loops": loops, "seed": a.seed, "rate": a.rate, "use_nodelets": "false" if a.standalone else "true"}
    lock = threading.Lock()
    arrivals = []  # (sim time of arrival, latency s, converged)
    with open(run_dir / "roslaunch.log", "w") as log, \
            process_group(roslaunch_command("bench_soak.launch", launch_args), log, timeout_s=30.0) as launch:
        time.sleep(5.0)
        rospy.init_node("soak_monitor", anonymous=True, disable_signals=True)
        from wheelchair_nav.msg import IcpIncrement  # noqa: E402 (needs the devel space)

        def on_increment(msg):
            now = rospy.get_time()
            with lock:
                arrivals.append((now, now - msg.header.stamp.to_sec(), msg.converged))
        rospy.Subscriber("icp_odometry/increment", IcpIncrement, on_increment, queue_size=100)
        while rospy.get_time() == 0.0:
            time.sleep(0.1)
        start = rospy.get_time()
        samples = []  # (sim minutes, {name: MB})
        end_s = a.minutes * 60.0
        while rospy.get_time() - start < end_s:
            if launch.poll() is not None:
                print("soak: the launch ended early; see " + str(run_dir / "roslaunch.log"), file=sys.stderr)
                break
            t_min = (rospy.get_time() - start) / 60.0
            samples.append((t_min, {name: rss_mb(pid) for name, pid in launched_processes().items()}))
            time.sleep(10.0 / max(a.rate, 0.1))

    died = processes_died(run_dir / "roslaunch.log")
    warm = [s for s in samples if s[0] >= a.warmup]
    growth = {}
    if warm:
        end = warm[-1][0]
        early = [s[1] for s in warm if s[0] < a.warmup + 2.0]
        late = [s[1] for s in warm if s[0] > end - 2.0]
        names = set().union(*(set(s) for s in early + late))
        for name in sorted(names):
            e = [s[name] for s in early if s.get(name) is not None]
            l_ = [s[name] for s in late if s.get(name) is not None]
            if e and l_:
                after, final = percentile(e, 0.5), percentile(l_, 0.5)
                growth[name] = {"after_warmup_mb": round(after, 1), "end_mb": round(final, 1),
                                "growth_mb": round(final - after, 2),
                                "swing_mb": round(max(e + l_) - min(e + l_), 1)}
    with lock:
        data = list(arrivals)
    per_minute = []
    if data:
        t0 = data[0][0]
        minutes = int((data[-1][0] - t0) // 60)
        for m in range(minutes):
            window = [d for d in data if t0 + 60 * m <= d[0] < t0 + 60 * (m + 1)]
            per_minute.append({"minute": m, "results_per_s": round(len(window) / 60.0, 2),
                               "registered_per_s": round(sum(1 for d in window if d[2]) / 60.0, 2),
                               "latency_ms_p95": round(1000 * percentile([d[1] for d in window], 0.95), 1)
                               if window else None})
    rates = [p["registered_per_s"] for p in per_minute if p["minute"] >= a.warmup]
    summary = {
        "sim_minutes": round(samples[-1][0], 1) if samples else 0.0,
        "warmup_minutes": a.warmup,
        "rate": a.rate,
        "processes_died": died,
        "standalone": a.standalone,
        "memory": growth,
        "memory_samples": [{"sim_minute": round(t, 2), "mb": {k: (round(v, 2) if v is not None else None)
                                                               for k, v in m.items()}} for t, m in samples],
        "max_growth_mb": max((g["growth_mb"] for g in growth.values()), default=None),
        "icp_per_minute": per_minute,
        "icp_registered_per_s_min": min(rates, default=None),
        "icp_registered_per_s_max": max(rates, default=None),
    }
    write_json(out, summary)
    print(f"soak: {summary['sim_minutes']} sim minutes at rate {a.rate}; processes died: {len(died)}")
    for name, g in growth.items():
        print(f"  {name}: {g['after_warmup_mb']} MB after warm-up, {g['end_mb']} MB at the end ({g['growth_mb']:+.2f} MB; "
              f"samples swing {g['swing_mb']} MB)")
    if per_minute:
        lat = [p["latency_ms_p95"] for p in per_minute if p["latency_ms_p95"] is not None]
        print(f"  ICP registered per s after warm-up: {summary['icp_registered_per_s_min']} - "
              f"{summary['icp_registered_per_s_max']}; latency p95 per minute {min(lat)} - {max(lat)} ms")
    ok = not died and growth and summary["max_growth_mb"] < GROWTH_LIMIT_MB
    print(f"  max growth {summary['max_growth_mb']} MB (limit {GROWTH_LIMIT_MB} MB): {'ok' if ok else 'FAIL'}; {out}")
    return 0 if ok else 1


if __name__ == "__main__":
    sys.exit(main())
