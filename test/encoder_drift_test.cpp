// The paper's uncalibrated platform, driven around one 2 x 2 m square by the encoder-only
// controller, must drift like the paper's wheelchair: 8-12 % of the distance travelled and
// 6-9 % of the rotation (paper: 0.8 m after ~8 m, 27 deg after 360 deg).
#include <gtest/gtest.h>
#include <ros/ros.h>

#include "rostest_utils.hpp"
#include "wheelchair_nav/TrajectoryEvaluation.h"

namespace wheelchair_nav {

TEST(EncoderDrift, SquareLoopDriftsLikeThePaper) {
  ros::NodeHandle nh;
  const TrajectoryEvaluation::ConstPtr result = testing_utils::waitForEvaluation(nh, "encoder", 200.0);
  ASSERT_TRUE(result != nullptr) << "no evaluation arrived";
  ROS_INFO("encoder drift: %.3f m = %.2f %% of %.2f m; %.1f deg = %.2f %% of %.0f deg", result->final_pos_err_m,
           result->pos_err_pct, result->distance_m, result->heading_err_deg, result->heading_err_pct,
           result->rotation_deg);
  EXPECT_NEAR(result->distance_m, 8.0, 0.3);
  EXPECT_NEAR(result->rotation_deg, 340.0, 30.0);  // the chair under-rotates: that is the drift
  EXPECT_GE(result->pos_err_pct, 8.0);
  EXPECT_LE(result->pos_err_pct, 12.0);
  EXPECT_GE(result->heading_err_pct, 6.0);
  EXPECT_LE(result->heading_err_pct, 9.0);
}

}  // namespace wheelchair_nav

int main(int argc, char** argv) {
  return wheelchair_nav::testing_utils::runRosTests(argc, argv, "encoder_drift_test", 1);
}
