#!/usr/bin/env python3
"""Unit tests of src/wheelchair_nav/mount_error.py (issue 23, 1): the composition of a mount error
with the true mount, the seeded draw within its bound (reproducible per seed), the options, and
the told profile the benches write (only the perturbed cameras' lines change).

In the suite (CMakeLists.txt: catkin_run_tests_target python mount_error), or alone, no build and
no ROS master needed: `python3 test/python/test_mount_error.py [--text]`.
"""
import argparse
import math
import pathlib
import sys
import tempfile
import unittest

ROOT = pathlib.Path(__file__).resolve().parents[2]
sys.path.insert(0, str(ROOT / "src"))  # this tree's library first (also without a devel space)

import yaml  # noqa: E402
from wheelchair_nav import mount_error as me  # noqa: E402

PAPER_CHAIR = ROOT / "config" / "chairs" / "paper.yaml"
PAPER_PLATFORM = ROOT / "config" / "platform_paper.yaml"
LOW_PLATFORM = ROOT / "config" / "platform_low_camera.yaml"


def apply(rotation, v):
    return [sum(rotation[i][k] * v[k] for k in range(3)) for i in range(3)]


def transpose(m):
    return [[m[j][i] for j in range(3)] for i in range(3)]


class CompositionTest(unittest.TestCase):
    mount = me.Mount((0.30, 0.06, 0.75), (0.0, 0.35, 0.174533))  # the low camera chair's odometry Kinect

    def assertSequenceAlmostEqual(self, a, b, places=9):
        self.assertEqual(len(a), len(b))
        for x, y in zip(a, b):
            self.assertAlmostEqual(x, y, places=places)

    def test_zero_error_is_the_true_mount(self):
        told = me.perturbed_mount(self.mount, me.MountError())
        self.assertSequenceAlmostEqual(told.xyz, self.mount.xyz)
        self.assertSequenceAlmostEqual(told.rpy, self.mount.rpy)
        self.assertAlmostEqual(me.mount_difference(self.mount, told)["rotation_deg"], 0.0, places=5)

    def test_offsets_add_in_base_link_axes(self):
        told = me.perturbed_mount(self.mount, me.MountError((0.02, -0.01, 0.03), (0, 0, 0)))
        self.assertSequenceAlmostEqual(told.xyz, (0.32, 0.05, 0.78))
        self.assertSequenceAlmostEqual(told.rpy, self.mount.rpy)
        self.assertAlmostEqual(me.mount_difference(self.mount, told)["offset_mm"], 1000 * math.sqrt(14e-4), places=6)

    def test_yaw_error_turns_about_the_vertical_only(self):
        told = me.perturbed_mount(self.mount, me.MountError((0, 0, 0), (0, 0, 2.0)))
        self.assertSequenceAlmostEqual(told.rpy, (0.0, 0.35, 0.174533 + math.radians(2.0)))
        # The base's up axis seen from the camera (what the floor tells) is unchanged by a yaw error.
        up = [0.0, 0.0, 1.0]
        self.assertSequenceAlmostEqual(apply(transpose(told.rotation()), up), apply(transpose(self.mount.rotation()), up))
        self.assertAlmostEqual(me.mount_difference(self.mount, told)["rotation_deg"], 2.0, places=6)

    def test_pitch_error_on_a_straight_mount_is_steeper(self):
        straight = me.Mount((0.30, 0.0, 1.10), (0.0, 0.20, 0.0))
        told = me.perturbed_mount(straight, me.MountError((0, 0, 0), (0, 1.5, 0)))
        self.assertSequenceAlmostEqual(told.rpy, (0.0, 0.20 + math.radians(1.5), 0.0))

    def test_the_error_rotation_is_composed_in_base_link_axes(self):
        err = me.MountError((0, 0, 0), (1.0, -2.0, 3.0))
        told = me.perturbed_mount(self.mount, err)
        expected = me._matmul(me.rotation_from_rpy([math.radians(a) for a in err.rpy_deg]), self.mount.rotation())
        for row, expected_row in zip(told.rotation(), expected):
            self.assertSequenceAlmostEqual(row, expected_row)
        # The angle between told and true is the error rotation's angle, whatever the mount.
        alone = me.rotation_angle_deg(me.rotation_from_rpy((0, 0, 0)),
                                      me.rotation_from_rpy([math.radians(a) for a in err.rpy_deg]))
        self.assertAlmostEqual(me.mount_difference(self.mount, told)["rotation_deg"], alone, places=6)
        self.assertGreater(alone, 3.0)

    def test_rpy_round_trip(self):
        for rpy in ((0.1, -0.4, 2.5), (0.0, 0.35, 0.174533), (-3.0, 1.2, -1.0)):
            self.assertSequenceAlmostEqual(me.rpy_from_rotation(me.rotation_from_rpy(rpy)), rpy)


