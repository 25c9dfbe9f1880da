#!/usr/bin/python3
"""rviz on a virtual display, a screenshot before and after a goal is driven (issue 5).

The node starts Xvfb and rviz (rviz/wheelchair_nav.rviz) itself, takes a screenshot once rviz
shows, sends the paper's goal on move_base_simple/goal as rviz's 2D Nav Goal would, waits for
the controller to finish, checks the chair got there by the motion-capture truth, and takes a
second screenshot. The second must show what the first cannot: each trajectory in its colour
and the mapped (free) grid. The screenshot is kept for the README (param ~screenshot).
"""
import math
import os
import pathlib
import signal
import threading
import time
import unittest

import rospy
import rostest
from geometry_msgs.msg import PoseStamped
from nav_msgs.msg import Odometry
from PIL import ImageGrab
from rostest_helpers import ControllerWatchingTest
from wheelchair_nav.processes import start_group, stop_group

GOAL = (-2.5, 2.5)  # the paper's goal, worlds/paper_avoidance.yaml
GOAL_TOLERANCE_M = 0.25  # `bench avoid` reaches it within about 0.1 m: this checks it was driven
# rviz/wheelchair_nav.rviz's colours.
COLOURS = {"ground truth": (40, 220, 40), "encoder-only": (255, 60, 30), "ICP-updated": (40, 120, 255)}
# The view is 90 px/m: a 5 cm line along 1 m of path covers about 400 px; each trajectory must
# add at least that many pixels of its colour (the drive is about 4 m; truth and the
# ICP-updated path overlap, which is why truth is drawn wider, beneath it).
MIN_NEW_PATH_PIXELS = 400
# Mapped free cells drawn light grey: at least one square metre of them (90 x 90 px) new.
MIN_NEW_FREE_PIXELS = 90 * 90


def count_near(image, colour, radius=60):
    r0, g0, b0 = colour
    return sum(1 for r, g, b in image.getdata() if (r - r0) ** 2 + (g - g0) ** 2 + (b - b0) ** 2 <= radius * radius)


def count_free_cells(image):
    """The occupancy grid's free cells: white under 0.7 alpha over the dark background."""
    return sum(1 for r, g, b in image.getdata() if min(r, g, b) >= 150 and max(r, g, b) - min(r, g, b) <= 12)


class RvizScreenshotTest(ControllerWatchingTest, unittest.TestCase):
    def setUp(self):
        self.lock = threading.Lock()
        self.truth = None
        self.watch_controller()
        rospy.Subscriber("ground_truth", Odometry, self.on_truth, queue_size=10)
        self.goal_pub = rospy.Publisher("move_base_simple/goal", PoseStamped, queue_size=1, latch=True)
        self.procs = []

    def tearDown(self):
        for proc in reversed(self.procs):
            stop_group(proc, signal.SIGTERM)

    def on_truth(self, msg):
        with self.lock:
            self.truth = msg.pose.pose.position

    def start_display(self, log_path):
        read_fd, write_fd = os.pipe()
        with open(log_path, "w") as log:
            xvfb = start_group(["Xvfb", "-displayfd", str(write_fd), "-screen", "0", "1280x800x24", "-nolisten", "tcp"],
                               log, pass_fds=(write_fd,))
        self.procs.append(xvfb)
        os.close(write_fd)
        with os.fdopen(read_fd) as f:
            number = f.readline().strip()
        self.assertTrue(number.isdigit(), "Xvfb did not report a display")
        display = f":{number}"
        self.wait(lambda: self.can_grab(display), 30, f"Xvfb to accept connections on {display}")
        return display

    def can_grab(self, display):
        try:
            self.grab(display)
            return True
        except OSError:
            return False

    def grab(self, display):
        return ImageGrab.grab(xdisplay=display).convert("RGB")

    def start_rviz(self, display, log_path):
        """rviz on display, waited for until its window shows. rviz (its OGRE GL start-up under
        Xvfb's software GL) can die before it draws, on a loaded machine: that is rviz's start,
        not this stack, so one such death is printed and rviz started again; a second fails the
        test with rviz's exit status and the end of its log."""
        env = dict(os.environ, DISPLAY=display, LIBGL_ALWAYS_SOFTWARE="1")
        for attempt in (1, 2):
            with open(log_path, "w") as log:
                rviz = start_group(["rosrun", "rviz", "rviz", "-d", rospy.get_param("~rviz_config")], log, env=env)
            self.procs.append(rviz)

            # rviz is up when its window covers most of the (black) screen.
            def rviz_shows():
                return rviz.poll() is not None or \
                    sum(1 for p in self.grab(display).resize((64, 40)).getdata() if max(p) > 20) > 0.8 * 64 * 40
            self.wait(rviz_shows, 120, "the rviz window")
            if rviz.poll() is None:
                return
            tail = "".join(pathlib.Path(log_path).read_text(errors="replace").splitlines(True)[-15:])
            report = f"rviz exited with status {rviz.returncode} before its window showed " \
                     f"(attempt {attempt}; log {log_path}), its log ends:\n{tail}"
            print(report, flush=True)
            self.assertLess(attempt, 2, report)

    def test_screenshot_shows_the_paths_and_the_map(self):
        out = pathlib.Path(rospy.get_param("~screenshot"))
        out.parent.mkdir(parents=True, exist_ok=True)
        display = self.start_display(out.with_suffix(".xvfb.log"))
        self.start_rviz(display, out.with_suffix(".rviz.log"))
        self.wait(lambda: self.state is not None and not self.state.pose_stale, 60, "a fresh pose for the controller")
        time.sleep(5.0)  # the displays subscribe and draw their first messages
        before = self.grab(display)
        before.save(out.with_name(out.stem + "_before.png"))

        goal = PoseStamped()
        goal.header.frame_id = "map"
        goal.header.stamp = rospy.Time.now()
        goal.pose.position.x, goal.pose.position.y = GOAL
        goal.pose.orientation.w = 1.0
        self.goal_pub.publish(goal)
        self.wait(lambda: self.state.phase not in ("idle", "done"), 30, "the controller to take the goal")
        self.wait(lambda: self.state.phase == "done", 180, f"the goal to be reached (phase {self.state.phase})")
        with self.lock:
            err = math.hypot(self.truth.x - GOAL[0], self.truth.y - GOAL[1])
        print(f"goal reached: {err:.3f} m from it by the truth", flush=True)
        self.assertLess(err, GOAL_TOLERANCE_M)
        time.sleep(3.0)  # the paths and grids are published at 2 Hz
        after = self.grab(display)
        after.save(out)
        print(f"screenshot: {out}", flush=True)

        for name, colour in COLOURS.items():
            added = count_near(after, colour) - count_near(before, colour)
            print(f"{name}: {added} pixels added", flush=True)
            self.assertGreaterEqual(added, MIN_NEW_PATH_PIXELS, f"the {name} trajectory is not in the picture")
        free = count_free_cells(after) - count_free_cells(before)
        print(f"mapped free cells: {free} pixels added", flush=True)
        self.assertGreaterEqual(free, MIN_NEW_FREE_PIXELS, "the occupancy grid is not in the picture")


if __name__ == "__main__":
    rospy.init_node("rviz_screenshot_test")
    rostest.rosrun("wheelchair_nav", "rviz_screenshot", RvizScreenshotTest)
