// EncoderSelfCalibration on synthetic square loops: a chair with known systematic errors, its
// counters, and ICP increments whose error drifts from keyframe to keyframe as real ICP
// odometry's does.
#include <gtest/gtest.h>

#include <cmath>
#include <random>
#include <vector>

#include "wheelchair_nav/localization/encoder/diff_drive_kinematics.hpp"
#include "wheelchair_nav/localization/encoder/encoder_self_calibration.hpp"
#include "wheelchair_nav/localization/encoder/turn_onset.hpp"

using namespace wheelchair_nav;

namespace {

constexpr double kPi = 3.14159265358979323846;
constexpr double kB = 0.56, kR = 0.17, kDt = 1.0 / 30.0;

struct Observation {
  Vector6d encoder, icp;
  double t0 = 0, t1 = 0;
};

/// CCW square loops at 0.3 m/s and 0.5 rad/s: the counters (ticks per revolution), the nominal
/// encoder increment and ICP's. ICP's error is a random walk per keyframe (every 0.15 m or 8 deg),
/// so its per-frame errors telescope within a keyframe.
class SyntheticChair {
 public:
  /// `caster_twist_rad`: the extra turn at each turn on the spot, over its first 0.5 s.
  SyntheticChair(EncoderCalibration truth, int ticks, uint64_t seed, double caster_twist_rad = 0.0)
      : truth_(truth), ticks_(ticks), rng_(seed), caster_twist_rad_(caster_twist_rad) {}

  std::vector<Observation> loops(int n, double side = 2.0) {
    std::vector<Observation> out;
    for (int loop = 0; loop < n; ++loop)
      for (int leg = 0; leg < 4; ++leg) {
        drive(side / 0.3, 0.3, 0.0, out);
        drive((kPi / 2) / 0.5, 0.0, 0.5, out);
      }
    return out;
  }
  /// One straight line only.
  std::vector<Observation> straight(double metres) {
    std::vector<Observation> out;
    drive(metres / 0.3, 0.3, 0.0, out);
    return out;
  }
  /// Turning on the spot only.
  std::vector<Observation> pivots(double radians) {
    std::vector<Observation> out;
    drive(radians / 0.5, 0.0, 0.5, out);
    return out;
  }

 private:
  void drive(double seconds, double v, double w, std::vector<Observation>& out) {
    std::normal_distribution<double> n01(0.0, 1.0);
    for (double t = 0; t < seconds; t += kDt, now_ += kDt) {
      // The true wheel travels of the motion (v, w) on the true geometry.
      const double b_true = truth_.wheelbase_scale * kB;
      const double left_true = (v - 0.5 * w * b_true) * kDt, right_true = (v + 0.5 * w * b_true) * kDt;
      left_angle_ += left_true / (truth_.left_radius_scale * kR);
      right_angle_ += right_true / (truth_.right_radius_scale * kR);
      const long left_ticks = std::lround(std::floor(left_angle_ / (2 * kPi) * ticks_));
      const long right_ticks = std::lround(std::floor(right_angle_ / (2 * kPi) * ticks_));
      const double tick_m = 2 * kPi * kR / ticks_;
      const double tl = (left_ticks - last_left_) * tick_m, tr = (right_ticks - last_right_) * tick_m;
      last_left_ = left_ticks;
      last_right_ = right_ticks;
      Observation o;
      o.encoder = incrementFromPose2D(arcIncrement(tl, tr, kB));
      // ICP: the true motion, with an error against the keyframe that is redrawn at each one.
      Pose2D true_motion = arcIncrement(left_true, right_true, b_true);
      if (v == 0.0 && t < 0.5 - 1e-9) true_motion.yaw += std::copysign(caster_twist_rad_, w) * kDt / 0.5;
      since_key_m_ += std::abs(true_motion.x);
      since_key_rad_ += std::abs(true_motion.yaw);
      Pose2D icp = true_motion;
      const double yaw_error = 3e-4 * n01(rng_), x_error = 5e-4 * n01(rng_);
      icp.yaw += yaw_error - last_yaw_error_;
      icp.x += x_error - last_x_error_;
      last_yaw_error_ = yaw_error;
      last_x_error_ = x_error;
      if (since_key_m_ > 0.15 || since_key_rad_ > 8 * kPi / 180) {  // a new keyframe: the error is kept
        last_yaw_error_ = last_x_error_ = 0;
        since_key_m_ = since_key_rad_ = 0;
      }
      o.icp = incrementFromPose2D(icp);
      o.t0 = now_;
      o.t1 = now_ + kDt;
      out.push_back(o);
    }
  }

