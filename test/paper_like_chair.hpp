#pragma once
// A chair profile like config/chairs/paper.yaml, as text: the gtests that parse, refuse or save
// profiles start from it.

namespace wheelchair_nav {
namespace testing_chairs {

inline constexpr const char* kPaperLike =
    "name: test\n"
    "wheel_radius: 0.17\n"
    "wheelbase: 0.56\n"
    "ticks_per_revolution: 4096\n"
    "counter_bits: 32\n"
    "cameras: [odom_camera]\n"
    "odom_camera: {xyz: [0.30, 0.0, 1.10], rpy: [0.0, 0.20, 0.0]}\n"
    "controller: {max_linear_velocity: 0.3, max_angular_velocity: 0.5, max_linear_acceleration: 0.3, "
    "max_angular_acceleration: 0.8}\n";

}  // namespace testing_chairs
}  // namespace wheelchair_nav
