// EKF correction (paper III-B-2, IV-B): for each ICP increment, the encoder increment over the
// same interval is the prediction and the ICP increment the measurement (eqs. 5-8); the fused
// increments accumulate into the ICP-updated pose, published as tf map -> odom (REP-105), so
// that map -> base_link follows the encoders between corrections, and as `odom_corrected`.
// A correction applies at its cloud's stamp, however late it arrives; without ICP the
// encoder increments stand and map -> odom keeps being published. `initialpose` (rviz's 2D
// Pose Estimate) puts the chair at a given pose: map -> odom is reset so that map -> base_link
// is that pose at the message's stamp, and the corrections go on from there.
#include <geometry_msgs/TransformStamped.h>
#include <nodelet/nodelet.h>
#include <pluginlib/class_list_macros.hpp>
#include <ros/ros.h>
#include <message_filters/subscriber.h>
#include <tf2_ros/buffer.h>
#include <tf2_ros/message_filter.h>
#include <tf2_ros/transform_broadcaster.h>
#include <std_srvs/Trigger.h>

#include <cmath>
#include <memory>
#include <mutex>
#include <optional>
#include <string>

#include "wheelchair_nav/localization/fusion/ekf_config_reader.hpp"
#include "wheelchair_nav/localization/encoder/self_calibration_saving.hpp"
#include "wheelchair_nav/ros/common/guarded_callback.hpp"
#include "wheelchair_nav/ros/common/tf_listening.hpp"
#include "wheelchair_nav/ros/common/nodelet_diagnostics.hpp"
#include "wheelchair_nav/ros/common/param_reader.hpp"
#include "wheelchair_nav/ros/common/transform_conversions.hpp"
#include "wheelchair_nav/ros/localization/ekf_correction_reports.hpp"

namespace wheelchair_nav {

class EkfCorrectionNodelet : public nodelet::Nodelet {
 private:
  void onInit() override {
    ros::NodeHandle& nh = getNodeHandle();
    config_ = readConfigOrFail(getPrivateNodeHandle(), "ekf_correction", &readEkfCorrectionNodeConfig<ParamReader>);
    corrector_ = std::make_unique<OdometryCorrector>(config_.ekf, config_.encoder_model);
    tf_ = std::make_unique<TfListening>(nh);
    broadcaster_ = std::make_unique<tf2_ros::TransformBroadcaster>();
    fusion_pub_ = nh.advertise<IncrementFusion>("ekf_correction/fusion", 10);
    corrected_pub_ = nh.advertise<nav_msgs::Odometry>("odom_corrected", 50);
    // Increments wait in a tf2_ros::MessageFilter until odom covers their stamp, rather than
    // blocking a manager thread on tf (which deadlocks in lockstep).
    increment_filter_sub_.subscribe(nh, "icp_odometry/increment", 10);
    increment_filter_ = std::make_unique<tf2_ros::MessageFilter<IcpIncrement>>(increment_filter_sub_, tf_->buffer,
                                                                             config_.odom_frame, 10, nh);
    increment_filter_->registerCallback(
        callbacks_.wrap("icp_odometry/increment", [this](const IcpIncrement::ConstPtr& m) { onIncrement(m); }));
    odom_sub_ = callbacks_.subscribe(nh, "odom", 50, &EkfCorrectionNodelet::onOdom, this);
    initial_pose_sub_ = callbacks_.subscribe(nh, "initialpose", 1, &EkfCorrectionNodelet::onInitialPose, this);
    republish_timer_ = callbacks_.timer(nh, "republish", ros::Duration(config_.republish_period), &EkfCorrectionNodelet::onRepublish, this);
    diagnostics_ = std::make_unique<NodeletDiagnostics>(nh, getPrivateNodeHandle(), getName());
    diagnostics_->add("EKF correction", [this](diagnostic_updater::DiagnosticStatusWrapper& s) { diagnose(s); });
    callbacks_.addTo(*diagnostics_);
    if (config_.encoder_model.self_calibrate) {
      diagnostics_->add("Encoder self-calibration",
                        [this](diagnostic_updater::DiagnosticStatusWrapper& s) { diagnoseCalibration(s); });
      save_service_ = callbacks_.service(getPrivateNodeHandle(), "save_calibration", &EkfCorrectionNodelet::onSave, this);
    }
    NODELET_INFO("ekf_correction: %s -> %s from %s", config_.map_frame.c_str(), config_.odom_frame.c_str(),
                 config_.calibration_file.empty() ? "default covariances" : config_.calibration_file.c_str());
  }

