#!/usr/bin/python3
"""./wheelchair bench selfcal: the encoder self-calibration (issue 12), learned and then used.

1. The chair profile (default config/chairs/paper.yaml) is copied into the run directory.
2. --loops online CCW square loops with ICP + EKF (`bench square --mode online --scheme
   fused`, the chair told the copy); the EKF self-calibrates, and at the end the square
   driver asks it to save the learned calibration into the copy (ekf_correction/
   save_calibration, before the evaluator finishes: bench_square.launch save_calibration).
3. One encoder-only loop with the saved profile (the encoder odometry integrates with its
   calibration), and 4. one with the original profile, same seed.
Prints the learned geometry against the true platform file's and the two encoder-only drifts,
PASS/FAIL against issue 12's targets, and writes the JSON (default results/selfcal.json).
Exit status 1 when a target is missed or nothing was saved (not converged).
With --mount-error / --mount-error-draw the copy tells the stack the Kinect mounts off by that
error from the platform's true ones (wheelchair_nav.mount_error); the JSON gains "mount_error".
"""
import pathlib
import shutil
import sys

import yaml
from wheelchair_nav.figures import fmt
from wheelchair_nav.json_file import write_json
from wheelchair_nav.launch import package_root
from wheelchair_nav.mount_error import add_mount_error_arguments, describe, spec_from_args, write_told_profile
from wheelchair_nav.options import json_output, results_parser

sys.path.insert(0, str(pathlib.Path(__file__).resolve().parent))
from bench_square import run_square  # noqa: E402

ROOT = package_root()
# Issue 12's targets.
MAX_WHEELBASE_ERR = 0.01       # relative to the truth
MAX_RADIUS_RATIO_ERR = 5e-4
MAX_RECALIBRATED_POS_PCT = 3.0
MAX_RECALIBRATED_HEADING_PCT = 2.0
NOT_CONVERGED = "no calibration saved: the self-calibration has not converged yet"


def truth_of(platform_file):
    p = yaml.safe_load(pathlib.Path(platform_file).read_text())
    return {"wheelbase_scale": p["wheelbase_scale"],
            "radius_ratio": p["right_radius_scale"] / p["left_radius_scale"],
            "distance_scale": 0.5 * (p["left_radius_scale"] + p["right_radius_scale"])}


def learned_of(calibration):
    """The saved `calibration:` block's figures (as EncoderCalibration's radiusRatio, distanceScale)."""
    left, right = calibration["left_radius_scale"], calibration["right_radius_scale"]
    return {"wheelbase_scale": calibration["wheelbase_scale"], "radius_ratio": right / left,
            "distance_scale": 0.5 * (left + right),
            "wheelbase_scale_sigma": calibration.get("wheelbase_scale_sigma"),
            "radius_ratio_sigma": calibration.get("radius_ratio_sigma"),
            "distance_scale_sigma": calibration.get("distance_scale_sigma"),
            # A zero sigma: not fitted yet (too little straight driving seen by ICP); the figure
            # is then the assumed one.
            "distance_scale_fitted": bool(calibration.get("distance_scale_sigma")),
            "metadata": calibration.get("metadata", {})}


def drift_of(figures):
    e = (figures or {}).get("encoder", {})
    return {"pos_err_pct": e.get("pos_err_pct"), "heading_err_pct": e.get("heading_err_pct"),
            "final_pos_err_m": e.get("final_pos_err_m"), "heading_err_deg": e.get("heading_err_deg")}


def rel_err(value, truth):
    return abs(value / truth - 1.0)


