"""Shared by the Python rostest nodes (replay_test.py, record_replay_complete_test.py,
rviz_screenshot_test.py, self_calibration_test.py)."""
import bisect
import math
import os
import pathlib
import shutil
import signal
import socket
import threading
import time

import rospy
from geometry_msgs.msg import PoseStamped
from nav_msgs.msg import Path
from wheelchair_nav.launch import roslaunch_command
from wheelchair_nav.msg import ControllerState
from wheelchair_nav.processes import process_group


class ControllerWatchingTest:
    """A unittest.TestCase mixin: the latest controller_state, and waiting for a condition."""

    def watch_controller(self):
        self.lock = getattr(self, "lock", None) or threading.Lock()
        self.state = None
        rospy.Subscriber("controller_state", ControllerState, self.on_state, queue_size=10)

    def on_state(self, msg):
        with self.lock:
            self.state = msg

    def start_recording_test(self):
        """The recording tests' common set-up: ~bag, ~duration and ~rate, a fresh work directory
        beside the bag, the lock, the controller watched, and the waypoints publisher."""
        self.bag = pathlib.Path(rospy.get_param("~bag"))
        self.duration = float(rospy.get_param("~duration"))
        self.rate = float(rospy.get_param("~rate"))
        self.work = self.bag.with_suffix("")
        shutil.rmtree(self.work, ignore_errors=True)
        self.work.mkdir(parents=True)
        self.lock = threading.Lock()
        self.recording_live = True
        self.watch_controller()
        self.waypoints = rospy.Publisher("waypoints", Path, queue_size=1, latch=True)

    def drive_while_recording(self, fresh_pose, rest_s, drive_wall_s):
        """The recording tests' drive: once the controller has a fresh pose (fresh_pose: what the
        failure says it waited for) and the recording has started, rest_s standing still, then 1 m
        ahead, a 90 deg turn and 1 m to the left (odom); waits for the recorder to stop itself
        after ~duration and rename the bag, and stops keeping the live samples."""
        self.wait(lambda: self.state is not None and not self.state.pose_stale, 120, fresh_pose)
        recording = Recording(self.bag)
        self.wait(recording.started, 60, f"the recording to start ({recording.active})")
        time.sleep(rest_s)
        self.waypoints.publish(waypoint_path("odom", ((1.0, 0.0), (1.0, 1.0))))
        self.wait(lambda: self.state.phase not in ("idle", "done"), 30, "the controller to take the path")
        self.wait(lambda: self.state.phase == "done", drive_wall_s, f"the path to be driven (phase {self.state.phase})")
        self.wait(recording.finished, self.duration / self.rate + 60, "the recording to end")
        with self.lock:
            self.recording_live = False

    def wait(self, done, wall_s, what, poll_s=0.05):
        """Polls done() until it is true; fails the test after wall_s seconds of wall time."""
        deadline = time.monotonic() + wall_s
        while not done():
            if rospy.is_shutdown() or time.monotonic() > deadline:
                self.fail(f"timed out ({wall_s:.0f} s) waiting for {what}")
            time.sleep(poll_s)


def compose(a, b):
    """2D pose a * b, poses as (x, y, yaw)."""
    c, s = math.cos(a[2]), math.sin(a[2])
    return (a[0] + c * b[0] - s * b[1], a[1] + s * b[0] + c * b[1], a[2] + b[2])


def inverse(a):
    """The inverse of a 2D pose (x, y, yaw)."""
    c, s = math.cos(a[2]), math.sin(a[2])
    return (-c * a[0] - s * a[1], s * a[0] - c * a[1], -a[2])


def wrap(angle):
    return math.atan2(math.sin(angle), math.cos(angle))


def yaw_of(q):
    return math.atan2(2.0 * (q.w * q.z + q.x * q.y), 1.0 - 2.0 * (q.y * q.y + q.z * q.z))


def waypoint_path(frame, points, yaws=None):
    """A nav_msgs/Path through the (x, y) points in frame, each facing the frame's x axis, or
    with yaws the yaw [rad] of each (None: an all-zero quaternion, no heading goal there)."""
    path = Path()
    path.header.frame_id = frame
    path.header.stamp = rospy.Time.now()
    for (x, y), yaw in zip(points, yaws or [0.0] * len(points)):
        wp = PoseStamped()
        wp.header = path.header
        wp.pose.position.x, wp.pose.position.y = x, y
        if yaw is None:
            wp.pose.orientation.w = 0.0
        else:
            wp.pose.orientation.z, wp.pose.orientation.w = math.sin(yaw / 2.0), math.cos(yaw / 2.0)
        path.poses.append(wp)
    return path


class Recording:
    """launch/record.launch's bag: rosbag record writes BAG.active and renames it when it stops."""

    def __init__(self, bag):
        self.bag = pathlib.Path(bag)
        self.active = pathlib.Path(str(self.bag) + ".active")

    def started(self):
        return self.active.exists()

    def finished(self):
        return self.bag.exists() and not self.active.exists()


def difference(replayed, live, max_dt=0.002):
    """Largest position and heading difference (m, deg) between a replayed trajectory (the
    evaluator's TUM rows, aligned to the truth at its first sample) and the live samples at the
    same stamps, the live ones aligned to the replayed one at the first common stamp; and the
    number of stamps compared."""
    live_t = [row[0] for row in live]
    pairs = []
    for t, x, y, yaw in replayed:
        i = bisect.bisect_left(live_t, t)
        best = min((j for j in (i - 1, i) if 0 <= j < len(live)), key=lambda j: abs(live_t[j] - t), default=None)
        if best is not None and abs(live_t[best] - t) <= max_dt:
            pairs.append(((x, y, yaw), live[best][1:]))
    if not pairs:
        return math.inf, math.inf, 0
    align = compose(pairs[0][0], inverse(pairs[0][1]))
    pos, head = 0.0, 0.0
    for r, l in pairs:
        a = compose(align, l)
        pos = max(pos, math.hypot(a[0] - r[0], a[1] - r[1]))
        head = max(head, abs(math.degrees(wrap(a[2] - r[2]))))
    return pos, head, len(pairs)


def free_port():
    with socket.socket() as s:
        s.bind(("localhost", 0))
        return s.getsockname()[1]


def run_replay(bag, out_dir, rate, timeout_s, launch_args=None, stop_after_s=None):
    """launch/replay.launch on bag, on a master of its own (the replay has its own clock), writing
    into out_dir, its output into out_dir.log; launch_args: more replay.launch arguments. With
    stop_after_s it is stopped as by Ctrl-C after that many wall seconds; returns whether it was
    still running then (None without)."""
    port = free_port()
    env = dict(os.environ, ROS_MASTER_URI=f"http://localhost:{port}")
    cmd = roslaunch_command("replay.launch", {"bag": bag, "output_dir": out_dir, "rate": rate, **(launch_args or {})},
                            port)
    running = None
    with open(pathlib.Path(out_dir).with_suffix(".log"), "w") as log, \
            process_group(cmd, log, first_signal=signal.SIGKILL, env=env) as proc:
        if stop_after_s is not None:
            time.sleep(stop_after_s)
            running = proc.poll() is None
            if running:
                os.killpg(proc.pid, signal.SIGINT)
        proc.wait(timeout=timeout_s)
    return running