 public:
  ~EkfCorrectionNodelet() override {
    if (!corrector_ || !config_.save_calibration_on_shutdown) return;
    std::string message;
    if (saveCalibration(&message)) NODELET_INFO("ekf_correction: on shutdown: %s", message.c_str());
    else NODELET_WARN("ekf_correction: on shutdown, calibration not saved: %s", message.c_str());
  }

 private:
  /// Writes the learned calibration into the profile; false (and why) when there is none yet.
  bool saveCalibration(std::string* message) {
    std::lock_guard<std::mutex> lock(mutex_);
    const EncoderSelfCalibration* learned = corrector_->selfCalibration();
    if (!learned) {
      *message = "no calibration saved: the self-calibration has not converged yet";
      return false;
    }
    return saveSelfCalibration(*learned, config_.chair_file, config_.calibration_output, message);
  }

  bool onSave(std_srvs::Trigger::Request&, std_srvs::Trigger::Response& res) {
    res.success = saveCalibration(&res.message);
    if (res.success) NODELET_INFO("ekf_correction: %s", res.message.c_str());
    else NODELET_WARN("ekf_correction: %s", res.message.c_str());
    return true;
  }

  void diagnoseCalibration(diagnostic_updater::DiagnosticStatusWrapper& s) {
    std::lock_guard<std::mutex> lock(mutex_);
    reportSelfCalibration(s, *corrector_->selfCalibration(), corrector_->encoderModel(), stats_.last_learning_refusal);
  }

  std::optional<Eigen::Isometry3d> odomPose(const ros::Time& stamp) {
    try {
      return toIsometry(tf_->buffer.lookupTransform(config_.odom_frame, config_.base_frame, stamp,
                                                    ros::Duration(0)).transform);
    } catch (const tf2::TransformException& e) {
      NODELET_WARN_THROTTLE(2.0, "ekf_correction: no %s -> %s at %.3f: %s", config_.odom_frame.c_str(),
                            config_.base_frame.c_str(), stamp.toSec(), e.what());
      return std::nullopt;
    }
  }

  /// rviz's 2D Pose Estimate (or any initial pose): applied at once when tf covers its stamp,
  /// else retried by the republish timer for initial_pose_timeout (the odometry's tf can lag
  /// a pose stamped "now"); blocking here for tf would stall the manager's thread.
  void onInitialPose(const geometry_msgs::PoseWithCovarianceStamped::ConstPtr& msg) {
    std::lock_guard<std::mutex> lock(mutex_);
    const std::string problem = initialPoseProblem(*msg);
    if (!problem.empty()) {
      NODELET_ERROR_THROTTLE(1.0, "ekf_correction: initialpose ignored: %s", problem.c_str());
      return;
    }
    pending_initial_pose_ = *msg;
    if (pending_initial_pose_->header.stamp.isZero()) {
      // No stamp: "now", i.e. at the odometry's latest pose.
      try {
        pending_initial_pose_->header.stamp =
            tf_->buffer.lookupTransform(config_.odom_frame, config_.base_frame, ros::Time(0)).header.stamp;
      } catch (const tf2::TransformException&) {
        pending_initial_pose_->header.stamp = ros::Time::now();
      }
    }
    pending_since_ = ros::Time::now();
    applyPendingInitialPose();
  }

  /// T_map_base and its covariance (map axes) of the pending initial pose, or nothing while
  /// tf cannot place its frame in the map frame at its stamp.
  std::optional<std::pair<Eigen::Isometry3d, Matrix6d>> initialPoseInMap(std::string* why) {
    const geometry_msgs::PoseWithCovarianceStamped& m = *pending_initial_pose_;
    Eigen::Isometry3d T_map_frame = Eigen::Isometry3d::Identity();
    if (m.header.frame_id != config_.map_frame) {
      try {
        T_map_frame = toIsometry(tf_->buffer.lookupTransform(config_.map_frame, m.header.frame_id, m.header.stamp,
                                                             ros::Duration(0)).transform);
      } catch (const tf2::TransformException& e) {
        *why = e.what();
        return std::nullopt;
      }
    }
    return initialPoseIn(m, T_map_frame);
  }

