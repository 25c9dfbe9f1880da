#include <gtest/gtest.h>

#include <cctype>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <limits>
#include <map>
#include <optional>
#include <random>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

#include "throw_expectations.hpp"
#include "wheelchair_nav/common/pose2d.hpp"
#include "wheelchair_nav/evaluation/trajectory_metrics.hpp"
#include "wheelchair_nav/evaluation/tum_io.hpp"

using namespace wheelchair_nav;

namespace {

constexpr double kPi = 3.14159265358979323846;
constexpr double kDegToRad = kPi / 180.0;
constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

// The 2 x 2 m square loop, driven counter-clockwise from (0,0) heading +x: each side is 4 s of
// straight driving at 0.5 m/s, each corner a 2 s turn in place of +90 deg. The final turn brings
// the heading back to 0, so the loop is 8 m and 360 deg and takes 24 s.
constexpr double kSideTime = 4.0;
constexpr double kTurnTime = 2.0;
constexpr double kLegTime = kSideTime + kTurnTime;
constexpr double kLoopTime = 4.0 * kLegTime;

Pose2D squarePoseAt(double t) {
  const double corners[4][2] = {{0, 0}, {2, 0}, {2, 2}, {0, 2}};
  const int leg = std::min(3, static_cast<int>(t / kLegTime));
  const double tau = t - leg * kLegTime;
  const double leg_heading = leg * kPi / 2.0;
  const double dir_x = std::cos(leg_heading), dir_y = std::sin(leg_heading);
  Pose2D p;
  if (tau <= kSideTime) {
    const double s = 2.0 * tau / kSideTime;
    p.x = corners[leg][0] + s * dir_x;
    p.y = corners[leg][1] + s * dir_y;
    p.yaw = normalizeAngle(leg_heading);
  } else {
    p.x = corners[leg][0] + 2.0 * dir_x;
    p.y = corners[leg][1] + 2.0 * dir_y;
    p.yaw = normalizeAngle(leg_heading + (tau - kSideTime) / kTurnTime * kPi / 2.0);
  }
  // Round away the last bits so the loop closes exactly at (0,0).
  if (std::abs(p.x) < 1e-12) p.x = 0.0;
  if (std::abs(p.y) < 1e-12) p.y = 0.0;
  return p;
}

std::vector<StampedPose2D> squareTruth(double rate_hz = 120.0, double duration = kLoopTime) {
  std::vector<StampedPose2D> truth;
  const int n = static_cast<int>(std::lround(duration * rate_hz));
  for (int k = 0; k <= n; ++k) {
    const double t = k / rate_hz;
    truth.push_back({t, squarePoseAt(t)});
  }
  return truth;
}

// Straight drive along +x at `speed` m/s, sampled at 100 Hz.
std::vector<StampedPose2D> straightTruth(double duration, double speed) {
  std::vector<StampedPose2D> truth;
  for (int k = 0; k <= static_cast<int>(std::lround(duration * 100.0)); ++k) {
    const double t = k / 100.0;
    truth.push_back({t, Pose2D{speed * t, 0.0, 0.0}});
  }
  return truth;
}

std::vector<StampedPose2D> transformed(const Pose2D& transform,
                                       const std::vector<StampedPose2D>& trajectory) {
  std::vector<StampedPose2D> out;
  for (const auto& s : trajectory) out.push_back({s.t, transform * s.pose});
  return out;
}

std::vector<StampedPose2D> withYawOffset(std::vector<StampedPose2D> trajectory, double offset) {
  for (auto& s : trajectory) s.pose.yaw = normalizeAngle(s.pose.yaw + offset);
  return trajectory;
}

void expectSameFigures(const TrajectoryErrors& a, const TrajectoryErrors& b, double tol) {
  EXPECT_NEAR(a.distance_m, b.distance_m, tol);
  EXPECT_NEAR(a.rotation_deg, b.rotation_deg, tol);
  EXPECT_NEAR(a.final_pos_err_m, b.final_pos_err_m, tol);
  EXPECT_NEAR(a.max_pos_err_m, b.max_pos_err_m, tol);
  EXPECT_NEAR(a.heading_err_deg, b.heading_err_deg, tol);
  EXPECT_NEAR(a.max_heading_err_deg, b.max_heading_err_deg, tol);
  EXPECT_NEAR(a.ate_rmse_m, b.ate_rmse_m, tol);
  EXPECT_NEAR(a.rpe_trans_per_m, b.rpe_trans_per_m, tol);
  EXPECT_NEAR(a.rpe_rot_deg_per_m, b.rpe_rot_deg_per_m, tol);
  EXPECT_EQ(a.samples, b.samples);
  EXPECT_EQ(a.rpe_segments, b.rpe_segments);
}

std::string tempPath(const std::string& name) {
  return testing::TempDir() + "test_trajectory_metrics_" + name;
}

// Strict parser for the flat JSON objects trajectoryErrorsToJson produces: string keys mapped to
// numbers (JSON grammar) or null. Throws on anything else, so a passing parse means valid JSON.
class FlatJsonParser {
 public:
  explicit FlatJsonParser(const std::string& text) : s_(text) {}

