#!/usr/bin/python3
"""A complete recording from a chair with joint states and a driver's /tf mount (issue 13).

test/record_replay_complete.test runs the simulator with its encoders as sensor_msgs/JointState
and the odometry Kinect's mount on /tf (not /tf_static), and records a drive with
record.launch encoder_input:=joint_states. This node drives the chair (1 m, a 90 deg turn, 1 m)
while it keeps the live encoder odometry, then checks that the bag holds what the offline tools
need (joint_states, the mount on /tf, both cameras' camera_info), calibrates from it
(calibrate_from_bag --encoder-input joint_states: at least 90 % of the frames registered, the
ICP-updated estimate's relative error per metre below the encoders'), and replays it (replay.launch
encoder_input:=joint_states: the replayed encoder odometry is the live one, the ICP runs on
the mount from /tf, and the bag's own odom -> base_link does not collide with the replayed one).
"""
import math
import subprocess
import unittest
from pathlib import Path

import rosbag
import rospy
import rostest
import yaml
from nav_msgs.msg import Odometry
from rostest_helpers import ControllerWatchingTest, difference, run_replay, yaw_of
from wheelchair_nav.json_file import read_json
from wheelchair_nav.tum import read_tum

ENCODER_RATE_HZ, CAMERA_RATE_HZ = 100.0, 30.0  # the simulator's
MOUNT = ("base_link", "odom_camera_link")
# Offline, every frame is registered but those ICP refuses; the replay test's drive has none.
MIN_REGISTERED_RATIO = 0.9
# Same joint states, same arithmetic: the replayed encoder odometry is the live one (replay test).
ENCODER_TOLERANCE_M = 1e-3