  void applyPendingInitialPose() {
    if (!pending_initial_pose_) return;
    const ros::Time stamp = pending_initial_pose_->header.stamp;
    std::string why = "no " + config_.odom_frame + " -> " + config_.base_frame + " at its stamp";
    const auto in_map = initialPoseInMap(&why);
    if (in_map && corrector_->setPose(stamp.toSec(), in_map->first, in_map->second,
                                      [this](double t) { return odomPose(ros::Time(t)); })) {
      const Eigen::Vector3d xyz = in_map->first.translation();
      NODELET_INFO("ekf_correction: initial pose (%.3f, %.3f, %.3f m, yaw %.1f deg) in %s at %.3f: map -> odom reset",
                   xyz.x(), xyz.y(), xyz.z(),
                   std::atan2(in_map->first.linear()(1, 0), in_map->first.linear()(0, 0)) * 180 / M_PI,
                   config_.map_frame.c_str(), stamp.toSec());
      ++stats_.initial_poses;
      pending_initial_pose_.reset();
      publishMapToOdom(stamp);
      return;
    }
    if ((ros::Time::now() - pending_since_).toSec() > config_.initial_pose_timeout) {
      NODELET_ERROR_THROTTLE(1.0, "ekf_correction: initialpose in '%s' at %.3f dropped after %.1f s: %s",
                             pending_initial_pose_->header.frame_id.c_str(), stamp.toSec(),
                             config_.initial_pose_timeout, why.c_str());
      pending_initial_pose_.reset();
    }
  }

  void onIncrement(const IcpIncrement::ConstPtr& msg) {
    std::lock_guard<std::mutex> lock(mutex_);
    const CorrectionStep step = corrector_->correct(msg->previous_stamp.toSec(), msg->header.stamp.toSec(),
                                                    icpMeasurement(*msg), [this](double t) { return odomPose(ros::Time(t)); });
    if (step.restarted) {
      ++stats_.restarts;
      NODELET_WARN("ekf_correction: increments went back in time (a looping bag?): starting over at %.3f",
                   msg->header.stamp.toSec());
      last_sent_stamp_ = ros::Time();
    }
    if (step.superseded)
      NODELET_INFO("ekf_correction: ICP increment from %.3f ignored: it began before the initial pose",
                   msg->previous_stamp.toSec());
    if (!step.placed) return;  // no odometry at its stamps (warned by odomPose); the next one will
    if (!step.learning.refusal.empty()) stats_.last_learning_refusal = step.learning.refusal;
    if (corrector_->selfCalibration() && corrector_->encoderModel().wheelbase_scale != model_logged_.wheelbase_scale) {
      model_logged_ = corrector_->encoderModel();
      NODELET_INFO_THROTTLE(30.0, "ekf_correction: predicting with the learned encoder geometry: %s",
                            describeCalibration(model_logged_).c_str());
    }
    const FusionResult& fused = step.fused;
    ++(fused.icp_used ? stats_.fused : stats_.rejected);
    if (fused.icp_used) stats_.last_fused = msg->header.stamp;
    else stats_.last_rejection = fused.rejection;
    stats_.last_increment = msg->header.stamp;
    stats_.last_mahalanobis2 = fused.mahalanobis2;
    if (!fused.icp_used)
      NODELET_WARN_THROTTLE(2.0, "ekf_correction: ICP increment rejected (%s): encoder increment used",
                            fused.rejection.c_str());
    if (fused.encoders_suspect) {
      ++stats_.encoders_suspect;
      // A few in a row happen in plain driving (the covariances are estimates): noted. Three
      // times as long is a fault: a wheel slipping on a threshold, a counter stuck.
      if (fused.disagreements < 3 * config_.ekf.encoder_suspect_after) {
        NODELET_INFO_THROTTLE(5.0, "ekf_correction: encoders disagree with %d good registrations in a row "
                              "(Mahalanobis distance^2 %.1f): ICP corrects them", fused.disagreements, fused.mahalanobis2);
      } else {
        stats_.last_encoders_suspect = msg->header.stamp;
        NODELET_WARN_THROTTLE(2.0, "ekf_correction: encoders disagree with %d good registrations in a row "
                              "(Mahalanobis distance^2 %.1f): encoder fault suspected (a slipping or stuck wheel), "
                              "ICP corrects them", fused.disagreements, fused.mahalanobis2);
      }
    }
    publishMapToOdom(msg->header.stamp);
    fusion_pub_.publish(fusionMessage(*msg, step));
  }

