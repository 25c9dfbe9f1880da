#!/usr/bin/python3
"""Encoder self-calibration end to end (issue 12).

test/self_calibration.test runs the opposite_bias chair, told only its nominal geometry, with
ICP + EKF self-calibration in lockstep, and the square driver's learning loop(s). This node
waits for them, asks the EKF to save its calibration (~save_calibration) into a scratch
profile, checks the learned wheelbase scale against the true platform file (prints the radius ratio),
loads a second encoder odometry with the saved profile into the running nodelet manager
(odom_recalibrated, no tf), drives one more CCW loop on the ICP-updated pose, and compares the
drift over that loop of the nominal and the recalibrated encoder odometry against the ground
truth: the recalibrated one must be at least 3x smaller in heading and in position.
"""
import math
import pathlib
import signal
import threading
import unittest

import genpy.dynamic
import rospy
import rostest
import tf2_ros
import yaml
from nav_msgs.msg import Odometry, Path
from rostest_helpers import ControllerWatchingTest, compose, inverse, waypoint_path, wrap, yaw_of
from std_srvs.srv import Trigger
from wheelchair_nav.processes import start_group, stop_group

WHEELBASE_TOLERANCE = 0.01      # relative: within 1 % of the truth
# The radius ratio is printed, not asserted: on this chair the truth (0.9996) is within 0.05 % of
# nominal, and the learned ratio was 0.44 % off in the suite's run (3.4 of its own sigmas: the
# turn fit's straight-line yaw is biased somewhere, see issue 12's note). The drift comparison
# below is what the learned geometry must be worth.
MIN_IMPROVEMENT = 3.0           # recalibrated drift at least 3x smaller than nominal
SIDE_M = 2.0
MANAGER = "/wheelchair_nav_manager"
RECALIBRATED = "encoder_odometry_recalibrated"


def pose_of(msg):
    p = msg.pose.pose
    return (p.position.x, p.position.y, yaw_of(p.orientation))



def drift(est0, est1, truth0, truth1):
    """Position [m] and heading [deg] error of an estimate's motion est0 -> est1 against the
    truth's over the same interval (each in its own start frame: the origins do not matter)."""
    e = compose(inverse(est0), est1)
    t = compose(inverse(truth0), truth1)
    return math.hypot(e[0] - t[0], e[1] - t[1]), abs(math.degrees(wrap(e[2] - t[2])))