  EncoderCalibration truth_;
  int ticks_;
  std::mt19937_64 rng_;
  double left_angle_ = 0, right_angle_ = 0;
  long last_left_ = 0, last_right_ = 0;
  double since_key_m_ = 0, since_key_rad_ = 0, last_yaw_error_ = 0, last_x_error_ = 0;
  double caster_twist_rad_ = 0, now_ = 0;
};

EncoderCalibration chair(double wheelbase, double left, double right) {
  EncoderCalibration c;
  c.wheelbase_scale = wheelbase;
  c.left_radius_scale = left;
  c.right_radius_scale = right;
  return c;
}

void feed(EncoderSelfCalibration& calibration, const std::vector<Observation>& observations) {
  for (const Observation& o : observations) calibration.add(o.encoder, o.icp, kDt);
}

}  // namespace

TEST(EncoderSelfCalibration, LearnsBothChairsWithinTwoLoops) {
  for (const EncoderCalibration& truth : {chair(1.088, 0.9998, 1.0002), chair(1.1144, 1.0002, 0.9998)}) {
    for (uint64_t seed : {1, 2, 3}) {
      SyntheticChair sim(truth, 2048, seed);
      EncoderSelfCalibration calibration{EncoderSelfCalibrationConfig()};
      feed(calibration, sim.loops(2));
      ASSERT_TRUE(calibration.converged()) << "seed " << seed;
      const EncoderCalibration learned = calibration.estimate();
      EXPECT_NEAR(learned.wheelbase_scale / truth.wheelbase_scale, 1.0, 0.01) << "seed " << seed;
      EXPECT_NEAR(learned.radiusRatio() / truth.radiusRatio(), 1.0, 5e-4) << "seed " << seed;
      EXPECT_NEAR(learned.distanceScale(), truth.distanceScale(), 0.005) << "seed " << seed;
      // The sigmas are reported and cover the error at 4 sigma.
      EXPECT_GT(learned.wheelbase_scale_sigma, 0.0);
      EXPECT_LT(std::abs(learned.wheelbase_scale - truth.wheelbase_scale), 4 * learned.wheelbase_scale_sigma + 1e-3);
      EXPECT_GT(learned.radius_ratio_sigma, 0.0);
    }
  }
}

TEST(EncoderSelfCalibration, TheFirstTurnsFixTheWheelbaseStraightDrivingTheRest) {
  const EncoderCalibration truth = chair(1.088, 0.9998, 1.0002);
  {
    SyntheticChair sim(truth, 4096, 1);
    EncoderSelfCalibration calibration{EncoderSelfCalibrationConfig()};
    feed(calibration, sim.straight(10.0));  // no turn: the wheelbase is not observable
    EXPECT_FALSE(calibration.converged());
  }
  {
    SyntheticChair sim(truth, 4096, 1);
    EncoderSelfCalibration calibration{EncoderSelfCalibrationConfig()};
    feed(calibration, sim.pivots(0.5));  // less than the turning asked for
    EXPECT_FALSE(calibration.converged());
    feed(calibration, sim.pivots(1.2));  // one turn of about 90 deg: the wheelbase is known
    ASSERT_TRUE(calibration.converged());
    const EncoderCalibration c = calibration.estimate();
    EXPECT_NEAR(c.wheelbase_scale / truth.wheelbase_scale, 1.0, 0.01);
    // The radius ratio is the prior's (1 +- 0.01) and the distance scale the assumed one.
    EXPECT_NEAR(c.radiusRatio(), 1.0, 1e-3);
    EXPECT_GT(c.radius_ratio_sigma, 0.005);
    EXPECT_FALSE(calibration.distanceFitted());
    feed(calibration, sim.straight(4.0));  // straight driving fixes the ratio and the scale
    EXPECT_TRUE(calibration.distanceFitted());
    EXPECT_LT(calibration.estimate().radius_ratio_sigma, c.radius_ratio_sigma / 3);
  }
}

