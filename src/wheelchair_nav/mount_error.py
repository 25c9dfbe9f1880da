"""Kinect mounts told with an error (issue 23, 1): the stack is told a perturbed chair profile
while the simulator keeps rendering the true mounts (the platform file's).

An error is six numbers per camera, dx, dy, dz (m) and droll, dpitch, dyaw (deg), composed with
the TRUE mount (the platform file's `<camera>: {xyz, rpy}`), in base_link's axes:
    told position    = true position + (dx, dy, dz)
    told orientation = Rz(dyaw) Ry(dpitch) Rx(droll) * true orientation
so a dyaw turns the camera about base_link's vertical (invisible in the floor it sees: only the
motion tells it), while droll and dpitch tilt it (the floor plane tells those).
A draw (`--mount-error-draw 0.03,2`) takes each axis uniformly within +-bound, from a stream
seeded by the run's seed and the camera's name: a seed reproduces its errors, and a camera's
errors do not depend on which other cameras are drawn.

The told profile is the chair profile's text with only the perturbed cameras' lines rewritten
(comments, the controller limits and any learned calibration block stay byte for byte), checked
to parse to exactly that before it is written. No ROS needed (the scripts pass the paths).
"""
import argparse
import math
import pathlib
import random
import re
from dataclasses import dataclass, field

import yaml

AXES = ("dx", "dy", "dz", "droll", "dpitch", "dyaw")
MAX_OFFSET_M = 0.5     # per axis: beyond this it is another chair, not a tape measure's error
MAX_ANGLE_DEG = 45.0   # per axis
# A platform camera without xyz / rpy: the simulator's defaults (src/simulation/platform_yaml.cpp).
PLATFORM_DEFAULT_XYZ, PLATFORM_DEFAULT_RPY = (0.3, 0.0, 1.0), (0.0, 0.0, 0.0)


@dataclass(frozen=True)
class MountError:
    xyz_m: tuple = (0.0, 0.0, 0.0)
    rpy_deg: tuple = (0.0, 0.0, 0.0)

    @classmethod
    def parse(cls, text):
        """'dx,dy,dz,droll,dpitch,dyaw' (m, deg); ValueError saying what is wrong."""
        parts = [p.strip() for p in text.split(",")]
        if len(parts) != 6:
            raise ValueError(f"'{text}': expected 6 numbers {','.join(AXES)} (m and deg), got {len(parts)}")
        try:
            values = [float(p) for p in parts]
        except ValueError:
            raise ValueError(f"'{text}': expected 6 numbers {','.join(AXES)} (m and deg)") from None
        error = cls(tuple(values[:3]), tuple(values[3:]))
        error.check()
        return error

    def check(self):
        for axis, value, limit in zip(AXES, self.xyz_m + self.rpy_deg, (MAX_OFFSET_M,) * 3 + (MAX_ANGLE_DEG,) * 3):
            if not math.isfinite(value) or abs(value) > limit:
                raise ValueError(f"{axis} {value:g} must be finite and within +-{limit:g} "
                                 f"({'m' if axis in AXES[:3] else 'deg'})")

    def as_dict(self):
        return {"xyz_m": list(self.xyz_m), "rpy_deg": list(self.rpy_deg)}


@dataclass(frozen=True)
class DrawBound:
    """A seeded draw: every axis uniform in [-offset_m, offset_m] / [-angle_deg, angle_deg]."""
    offset_m: float
    angle_deg: float

    @classmethod
    def parse(cls, text):
        """'OFFSET_M,ANGLE_DEG', e.g. '0.03,2'."""
        parts = text.split(",")
        try:
            offset, angle = (float(p) for p in parts)
        except ValueError:
            raise ValueError(f"'{text}': expected OFFSET_M,ANGLE_DEG (e.g. 0.03,2)") from None
        for name, value, limit in (("offset", offset, MAX_OFFSET_M), ("angle", angle, MAX_ANGLE_DEG)):
            if not (math.isfinite(value) and 0.0 <= value <= limit):
                raise ValueError(f"'{text}': the {name} bound must be in [0, {limit:g}]")
        return cls(offset, angle)


def draw_error(seed, camera, bound):
    """The error of `camera` in the run of `seed`: each axis uniform within the bound."""
    rng = random.Random(f"wheelchair_nav mount error: seed {seed}, camera {camera}")
    xyz = tuple(rng.uniform(-bound.offset_m, bound.offset_m) for _ in range(3))
    rpy = tuple(rng.uniform(-bound.angle_deg, bound.angle_deg) for _ in range(3))
    return MountError(xyz, rpy)