class DrawTest(unittest.TestCase):
    bound = me.DrawBound(0.03, 2.0)

    def test_within_the_bound(self):
        for seed in range(1, 200):
            e = me.draw_error(seed, "odom_camera", self.bound)
            self.assertTrue(all(abs(v) <= 0.03 for v in e.xyz_m), e)
            self.assertTrue(all(abs(v) <= 2.0 for v in e.rpy_deg), e)

    def test_uses_the_bound(self):
        """Not all near zero: the draw spreads over the bound (199 seeds x 3 axes)."""
        xs = [abs(v) for s in range(1, 200) for v in me.draw_error(s, "odom_camera", self.bound).xyz_m]
        self.assertGreater(max(xs), 0.027)
        self.assertAlmostEqual(sum(xs) / len(xs), 0.015, delta=0.003)

    def test_reproducible_per_seed_and_distinct_between_seeds_and_cameras(self):
        a = me.draw_error(3, "odom_camera", self.bound)
        self.assertEqual(a, me.draw_error(3, "odom_camera", self.bound))
        self.assertNotEqual(a, me.draw_error(4, "odom_camera", self.bound))
        self.assertNotEqual(a, me.draw_error(3, "obstacle_camera", self.bound))

    def test_a_cameras_draw_does_not_depend_on_the_others(self):
        spec = me.MountErrorSpec(draw=self.bound)
        both = spec.errors_for(["odom_camera", "obstacle_camera"], 5)
        alone = spec.errors_for(["odom_camera"], 5)
        self.assertEqual(both["odom_camera"], alone["odom_camera"])

    def test_zero_bound_is_no_error(self):
        e = me.draw_error(1, "odom_camera", me.DrawBound(0.0, 0.0))
        self.assertEqual(e, me.MountError())


class OptionsTest(unittest.TestCase):
    def parser(self):
        p = argparse.ArgumentParser()
        me.add_mount_error_arguments(p)
        return p

    def test_per_camera_errors(self):
        a = self.parser().parse_args(["--mount-error", "odom_camera=0.02,0,0.02,0,1,1",
                                      "--mount-error", "obstacle_camera=0,0.01,0,0.5,0,0"])
        spec = me.spec_from_args(a)
        self.assertTrue(spec.active)
        self.assertEqual(spec.errors["odom_camera"], me.MountError((0.02, 0.0, 0.02), (0.0, 1.0, 1.0)))
        self.assertEqual(spec.errors["obstacle_camera"].rpy_deg, (0.5, 0.0, 0.0))

    def test_draw(self):
        spec = me.spec_from_args(self.parser().parse_args(["--mount-error-draw", "0.03,2"]))
        self.assertEqual(spec.draw, me.DrawBound(0.03, 2.0))

    def test_none_given_is_inactive(self):
        self.assertFalse(me.spec_from_args(self.parser().parse_args([])).active)

    def test_bad_values_are_refused(self):
        for text in ("odom_camera=0.02,0,0.02,0,1", "0.02,0,0.02,0,1,1", "odom_camera=a,0,0,0,0,0",
                     "odom_camera=0.9,0,0,0,0,0", "odom_camera=0,0,0,0,0,90", "odom_camera=nan,0,0,0,0,0"):
            with self.assertRaises(argparse.ArgumentTypeError, msg=text):
                me.camera_error_arg(text)
        for text in ("0.03", "-0.01,2", "0.03,x", "0.03,2,1"):
            with self.assertRaises(argparse.ArgumentTypeError, msg=text):
                me.draw_bound_arg(text)

    def test_a_camera_the_files_do_not_have_is_refused(self):
        spec = me.MountErrorSpec({"rear_camera": me.MountError()})
        with self.assertRaises(ValueError):
            spec.errors_for(["odom_camera", "obstacle_camera"], 1)