  std::map<std::string, std::optional<double>> parse() {
    std::map<std::string, std::optional<double>> object;
    skipSpace();
    expect('{');
    skipSpace();
    if (peek() == '}') {
      ++pos_;
    } else {
      while (true) {
        skipSpace();
        const std::string key = parseString();
        if (object.count(key)) fail("duplicate key " + key);
        skipSpace();
        expect(':');
        skipSpace();
        object[key] = parseValue();
        skipSpace();
        if (peek() == ',') {
          ++pos_;
          continue;
        }
        expect('}');
        break;
      }
    }
    skipSpace();
    if (pos_ != s_.size()) fail("trailing characters");
    return object;
  }

 private:
  [[noreturn]] void fail(const std::string& why) const {
    throw std::runtime_error("JSON error at " + std::to_string(pos_) + ": " + why);
  }
  char peek() const { return pos_ < s_.size() ? s_[pos_] : '\0'; }
  void expect(char c) {
    if (peek() != c) fail(std::string("expected '") + c + "'");
    ++pos_;
  }
  void skipSpace() {
    while (pos_ < s_.size() && std::isspace(static_cast<unsigned char>(s_[pos_]))) ++pos_;
  }
  std::string parseString() {
    expect('"');
    const std::size_t start = pos_;
    while (peek() != '"') {
      if (peek() == '\0' || peek() == '\\') fail("unsupported string");
      ++pos_;
    }
    std::string out = s_.substr(start, pos_ - start);
    ++pos_;
    return out;
  }
  void digits() {
    if (!std::isdigit(static_cast<unsigned char>(peek()))) fail("digit expected");
    while (std::isdigit(static_cast<unsigned char>(peek()))) ++pos_;
  }
  std::optional<double> parseValue() {
    if (s_.compare(pos_, 4, "null") == 0) {
      pos_ += 4;
      return std::nullopt;
    }
    const std::size_t start = pos_;
    if (peek() == '-') ++pos_;
    if (peek() == '0') {
      ++pos_;
    } else {
      digits();
    }
    if (peek() == '.') {
      ++pos_;
      digits();
    }
    if (peek() == 'e' || peek() == 'E') {
      ++pos_;
      if (peek() == '+' || peek() == '-') ++pos_;
      digits();
    }
    return std::stod(s_.substr(start, pos_ - start));
  }

  std::string s_;
  std::size_t pos_ = 0;
};

}  // namespace

// ---------------------------------------------------------------- Pose2D

TEST(Pose2D, NormalizeAngleRange) {
  EXPECT_DOUBLE_EQ(normalizeAngle(kPi), kPi);
  EXPECT_DOUBLE_EQ(normalizeAngle(-kPi), kPi);  // half-open (-pi, pi]
  EXPECT_NEAR(normalizeAngle(3.0 * kPi / 2.0), -kPi / 2.0, 1e-15);
  EXPECT_NEAR(normalizeAngle(-7.0 * kPi), kPi, 1e-12);
  EXPECT_NEAR(normalizeAngle(0.1 + 20.0 * kPi), 0.1, 1e-12);
  EXPECT_TRUE(std::isnan(normalizeAngle(kNaN)));
}

TEST(Pose2D, ComposeAndInverse) {
  const Pose2D a{1.0, 2.0, kPi / 2.0};
  const Pose2D b{1.0, 0.0, kPi / 2.0};
  // b's forward metre, seen from a which faces +y, moves +y in the parent frame.
  const Pose2D ab = a * b;
  EXPECT_NEAR(ab.x, 1.0, 1e-12);
  EXPECT_NEAR(ab.y, 3.0, 1e-12);
  EXPECT_NEAR(ab.yaw, kPi, 1e-12);
  const Pose2D c{-0.3, 4.0, -2.5};
  for (const Pose2D& identity : {c * c.inverse(), c.inverse() * c}) {
    EXPECT_NEAR(identity.x, 0.0, 1e-12);
    EXPECT_NEAR(identity.y, 0.0, 1e-12);
    EXPECT_NEAR(identity.yaw, 0.0, 1e-12);
  }
}

// ---------------------------------------------------------------- interpolation