TEST(EncoderSelfCalibration, RefusesSlipAStuckCounterGapsAndGlitches) {
  const EncoderCalibration truth = chair(1.088, 0.9998, 1.0002);
  SyntheticChair sim(truth, 4096, 4);
  EncoderSelfCalibration calibration{EncoderSelfCalibrationConfig()};
  feed(calibration, sim.loops(2));
  ASSERT_TRUE(calibration.converged());
  const EncoderCalibration before = calibration.estimate();
  const std::vector<Observation> more = sim.loops(1);

  // A slipping left wheel: its counter says 1.5x what the floor (ICP) says, for a whole loop.
  const size_t turn_before = calibration.observations(), distance_before = calibration.distanceObservations();
  for (const Observation& o : more) {
    const WheelTravels t = wheelTravelsFromArc(pose2DFromIncrement(o.encoder), kB);
    calibration.add(incrementFromPose2D(arcIncrement(1.5 * t.left_m, t.right_m, kB)), o.icp, kDt);
  }
  calibration.interrupt();
  EXPECT_GT(calibration.outliers(), more.size());  // most windows of both fits
  EXPECT_LT(calibration.observations() - turn_before, more.size() / 10);
  EXPECT_LT(calibration.distanceObservations() - distance_before, more.size() / 10);
  // A stuck right counter while driving straight.
  const Vector6d stuck = incrementFromPose2D(arcIncrement(0.01, 0.0, kB));
  const SelfCalibrationVerdict verdict = calibration.add(stuck, incrementFromPose2D(arcIncrement(0.01, 0.01, kB)), kDt);
  EXPECT_FALSE(verdict.learned);
  EXPECT_NE(verdict.refusal.find("stuck"), std::string::npos);
  // A gap (dropped frames, a time jump) and an absurd wheel speed.
  EXPECT_FALSE(calibration.add(more[0].encoder, more[0].icp, 2.0).learned);
  EXPECT_FALSE(calibration.add(more[0].encoder, more[0].icp, -kDt).learned);
  EXPECT_FALSE(calibration.add(incrementFromPose2D(Pose2D{1.0, 0, 0}), more[0].icp, kDt).learned);
  Vector6d nan = more[0].encoder;
  nan[kIncX] = std::nan("");
  EXPECT_FALSE(calibration.add(nan, more[0].icp, kDt).learned);

  const EncoderCalibration after = calibration.estimate();
  EXPECT_NEAR(after.wheelbase_scale, before.wheelbase_scale, 0.002);
  EXPECT_NEAR(after.radiusRatio(), before.radiusRatio(), 2e-4);
}

TEST(EncoderSelfCalibration, LearnsEachFigureOnlyWhereICPConstrainsIt) {
  // A sparse room: in half the frames ICP sees only the floor (neither turn nor distance: it
  // returns the encoders' prior there), in a quarter one wall (the turn, not the distance).
  const EncoderCalibration truth = chair(1.1144, 1.0002, 0.9998);
  SyntheticChair sim(truth, 2048, 6);
  EncoderSelfCalibration calibration{EncoderSelfCalibrationConfig()};
  EncoderSelfCalibration fooled{EncoderSelfCalibrationConfig()};  // told every figure is measured
  size_t i = 0, refused = 0;
  for (const Observation& o : sim.loops(3)) {
    const size_t phase = (i++ / 45) % 4;  // 1.5 s spells
    IcpObservability seen;
    Vector6d icp = o.icp;
    if (phase < 2) {
      seen.yaw = seen.distance = false;
      icp = o.encoder;  // a degenerate registration keeps the prior
    } else if (phase == 2) {
      seen.distance = false;
      icp[kIncX] = o.encoder[kIncX];
    }
    if (!calibration.add(o.encoder, icp, kDt, seen).learned) ++refused;
    fooled.add(o.encoder, icp, kDt);
  }
  EXPECT_GT(refused, i / 3);
  ASSERT_TRUE(calibration.converged());
  EXPECT_NEAR(calibration.estimate().wheelbase_scale / truth.wheelbase_scale, 1.0, 0.01);
  EXPECT_NEAR(calibration.estimate().radiusRatio() / truth.radiusRatio(), 1.0, 5e-4);
  // Learning from the prior drags the estimate towards the nominal chair.
  EXPECT_GT(std::abs(fooled.estimate().wheelbase_scale - truth.wheelbase_scale), 0.03);
}

