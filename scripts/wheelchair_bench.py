"""Shared helpers of the benchmark scripts: run one roslaunch experiment, read its JSON."""
import json
import os
import pathlib
import subprocess
import sys
import time

import rospkg
from roslib.packages import find_node

# The package's data (config/, launch/, worlds/) is where ROS_PACKAGE_PATH says, as for
# $(find wheelchair_nav): the source tree from a devel space, share/wheelchair_nav installed.
# The scripts themselves sit together (scripts/, or lib/wheelchair_nav/ installed).
try:
    ROOT = pathlib.Path(rospkg.RosPack().get_path("wheelchair_nav"))
except rospkg.ResourceNotFound:
    sys.exit("package 'wheelchair_nav' not found on ROS_PACKAGE_PATH: "
             "source the devel/ or install/ setup.bash of its workspace")
SCRIPTS = pathlib.Path(__file__).resolve().parent


def program(name):
    """The path of the package's executable NAME (devel or install space), as rosrun finds it."""
    found = find_node("wheelchair_nav", name)
    if not found:
        raise FileNotFoundError(f"wheelchair_nav has no executable '{name}' (is the package built?)")
    return found[0]


def run_launch(launch_file, args, log_path, timeout_s):
    """roslaunch wheelchair_nav LAUNCH k:=v ... on this process's private master port."""
    port = os.environ.get("ROS_PORT", "11311")
    cmd = ["roslaunch", "-p", port, "wheelchair_nav", launch_file] + [f"{k}:={v}" for k, v in args.items()]
    start = time.monotonic()
    with open(log_path, "w") as log:
        try:
            proc = subprocess.run(cmd, stdout=log, stderr=subprocess.STDOUT, timeout=timeout_s)
            code = proc.returncode
        except subprocess.TimeoutExpired:
            code = "timeout"
    return code, time.monotonic() - start


def read_json(path):
    with open(path) as f:
        return json.load(f)


def plot(prefix_path, estimates, title):
    """Fig. 6/7-style PNGs from the evaluator's TUM and CSV files."""
    truth = f"{prefix_path}_truth.tum"
    cmd = [sys.executable, str(SCRIPTS / "plot_trajectories.py"), "--truth", truth,
           "--out-prefix", str(prefix_path), "--title", title]
    for name in estimates:
        cmd += ["--estimate", f"{name}={prefix_path}_{name}.tum", "--errors", f"{name}={prefix_path}_{name}_errors.csv"]
    return subprocess.run(cmd, stdout=subprocess.DEVNULL, stderr=subprocess.PIPE, text=True)


def fmt(value, digits=2):
    return "n/a" if value is None else f"{value:.{digits}f}"


def percentile(values, q):
    """Nearest-rank q-quantile (as core/percentile.hpp): a measured value; None for none."""
    if not values:
        return None
    ordered = sorted(values)
    rank = max(1, min(len(ordered), int(-(-q * len(ordered) // 1))))
    return ordered[rank - 1]