class RecordReplayCompleteTest(ControllerWatchingTest, unittest.TestCase):
    def setUp(self):
        self.start_recording_test()
        self.live_encoder = []
        rospy.Subscriber("odom", Odometry, self.on_odom, queue_size=200)

    def on_odom(self, msg):
        p = msg.pose.pose
        with self.lock:
            if self.recording_live:
                self.live_encoder.append((msg.header.stamp.to_sec(), p.position.x, p.position.y, yaw_of(p.orientation)))

    def check_bag(self):
        with rosbag.Bag(str(self.bag)) as bag:
            topics = bag.get_type_and_topic_info().topics
            counts = {name: info.message_count for name, info in topics.items()}
            print(f"bag: {self.bag.stat().st_size / 1e6:.0f} MB, {counts}", flush=True)
            for topic in ("joint_states", "/tf", "/tf_static", "odom_camera/depth/image_raw",
                          "odom_camera/depth/camera_info", "obstacle_camera/depth/camera_info", "ground_truth"):
                self.assertIn(topic, counts, f"the bag has no {topic}")
            self.assertNotIn("wheel_encoders", counts, "the simulator published counters (encoder_output)")
            self.assertGreater(counts["joint_states"], 0.8 * self.duration * ENCODER_RATE_HZ)
            static_children = {t.child_frame_id for _, m, _ in bag.read_messages(topics=["/tf_static"])
                               for t in m.transforms}
            self.assertNotIn(MOUNT[1], static_children, "the mount went on /tf_static (extrinsics_on_tf)")
            mounts, odometry = 0, 0
            for _, m, _ in bag.read_messages(topics=["/tf"]):
                for t in m.transforms:
                    mounts += (t.header.frame_id, t.child_frame_id) == MOUNT
                    odometry += (t.header.frame_id, t.child_frame_id) == ("odom", "base_link")
            print(f"/tf: {mounts} x {MOUNT[0]} -> {MOUNT[1]}, {odometry} x odom -> base_link", flush=True)
            self.assertGreater(mounts, 0.8 * self.duration * CAMERA_RATE_HZ, "the mount is not on /tf with the frames")
            self.assertGreater(odometry, 0, "the live odometry's transform is not on /tf (the readers must skip it)")
            joints = next(m for _, m, _ in bag.read_messages(topics=["joint_states"]))
            self.assertEqual(sorted(joints.name), ["left_wheel_joint", "right_wheel_joint"])

    def calibrate(self):
        out = self.work / "calibration.json"
        log = self.work / "calibrate_from_bag.log"
        with open(log, "w") as f:
            rc = subprocess.call(["rosrun", "wheelchair_nav", "calibrate_from_bag", str(self.bag),
                                  "--encoder-input", "joint_states", "--json", str(out),
                                  # A 20 s drive: windows of 5 increments give the covariance fit enough samples.
                                  "--window", "5"],
                                 stdout=f, stderr=subprocess.STDOUT, timeout=300)
        print(log.read_text(), flush=True)
        self.assertEqual(rc, 0, f"calibrate_from_bag failed (log: {log})")
        r = read_json(out)
        # Its ICP-updated line is the node's filter: the covariances and the learning as
        # config/ekf_correction.yaml gives them to ekf_correction, not a mix the node never runs.
        ekf = yaml.safe_load((Path(__file__).resolve().parents[1] / "config" / "ekf_correction.yaml").read_text())
        self.assertEqual(r["filter"], {k: ekf[k] for k in ("measurement_covariance", "encoder_covariance",
                                                           "self_calibrate")})
        ratio = r["registered"] / r["frames"]
        print(f"calibrate_from_bag: {r['frames']} frames, {r['registered']} registered ({ratio:.3f}); final error "
              f"encoder {r['encoder']['final_pos_err_m']:.4f} m {r['encoder']['heading_err_deg']:.3f} deg, ICP-updated "
              f"{r['fused']['final_pos_err_m']:.4f} m {r['fused']['heading_err_deg']:.3f} deg; RPE encoder "
              f"{r['encoder']['rpe_trans_per_m']:.4f} m/m, ICP-updated {r['fused']['rpe_trans_per_m']:.4f} m/m", flush=True)
        self.assertGreater(r["frames"], 0.8 * self.duration * CAMERA_RATE_HZ)
        self.assertGreaterEqual(ratio, MIN_REGISTERED_RATIO)
        self.assertTrue(all(math.isfinite(r[k][e]) for k in ("encoder", "fused")
                            for e in ("final_pos_err_m", "heading_err_deg", "rpe_trans_per_m")))
        # On this platform the encoders' distance scale is off by a few percent: the relative error
        # per metre, over the whole drive, has a clear margin (the final error alone is one sample).
        self.assertLess(r["fused"]["rpe_trans_per_m"], r["encoder"]["rpe_trans_per_m"],
                        "the ICP-updated estimate drifts no less than the encoders'")

    def replay(self, live_encoder):
        out_dir = self.work / "replay"
        run_replay(self.bag, out_dir, self.rate, self.duration / self.rate + 120, {"encoder_input": "joint_states"})
        log = out_dir.with_suffix(".log")
        for name in ("replay_encoder.tum", "replay_fused.tum", "replay.json"):
            self.assertTrue((out_dir / name).exists(), f"the replay wrote no {name} (log: {log})")
        text = log.read_text()
        # The bag's odom -> base_link, were it played on /tf, would repeat the replayed one's stamps.
        self.assertNotIn("TF_REPEATED_DATA", text, f"the recorded odometry tf reached the replay (log: {log})")
        encoder = read_tum(out_dir / "replay_encoder.tum")
        pos, head, n = difference(encoder, live_encoder)
        print(f"replay, encoder: {n} stamps compared, largest difference {pos:.5f} m, {head:.4f} deg", flush=True)
        self.assertGreater(n, 0.5 * self.duration * 50)
        self.assertLess(pos, ENCODER_TOLERANCE_M)
        self.assertLess(head, 0.05)
        fused = read_tum(out_dir / "replay_fused.tum")
        r = read_json(out_dir / "replay.json")
        print(f"replay, ICP-updated: {len(fused)} poses; final error encoder {r['encoder']['final_pos_err_m']:.4f} m "
              f"{r['encoder']['heading_err_deg']:.3f} deg, ICP-updated {r['fused']['final_pos_err_m']:.4f} m "
              f"{r['fused']['heading_err_deg']:.3f} deg", flush=True)
        # The EKF publishes an ICP-updated pose with every encoder reading once the ICP runs.
        self.assertGreater(len(fused), 0.5 * self.duration * 50, f"the replayed ICP did not run (log: {log})")
        self.assertLess(r["fused"]["final_pos_err_m"], r["encoder"]["final_pos_err_m"])

    def test_records_joint_states_and_a_tf_mount_then_calibrates_and_replays(self):
        self.drive_while_recording("a fresh pose for the controller (the encoder odometry on joint_states)",
                                   rest_s=1.0, drive_wall_s=120)
        with self.lock:
            live = list(self.live_encoder)
        travelled = sum(math.hypot(b[1] - a[1], b[2] - a[2]) for a, b in zip(live, live[1:]))
        print(f"live run: {travelled:.2f} m by the encoders (joint_states)", flush=True)
        self.assertGreater(travelled, 1.5, "the chair did not drive the path")
        self.check_bag()
        self.calibrate()
        self.replay(live)


if __name__ == "__main__":
    rospy.init_node("record_replay_complete_test")
    rostest.rosrun("wheelchair_nav", "record_replay_complete", RecordReplayCompleteTest)