TEST(InterpolatePose, YawTakesShortestArcAcrossPi) {
  const StampedPose2D a{0.0, Pose2D{0.0, 0.0, kPi - 0.1}};
  const StampedPose2D b{1.0, Pose2D{2.0, -4.0, -kPi + 0.1}};
  const Pose2D mid = interpolatePose(a, b, 0.5);
  EXPECT_NEAR(mid.x, 1.0, 1e-12);
  EXPECT_NEAR(mid.y, -2.0, 1e-12);
  EXPECT_NEAR(std::abs(mid.yaw), kPi, 1e-12);  // not 0, which a naive average would give
  const Pose2D quarter = interpolatePose(a, b, 0.25);
  EXPECT_NEAR(quarter.yaw, kPi - 0.05, 1e-12);
  const Pose2D three_quarter = interpolatePose(a, b, 0.75);
  EXPECT_NEAR(three_quarter.yaw, -kPi + 0.05, 1e-12);
}

TEST(EvaluateTrajectory, TruthYawInterpolatedAcrossPi) {
  // Truth at 1 Hz turning slowly through +-pi; the estimate at 4 Hz matches it exactly, so any
  // long-way-round interpolation would show up as a ~180 deg heading error.
  std::vector<StampedPose2D> truth, estimate;
  const double rate = 0.2;  // rad/s
  for (int k = 0; k <= 2; ++k) truth.push_back({double(k), Pose2D{0, 0, normalizeAngle(kPi - 0.2 + rate * k)}});
  for (int k = 0; k <= 8; ++k) {
    const double t = 0.25 * k;
    estimate.push_back({t, Pose2D{0, 0, normalizeAngle(kPi - 0.2 + rate * t)}});
  }
  const Evaluation eval = evaluateTrajectory(truth, estimate);
  EXPECT_LT(eval.errors.max_heading_err_deg, 1e-9);
  EXPECT_NEAR(eval.errors.rotation_deg, 0.4 / kDegToRad, 1e-9);
}

// ---------------------------------------------------------------- basic figures

TEST(EvaluateTrajectory, IdenticalTrajectoriesGiveZeroErrors) {
  const auto truth = squareTruth();
  const Evaluation eval = evaluateTrajectory(truth, truth);
  const TrajectoryErrors& e = eval.errors;
  EXPECT_EQ(e.samples, static_cast<int>(truth.size()));
  EXPECT_NEAR(e.final_pos_err_m, 0.0, 1e-12);
  EXPECT_NEAR(e.max_pos_err_m, 0.0, 1e-12);
  EXPECT_NEAR(e.heading_err_deg, 0.0, 1e-12);
  EXPECT_NEAR(e.max_heading_err_deg, 0.0, 1e-12);
  EXPECT_NEAR(e.pos_err_pct, 0.0, 1e-12);
  EXPECT_NEAR(e.heading_err_pct, 0.0, 1e-12);
  EXPECT_NEAR(e.ate_rmse_m, 0.0, 1e-12);
  EXPECT_GT(e.rpe_segments, 0);
  EXPECT_NEAR(e.rpe_trans_per_m, 0.0, 1e-12);
  EXPECT_NEAR(e.rpe_rot_deg_per_m, 0.0, 1e-12);
  EXPECT_EQ(e.truth_gaps, 0);
  ASSERT_EQ(eval.series.size(), truth.size());
  ASSERT_EQ(eval.aligned_estimate.size(), truth.size());
  EXPECT_DOUBLE_EQ(eval.series.front().distance_m, 0.0);
  EXPECT_NEAR(eval.series.back().distance_m, 8.0, 1e-9);
}

TEST(EvaluateTrajectory, SquareLoopIsEightMetresAndFullTurn) {
  const Evaluation eval = evaluateTrajectory(squareTruth(), squareTruth());
  EXPECT_NEAR(eval.errors.distance_m, 8.0, 1e-9);
  EXPECT_NEAR(eval.errors.rotation_deg, 360.0, 1e-9);
  // Sparser estimate stamps (10 Hz, not on the truth grid) must still see the whole truth path.
  std::vector<StampedPose2D> sparse;
  for (int k = 0; k <= 240; ++k) sparse.push_back({0.1 * k, squarePoseAt(0.1 * k)});
  const Evaluation sparse_eval = evaluateTrajectory(squareTruth(), sparse);
  EXPECT_NEAR(sparse_eval.errors.distance_m, 8.0, 1e-9);
  EXPECT_NEAR(sparse_eval.errors.rotation_deg, 360.0, 1e-9);
}