class ToldProfileTest(unittest.TestCase):
    def setUp(self):
        self.dir = tempfile.TemporaryDirectory()
        self.out = pathlib.Path(self.dir.name) / "chair_told.yaml"

    def tearDown(self):
        self.dir.cleanup()

    def test_only_the_perturbed_mount_changes(self):
        spec = me.MountErrorSpec({"odom_camera": me.MountError((0.02, 0.0, 0.02), (0.0, 1.0, 1.0))})
        record = me.write_told_profile(PAPER_CHAIR, PAPER_PLATFORM, spec, 1, self.out)
        before, after = yaml.safe_load(PAPER_CHAIR.read_text()), yaml.safe_load(self.out.read_text())
        self.assertEqual({k: v for k, v in after.items() if k != "odom_camera"},
                         {k: v for k, v in before.items() if k != "odom_camera"})
        told = me.perturbed_mount(me.Mount((0.30, 0.0, 1.10), (0.0, 0.20, 0.0)), spec.errors["odom_camera"])
        self.assertEqual(len(after["odom_camera"]["xyz"]), 3)
        for got, want in zip(after["odom_camera"]["xyz"] + after["odom_camera"]["rpy"], told.xyz + told.rpy):
            self.assertAlmostEqual(got, want, places=8)
        # The obstacle Kinect's line is the profile's, byte for byte.
        line = next(l for l in PAPER_CHAIR.read_text().splitlines() if l.startswith("obstacle_camera:"))
        self.assertIn(line, self.out.read_text().splitlines())
        cam = record["cameras"]["odom_camera"]
        self.assertEqual(list(record["cameras"]), ["odom_camera"])
        self.assertEqual(cam["true"], {"xyz": [0.30, 0.0, 1.10], "rpy": [0.0, 0.20, 0.0]})
        self.assertAlmostEqual(cam["offset_mm"], 1000 * math.hypot(0.02, 0.02), places=6)
        self.assertAlmostEqual(cam["rotation_deg"], 1.414, delta=0.01)
        self.assertEqual(cam["error"], {"xyz_m": [0.02, 0.0, 0.02], "rpy_deg": [0.0, 1.0, 1.0]})

    def test_the_error_is_from_the_truth_not_the_profile(self):
        """The low camera platform told through the paper profile: the told mount is the truth's + the error."""
        spec = me.MountErrorSpec({"odom_camera": me.MountError()})
        record = me.write_told_profile(PAPER_CHAIR, LOW_PLATFORM, spec, 1, self.out)
        after = yaml.safe_load(self.out.read_text())
        for got, want in zip(after["odom_camera"]["xyz"] + after["odom_camera"]["rpy"], (0.30, 0.06, 0.75, 0.0, 0.35, 0.174533)):
            self.assertAlmostEqual(got, want, places=8)
        self.assertEqual(record["cameras"]["odom_camera"]["profile"], {"xyz": [0.30, 0.0, 1.10], "rpy": [0.0, 0.20, 0.0]})

    def test_a_draw_perturbs_every_camera_and_keeps_a_learned_calibration(self):
        chair = pathlib.Path(self.dir.name) / "learned.yaml"
        marker = "# --- learned calibration (written by the self-calibration; absent: the nominal geometry) ---"
        calibration = (f"{marker}\ncalibration:\n  left_radius_scale: 0.999\n  right_radius_scale: 1.001\n"
                       "  wheelbase_scale: 1.08\n")
        # Block-style mounts too (as the platform files write them).
        text = PAPER_CHAIR.read_text().replace("obstacle_camera: {xyz: [0.40, 0.0, 0.80], rpy: [0.0, 0.35, 0.0]}",
                                               "obstacle_camera:\n  xyz: [0.40, 0.0, 0.80]\n  rpy: [0.0, 0.35, 0.0]")
        chair.write_text(text + calibration)
        spec = me.MountErrorSpec(draw=me.DrawBound(0.03, 2.0))
        record = me.write_told_profile(chair, PAPER_PLATFORM, spec, 7, self.out)
        self.assertEqual(sorted(record["cameras"]), ["obstacle_camera", "odom_camera"])
        self.assertTrue(self.out.read_text().endswith(calibration))
        self.assertEqual(record["draw"], {"offset_m": 0.03, "angle_deg": 2.0})
        for c, r in record["cameras"].items():
            self.assertEqual(me.MountError(tuple(r["error"]["xyz_m"]), tuple(r["error"]["rpy_deg"])),
                             me.draw_error(7, c, spec.draw))
            self.assertLessEqual(r["offset_mm"], 1000 * math.sqrt(3) * 0.03)
        # The same seed writes the same file.
        again = pathlib.Path(self.dir.name) / "again.yaml"
        me.write_told_profile(chair, PAPER_PLATFORM, spec, 7, again)
        self.assertEqual(again.read_text(), self.out.read_text())


if __name__ == "__main__":
    if any(a.startswith("--gtest_output=xml:") for a in sys.argv):  # the suite: JUnit XML there
        import rosunit
        rosunit.unitrun("wheelchair_nav", "test_mount_error", "__main__")
    else:
        unittest.main()
