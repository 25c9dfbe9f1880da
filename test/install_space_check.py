#!/usr/bin/python3
"""The package as installed (issue 13): the workspace's install rules (cmake/install_rules.cmake
and catkin's own) copy the already-built artifacts into a scratch staging directory (DESTDIR, as
packagers stage: catkin's setup files are installed to the configured CMAKE_INSTALL_PREFIX by
absolute path, so only DESTDIR moves all of it), and the simulated stack
(launch/wheelchair_nav.launch, headless) runs from there for a while on a private master, in an
environment that has only that prefix: no devel space, no source tree.

Test cases (one JUnit file, for catkin's run_tests and scripts/test_summary.py):
  install                      the install step succeeds
  clean_environment            the prefix's local_setup.bash leads nowhere into the workspace
  package_found_in_prefix      rospack finds wheelchair_nav in <prefix>/share
  launch_references_installed  every $(find wheelchair_nav)/... and pkg="wheelchair_nav" type
                               in the installed launch files exists in the prefix
  python_library_from_prefix   the installed scripts import the package's Python library
                               (wheelchair_nav.*, beside the generated wheelchair_nav.msg) from the prefix
  stack_runs                   roslaunch keeps every process alive for the window
  icp_increments_arrive        the ICP odometry publishes increments (message module installed)
  nodelets_from_prefix         the nodelet manager mapped the installed libwheelchair_nav_*.so
  default_files_from_prefix    a nodelet without chair_file reads <prefix>/share/.../paper.yaml

usage (B built already): install_space_check.py --build-dir B --source-dir S --devel-dir D --results FILE [--seconds N]
"""
import argparse
import glob
import json
import os
import pathlib
import random
import re
import select
import shutil
import subprocess
import sys
import tempfile
import time
import traceback
import xml.etree.ElementTree as ET

from wheelchair_nav.launch import PACKAGE, roslaunch_command
from wheelchair_nav.processes import process_group

MANAGER = "/wheelchair_nav_manager"
# What "arrive" means: far fewer than the window's camera frames, more than a stray one.
MIN_INCREMENTS = 5
LISTENER = pathlib.Path(__file__).resolve().parent / "install_space_listener.py"


class Report:
    """The JUnit test cases, written after every case so that a crash leaves what was found."""

    def __init__(self, path):
        self.path = pathlib.Path(path)
        self.cases = []

    def add(self, name, started, failure=None):
        self.cases.append((name, time.monotonic() - started, failure))
        print(f"[install_space] {name}: {'FAILED: ' + failure if failure else 'ok'}", flush=True)
        self.write()
        return failure is None

    def write(self):
        suite = ET.Element("testsuite", name="install_space", tests=str(len(self.cases)),
                           failures=str(sum(1 for c in self.cases if c[2])), errors="0",
                           time=f"{sum(c[1] for c in self.cases):.3f}")
        for name, seconds, failure in self.cases:
            case = ET.SubElement(suite, "testcase", classname=f"{PACKAGE}.install_space", name=name,
                                 time=f"{seconds:.3f}")
            if failure:
                ET.SubElement(case, "failure", message=failure.splitlines()[0], type="").text = failure
        self.path.parent.mkdir(parents=True, exist_ok=True)
        ET.ElementTree(suite).write(self.path, encoding="utf-8", xml_declaration=True)

    def failed(self):
        return any(c[2] for c in self.cases)


def plain(text):
    return re.sub(r"\x1b\[[0-9;]*m", "", text)  # rosconsole's colours


def tail(path, lines=40):
    try:
        return plain("\n".join(pathlib.Path(path).read_text(errors="replace").splitlines()[-lines:]))
    except OSError:
        return "(no log)"


def configured_prefix(build_dir):
    cache = (pathlib.Path(build_dir) / "CMakeCache.txt").read_text()
    return re.search(r"^CMAKE_INSTALL_PREFIX:PATH=(.*)$", cache, re.M).group(1)