TEST(EvaluateTrajectory, ConstantHeadingOffsetOnSquare) {
  // An estimate whose heading is off by delta throughout: start alignment rotates the whole
  // estimate by -delta about the start, so a point r from the start is 2 r sin(delta/2) off while
  // the heading error vanishes.
  const double delta = 5.0 * kDegToRad;
  const auto truth = squareTruth();
  const double chord_at_far_corner = 2.0 * std::sqrt(8.0) * std::sin(delta / 2.0);

  // Evaluated up to the arrival at the far corner (2,2): two sides and one turn.
  std::vector<StampedPose2D> to_far_corner;
  for (const auto& s : truth) {
    if (s.t <= kLegTime + kSideTime + 1e-9) to_far_corner.push_back(s);
  }
  const Evaluation partial = evaluateTrajectory(truth, withYawOffset(to_far_corner, delta));
  EXPECT_NEAR(partial.errors.distance_m, 4.0, 1e-9);
  EXPECT_NEAR(partial.errors.rotation_deg, 90.0, 1e-9);
  EXPECT_NEAR(partial.errors.final_pos_err_m, chord_at_far_corner, 1e-9);
  EXPECT_NEAR(partial.errors.pos_err_pct, 100.0 * chord_at_far_corner / 4.0, 1e-7);
  EXPECT_NEAR(partial.errors.max_pos_err_m, chord_at_far_corner, 1e-9);
  EXPECT_NEAR(partial.errors.heading_err_deg, 0.0, 1e-9);
  EXPECT_NEAR(partial.errors.ate_rmse_m, 0.0, 1e-9);  // a rigid rotation of the truth

  // Over the full loop the estimate returns to the start, so the final error is zero again.
  const Evaluation full = evaluateTrajectory(truth, withYawOffset(truth, delta));
  EXPECT_NEAR(full.errors.final_pos_err_m, 0.0, 1e-9);
  EXPECT_NEAR(full.errors.max_pos_err_m, chord_at_far_corner, 1e-9);
  EXPECT_NEAR(full.errors.ate_rmse_m, 0.0, 1e-9);
  EXPECT_GT(full.errors.rpe_trans_per_m, 0.0);
}

TEST(EvaluateTrajectory, HeadingStepAfterStartGivesHeadingErrorAndPercent) {
  const double delta = 3.0 * kDegToRad;
  auto estimate = squareTruth();
  for (std::size_t i = 1; i < estimate.size(); ++i) {
    estimate[i].pose.yaw = normalizeAngle(estimate[i].pose.yaw + delta);
  }
  const Evaluation eval = evaluateTrajectory(squareTruth(), estimate);
  EXPECT_NEAR(eval.errors.heading_err_deg, 3.0, 1e-9);
  EXPECT_NEAR(eval.errors.max_heading_err_deg, 3.0, 1e-9);
  EXPECT_NEAR(eval.errors.heading_err_pct, 100.0 * 3.0 / 360.0, 1e-9);
  EXPECT_NEAR(eval.errors.final_pos_err_m, 0.0, 1e-12);
}

TEST(EvaluateTrajectory, StartAlignmentMakesFiguresFrameIndependent) {
  // The same (erroneous) odometry expressed in an arbitrary odom frame must give the same figures.
  const auto truth = squareTruth();
  auto estimate = withYawOffset(truth, 4.0 * kDegToRad);
  for (auto& s : estimate) s.pose.x += 0.002 * s.t;  // and a position drift
  const Pose2D odom_in_world{3.0, -7.5, 2.2};
  const Evaluation in_truth_frame = evaluateTrajectory(truth, estimate);
  const Evaluation in_odom_frame = evaluateTrajectory(truth, transformed(odom_in_world, estimate));
  EXPECT_GT(in_truth_frame.errors.final_pos_err_m, 0.01);
  expectSameFigures(in_truth_frame.errors, in_odom_frame.errors, 1e-9);
  ASSERT_EQ(in_odom_frame.aligned_estimate.size(), in_truth_frame.aligned_estimate.size());
  for (std::size_t i = 0; i < in_odom_frame.aligned_estimate.size(); i += 97) {
    EXPECT_NEAR(in_odom_frame.aligned_estimate[i].pose.x, in_truth_frame.aligned_estimate[i].pose.x, 1e-9);
    EXPECT_NEAR(in_odom_frame.aligned_estimate[i].pose.y, in_truth_frame.aligned_estimate[i].pose.y, 1e-9);
  }
  // The aligned estimate starts exactly on the truth.
  const Pose2D& first = in_odom_frame.aligned_estimate.front().pose;
  EXPECT_NEAR(first.x, 0.0, 1e-12);
  EXPECT_NEAR(first.y, 0.0, 1e-12);
  EXPECT_NEAR(first.yaw, 0.0, 1e-12);
}