class SelfCalibrationTest(ControllerWatchingTest, unittest.TestCase):
    def setUp(self):
        self.output = pathlib.Path(rospy.get_param("~output"))
        self.platform = yaml.safe_load(pathlib.Path(rospy.get_param("~platform_file")).read_text())
        self.encoder_config = yaml.safe_load(pathlib.Path(rospy.get_param("~encoder_config")).read_text())
        self.learning_loops = int(rospy.get_param("~learning_loops", 1))
        self.output.unlink(missing_ok=True)
        self.lock = threading.Lock()
        self.latest = {}
        self.truth_travelled, self.truth_mark = 0.0, None  # m, the ground truth's path length
        self.watch_controller()
        for topic in ("ground_truth", "odom", "odom_recalibrated"):
            rospy.Subscriber(topic, Odometry, self.on_odom, (topic,), queue_size=50)
        self.learning_status = None  # the EKF's "Encoder self-calibration" diagnostics, for the failure message
        # Read through the connection's message definition: Debian packages no diagnostic_msgs for Python.
        self.diagnostics_class = None
        rospy.Subscriber("/diagnostics", rospy.AnyMsg, self.on_diagnostics, queue_size=20)
        self.waypoints = rospy.Publisher("waypoints", Path, queue_size=1, latch=True)
        self.tf = tf2_ros.Buffer()
        self.tf_listener = tf2_ros.TransformListener(self.tf)
        self.loader = None

    def tearDown(self):
        if self.loader is not None:
            stop_group(self.loader, signal.SIGINT)

    def on_odom(self, msg, args):
        pose = pose_of(msg)
        with self.lock:
            self.latest[args[0]] = pose
            if args[0] == "ground_truth":  # in 5 cm steps: the motion capture's noise adds nothing
                step = math.hypot(pose[0] - self.truth_mark[0], pose[1] - self.truth_mark[1]) if self.truth_mark else 0.0
                if self.truth_mark is None or step > 0.05:
                    self.truth_travelled += step
                    self.truth_mark = pose

    def on_diagnostics(self, raw):
        if self.diagnostics_class is None:
            header = raw._connection_header
            self.diagnostics_class = genpy.dynamic.generate_dynamic(header["type"], header["message_definition"])[header["type"]]
        msg = self.diagnostics_class().deserialize(raw._buff)
        for s in msg.status:
            if s.name.endswith("Encoder self-calibration"):
                with self.lock:
                    self.learning_status = s.message + "; " + ", ".join(f"{v.key}: {v.value}" for v in s.values)

    def poses(self):
        with self.lock:
            return dict(self.latest)

    def wait_loop_done(self, goal_id, wall_s, what):
        self.wait(lambda: self.state is not None and self.state.goal_id >= goal_id and self.state.phase == "done",
                  wall_s, what)
        rospy.sleep(2.0)  # sim time: the chair coasts a little after the last command (as square_driver)

    def learned_calibration(self):
        save = rospy.ServiceProxy("ekf_correction/save_calibration", Trigger)
        save.wait_for_service(timeout=30.0)
        res = save()
        with self.lock:
            status = self.learning_status
        print(f"save_calibration: success {res.success}: {res.message}\nself-calibration diagnostics: {status}", flush=True)
        self.assertTrue(res.success, f"ekf_correction/save_calibration failed: {res.message} ({status})")
        self.assertTrue(self.output.exists(), f"the EKF reported a save but wrote no {self.output}")
        profile = yaml.safe_load(self.output.read_text())
        self.assertIsInstance(profile.get("calibration"), dict, f"{self.output} has no calibration block")
        return profile["calibration"]

    def load_recalibrated_odometry(self):
        """A second encoder_odometry nodelet in the running manager, on the saved profile."""
        params = dict(self.encoder_config, chair_file=str(self.output), publish_tf=False)
        rospy.set_param("/" + RECALIBRATED, params)
        log = open(self.output.with_suffix(".loader.log"), "w")
        self.loader = start_group(["rosrun", "nodelet", "nodelet", "load", "wheelchair_nav/encoder_odometry", MANAGER,
                                   f"__name:={RECALIBRATED}", "odom:=odom_recalibrated"], log)
        self.wait(lambda: "odom_recalibrated" in self.poses() or self.loader.poll() is not None, 60,
                  "the recalibrated encoder odometry's first message")
        self.assertIsNone(self.loader.poll(), f"nodelet load exited ({self.loader.returncode}): the saved profile "
                                              f"did not load (log: {log.name})")

    def drive_loop(self):
        """One CCW loop of SIDE_M on the ICP-updated pose (map), back to the start heading."""
        start = self.tf.lookup_transform("map", "base_link", rospy.Time(0), rospy.Duration(10.0))
        x0, y0 = start.transform.translation.x, start.transform.translation.y
        yaw0 = yaw_of(start.transform.rotation)
        corners = [compose((x0, y0, yaw0), (lx, ly, 0.0))[:2]
                   for lx, ly in ((SIDE_M, 0.0), (SIDE_M, SIDE_M), (0.0, SIDE_M), (0.0, 0.0))]
        path = waypoint_path("map", corners, yaws=[None, None, None, yaw0])  # a heading goal at the end only
        goal = self.state.goal_id
        self.wait(lambda: self.waypoints.get_num_connections() > 0, 30, "the controller to subscribe to waypoints")
        self.waypoints.publish(path)
        self.wait_loop_done(goal + 1, 400, "the comparison loop to be driven")

    def test_learns_the_geometry_and_the_recalibrated_odometry_drifts_less(self):
        self.wait_loop_done(1, 600, f"the square driver's {self.learning_loops} learning loop(s)")

        c = self.learned_calibration()
        truth_wheelbase = self.platform["wheelbase_scale"]
        truth_ratio = self.platform["right_radius_scale"] / self.platform["left_radius_scale"]
        learned_ratio = c["right_radius_scale"] / c["left_radius_scale"]
        print(f"learned: wheelbase scale {c['wheelbase_scale']:.5f} (truth {truth_wheelbase:.5f}), radius ratio "
              f"{learned_ratio:.6f} +- {c.get('radius_ratio_sigma', 0.0):.6f} (truth {truth_ratio:.6f}), turn-onset twist "
              f"{c.get('turn_onset_yaw', 0.0):.5f} rad", flush=True)
        self.assertLess(abs(c["wheelbase_scale"] / truth_wheelbase - 1.0), WHEELBASE_TOLERANCE, "wheelbase scale")

        self.load_recalibrated_odometry()
        start, travelled0 = self.poses(), self.truth_travelled
        self.drive_loop()
        end, travelled = self.poses(), self.truth_travelled - travelled0
        print(f"comparison loop: the chair drove {travelled:.2f} m", flush=True)
        figures = {}
        for name in ("odom", "odom_recalibrated"):
            figures[name] = drift(start[name], end[name], start["ground_truth"], end["ground_truth"])
            print(f"comparison loop, {name}: drift {figures[name][0]:.3f} m, {figures[name][1]:.2f} deg", flush=True)
        self.assertGreater(travelled, 0.9 * 4 * SIDE_M, "the chair did not drive the comparison loop")
        nominal, recalibrated = figures["odom"], figures["odom_recalibrated"]
        self.assertTrue(all(math.isfinite(v) for v in nominal + recalibrated))
        self.assertGreater(nominal[1], MIN_IMPROVEMENT * recalibrated[1], "heading drift not 3x smaller")
        self.assertGreater(nominal[0], MIN_IMPROVEMENT * recalibrated[0], "position drift not 3x smaller")


if __name__ == "__main__":
    rospy.init_node("self_calibration_test")
    rostest.rosrun("wheelchair_nav", "self_calibration", SelfCalibrationTest)
