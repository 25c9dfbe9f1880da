#!/usr/bin/python3
"""The stack's nodelet manager killed (SIGKILL, as a crash) while the chair drives at 0.3 m/s:
the drive gets zero within the watchdog's timeout, the chair comes to rest, and the watchdog
goes on sending zero. test/drive_watchdog.test runs the simulated chair in a manager apart.
"""
import os
import signal
import threading
import unittest
import xmlrpc.client

import rosgraph
import rosnode
import rospy
import rostest
from geometry_msgs.msg import Twist
from nav_msgs.msg import Odometry
from rostest_helpers import ControllerWatchingTest, waypoint_path
from nav_msgs.msg import Path

STACK_MANAGER = "/wheelchair_nav_manager"


def pid_of(node):
    uri = rosnode.get_api_uri(rosgraph.Master("/drive_watchdog_test"), node)
    code, _, pid = xmlrpc.client.ServerProxy(uri).getPid("/drive_watchdog_test")
    if code != 1:
        raise RuntimeError(f"{node}: getPid failed")
    return pid


class DriveWatchdogTest(ControllerWatchingTest, unittest.TestCase):
    def setUp(self):
        self.lock = threading.Lock()
        self.drive = []  # (receipt time, linear, angular)
        self.truth = None
        self.timeout = float(rospy.get_param("~watchdog/timeout"))
        self.rate = float(rospy.get_param("~watchdog/rate"))
        self.watch_controller()
        rospy.Subscriber("drive/cmd_vel", Twist, self.on_drive, queue_size=100)
        rospy.Subscriber("ground_truth", Odometry, self.on_truth, queue_size=10)
        self.waypoints = rospy.Publisher("waypoints", Path, queue_size=1, latch=True)

    def on_drive(self, msg):
        with self.lock:
            self.drive.append((rospy.get_rostime().to_sec(), msg.linear.x, msg.angular.z))

    def on_truth(self, msg):
        with self.lock:
            self.truth = msg

    def speed(self):
        with self.lock:
            return abs(self.truth.twist.twist.linear.x) if self.truth else 0.0

    def test_manager_crash_while_driving_zeroes_the_drive(self):
        self.wait(lambda: self.state is not None and not self.state.pose_stale, 60, "a fresh pose")
        self.waypoints.publish(waypoint_path("odom", ((4.0, 0.0),)))
        self.wait(lambda: self.speed() > 0.28, 30, "the chair at 0.3 m/s")
        with self.lock:
            self.assertGreater(self.drive[-1][1], 0.28, "the drive is not getting the controller's command")
        killed_at = rospy.get_rostime().to_sec()
        os.kill(pid_of(STACK_MANAGER), signal.SIGKILL)
        self.wait(lambda: self.speed() < 0.005, 10, "the chair at rest after the crash")
        rospy.sleep(1.0)
        with self.lock:
            after = [d for d in self.drive if d[0] >= killed_at]
        self.assertTrue(after, "the watchdog sent nothing after the crash")
        first_zero = next((t for t, v, w in after if v == 0.0 and w == 0.0), None)
        self.assertIsNotNone(first_zero, "no zero reached the drive")
        # The last command came before the kill, so zero is due within the timeout of the kill,
        # plus one watchdog period (its tick) and the delivery here.
        self.assertLessEqual(first_zero - killed_at, self.timeout + 1.0 / self.rate + 0.05,
                             f"zero reached the drive {first_zero - killed_at:.3f} s after the crash")
        zeros_after = [(t, v, w) for t, v, w in after if t >= first_zero]
        self.assertTrue(all(v == 0.0 and w == 0.0 for _, v, w in zeros_after), "a non-zero command after the zero")
        # It goes on sending zero at its rate (a drive with a timeout of its own stays stopped too).
        self.assertGreater(len(zeros_after), 0.5 * self.rate)
        print(f"zero at the drive {first_zero - killed_at:.3f} s after the manager was killed "
              f"(timeout {self.timeout} s)")


if __name__ == "__main__":
    rospy.init_node("drive_watchdog_manager_crash")
    rostest.rosrun("wheelchair_nav", "drive_watchdog_manager_crash", DriveWatchdogTest)