TEST(EvaluateTrajectory, AteOfRigidlyDisplacedEstimateIsZero) {
  // Odometry in another frame whose first heading is off: start alignment then swings the whole
  // estimate about the start point, giving large absolute errors that are one rigid motion of the
  // truth, which the best SE(2) fit removes completely.
  const double first_heading_error = 0.1;
  auto estimate = transformed(Pose2D{-1.0, 2.0, 0.7}, squareTruth());
  estimate.front().pose.yaw += first_heading_error;
  const Evaluation eval = evaluateTrajectory(squareTruth(), estimate);
  EXPECT_NEAR(eval.errors.max_pos_err_m, 2.0 * std::sqrt(8.0) * std::sin(first_heading_error / 2.0), 1e-9);
  EXPECT_NEAR(eval.errors.ate_rmse_m, 0.0, 1e-9);
}

TEST(EvaluateTrajectory, AteMatchesBruteForceAlignment) {
  // Noisy, drifting estimate; ATE must equal the minimum position RMSE over all rotations and
  // translations, found here by a dense search over the angle (the best translation for a fixed
  // angle is the centroid difference).
  const auto truth = squareTruth(60.0);
  std::mt19937 rng(42);
  std::uniform_real_distribution<double> noise(-0.05, 0.05);
  std::vector<StampedPose2D> estimate;
  for (const auto& s : truth) {
    Pose2D p = s.pose;
    p.x += noise(rng) + 0.01 * s.t;
    p.y += noise(rng) - 0.004 * s.t * s.t / 24.0;
    p.yaw += noise(rng);
    estimate.push_back({s.t, p});
  }
  const Evaluation eval = evaluateTrajectory(truth, estimate);
  const auto& est = eval.aligned_estimate;
  ASSERT_EQ(est.size(), truth.size());
  const auto rmse_for = [&](double theta) {
    double ex = 0, ey = 0, gx = 0, gy = 0;
    for (std::size_t i = 0; i < est.size(); ++i) {
      ex += est[i].pose.x; ey += est[i].pose.y; gx += truth[i].pose.x; gy += truth[i].pose.y;
    }
    const double n = static_cast<double>(est.size());
    ex /= n; ey /= n; gx /= n; gy /= n;
    double sum = 0;
    for (std::size_t i = 0; i < est.size(); ++i) {
      const double ax = est[i].pose.x - ex, ay = est[i].pose.y - ey;
      const double rx = std::cos(theta) * ax - std::sin(theta) * ay - (truth[i].pose.x - gx);
      const double ry = std::sin(theta) * ax + std::cos(theta) * ay - (truth[i].pose.y - gy);
      sum += rx * rx + ry * ry;
    }
    return std::sqrt(sum / n);
  };
  double best_theta = 0, best = rmse_for(0);
  for (int k = -1800; k <= 1800; ++k) {
    const double theta = k * kPi / 1800.0;
    if (rmse_for(theta) < best) { best = rmse_for(theta); best_theta = theta; }
  }
  for (int k = -2000; k <= 2000; ++k) {
    const double theta = best_theta + k * 1e-6;
    best = std::min(best, rmse_for(theta));
  }
  EXPECT_GT(eval.errors.ate_rmse_m, 0.01);
  EXPECT_NEAR(eval.errors.ate_rmse_m, best, 1e-9);
  EXPECT_LE(eval.errors.ate_rmse_m, rmse_for(0.0) + 1e-12);  // no worse than start alignment alone
}

TEST(EvaluateTrajectory, RelativeErrorOfScaleErrorIsScaleMinusOne) {
  const auto truth = straightTruth(10.0, 0.8);
  auto estimate = truth;
  for (auto& s : estimate) s.pose.x *= 1.02;
  const Evaluation eval = evaluateTrajectory(truth, estimate, 1.0);
  EXPECT_GT(eval.errors.rpe_segments, 500);
  EXPECT_NEAR(eval.errors.rpe_trans_per_m, 0.02, 1e-9);
  EXPECT_NEAR(eval.errors.rpe_rot_deg_per_m, 0.0, 1e-12);
  EXPECT_NEAR(eval.errors.final_pos_err_m, 0.16, 1e-9);
  EXPECT_NEAR(eval.errors.pos_err_pct, 2.0, 1e-7);
  EXPECT_TRUE(std::isnan(eval.errors.heading_err_pct));  // no truth rotation to relate to
}