@dataclass
class MountErrorSpec:
    """What a bench was asked: errors per camera, or a draw for every camera; neither: none."""
    errors: dict = field(default_factory=dict)
    draw: DrawBound = None

    @property
    def active(self):
        return bool(self.errors) or self.draw is not None

    def errors_for(self, cameras, seed):
        """{camera: MountError} for the run of `seed` (cameras: the ones both files have)."""
        if self.draw is not None:
            return {c: draw_error(seed, c, self.draw) for c in cameras}
        unknown = [c for c in self.errors if c not in cameras]
        if unknown:
            raise ValueError(f"--mount-error: no camera {', '.join(unknown)} in both the platform and the "
                             f"chair profile (cameras: {', '.join(cameras) or 'none'})")
        return dict(self.errors)


# --- rotations (3 x 3 as nested lists; the conventions of poseFromXyzRpy: R = Rz(y) Ry(p) Rx(r)) ---

def _matmul(a, b):
    return [[sum(a[i][k] * b[k][j] for k in range(3)) for j in range(3)] for i in range(3)]


def rotation_from_rpy(rpy):
    r, p, y = rpy
    cr, sr, cp, sp, cy, sy = math.cos(r), math.sin(r), math.cos(p), math.sin(p), math.cos(y), math.sin(y)
    rz = [[cy, -sy, 0.0], [sy, cy, 0.0], [0.0, 0.0, 1.0]]
    ry = [[cp, 0.0, sp], [0.0, 1.0, 0.0], [-sp, 0.0, cp]]
    rx = [[1.0, 0.0, 0.0], [0.0, cr, -sr], [0.0, sr, cr]]
    return _matmul(rz, _matmul(ry, rx))


def rpy_from_rotation(m):
    """Roll, pitch, yaw (rad) with R = Rz(yaw) Ry(pitch) Rx(roll), pitch in [-pi/2, pi/2]."""
    pitch = math.asin(max(-1.0, min(1.0, -m[2][0])))
    return (math.atan2(m[2][1], m[2][2]), pitch, math.atan2(m[1][0], m[0][0]))


def rotation_angle_deg(a, b):
    """The angle of the rotation between two orientations (deg)."""
    trace = sum(a[k][i] * b[k][i] for i in range(3) for k in range(3))  # trace(a^T b)
    return math.degrees(math.acos(max(-1.0, min(1.0, 0.5 * (trace - 1.0)))))


@dataclass(frozen=True)
class Mount:
    """A camera's `<name>_link` in base_link: xyz (m), rpy (rad), as the YAML files write it."""
    xyz: tuple
    rpy: tuple

    def rotation(self):
        return rotation_from_rpy(self.rpy)

    def as_dict(self):
        return {"xyz": list(self.xyz), "rpy": list(self.rpy)}


def perturbed_mount(true_mount, error):
    """The told mount: the error composed with the true mount (the module's docstring)."""
    xyz = tuple(t + d for t, d in zip(true_mount.xyz, error.xyz_m))
    r_error = rotation_from_rpy(tuple(math.radians(a) for a in error.rpy_deg))
    return Mount(xyz, rpy_from_rotation(_matmul(r_error, true_mount.rotation())))


def mount_difference(true_mount, told_mount):
    """How far the told mount is from the truth: position (mm) and rotation angle (deg)."""
    offset = math.sqrt(sum((a - b) ** 2 for a, b in zip(told_mount.xyz, true_mount.xyz)))
    return {"offset_mm": 1000.0 * offset, "rotation_deg": rotation_angle_deg(true_mount.rotation(), told_mount.rotation())}


def mounts_of(data, source, defaults=False):
    """{camera: Mount} of a parsed platform file (defaults: its xyz / rpy may be left out) or chair profile."""
    mounts = {}
    for name in data.get("cameras") or []:
        node = data.get(name)
        if not isinstance(node, dict):
            raise ValueError(f"{source}: camera '{name}' is listed but has no {{xyz, rpy}} map")
        if not defaults and ("xyz" not in node or "rpy" not in node):
            raise ValueError(f"{source}: camera '{name}' needs xyz and rpy")
        xyz, rpy = node.get("xyz", PLATFORM_DEFAULT_XYZ), node.get("rpy", PLATFORM_DEFAULT_RPY)
        mounts[name] = Mount(tuple(float(v) for v in xyz), tuple(float(v) for v in rpy))
    return mounts


def _number(v):
    return f"{v:.12g}" if v != 0 else "0.0"


def mount_line(name, mount, error):
    return (f"{name}: {{xyz: [{', '.join(_number(v) for v in mount.xyz)}], "
            f"rpy: [{', '.join(_number(v) for v in mount.rpy)}]}}"
            f"  # told: the true mount + error {','.join(_number(v) for v in error.xyz_m)} m, "
            f"{','.join(_number(v) for v in error.rpy_deg)} deg")


def replace_mounts(text, lines):
    """The profile's text with each top-level `<camera>:` entry (its line and the indented lines
    under it) replaced by lines[camera]; every other line kept as it was."""
    out, skipping = [], False
    for line in text.splitlines(keepends=True):
        if skipping and line[:1] in (" ", "\t"):
            continue
        skipping = False
        key = re.match(r"([A-Za-z0-9_]+)\s*:", line)
        if key and key.group(1) in lines:
            out.append(lines[key.group(1)] + "\n")
            skipping = True
        else:
            out.append(line)
    return "".join(out)