def install(build_dir, destdir, log_path):
    """The workspace's install step (what `catkin_make install` runs after building), staged in destdir."""
    with open(log_path, "w") as log:
        return subprocess.run(["cmake", "-P", str(pathlib.Path(build_dir) / "cmake_install.cmake")],
                              env=dict(os.environ, DESTDIR=str(destdir)), stdout=log,
                              stderr=subprocess.STDOUT).returncode


def install_space_environment(prefix, ros_home):
    """The environment of a fresh shell that sourced only the prefix: local_setup.bash, because
    setup.bash also chains the workspaces on CMAKE_PREFIX_PATH when the build was configured (in a
    developer's shell, often this very devel space, which would hide a file not installed)."""
    clean = {"HOME": os.environ.get("HOME", "/tmp"), "PATH": "/usr/bin:/bin", "LANG": "C.UTF-8"}
    out = subprocess.run(["bash", "-c", 'source "$1/local_setup.bash" && env -0', "_", str(prefix)], env=clean,
                         check=True, stdout=subprocess.PIPE).stdout.decode()
    env = dict(item.split("=", 1) for item in out.split("\0") if "=" in item)
    env["ROS_HOME"] = str(ros_home)  # a fresh rospack cache, private logs
    return env


def workspace_leaks(env, workspace_paths):
    """Entries of the search paths that point into the source tree or the devel space."""
    leaks = []
    for var in ["ROS_PACKAGE_PATH", "CMAKE_PREFIX_PATH", "PYTHONPATH", "LD_LIBRARY_PATH", "PKG_CONFIG_PATH", "PATH"]:
        for entry in filter(None, env.get(var, "").split(os.pathsep)):
            real = os.path.realpath(entry)
            for bad in workspace_paths:
                if real == bad or real.startswith(bad + os.sep):
                    leaks.append(f"{var} has {entry}")
    return leaks


def launch_problems(share):
    """What the installed launch files name that the prefix lacks."""
    problems = []
    prog_dir = share.parent.parent / "lib" / PACKAGE
    launch_files = sorted((share / "launch").glob("*.launch"))
    if not launch_files:
        return [f"no launch files in {share / 'launch'}"]
    for launch in launch_files:
        text = launch.read_text()
        for ref in re.findall(r"\$\(find " + PACKAGE + r"\)/((?:\$\([^)]*\)|[^\"'\s$])+)", text):
            pattern = re.sub(r"\$\([^)]*\)", "*", ref)  # e.g. config/platform_$(arg platform).yaml
            if not glob.glob(str(share / pattern)):
                problems.append(f"{launch.name}: $(find {PACKAGE})/{ref} is not installed")
        for node_type in re.findall(r'pkg="' + PACKAGE + r'"\s+type="([^"]+)"', text):
            if not os.access(prog_dir / node_type, os.X_OK):
                problems.append(f"{launch.name}: node type {node_type} is not installed in {prog_dir}")
    return problems


def python_library_problem(env, prefix):
    """What keeps the installed scripts from importing the package's Python library from the prefix."""
    probe = subprocess.run(["/usr/bin/python3", "-c", "import wheelchair_nav.launch, wheelchair_nav.msg; "
                            "print(wheelchair_nav.launch.__file__, wheelchair_nav.msg.__file__)"],
                           env=env, stdout=subprocess.PIPE, stderr=subprocess.STDOUT, text=True, timeout=60)
    if probe.returncode != 0:
        return f"importing wheelchair_nav.launch and wheelchair_nav.msg failed:\n{probe.stdout[-3000:]}"
    outside = [f for f in probe.stdout.split() if not f.startswith(str(prefix) + os.sep)]
    if outside:
        return f"imported from outside {prefix}: {outside}"
    # demo.py imports its sibling scripts (bench_square, bench_avoid); bench_matrix.py finds the
    # package's data through rospkg as well.
    for script in ("demo.py", "bench_matrix.py"):
        path = prefix / "lib" / PACKAGE / script
        run = subprocess.run(["/usr/bin/python3", str(path), "--help"], env=env, stdout=subprocess.PIPE,
                             stderr=subprocess.STDOUT, text=True, timeout=60)
        if run.returncode != 0:
            return f"{path} --help exited with {run.returncode}:\n{run.stdout[-3000:]}"
    return None