def main():
    parser = results_parser(__doc__)
    parser.add_argument("--platform", required=True, help="the simulated truth: platform YAML file "
                        "(e.g. config/platform_opposite_bias.yaml)")
    parser.add_argument("--chair", default=str(ROOT / "config" / "chairs" / "paper.yaml"),
                        help="the chair profile the software is told (default config/chairs/paper.yaml)")
    parser.add_argument("--seed", type=int, default=1)
    parser.add_argument("--loops", type=int, default=2, help="learning loops (default 2)")
    parser.add_argument("--world", help="world YAML file (default worlds/mocap_lab.yaml)")
    parser.add_argument("--json", help="default: <results>/selfcal.json")
    add_mount_error_arguments(parser)
    a = parser.parse_args()
    mount_error = spec_from_args(a)
    platform, chair = pathlib.Path(a.platform).resolve(), pathlib.Path(a.chair).resolve()
    json_path = json_output(a, "selfcal.json")
    json_path.parent.mkdir(parents=True, exist_ok=True)
    name = f"selfcal/{platform.stem}_{chair.stem}_seed{a.seed}_loops{a.loops}"
    base = pathlib.Path(a.results) / name
    shutil.rmtree(base, ignore_errors=True)
    base.mkdir(parents=True)
    copy = (base / chair.name).resolve()
    told = write_told_profile(chair, platform, mount_error, a.seed, copy) if mount_error.active else None
    if told is None:
        shutil.copyfile(chair, copy)
    before = copy.read_text()
    result = {"platform": str(platform), "chair": str(chair), "profile": str(copy), "seed": a.seed,
              "loops": a.loops, "truth": truth_of(platform)}
    if told is not None:
        result["mount_error"] = told
        for line in describe(told):
            print(line)

    def write():
        write_json(json_path, result)

    print(f"selfcal: learning: {a.loops} online CCW loop(s), ICP + EKF, seed {a.seed}, chair {chair.name} ...",
          flush=True)
    learning, learn_dir = run_square(a.results, a.loops, a.seed, "ccw", world=a.world, platform=platform,
                                     chair=copy, scheme="fused", mode="online", plots=False, tag=f"{name}/learn",
                                     launch_args={"save_calibration": "true", "calibration_output": copy})
    log = learn_dir / "roslaunch.log"
    saved = copy.read_text() != before and isinstance(yaml.safe_load(copy.read_text()).get("calibration"), dict)
    result["learning"] = {k: learning.get(k) for k in ("encoder", "fused", "improvement", "frames_received",
                                                       "frames_registered", "frames_ratio", "nis_per_dof",
                                                       "wall_time_s")} if learning else None
    result["learning_log"] = str(log)
    if not saved:
        why = (NOT_CONVERGED + f" after {a.loops} loop(s)") if log.exists() and NOT_CONVERGED in log.read_text() \
            else "the learning run failed before the calibration was saved"
        result["saved"], result["failure"] = False, why
        write()
        print(f"FAIL selfcal: {why}; nothing saved into {copy} (log: {log}; JSON: {json_path})")
        return 1
    result["saved"] = True
    result["learned"] = learned_of(yaml.safe_load(copy.read_text())["calibration"])
    write()

    runs = {}
    for label, profile in (("recalibrated", copy), ("nominal", chair)):
        print(f"selfcal: {label}: 1 encoder-only CCW loop, seed {a.seed}, profile {profile} ...", flush=True)
        figures, run_dir = run_square(a.results, 1, a.seed, "ccw", world=a.world, platform=platform, chair=profile,
                                      scheme="encoder", mode=None, tag=f"{name}/{label}")
        runs[label] = figures
        result[label] = drift_of(figures)
        if figures is None:
            result[label]["failed"] = str(run_dir / "roslaunch.log")
        write()

    t, l, f = result["truth"], result["learned"], (learning or {}).get("fused", {})
    print(f"{'':<16} {'learned':>10} {'sigma':>9} {'truth':>10} {'error %':>9}")
    for key in ("wheelbase_scale", "radius_ratio", "distance_scale"):
        print(f"{key:<16} {l[key]:>10.5f} {fmt(l[key + '_sigma'], 5):>9} {t[key]:>10.5f} "
              f"{100 * rel_err(l[key], t[key]):>9.3f}"
              + ("  (not fitted: the assumed scale)" if key == "distance_scale" and not l["distance_scale_fitted"] else ""))
    print(f"{'1 loop, encoder-only':<24} {'pos % of distance':>18} {'heading % of rotation':>22}")
    for label in ("nominal", "recalibrated"):
        r = result[label]
        print(f"{label:<24} {fmt(r['pos_err_pct']):>18} {fmt(r['heading_err_pct']):>22}")
    print(f"{'learning run, fused':<24} {fmt(f.get('pos_err_pct')):>18} {fmt(f.get('heading_err_pct')):>22}")

    rec = result["recalibrated"]
    checks = [("learned wheelbase scale within 1 % of the truth",
               rel_err(l["wheelbase_scale"], t["wheelbase_scale"]) <= MAX_WHEELBASE_ERR),
              ("learned radius ratio within 0.05 % of the truth",
               rel_err(l["radius_ratio"], t["radius_ratio"]) <= MAX_RADIUS_RATIO_ERR),
              (f"recalibrated encoder-only drift <= {MAX_RECALIBRATED_POS_PCT:g} % of distance",
               rec["pos_err_pct"] is not None and rec["pos_err_pct"] <= MAX_RECALIBRATED_POS_PCT),
              (f"recalibrated encoder-only drift <= {MAX_RECALIBRATED_HEADING_PCT:g} % of rotation",
               rec["heading_err_pct"] is not None and rec["heading_err_pct"] <= MAX_RECALIBRATED_HEADING_PCT)]
    if runs["nominal"] is None:
        checks.append(("the nominal encoder-only run", False))
    result["pass"] = all(ok for _, ok in checks)
    result["checks"] = {what: ok for what, ok in checks}
    write()
    for what, ok in checks:
        print(f"{'PASS' if ok else 'FAIL'} {what}")
    print(f"{'PASS' if result['pass'] else 'FAIL'} selfcal (profile: {copy}; JSON: {json_path}; runs: {base})")
    return 0 if result["pass"] else 1


if __name__ == "__main__":
    sys.exit(main())