def write_told_profile(chair_path, platform_path, spec, seed, out_path):
    """Writes the told profile to out_path (the chair profile, the perturbed cameras' mounts the true
    ones composed with their errors); returns the record for the bench's JSON."""
    chair_path, platform_path, out_path = (pathlib.Path(p) for p in (chair_path, platform_path, out_path))
    text = chair_path.read_text()
    profile = yaml.safe_load(text)
    true_mounts = mounts_of(yaml.safe_load(platform_path.read_text()) or {}, str(platform_path), defaults=True)
    profile_mounts = mounts_of(profile, str(chair_path))
    cameras = [c for c in true_mounts if c in profile_mounts]
    errors = spec.errors_for(cameras, seed)
    told = {c: perturbed_mount(true_mounts[c], e) for c, e in errors.items()}
    header = (f"# Told with mount errors (issue 23; the bench wrote it): {chair_path.name} with the mounts of "
              f"{', '.join(told)} = the true mounts ({platform_path.name}) + the errors below.\n")
    new_text = header + replace_mounts(text, {c: mount_line(c, m, errors[c]) for c, m in told.items()})
    _check_told(profile, yaml.safe_load(new_text), told, out_path)
    out_path.write_text(new_text)
    record = {"profile": str(out_path), "chair": str(chair_path), "platform": str(platform_path), "seed": seed,
              "draw": ({"offset_m": spec.draw.offset_m, "angle_deg": spec.draw.angle_deg} if spec.draw else None),
              "cameras": {}}
    for c, m in told.items():
        record["cameras"][c] = {"error": errors[c].as_dict(), "true": true_mounts[c].as_dict(), "told": m.as_dict(),
                                "profile": profile_mounts[c].as_dict(), **mount_difference(true_mounts[c], m)}
    return record


def _check_told(before, after, told, out_path):
    """The rewritten text says exactly the told mounts and nothing else changed."""
    problem = None
    if not isinstance(after, dict) or set(after) != set(before):
        problem = "its keys differ from the profile's"
    else:
        for key, value in before.items():
            if key in told:
                got = mounts_of(after, str(out_path)).get(key)
                if got is None or any(abs(a - b) > 1e-8 for a, b in zip(got.xyz + got.rpy, told[key].xyz + told[key].rpy)):
                    problem = f"{key} reads back as {got}, not {told[key]}"
            elif after[key] != value:
                problem = f"'{key}' changed"
    if problem:
        raise ValueError(f"told profile {out_path}: {problem} (is the camera's entry a top-level `name:` map?)")


# --- the benches' options ---

def camera_error_arg(text):
    """argparse type of --mount-error: 'CAMERA=dx,dy,dz,droll,dpitch,dyaw'."""
    camera, sep, values = text.partition("=")
    if not sep or not camera.strip():
        raise argparse.ArgumentTypeError(f"'{text}': expected CAMERA=dx,dy,dz,droll,dpitch,dyaw "
                                         "(m and deg), e.g. odom_camera=0.02,0,0.02,0,1,1")
    try:
        return camera.strip(), MountError.parse(values)
    except ValueError as e:
        raise argparse.ArgumentTypeError(str(e)) from None


def draw_bound_arg(text):
    try:
        return DrawBound.parse(text)
    except ValueError as e:
        raise argparse.ArgumentTypeError(str(e)) from None


def add_mount_error_arguments(parser):
    group = parser.add_mutually_exclusive_group()
    group.add_argument("--mount-error", action="append", type=camera_error_arg, default=[], metavar="CAMERA=ERR",
                       help="tell the stack this camera's mount off by ERR = dx,dy,dz,droll,dpitch,dyaw (m, deg; "
                       "base_link axes) from the truth the simulator renders; repeat per camera")
    group.add_argument("--mount-error-draw", type=draw_bound_arg, metavar="OFFSET_M,ANGLE_DEG",
                       help="tell every camera's mount off by a draw within +-OFFSET_M and +-ANGLE_DEG per axis, "
                       "seeded by the run's seed (e.g. 0.03,2)")


def spec_from_args(a):
    errors = {}
    for camera, error in a.mount_error:
        if camera in errors:
            raise SystemExit(f"--mount-error: camera '{camera}' given twice")
        errors[camera] = error
    return MountErrorSpec(errors, a.mount_error_draw)


def describe(record):
    """One line per camera for a bench's summary."""
    return [f"  mount told off: {c}: error {','.join(f'{v:+.3f}' for v in r['error']['xyz_m'])} m, "
            f"{','.join(f'{v:+.2f}' for v in r['error']['rpy_deg'])} deg ({r['offset_mm']:.1f} mm, "
            f"{r['rotation_deg']:.2f} deg from the truth)" for c, r in record["cameras"].items()]
