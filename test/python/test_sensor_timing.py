#!/usr/bin/env python3
"""Unit tests of src/wheelchair_nav/sensor_timing.py: the bench options of the simulated drivers'
clocks (ms) become the launch args (s), and nothing at all when none is given (the defaults stay
the launch file's). In the suite (catkin_run_tests_target python), or `python3 test/python/test_sensor_timing.py`."""
import argparse
import pathlib
import sys
import unittest

sys.path.insert(0, str(pathlib.Path(__file__).resolve().parents[2] / "src"))
from wheelchair_nav import sensor_timing as st  # noqa: E402


def parse(args):
    p = argparse.ArgumentParser()
    st.add_timing_arguments(p)
    return p.parse_args(args)


class SensorTimingOptionsTest(unittest.TestCase):
    def test_none_given_passes_nothing(self):
        a = parse([])
        self.assertEqual(st.timing_launch_args(a), {})
        self.assertIsNone(st.timing_record(a))

    def test_milliseconds_become_seconds(self):
        a = parse(["--camera-latency", "50", "--camera-jitter", "3", "--encoder-jitter", "2", "--clock-offset", "-12",
                   "--camera-drop-probability", "0.02", "--camera-late-probability", "0.01", "--camera-late-delay", "66"])
        got = st.timing_launch_args(a)
        want = {"camera_latency": 0.05, "camera_jitter": 0.003, "encoder_jitter": 0.002, "clock_offset": -0.012,
                "camera_drop_probability": 0.02, "camera_late_probability": 0.01, "camera_late_delay": 0.066}
        self.assertEqual(set(got), set(want))
        for k, v in want.items():
            self.assertAlmostEqual(got[k], v, places=12, msg=k)
        self.assertEqual(st.timing_record(a)["camera_latency_ms"], 50.0)
        self.assertEqual(st.timing_record(a)["camera_drop_probability"], 0.02)

    def test_the_launch_args_exist(self):
        launch = (pathlib.Path(__file__).resolve().parents[2] / "launch" / "bench_square.launch").read_text()
        for arg, _, _ in st.OPTIONS.values():
            self.assertIn(f'<arg name="{arg}"', launch)

    def test_bad_values_are_refused(self):
        for args in (["--camera-latency", "-1"], ["--camera-jitter", "nan"], ["--camera-drop-probability", "1"],
                     ["--encoder-jitter", "x"], ["--clock-offset", "inf"]):
            with self.assertRaises(SystemExit, msg=args):
                with open("/dev/null", "w") as devnull:
                    stderr, sys.stderr = sys.stderr, devnull
                    try:
                        parse(args)
                    finally:
                        sys.stderr = stderr


if __name__ == "__main__":
    if any(a.startswith("--gtest_output=xml:") for a in sys.argv):  # the suite: JUnit XML there
        import rosunit
        rosunit.unitrun("wheelchair_nav", "test_sensor_timing", "__main__")
    else:
        unittest.main()