TEST(EvaluateTrajectory, JitterDoesNotCountAsDistanceOrRotation) {
  // A chair at rest for 60 s under 120 Hz motion capture with 0.3 mm / 0.03 deg noise, then a
  // 1 m straight run: counted exactly, the jitter alone would add metres and many degrees.
  std::mt19937 rng(7);
  std::normal_distribution<double> noise(0.0, 1.0);
  std::vector<StampedPose2D> truth;
  for (int i = 0; i <= 120 * 64; ++i) {
    const double t = i / 120.0;
    const double x = t < 60.0 ? 0.0 : std::min(1.0, 0.25 * (t - 60.0));
    truth.push_back({t, Pose2D{x + 3e-4 * noise(rng), 3e-4 * noise(rng), 5e-4 * noise(rng)}});
  }
  const Evaluation counted = evaluateTrajectory(truth, truth);
  EXPECT_NEAR(counted.errors.distance_m, 1.0, 0.01);
  EXPECT_LT(counted.errors.rotation_deg, 1.0);
  const Evaluation exact = evaluateTrajectory(truth, truth, 1.0, MotionCounting{0.0, 0.0});
  EXPECT_GT(exact.errors.distance_m, 3.0);  // what the steps protect against
  EXPECT_THROW(evaluateTrajectory(truth, truth, 1.0, MotionCounting{-1.0, 0.5}), std::invalid_argument);
}

TEST(EvaluateTrajectory, RelativeRotationErrorOfGyroBias) {
  // A heading drift of b deg/s at speed v accumulates b / v deg per metre.
  const double speed = 0.5, bias_deg_per_s = 0.3;
  const auto truth = straightTruth(20.0, speed);
  auto estimate = truth;
  for (auto& s : estimate) s.pose.yaw += bias_deg_per_s * kDegToRad * s.t;
  const Evaluation eval = evaluateTrajectory(truth, estimate, 2.0, MotionCounting{0.0, 0.0});
  EXPECT_NEAR(eval.errors.rpe_rot_deg_per_m, bias_deg_per_s / speed, 1e-9);
  EXPECT_NEAR(eval.errors.heading_err_deg, bias_deg_per_s * 20.0, 1e-9);
}

TEST(EvaluateTrajectory, RelativeErrorUndefinedWhenPathShorterThanSegment) {
  const auto truth = straightTruth(1.0, 0.5);
  const Evaluation eval = evaluateTrajectory(truth, truth, 1.0);
  EXPECT_EQ(eval.errors.rpe_segments, 0);
  EXPECT_TRUE(std::isnan(eval.errors.rpe_trans_per_m));
  EXPECT_TRUE(std::isnan(eval.errors.rpe_rot_deg_per_m));
  EXPECT_THROW(evaluateTrajectory(truth, truth, 0.0), std::invalid_argument);
  EXPECT_THROW(evaluateTrajectory(truth, truth, kNaN), std::invalid_argument);
}

// ---------------------------------------------------------------- robustness

TEST(EvaluateTrajectory, NonFiniteSamplesAreSkippedAndCounted) {
  const MotionCounting exact{0.0, 0.0};  // step counting would depend on which samples exist
  const auto truth = squareTruth();
  auto estimate = withYawOffset(truth, 2.0 * kDegToRad);
  const Evaluation clean = evaluateTrajectory(truth, estimate, 1.0, exact);

  auto dirty_truth = truth;
  dirty_truth[100].pose.x = kNaN;
  dirty_truth[2000].pose.yaw = std::numeric_limits<double>::infinity();
  dirty_truth.insert(dirty_truth.begin() + 500, StampedPose2D{kNaN, Pose2D{}});
  auto dirty_estimate = estimate;
  dirty_estimate[0].pose.y = kNaN;  // the first estimate sample is the alignment reference
  dirty_estimate[1500].t = kNaN;

  const Evaluation dirty = evaluateTrajectory(dirty_truth, dirty_estimate, 1.0, exact);
  EXPECT_EQ(dirty.errors.truth_nonfinite_skipped, 3);
  EXPECT_EQ(dirty.errors.estimate_nonfinite_skipped, 2);
  EXPECT_EQ(dirty.errors.samples, clean.errors.samples - 2);
  for (const auto& s : dirty.series) {
    EXPECT_TRUE(std::isfinite(s.pos_err_m) && std::isfinite(s.heading_err_deg));
  }
  EXPECT_TRUE(std::isfinite(dirty.errors.ate_rmse_m));
  // Dropping isolated truth samples on straight/linear parts is exact, so the figures match the
  // clean run started at the second sample.
  std::vector<StampedPose2D> reference;  // the estimate without the two spoilt samples
  for (std::size_t i = 0; i < estimate.size(); ++i) {
    if (i != 0 && i != 1500) reference.push_back(estimate[i]);
  }
  const Evaluation expected = evaluateTrajectory(truth, reference, 1.0, exact);
  expectSameFigures(dirty.errors, expected.errors, 1e-9);
}

