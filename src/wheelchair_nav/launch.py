"""Running the package's experiments: roslaunch on this process's private master, and the
package's data and executables as ROS finds them (the devel space or an install prefix)."""
import os
import pathlib
import subprocess
import sys
import time

import rospkg
from roslib.packages import find_node

PACKAGE = "wheelchair_nav"


def package_root():
    """The package's data (config/, launch/, worlds/) as $(find wheelchair_nav) finds it: the
    source tree from a devel space, share/wheelchair_nav installed. Exits when it is not found."""
    try:
        return pathlib.Path(rospkg.RosPack().get_path(PACKAGE))
    except rospkg.ResourceNotFound:
        sys.exit(f"package '{PACKAGE}' not found on ROS_PACKAGE_PATH: "
                 "source the devel/ or install/ setup.bash of its workspace")


def program(name):
    """The path of the package's executable NAME (devel or install space), as rosrun finds it."""
    found = find_node(PACKAGE, name)
    if not found:
        raise FileNotFoundError(f"{PACKAGE} has no executable '{name}' (is the package built?)")
    return found[0]


def path_args(**paths):
    """Launch arguments for the files given (None: left out), as absolute paths."""
    return {name: pathlib.Path(path).resolve() for name, path in paths.items() if path}


def roslaunch_command(launch_file, args, port=None):
    """roslaunch wheelchair_nav LAUNCH k:=v ... on port (default $ROS_PORT, this process's master)."""
    port = port if port is not None else os.environ.get("ROS_PORT", "11311")
    return ["roslaunch", "-p", str(port), PACKAGE, launch_file] + [f"{k}:={v}" for k, v in args.items()]


def run_launch(launch_file, args, log_path, timeout_s):
    """Runs roslaunch_command(launch_file, args) to its end; returns (exit code or "timeout", wall s)."""
    start = time.monotonic()
    with open(log_path, "w") as log:
        try:
            proc = subprocess.run(roslaunch_command(launch_file, args), stdout=log, stderr=subprocess.STDOUT,
                                  timeout=timeout_s)
            code = proc.returncode
        except subprocess.TimeoutExpired:
            code = "timeout"
    return code, time.monotonic() - start


def processes_died(log_path):
    """roslaunch's 'process has died' lines in a launch's log."""
    return [line for line in pathlib.Path(log_path).read_text(errors="replace").splitlines()
            if "process has died" in line]