  // Fallback: ICP increments stopped arriving, or all were rejected: the encoders carry the pose.
  void diagnose(diagnostic_updater::DiagnosticStatusWrapper& s) {
    std::lock_guard<std::mutex> lock(mutex_);
    reportCorrection(s, stats_, ros::Time::now(), config_.fallback_after, last_publish_, &reported_restarts_);
  }

  void publishMapToOdom(const ros::Time& stamp) {
    geometry_msgs::TransformStamped tf;
    tf.header.stamp = stamp + ros::Duration(config_.transform_tolerance);
    // tf2 refuses a repeated stamp: a correction landing on the republished stamp goes 1 us later.
    if (tf.header.stamp <= last_sent_stamp_) tf.header.stamp = last_sent_stamp_ + ros::Duration(1e-6);
    last_sent_stamp_ = tf.header.stamp;
    tf.header.frame_id = config_.map_frame;
    tf.child_frame_id = config_.odom_frame;
    tf.transform = toTransformMsg(corrector_->mapToOdom());
    broadcaster_->sendTransform(tf);
    last_publish_ = ros::Time::now();
  }

  // Without ICP results (no camera, a stalled ICP) map -> odom must not go stale: the encoders
  // then carry the pose alone, the paper's worst case.
  void onRepublish(const ros::TimerEvent&) {
    std::lock_guard<std::mutex> lock(mutex_);
    applyPendingInitialPose();
    const ros::Time now = ros::Time::now();
    if (!last_publish_.isZero() && (now - last_publish_).toSec() < config_.republish_period) return;
    if (last_publish_.isZero() || (now - last_publish_).toSec() > 1.0)
      NODELET_WARN_THROTTLE(5.0, "ekf_correction: no ICP increments: map -> odom held, encoders only");
    publishMapToOdom(now);
  }

  void onOdom(const nav_msgs::Odometry::ConstPtr& odom) {
    Eigen::Isometry3d map_to_odom;
    Matrix6d correction_covariance;
    {
      std::lock_guard<std::mutex> lock(mutex_);
      if (!last_odom_stamp_.isZero() && odom->header.stamp < last_odom_stamp_) {
        // The odometry started over (a looping bag): so does the correction, at once. Waiting
        // for the next ICP increment would put the old pass's map -> odom on the new odometry.
        corrector_->reset();
        ++stats_.restarts;
        last_sent_stamp_ = ros::Time();
        NODELET_WARN("ekf_correction: odometry went back in time (a looping bag?): map -> odom reset at %.3f",
                     odom->header.stamp.toSec());
        publishMapToOdom(odom->header.stamp);
      }
      last_odom_stamp_ = odom->header.stamp;
      map_to_odom = corrector_->mapToOdom();
      correction_covariance = corrector_->mapCovariance();
    }
    corrected_pub_.publish(correctedOdometry(*odom, map_to_odom, correction_covariance, config_.map_frame));
  }

  EkfCorrectionNodeConfig config_;
  CallbackGuard callbacks_{"ekf_correction"};
  std::mutex mutex_;
  std::unique_ptr<OdometryCorrector> corrector_;
  ros::Time last_publish_, last_sent_stamp_, last_odom_stamp_;
  EkfCorrectionStats stats_;
  size_t reported_restarts_ = 0;  // stats_.restarts at the last diagnostics report
  EncoderCalibration model_logged_;  // the learned geometry last logged
  std::unique_ptr<NodeletDiagnostics> diagnostics_;
  std::unique_ptr<TfListening> tf_;  // the one tf2 buffer
  std::unique_ptr<tf2_ros::TransformBroadcaster> broadcaster_;
  ros::Publisher fusion_pub_, corrected_pub_;
  ros::Subscriber odom_sub_, initial_pose_sub_;
  std::optional<geometry_msgs::PoseWithCovarianceStamped> pending_initial_pose_;
  ros::Time pending_since_;  // when it arrived
  ros::ServiceServer save_service_;
  message_filters::Subscriber<IcpIncrement> increment_filter_sub_;
  std::unique_ptr<tf2_ros::MessageFilter<IcpIncrement>> increment_filter_;
  ros::Timer republish_timer_;
};

}  // namespace wheelchair_nav

PLUGINLIB_EXPORT_CLASS(wheelchair_nav::EkfCorrectionNodelet, nodelet::Nodelet)