TEST(EvaluateTrajectory, UnsortedInputIsRejectedWithIndex) {
  auto truth = squareTruth();
  auto unsorted = truth;
  std::swap(unsorted[10], unsorted[11]);
  EXPECT_TRUE(test::throwsMentioning<std::invalid_argument>([&] { evaluateTrajectory(unsorted, truth); },
                                                           {"truth", "not time-ordered", "sample 11"}))
      << "unsorted truth";
  EXPECT_TRUE(test::throwsMentioning<std::invalid_argument>([&] { evaluateTrajectory(truth, unsorted); }, {"estimate"}))
      << "unsorted estimate";
}

TEST(EvaluateTrajectory, EstimateOutsideTruthSpanIsIgnored) {
  const auto truth = squareTruth();
  std::vector<StampedPose2D> estimate;
  for (int k = -10; k <= 250; ++k) estimate.push_back({0.1 * k, squarePoseAt(std::clamp(0.1 * k, 0.0, kLoopTime))});
  const Evaluation eval = evaluateTrajectory(truth, estimate);
  EXPECT_EQ(eval.errors.samples, 241);
  EXPECT_EQ(eval.errors.estimate_outside_truth, 20);
  EXPECT_NEAR(eval.errors.distance_m, 8.0, 1e-9);
  EXPECT_NEAR(eval.errors.max_pos_err_m, 0.0, 1e-9);
  EXPECT_DOUBLE_EQ(eval.series.front().t, 0.0);
}

TEST(EvaluateTrajectory, FewerThanTwoOverlappingSamplesThrows) {
  const auto truth = squareTruth();
  const std::vector<StampedPose2D> after{{30.0, Pose2D{}}, {31.0, Pose2D{}}};
  EXPECT_THROW(evaluateTrajectory(truth, after), std::invalid_argument);
  const std::vector<StampedPose2D> one_inside{{5.0, Pose2D{}}, {30.0, Pose2D{}}};
  EXPECT_THROW(evaluateTrajectory(truth, one_inside), std::invalid_argument);
  EXPECT_THROW(evaluateTrajectory({truth.front()}, truth), std::invalid_argument);
  EXPECT_THROW(evaluateTrajectory({}, {}), std::invalid_argument);
}

TEST(EvaluateTrajectory, TruthGapIsInterpolatedAndCounted) {
  // Mocap dropout during the first turn (t in 4..6 s is a linear turn in place, so interpolating
  // across the gap is exact).
  auto truth = squareTruth();
  std::vector<StampedPose2D> gappy;
  for (const auto& s : truth) {
    if (s.t <= 4.2 || s.t >= 5.5) gappy.push_back(s);
  }
  const Evaluation eval = evaluateTrajectory(gappy, truth);
  EXPECT_EQ(eval.errors.truth_gaps, 1);
  EXPECT_NEAR(eval.errors.max_truth_gap_s, 5.5 - 4.2, 1.0 / 120.0 + 1e-9);
  EXPECT_EQ(eval.errors.samples, static_cast<int>(truth.size()));
  EXPECT_LT(eval.errors.max_heading_err_deg, 1e-9);
  EXPECT_LT(eval.errors.max_pos_err_m, 1e-9);
  // A gap outside the evaluated interval does not count.
  std::vector<StampedPose2D> late(truth.begin(), truth.begin() + 240);
  EXPECT_EQ(evaluateTrajectory(gappy, late).errors.truth_gaps, 0);
}

// ---------------------------------------------------------------- file formats

TEST(TumIo, WriteReadRoundTrip) {
  std::vector<StampedPose2D> trajectory = {
      {1700000000.123456, Pose2D{1.5, -2.25, 0.3}},
      {1700000000.131789, Pose2D{-1e-7, 3.0, kPi}},
      {1700000000.140001, Pose2D{0.1, 0.2, -kPi + 1e-9}},
      {1700000000.15, Pose2D{123.456, -0.001, -1.2}},
  };
  const std::string path = tempPath("roundtrip.tum");
  writeTumTrajectory(path, trajectory);
  const auto back = readTumTrajectory(path);
  std::remove(path.c_str());
  ASSERT_EQ(back.size(), trajectory.size());
  for (std::size_t i = 0; i < back.size(); ++i) {
    EXPECT_EQ(back[i].t, trajectory[i].t);
    EXPECT_EQ(back[i].pose.x, trajectory[i].pose.x);
    EXPECT_EQ(back[i].pose.y, trajectory[i].pose.y);
    EXPECT_NEAR(normalizeAngle(back[i].pose.yaw - trajectory[i].pose.yaw), 0.0, 1e-12);
  }
}

