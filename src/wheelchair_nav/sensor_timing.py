"""The simulated drivers' clocks as bench options (issue 23, 1): the Kinects stamp a frame on
arrival (exposure + latency + jitter, a frame now and then lost or late), the encoders with their
own jitter, and the cameras' clock may be off the encoders' (two computers). The options are in
ms; the simulator's parameters (launch/sim.launch, bench_square.launch args) in s. Left out, an
option passes nothing: the launch file's default (exact stamps)."""
import argparse
import math

# option dest -> (launch arg, scale to the launch arg's unit, kind)
OPTIONS = {
    "camera_latency": ("camera_latency", 1e-3, "ms"),
    "camera_jitter": ("camera_jitter", 1e-3, "ms"),
    "camera_drop_probability": ("camera_drop_probability", 1.0, "probability"),
    "camera_late_probability": ("camera_late_probability", 1.0, "probability"),
    "camera_late_delay": ("camera_late_delay", 1e-3, "ms"),
    "encoder_jitter": ("encoder_jitter", 1e-3, "ms"),
    "clock_offset": ("clock_offset", 1e-3, "signed ms"),
}
HELP = {
    "camera_latency": "each Kinect's frames stamped this long after their exposure, on arrival (e.g. 30-80)",
    "camera_jitter": "std of the frame stamps' jitter (Gaussian cut at 3 sigma; e.g. 3)",
    "camera_drop_probability": "per frame: lost on the way",
    "camera_late_probability": "per frame: arrives --camera-late-delay later (the next frames wait for it)",
    "camera_late_delay": "how late a late frame is (default 100)",
    "encoder_jitter": "std of the encoder stamps' jitter (e.g. 2)",
    "clock_offset": "the cameras' clock ahead of the encoders' (two computers; negative: behind)",
}


def _number(kind):
    def parse(text):
        try:
            v = float(text)
        except ValueError:
            raise argparse.ArgumentTypeError(f"'{text}': expected a number ({kind})") from None
        if not math.isfinite(v) or (kind != "signed ms" and v < 0) or (kind == "probability" and v >= 1):
            raise argparse.ArgumentTypeError(
                f"'{text}': must be {'in [0, 1)' if kind == 'probability' else 'finite' + (' and >= 0' if kind == 'ms' else '')}")
        return v
    parse.__name__ = kind.replace(" ", "_")  # argparse names the type in its errors
    return parse


def add_timing_arguments(parser):
    group = parser.add_argument_group("the simulated drivers' clocks (issue 23; default exact stamps)")
    for dest, (_, _, kind) in OPTIONS.items():
        unit = "P" if kind == "probability" else "MS"
        group.add_argument("--" + dest.replace("_", "-"), dest=dest, type=_number(kind), metavar=unit,
                           help=HELP[dest] + ("" if kind == "probability" else " (ms)"))


def timing_launch_args(a):
    """The launch args (s) of the options given; {} when none was."""
    return {arg: getattr(a, dest) * scale for dest, (arg, scale, _) in OPTIONS.items() if getattr(a, dest) is not None}


def timing_record(a):
    """The options given, as the bench's JSON records them (ms, probabilities); None when none was."""
    given = {dest + ("" if kind == "probability" else "_ms"): getattr(a, dest)
             for dest, (_, _, kind) in OPTIONS.items() if getattr(a, dest) is not None}
    return given or None
