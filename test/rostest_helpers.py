"""Shared by the Python rostest nodes (replay_test.py, rviz_screenshot_test.py, self_calibration_test.py)."""
import math
import os
import signal
import subprocess
import threading
import time

import rospy
from wheelchair_nav.msg import ControllerState


class ControllerWatchingTest:
    """A unittest.TestCase mixin: the latest controller_state, and waiting for a condition."""

    def watch_controller(self):
        self.lock = getattr(self, "lock", None) or threading.Lock()
        self.state = None
        rospy.Subscriber("controller_state", ControllerState, self.on_state, queue_size=10)

    def on_state(self, msg):
        with self.lock:
            self.state = msg

    def wait(self, done, wall_s, what, poll_s=0.05):
        """Polls done() until it is true; fails the test after wall_s seconds of wall time."""
        deadline = time.monotonic() + wall_s
        while not done():
            if rospy.is_shutdown() or time.monotonic() > deadline:
                self.fail(f"timed out ({wall_s:.0f} s) waiting for {what}")
            time.sleep(poll_s)


def stop_group(proc, first_signal, timeout_s=10.0):
    """Ends proc's process group: first_signal, then SIGKILL if it is still running after timeout_s."""
    if proc.poll() is not None:
        return
    os.killpg(proc.pid, first_signal)
    try:
        proc.wait(timeout=timeout_s)
    except subprocess.TimeoutExpired:
        os.killpg(proc.pid, signal.SIGKILL)
        proc.wait()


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