TEST(TumIo, ReadsCommentsAndNonUnitQuaternions) {
  const std::string path = tempPath("comments.tum");
  {
    std::ofstream out(path);
    out << "# written by hand\n\n"
        << "0.0 1 2 0.5 0 0 0 1   # trailing comment\n"
        << "  0.1\t1 2 0 0 0 2 2\n";  // 90 deg, quaternion not normalised
  }
  const auto trajectory = readTumTrajectory(path);
  std::remove(path.c_str());
  ASSERT_EQ(trajectory.size(), 2u);
  EXPECT_DOUBLE_EQ(trajectory[0].pose.x, 1.0);
  EXPECT_DOUBLE_EQ(trajectory[0].pose.y, 2.0);
  EXPECT_NEAR(trajectory[0].pose.yaw, 0.0, 1e-15);
  EXPECT_NEAR(trajectory[1].pose.yaw, kPi / 2.0, 1e-12);
}

TEST(TumIo, MalformedLineReportsLineNumber) {
  const std::string path = tempPath("malformed.tum");
  const std::vector<std::string> bad_lines = {"0.2 1 2 0 0 0 0", "0.2 1 x 0 0 0 0 1",
                                              "0.2 1 2 0 0 0 0 0", "0.2 1 2 0 0 0 0 1 9",
                                              "0.2 1,5 2 0 0 0 0 1"};
  for (const auto& bad : bad_lines) {
    {
      std::ofstream out(path);
      out << "# header\n0.1 0 0 0 0 0 0 1\n" << bad << "\n0.3 0 0 0 0 0 0 1\n";
    }
    EXPECT_TRUE(test::throwsMentioning<std::runtime_error>([&] { readTumTrajectory(path); }, {path + ":3:"})) << bad;
  }
  std::remove(path.c_str());
  EXPECT_THROW(readTumTrajectory(tempPath("does_not_exist.tum")), std::runtime_error);
}

TEST(TumIo, ErrorSeriesCsv) {
  const std::string path = tempPath("series.csv");
  writeErrorSeriesCsv(path, {{0.0, 0.0, 0.0, 0.0}, {0.5, 0.25, 0.01, 1.5}});
  std::ifstream in(path);
  std::vector<std::string> lines;
  for (std::string line; std::getline(in, line);) lines.push_back(line);
  std::remove(path.c_str());
  ASSERT_EQ(lines.size(), 3u);
  EXPECT_EQ(lines[0], "t,distance_m,pos_err_m,heading_err_deg");
  EXPECT_EQ(lines[2], "0.5,0.25,0.01,1.5");
}

TEST(TumIo, JsonIsValidWithExactKeysAndNullForNonFinite) {
  const auto truth = straightTruth(10.0, 0.8);
  auto estimate = truth;
  for (auto& s : estimate) s.pose.x *= 1.02;
  TrajectoryErrors errors = evaluateTrajectory(truth, estimate).errors;  // heading_err_pct is NaN
  errors.rpe_rot_deg_per_m = std::numeric_limits<double>::infinity();
  const std::vector<std::string> keys = {
      "final_pos_err_m", "pos_err_pct", "max_pos_err_m", "heading_err_deg", "heading_err_pct",
      "max_heading_err_deg", "ate_rmse_m", "rpe_trans_per_m", "rpe_rot_deg_per_m", "distance_m",
      "rotation_deg", "samples"};
  for (int indent : {2, 0}) {
    const std::string json = trajectoryErrorsToJson(errors, indent);
    std::map<std::string, std::optional<double>> parsed;
    ASSERT_NO_THROW(parsed = FlatJsonParser(json).parse()) << json;
    ASSERT_EQ(parsed.size(), keys.size()) << json;
    for (const auto& key : keys) ASSERT_TRUE(parsed.count(key)) << key << " missing in " << json;
    EXPECT_FALSE(parsed["heading_err_pct"].has_value());
    EXPECT_FALSE(parsed["rpe_rot_deg_per_m"].has_value());
    EXPECT_EQ(*parsed["final_pos_err_m"], errors.final_pos_err_m);  // full precision
    EXPECT_EQ(*parsed["rpe_trans_per_m"], errors.rpe_trans_per_m);
    EXPECT_EQ(*parsed["samples"], errors.samples);
    EXPECT_EQ(json.find('\n') == std::string::npos, indent == 0) << json;
  }
}

int main(int argc, char** argv) {
  testing::InitGoogleTest(&argc, argv);
  return RUN_ALL_TESTS();
}