def node_pid(env, node):
    out = subprocess.run(["rosnode", "info", node], env=env, stdout=subprocess.PIPE,
                         stderr=subprocess.STDOUT, text=True, timeout=30).stdout
    match = re.search(r"Pid: (\d+)", out)
    return int(match.group(1)) if match else None


def mapped_package_libraries(pid):
    with open(f"/proc/{pid}/maps") as maps:
        return sorted({line.split()[-1] for line in maps if f"lib{PACKAGE}_" in line})


def default_chair_problem(env, share, timeout_s=30.0):
    """An encoder odometry started without a chair_file must read the default profile from the
    prefix (found at start-up through ROS_PACKAGE_PATH); it logs which file it read."""
    expected = share / "config" / "chairs" / "paper.yaml"
    seen = []
    with process_group(["rosrun", "nodelet", "nodelet", "standalone", f"{PACKAGE}/encoder_odometry",
                        "__name:=install_check_encoder_odometry", "__ns:=/install_check", "_publish_tf:=false"],
                       env=dict(env, ROSCONSOLE_STDOUT_LINE_BUFFERED="1"), stdout=subprocess.PIPE,
                       stderr=subprocess.STDOUT, text=True) as proc:
        deadline = time.monotonic() + timeout_s
        while time.monotonic() < deadline:
            ready, _, _ = select.select([proc.stdout], [], [], 0.5)
            if not ready:
                continue
            line = proc.stdout.readline()
            if not line:
                break  # it exited
            seen.append(plain(line.rstrip()))
            match = re.search(r"encoder_odometry: chair '[^']*' \(([^)]*)\)", seen[-1])
            if match:
                return None if match.group(1) == str(expected) else \
                    f"the default chair profile was {match.group(1)}, not {expected}"
        return f"no 'encoder_odometry: chair' line within {timeout_s:.0f} s:\n" + "\n".join(seen[-30:])


def run_stack(report, env, prefix, work, seconds):
    port = random.randint(20000, 40000)
    env = dict(env, ROS_MASTER_URI=f"http://localhost:{port}", ROS_PORT=str(port))
    launch_log = work / "roslaunch.log"
    started = time.monotonic()
    # Headless: the simulated lab, no rviz, no recording (the launch file's defaults, spelled out).
    command = roslaunch_command("wheelchair_nav.launch", {"sim": "true", "rviz": "false", "record": "false"}, port)
    with open(launch_log, "w") as log, process_group(command, log, timeout_s=20.0, env=env) as roslaunch:
        listener = subprocess.run(["/usr/bin/python3", str(LISTENER), str(seconds)], env=env, stdout=subprocess.PIPE,
                                  stderr=subprocess.STDOUT, text=True, timeout=seconds + 60)
        alive = roslaunch.poll() is None
        died = [line for line in plain(launch_log.read_text(errors="replace")).splitlines()
                if "process has died" in line or "[FATAL]" in line]
        report.add("stack_runs", started, None if alive and not died else
                   ("roslaunch exited with " + str(roslaunch.returncode) if not alive else "a process died") +
                   ":\n" + "\n".join(died) + "\n--- roslaunch log tail:\n" + tail(launch_log))

        started = time.monotonic()
        try:
            result = json.loads(listener.stdout.strip().splitlines()[-1])
        except (ValueError, IndexError):
            result = None
        if result is None:
            failure = f"the listener failed (exit {listener.returncode}):\n{listener.stdout[-3000:]}"
        elif not result["message_module"].startswith(str(prefix) + os.sep):
            failure = f"wheelchair_nav.msg came from {result['message_module']}, not from {prefix}"
        elif result["increments"] < MIN_INCREMENTS:
            failure = (f"{result['increments']} increments on {result['topic']} in {seconds:.0f} s "
                       f"(at least {MIN_INCREMENTS} expected)\n--- roslaunch log tail:\n{tail(launch_log)}")
        else:
            failure = None
            print(f"[install_space] {result['increments']} increments on {result['topic']} in {seconds:.0f} s")
        report.add("icp_increments_arrive", started, failure)

        started = time.monotonic()
        pid = node_pid(env, MANAGER) if roslaunch.poll() is None else None
        libraries = mapped_package_libraries(pid) if pid else []
        outside = [lib for lib in libraries if not lib.startswith(str(prefix) + os.sep)]
        if not pid:
            failure = f"no pid for {MANAGER} (rosnode info)"
        elif not any(f"lib{PACKAGE}_nodelets.so" in lib for lib in libraries):
            failure = f"{MANAGER} (pid {pid}) has not mapped lib{PACKAGE}_nodelets.so: {libraries}"
        elif outside:
            failure = f"{MANAGER} (pid {pid}) mapped libraries from outside {prefix}: {outside}"
        else:
            failure = None
            print(f"[install_space] {MANAGER} mapped {', '.join(libraries)}")
        report.add("nodelets_from_prefix", started, failure)

        started = time.monotonic()
        report.add("default_files_from_prefix", started, default_chair_problem(env, prefix / "share" / PACKAGE))


