// Offline calibration (paper V-A/B): collects, for every EKF step, the encoder and the ICP
// increments of the same interval, and the motion-capture truth; on `~finish` it estimates the
// four covariance matrices (encoder / ICP x translation / rotation) from their errors and
// writes the YAML the EKF loads. Runs live beside a lockstep experiment or on a replayed bag.
#include <nav_msgs/Odometry.h>
#include <nodelet/nodelet.h>
#include <pluginlib/class_list_macros.hpp>
#include <ros/ros.h>
#include <std_srvs/Trigger.h>
#include <tf2/utils.h>

#include <mutex>
#include <sstream>

#include "wheelchair_nav/IncrementFusion.h"
#include "wheelchair_nav/localization/fusion/covariance_calibration.hpp"
#include "wheelchair_nav/localization/fusion/covariance_calibrator_config_reader.hpp"
#include "wheelchair_nav/ros/common/guarded_callback.hpp"
#include "wheelchair_nav/ros/common/param_reader.hpp"
#include "wheelchair_nav/ros/common/transform_conversions.hpp"

namespace wheelchair_nav {

class CovarianceCalibratorNodelet : public nodelet::Nodelet {
 private:
  void onInit() override {
    ros::NodeHandle& nh = getNodeHandle();
    const CovarianceCalibratorConfig config =
        readConfigOrFail(getPrivateNodeHandle(), "covariance_calibrator", &readCovarianceCalibratorConfig<ParamReader>);
    output_file_ = config.output_file;
    options_ = config.options;
    truth_sub_ = callbacks_.subscribe(nh, "ground_truth", 500, &CovarianceCalibratorNodelet::onTruth, this);
    fusion_sub_ = callbacks_.subscribe(nh, "ekf_correction/fusion", 100, &CovarianceCalibratorNodelet::onFusion, this);
    finish_srv_ = callbacks_.service(getPrivateNodeHandle(), "finish", &CovarianceCalibratorNodelet::onFinish, this);
  }

  void onTruth(const nav_msgs::Odometry::ConstPtr& m) {
    std::lock_guard<std::mutex> lock(mutex_);
    const double t = m->header.stamp.toSec();
    if (!truth_.empty() && t < truth_.back().t) {
      NODELET_WARN("covariance_calibrator: time jumped back: starting over");
      truth_.clear();
      steps_.clear();
    }
    if (!truth_.empty() && t == truth_.back().t) return;
    truth_.push_back({t, Pose2D{m->pose.pose.position.x, m->pose.pose.position.y, tf2::getYaw(m->pose.pose.orientation)}});
  }

  void onFusion(const IncrementFusion::ConstPtr& m) {
    std::lock_guard<std::mutex> lock(mutex_);
    steps_.push_back({incrementFromIsometry(toIsometry(m->encoder_increment)),
                      incrementFromIsometry(toIsometry(m->icp_increment)),
                      Vector6d::Zero(),  // the truth: ~finish computes it, once it has the trajectory
                      static_cast<bool>(m->icp_converged), m->previous_stamp.toSec(), m->header.stamp.toSec()});
  }

  bool onFinish(std_srvs::Trigger::Request&, std_srvs::Trigger::Response& res) {
    std::lock_guard<std::mutex> lock(mutex_);
    try {
      std::vector<CalibrationSample> samples;
      for (CalibrationSample s : steps_) {
        if (truth_.empty() || s.t0 < truth_.front().t || s.t1 > truth_.back().t) continue;
        s.truth = truthIncrement(truth_, s.t0, s.t1);
        samples.push_back(s);
      }
      const CovarianceCalibration cal = calibrateMotionCovariances(samples, options_);
      std::ostringstream counts;
      counts << "encoder translation " << cal.encoder_translation.samples << ", encoder rotation "
             << cal.encoder_rotation.samples << ", icp translation " << cal.icp_translation.samples
             << ", icp rotation " << cal.icp_rotation.samples;
      saveMotionCovariancesYaml(output_file_, cal.covariances,
                                {{"source", "covariance_calibrator: increment errors against motion capture"},
                                 {"samples", counts.str()}});
      res.success = true;
      res.message = "wrote " + output_file_ + " (" + counts.str() + " samples)";
      NODELET_INFO("covariance_calibrator: %s", res.message.c_str());
    } catch (const std::exception& e) {
      res.success = false;
      res.message = e.what();
      NODELET_ERROR("covariance_calibrator: %s", e.what());
    }
    return true;
  }

  std::string output_file_;
  CallbackGuard callbacks_{"covariance_calibrator"};
  CovarianceCalibrationOptions options_;
  std::mutex mutex_;
  std::vector<StampedPose2D> truth_;
  std::vector<CalibrationSample> steps_;  // the EKF steps, their truth still zero
  ros::Subscriber truth_sub_, fusion_sub_;
  ros::ServiceServer finish_srv_;
};

}  // namespace wheelchair_nav

PLUGINLIB_EXPORT_CLASS(wheelchair_nav::CovarianceCalibratorNodelet, nodelet::Nodelet)
