#pragma once
// The paper's square-loop path (2 x 2 m, turns in place at the corners) as the benchmarks
// sample it: by time along one clockwise loop, or spread evenly over both loops.
#include <vector>

#include "wheelchair_nav/common/pose2d.hpp"

namespace wheelchair_nav {

/// Base pose at time t [s] along the clockwise square of `side` m from (0, 0) facing +x,
/// driving at `linear_speed` [m/s] and turning in place at `angular_speed` [rad/s].
Pose2D clockwiseSquareLoopPose(double t, double side, double linear_speed, double angular_speed);

/// x, y, yaw keyframes of both 2 x 2 m square loops (clockwise, then counter-clockwise), each
/// from the origin facing +x, a keyframe before and after every turn in place. The yaw keeps
/// counting (not wrapped), so that interpolating between keyframes turns the short way.
std::vector<Pose2D> bothSquareLoopsKeyframes();

/// `count` poses spread evenly over the keyframes' path by its cost, driving distance plus
/// `turn_cost_m_per_rad` times the turning, linearly interpolated (yaw not wrapped).
std::vector<Pose2D> sampleKeyframePath(const std::vector<Pose2D>& keyframes, int count, double turn_cost_m_per_rad);

}  // namespace wheelchair_nav