def check(a, report, work):
    destdir = work / "root"
    prefix = pathlib.Path(str(destdir) + configured_prefix(a.build_dir))

    started = time.monotonic()
    code = install(a.build_dir, destdir, work / "install.log")
    if not report.add("install", started, None if code == 0 else f"install exited with {code}:\n{tail(work / 'install.log')}"):
        return
    print(f"[install_space] installed to {prefix} in {time.monotonic() - started:.1f} s")

    started = time.monotonic()
    (work / "ros_home").mkdir()
    env = install_space_environment(prefix, work / "ros_home")
    workspace = sorted({os.path.realpath(p) for p in [a.source_dir, a.devel_dir]})
    leaks = workspace_leaks(env, workspace)
    report.add("clean_environment", started, "; ".join(leaks) if leaks else None)

    started = time.monotonic()
    share = prefix / "share" / PACKAGE
    found = subprocess.run(["rospack", "find", PACKAGE], env=env, stdout=subprocess.PIPE, stderr=subprocess.STDOUT,
                           text=True).stdout.strip()
    report.add("package_found_in_prefix", started,
               None if found == str(share) else f"rospack find {PACKAGE} gives '{found}', not {share}")

    started = time.monotonic()
    problems = launch_problems(share)
    report.add("launch_references_installed", started, "\n".join(problems) if problems else None)

    started = time.monotonic()
    report.add("python_library_from_prefix", started, python_library_problem(env, prefix))

    run_stack(report, env, prefix, work, a.seconds)


def main():
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("--build-dir", required=True, help="the workspace's build directory (built already)")
    parser.add_argument("--source-dir", required=True, help="the package's source directory")
    parser.add_argument("--devel-dir", required=True, help="the workspace's devel space")
    parser.add_argument("--results", required=True, help="the JUnit file to write")
    parser.add_argument("--seconds", type=float, default=20.0, help="how long the stack runs (wall s)")
    a = parser.parse_args()
    report = Report(a.results)
    # Outside the workspace (which may sit inside the source tree, as .ws/ does).
    work = pathlib.Path(tempfile.mkdtemp(prefix=f"{PACKAGE}_install_space_"))
    started = time.monotonic()
    try:
        check(a, report, work)
    except Exception:  # a crash is a failure, not a short list of passed cases
        report.add("completed", started, traceback.format_exc())
    if report.failed():
        print(f"[install_space] FAILED; the install space and logs stay in {work}")
    else:
        shutil.rmtree(work, ignore_errors=True)
    return 0  # the verdict is the JUnit file (catkin's run_tests.py reads it)


if __name__ == "__main__":
    sys.exit(main())
