#!/usr/bin/python3
"""Record -> replay -> compare (issue 5), and a looping bag.

While test/replay.test records a short drive, this node keeps the live encoder and ICP-updated
trajectories. It then replays the bag with launch/replay.launch on a master of its own (the
replay has its own clock, starting at the bag's), reads the evaluator's TUM files, and compares
them with the live ones at the same stamps. Then it plays the bag again with loop:=true, stops
it during the second pass, and checks that the second pass repeats the live trajectory too:
every node started over when time jumped back instead of carrying the first pass's state.
"""
import math
import unittest

import rospy
import rostest
from nav_msgs.msg import Odometry
from rostest_helpers import ControllerWatchingTest, difference, run_replay, yaw_of
from wheelchair_nav.tum import read_tum

# Same encoder messages, same arithmetic: the replayed encoder odometry is the live one.
ENCODER_TOLERANCE_M = 1e-3
# The ICP-updated estimate is within about 1 % of distance of the truth (README, issue 3) and
# this drive is about 2 m: live and replayed estimates may differ by the corrections' timing,
# which must stay within that accuracy.
FUSED_TOLERANCE_M = 0.02
FUSED_TOLERANCE_DEG = 0.5


class ReplayTest(ControllerWatchingTest, unittest.TestCase):
    def setUp(self):
        self.start_recording_test()
        self.live = {"encoder": [], "fused": []}
        rospy.Subscriber("odom", Odometry, self.on_odom, ("encoder",), queue_size=200)
        rospy.Subscriber("odom_corrected", Odometry, self.on_odom, ("fused",), queue_size=200)

    def on_odom(self, msg, args):
        p = msg.pose.pose
        with self.lock:
            if self.recording_live:
                self.live[args[0]].append((msg.header.stamp.to_sec(), p.position.x, p.position.y, yaw_of(p.orientation)))

    def replay(self, out_dir, loop):
        """replay.launch on a master of its own; with loop, stopped (Ctrl-C) in the second pass."""
        running = run_replay(self.bag, out_dir, self.rate, self.duration / self.rate + 120,
                             {"loop": "true" if loop else "false"},
                             # start-up, a pass, and most of the next
                             stop_after_s=10.0 + 1.6 * self.duration / self.rate if loop else None)
        if loop:
            self.assertTrue(running, "the looping replay ended by itself")
        for name in ("replay_encoder.tum", "replay_fused.tum", "replay.json"):
            self.assertTrue((out_dir / name).exists(), f"the replay wrote no {name} (log: {out_dir.with_suffix('.log')})")
        return read_tum(out_dir / "replay_encoder.tum"), read_tum(out_dir / "replay_fused.tum")

    def check_same(self, label, replayed, live, tolerance_m, tolerance_deg, min_samples):
        pos, head, n = difference(replayed, live)
        print(f"{label}: {n} stamps compared, largest difference {pos:.4f} m, {head:.3f} deg", flush=True)
        self.assertGreaterEqual(n, min_samples, f"{label}: too few common stamps")
        self.assertTrue(all(math.isfinite(v) for row in replayed for v in row), f"{label}: non-finite pose")
        self.assertLess(pos, tolerance_m, label)
        self.assertLess(head, tolerance_deg, label)

    def test_replay_matches_live_and_a_loop_starts_over(self):
        # Standing still 2 s at the bag's start: both runs start from rest.
        self.drive_while_recording("a fresh pose for the controller", rest_s=2.0, drive_wall_s=240)
        with self.lock:
            live = {k: list(v) for k, v in self.live.items()}
        travelled = sum(math.hypot(b[1] - a[1], b[2] - a[2]) for a, b in zip(live["encoder"], live["encoder"][1:]))
        print(f"live run: {len(live['fused'])} ICP-updated poses, {travelled:.2f} m by the encoders", flush=True)
        self.assertGreater(travelled, 1.5, "the chair did not drive the path")

        # Odometry arrives at 100 Hz in the simulator: at least half the recorded span at 50 Hz.
        min_samples = int(0.5 * self.duration * 50)
        encoder, fused = self.replay(self.work / "replay", loop=False)
        self.check_same("replay, encoder", encoder, live["encoder"], ENCODER_TOLERANCE_M, 0.05, min_samples)
        self.check_same("replay, ICP-updated", fused, live["fused"], FUSED_TOLERANCE_M, FUSED_TOLERANCE_DEG, min_samples)

        # The looping replay's evaluator started over at the jump: its files hold the second pass.
        encoder, fused = self.replay(self.work / "loop", loop=True)
        min_samples = int(0.3 * self.duration * 50)
        self.check_same("loop, second pass, encoder", encoder, live["encoder"], ENCODER_TOLERANCE_M, 0.05, min_samples)
        self.check_same("loop, second pass, ICP-updated", fused, live["fused"], FUSED_TOLERANCE_M, FUSED_TOLERANCE_DEG,
                        min_samples)


if __name__ == "__main__":
    rospy.init_node("replay_test")
    rostest.rosrun("wheelchair_nav", "replay", ReplayTest)