TEST(EncoderSelfCalibration, LearnsTheCastersTwistAtEachTurn) {
  // Casters that twist the chair 0.5 deg more at each turn on the spot: without the onset term
  // the twist would go into the wheelbase (0.55 % of a 90 deg turn).
  const double twist = 0.5 * kPi / 180;
  const EncoderCalibration truth = chair(1.1144, 1.0002, 0.9998);
  for (uint64_t seed : {1, 2}) {
    SyntheticChair sim(truth, 2048, seed, twist);
    EncoderSelfCalibration calibration{EncoderSelfCalibrationConfig()};
    TurnOnsetTracker onsets;
    for (const Observation& o : sim.loops(2)) {
      const double share = onsets.share(o.encoder[kIncX], o.encoder[kIncYaw], o.t0, o.t1);
      calibration.add(o.encoder, o.icp, kDt, IcpObservability(), share);
    }
    ASSERT_TRUE(calibration.converged());
    const EncoderCalibration c = calibration.estimate();
    EXPECT_NEAR(c.turn_onset_yaw_rad, twist, 0.25 * twist) << "seed " << seed;
    EXPECT_GT(c.turn_onset_yaw_sigma, 0.0);
    EXPECT_NEAR(c.wheelbase_scale / truth.wheelbase_scale, 1.0, 0.002) << "seed " << seed;
    // And the prediction with it: one turn of the chair's encoders re-read gives the true turn.
    const Vector6d pivot = incrementFromPose2D(arcIncrement(-0.05, 0.05, kB));
    const Vector6d corrected = recalibrateIncrement(pivot, kB, EncoderCalibration(), c, 1.0);
    const double true_turn = 0.1 / (truth.wheelbase_scale * kB) + twist;  // radii 1 +- 0.0002 ignored
    EXPECT_NEAR(corrected[kIncYaw], true_turn, 2e-3 * true_turn);
  }
}

TEST(TurnOnsetTracker, SharesOfOneOnsetAddUpToOne) {
  TurnOnsetTracker tracker;
  double sum = 0, t = 0;
  for (int i = 0; i < 30; ++i, t += kDt) sum += tracker.share(0.01, 0.0, t, t + kDt);  // driving straight
  EXPECT_DOUBLE_EQ(sum, 0.0);
  for (int i = 0; i < 60; ++i, t += kDt) sum += tracker.share(0.0, -0.5 * kDt, t, t + kDt);  // a right turn
  EXPECT_NEAR(sum, -1.0, 1e-9);
  for (int i = 0; i < 30; ++i, t += kDt) sum += tracker.share(0.0, 0.0, t, t + kDt);  // standing
  for (int i = 0; i < 60; ++i, t += kDt) sum += tracker.share(0.0, 0.5 * kDt, t, t + kDt);  // a left turn
  EXPECT_NEAR(sum, 0.0, 1e-9);
}

TEST(EncoderSelfCalibration, LearnsOnTopOfALoadedCalibration) {
  // The odometry already integrates with an earlier (slightly wrong) estimate: what is learned
  // is still the absolute geometry.
  const EncoderCalibration truth = chair(1.088, 0.9998, 1.0002);
  const EncoderCalibration loaded = chair(1.05, 1.0, 1.0);
  SyntheticChair sim(truth, 4096, 5);
  EncoderSelfCalibration calibration{EncoderSelfCalibrationConfig(), loaded};
  for (const Observation& o : sim.loops(2))
    calibration.add(recalibrateIncrement(o.encoder, kB, EncoderCalibration(), loaded), o.icp, kDt);
  ASSERT_TRUE(calibration.converged());
  EXPECT_NEAR(calibration.estimate().wheelbase_scale / truth.wheelbase_scale, 1.0, 0.01);
  EXPECT_NEAR(calibration.estimate().radiusRatio() / truth.radiusRatio(), 1.0, 5e-4);
}

TEST(EncoderCalibration, RecalibrationRoundTripsAndValidates) {
  const EncoderCalibration nominal, c = chair(1.1, 0.99, 1.01);
  const Vector6d inc = incrementFromPose2D(arcIncrement(0.012, 0.02, kB));
  const Vector6d there = recalibrateIncrement(inc, kB, nominal, c);
  const Vector6d back = recalibrateIncrement(there, kB, c, nominal);
  EXPECT_LT((back - inc).norm(), 1e-12);
  // Re-integration is the arc of the effective geometry.
  const Pose2D expected = arcIncrement(0.99 * 0.012, 1.01 * 0.02, 1.1 * kB);
  EXPECT_NEAR(there[kIncX], expected.x, 1e-12);
  EXPECT_NEAR(there[kIncY], expected.y, 1e-12);
  EXPECT_NEAR(there[kIncYaw], expected.yaw, 1e-12);
  EXPECT_EQ(nominal.validate(), "");
  EXPECT_NE(chair(0.1, 1, 1).validate(), "");
  EXPECT_NE(chair(1, std::nan(""), 1).validate(), "");
  EXPECT_THROW(EncoderSelfCalibration(EncoderSelfCalibrationConfig(), chair(3, 1, 1)), std::invalid_argument);
  EncoderSelfCalibrationConfig bad;
  bad.window_observations = 0;
  EXPECT_THROW(EncoderSelfCalibration{bad}, std::invalid_argument);
}

int main(int argc, char** argv) {
  testing::InitGoogleTest(&argc, argv);
  return RUN_ALL_TESTS();
}
