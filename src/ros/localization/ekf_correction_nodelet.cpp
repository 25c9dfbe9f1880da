// EKF correction (paper III-B-2, IV-B): for each ICP increment, the encoder increment over the
// same interval is the prediction and the ICP increment the measurement (eqs. 5-8); the fused
// increments accumulate into the ICP-updated pose, published as tf map -> odom (REP-105), so
// that map -> base_link follows the encoders between corrections, and as `odom_corrected`.
// A correction applies at its cloud's stamp, however late it arrives; without ICP the
// encoder increments stand and map -> odom keeps being published. `initialpose` (rviz's 2D
// Pose Estimate) puts the chair at a given pose: map -> odom is reset so that map -> base_link
// is that pose at the message's stamp, and the corrections go on from there.
#include <geometry_msgs/PoseWithCovarianceStamped.h>
#include <geometry_msgs/TransformStamped.h>
#include <nav_msgs/Odometry.h>
#include <nodelet/nodelet.h>
#include <pluginlib/class_list_macros.hpp>
#include <ros/ros.h>
#include <message_filters/subscriber.h>
#include <tf2_ros/buffer.h>
#include <tf2_ros/message_filter.h>
#include <tf2_ros/transform_broadcaster.h>
#include <tf2_ros/transform_listener.h>

#include <std_srvs/Trigger.h>

#include <cmath>
#include <ctime>
#include <fstream>
#include <memory>
#include <mutex>
#include <optional>
#include <string>
#include <utility>

#include "wheelchair_nav/IcpIncrement.h"
#include "wheelchair_nav/IncrementFusion.h"
#include "wheelchair_nav/common/chair_profile.hpp"
#include "wheelchair_nav/localization/fusion/ekf_config_reader.hpp"
#include "wheelchair_nav/localization/fusion/odometry_corrector.hpp"
#include "wheelchair_nav/ros/common/nodelet_diagnostics.hpp"
#include "wheelchair_nav/ros/common/param_reader.hpp"
#include "wheelchair_nav/ros/common/transform_conversions.hpp"

namespace wheelchair_nav {

struct EkfCorrectionNodeConfig {
  IncrementEkfConfig ekf;
  std::string calibration_file;  // the four covariance matrices (offline calibration)
  std::string map_frame = "map";
  std::string odom_frame = "odom";
  std::string base_frame = "base_link";
  double transform_tolerance = 0.1;   // s map -> odom is post-dated by, as amcl does
  double republish_period = 0.1;      // s: map -> odom is re-sent this often without ICP
  double fallback_after = 1.0;        // s without a fused ICP increment: "encoders only" in /diagnostics
  double initial_pose_timeout = 1.0;  // s an initialpose waits for tf (odometry) at its stamp
  // The chair profile: its nominal wheelbase and the calibration the encoder odometry loaded
  // from it; the self-calibration learns from there and saves into calibration_output.
  std::string chair_file;
  EncoderModelConfig encoder_model;
  std::string calibration_output;     // "" : the chair profile itself
  bool save_calibration_on_shutdown = false;
};

class EkfCorrectionNodelet : public nodelet::Nodelet {
 private:
  void onInit() override {
    ros::NodeHandle& nh = getNodeHandle();
    config_ = readConfigOrFail(getPrivateNodeHandle(), "ekf_correction", &readConfig);
    corrector_ = std::make_unique<OdometryCorrector>(config_.ekf, config_.encoder_model);
    tf_buffer_ = std::make_unique<tf2_ros::Buffer>();
    tf_listener_ = std::make_unique<tf2_ros::TransformListener>(*tf_buffer_, nh);
    broadcaster_ = std::make_unique<tf2_ros::TransformBroadcaster>();
    fusion_pub_ = nh.advertise<IncrementFusion>("ekf_correction/fusion", 10);
    corrected_pub_ = nh.advertise<nav_msgs::Odometry>("odom_corrected", 50);
    // Increments wait in a tf2_ros::MessageFilter until odom covers their stamp, rather than
    // blocking a manager thread on tf (which deadlocks in lockstep).
    increment_filter_sub_.subscribe(nh, "icp_odometry/increment", 10);
    increment_filter_ = std::make_unique<tf2_ros::MessageFilter<IcpIncrement>>(increment_filter_sub_, *tf_buffer_,
                                                                             config_.odom_frame, 10, nh);
    increment_filter_->registerCallback(&EkfCorrectionNodelet::onIncrement, this);
    odom_sub_ = nh.subscribe("odom", 50, &EkfCorrectionNodelet::onOdom, this);
    initial_pose_sub_ = nh.subscribe("initialpose", 1, &EkfCorrectionNodelet::onInitialPose, this);
    republish_timer_ = nh.createTimer(ros::Duration(config_.republish_period), &EkfCorrectionNodelet::onRepublish, this);
    diagnostics_ = std::make_unique<NodeletDiagnostics>(nh, getPrivateNodeHandle(), getName());
    diagnostics_->add("EKF correction", [this](diagnostic_updater::DiagnosticStatusWrapper& s) { diagnose(s); });
    if (config_.encoder_model.self_calibrate) {
      diagnostics_->add("Encoder self-calibration",
                        [this](diagnostic_updater::DiagnosticStatusWrapper& s) { diagnoseCalibration(s); });
      save_service_ = getPrivateNodeHandle().advertiseService("save_calibration", &EkfCorrectionNodelet::onSave, this);
    }
    NODELET_INFO("ekf_correction: %s -> %s from %s", config_.map_frame.c_str(), config_.odom_frame.c_str(),
                 config_.calibration_file.empty() ? "default covariances" : config_.calibration_file.c_str());
  }

  static EkfCorrectionNodeConfig readConfig(const ParamReader& p) {
    EkfCorrectionNodeConfig c;
    c.ekf = readIncrementEkfConfig(p, &c.calibration_file);
    c.map_frame = p.nonEmpty("map_frame", c.map_frame);
    c.odom_frame = p.nonEmpty("odom_frame", c.odom_frame);
    c.base_frame = p.nonEmpty("base_frame", c.base_frame);
    ParamReader::requireUniqueFrames(
        {{"map_frame", c.map_frame}, {"odom_frame", c.odom_frame}, {"base_frame", c.base_frame}});
    c.transform_tolerance = p.nonNegative("transform_tolerance", c.transform_tolerance);
    c.republish_period = p.positive("republish_period", c.republish_period);
    c.fallback_after = p.positive("fallback_after", c.fallback_after);
    c.initial_pose_timeout = p.positive("initial_pose_timeout", c.initial_pose_timeout);
    c.chair_file = p.get<std::string>("chair_file", "");
    EncoderModelConfig& m = c.encoder_model;
    if (!c.chair_file.empty()) {
      try {
        const ChairProfile chair = loadChairProfile(c.chair_file);
        m.learning.nominal_wheelbase_m = chair.wheelbase_m;
        if (chair.has_calibration) m.odometry = chair.calibration;
      } catch (const std::exception& e) {
        p.fail("chair_file", e.what());
      }
    }
    m.self_calibrate = p.get("self_calibrate", m.self_calibrate);
    m.learning.min_turning_rad = p.get("self_calibration_min_turning", m.learning.min_turning_rad);
    m.learning.min_straight_m = p.get("self_calibration_min_straight", m.learning.min_straight_m);
    m.learning.max_wheelbase_sigma = p.get("self_calibration_max_wheelbase_sigma", m.learning.max_wheelbase_sigma);
    m.learning.min_constrained_fraction =
        p.get("self_calibration_min_constrained_fraction", m.learning.min_constrained_fraction);
    if (m.self_calibrate && c.chair_file.empty())
      p.fail("chair_file", "self_calibrate needs the chair profile (its nominal wheelbase, and where to save)");
    p.require(m.validate());
    c.calibration_output = p.get<std::string>("calibration_output", "");
    c.save_calibration_on_shutdown = p.get("save_calibration_on_shutdown", c.save_calibration_on_shutdown);
    return c;
  }

 public:
  ~EkfCorrectionNodelet() override {
    if (!corrector_ || !config_.save_calibration_on_shutdown) return;
    std::string message;
    saveCalibration(&message);
    NODELET_INFO("ekf_correction: on shutdown: %s", message.c_str());
  }

 private:
  /// Writes the learned calibration into the profile; false (and why) when there is none yet.
  bool saveCalibration(std::string* message) {
    std::lock_guard<std::mutex> lock(mutex_);
    const EncoderSelfCalibration* learned = corrector_->selfCalibration();
    if (!learned || !learned->converged()) {
      *message = "no calibration saved: the self-calibration has not converged yet";
      return false;
    }
    const std::string path = config_.calibration_output.empty() ? config_.chair_file : config_.calibration_output;
    const EncoderCalibration c = learned->estimate();
    char date[32];
    const std::time_t now = std::time(nullptr);
    std::strftime(date, sizeof(date), "%Y-%m-%dT%H:%M:%S", std::gmtime(&now));
    try {
      if (path != config_.chair_file) {
        // A new file: the profile's lines, then the calibration block.
        std::ifstream in(config_.chair_file);
        std::ofstream out(path);
        out << in.rdbuf();
        if (!out) throw std::runtime_error("cannot write '" + path + "'");
      }
      saveChairCalibration(path, c, {{"source", "ekf_correction self-calibration"}, {"date", date},
                                     {"observations", std::to_string(learned->observations())},
                                     {"distance_observations", std::to_string(learned->distanceObservations())},
                                     {"outliers", std::to_string(learned->outliers())}});
    } catch (const std::exception& e) {
      *message = std::string("saving the calibration failed: ") + e.what();
      return false;
    }
    *message = "calibration saved to " + path + ": " + describe(c);
    return true;
  }

  static std::string describe(const EncoderCalibration& c) {
    char text[320];
    std::snprintf(text, sizeof(text),
                  "wheelbase scale %.4f +- %.4f, radius ratio %.5f +- %.5f, distance scale %.4f +- %.4f, "
                  "turn-onset twist %.2f +- %.2f deg",
                  c.wheelbase_scale, c.wheelbase_scale_sigma, c.radiusRatio(), c.radius_ratio_sigma, c.distanceScale(),
                  c.distance_scale_sigma, c.turn_onset_yaw_rad * 180 / M_PI, c.turn_onset_yaw_sigma * 180 / M_PI);
    return text;
  }

  bool onSave(std_srvs::Trigger::Request&, std_srvs::Trigger::Response& res) {
    res.success = saveCalibration(&res.message);
    if (res.success) NODELET_INFO("ekf_correction: %s", res.message.c_str());
    else NODELET_WARN("ekf_correction: %s", res.message.c_str());
    return true;
  }

  void diagnoseCalibration(diagnostic_updater::DiagnosticStatusWrapper& s) {
    std::lock_guard<std::mutex> lock(mutex_);
    const EncoderSelfCalibration* learned = corrector_->selfCalibration();
    using diagnostic_msgs::DiagnosticStatus;
    const EncoderCalibration estimate = learned->estimate();
    if (learned->converged()) s.summary(DiagnosticStatus::OK, "learned: " + describe(estimate));
    else s.summary(DiagnosticStatus::OK, "learning (the loaded calibration is used until it converges)");
    s.add("in use: wheelbase scale", corrector_->encoderModel().wheelbase_scale);
    s.add("in use: radius ratio", corrector_->encoderModel().radiusRatio());
    s.add("in use: distance scale", corrector_->encoderModel().distanceScale());
    s.add("estimate: wheelbase scale", estimate.wheelbase_scale);
    s.add("estimate: wheelbase scale sigma", estimate.wheelbase_scale_sigma);
    s.add("estimate: radius ratio", estimate.radiusRatio());
    s.add("estimate: radius ratio sigma", estimate.radius_ratio_sigma);
    s.add("estimate: distance scale", estimate.distanceScale());
    s.add("estimate: distance scale sigma", estimate.distance_scale_sigma);
    s.add("estimate: turn-onset twist [deg]", estimate.turn_onset_yaw_rad * 180 / M_PI);
    s.add("estimate: turn-onset twist sigma [deg]", estimate.turn_onset_yaw_sigma * 180 / M_PI);
    s.add("observations learned (turn)", learned->observations());
    s.add("observations learned (distance)", learned->distanceObservations());
    s.add("observations refused as outliers", learned->outliers());
    s.add("turning seen [rad]", learned->turningRad());
    s.add("straight driving seen [m]", learned->straightM());
    s.add("distance scale fitted", learned->distanceFitted());
    s.add("last refusal", stats_.last_learning_refusal);
  }

  std::optional<Eigen::Isometry3d> odomPose(const ros::Time& stamp) {
    try {
      return toIsometry(tf_buffer_->lookupTransform(config_.odom_frame, config_.base_frame, stamp,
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
    const auto& p = msg->pose.pose;
    const Eigen::Quaterniond q(p.orientation.w, p.orientation.x, p.orientation.y, p.orientation.z);
    const Eigen::Vector3d position(p.position.x, p.position.y, p.position.z);
    const Matrix6d covariance = toMatrix6(msg->pose.covariance);
    std::string problem;
    if (msg->header.frame_id.empty()) problem = "no frame_id";
    else if (!position.allFinite() || !q.coeffs().allFinite()) problem = "pose not finite";
    else if (q.norm() < 1e-6) problem = "all-zero orientation (a pose needs a heading)";
    else if (!covariance.allFinite()) problem = "covariance not finite";
    if (!problem.empty()) {
      NODELET_ERROR_THROTTLE(1.0, "ekf_correction: initialpose ignored: %s", problem.c_str());
      return;
    }
    pending_initial_pose_ = *msg;
    if (pending_initial_pose_->header.stamp.isZero()) {
      // No stamp: "now", i.e. at the odometry's latest pose.
      try {
        pending_initial_pose_->header.stamp =
            tf_buffer_->lookupTransform(config_.odom_frame, config_.base_frame, ros::Time(0)).header.stamp;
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
    Eigen::Isometry3d T_frame_base = Eigen::Isometry3d::Identity();
    T_frame_base.translation() = Eigen::Vector3d(m.pose.pose.position.x, m.pose.pose.position.y, m.pose.pose.position.z);
    const auto& o = m.pose.pose.orientation;
    T_frame_base.linear() = Eigen::Quaterniond(o.w, o.x, o.y, o.z).normalized().toRotationMatrix();
    Eigen::Isometry3d T_map_frame = Eigen::Isometry3d::Identity();
    if (m.header.frame_id != config_.map_frame) {
      try {
        T_map_frame = toIsometry(tf_buffer_->lookupTransform(config_.map_frame, m.header.frame_id, m.header.stamp,
                                                             ros::Duration(0)).transform);
      } catch (const tf2::TransformException& e) {
        *why = e.what();
        return std::nullopt;
      }
    }
    // The covariance's axes turn with the frame: positions and rotations alike.
    Matrix6d G = Matrix6d::Zero();
    G.topLeftCorner<3, 3>() = G.bottomRightCorner<3, 3>() = T_map_frame.linear();
    const Matrix6d covariance = G * toMatrix6(m.pose.covariance) * G.transpose();
    return std::make_pair(T_map_frame * T_frame_base, covariance);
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
    IcpMeasurement icp;
    icp.increment = incrementFromIsometry(toIsometry(msg->increment));
    icp.converged = msg->converged;
    icp.inlier_ratio = msg->inlier_ratio;
    icp.fitness = msg->fitness;
    icp.has_covariance = true;
    icp.covariance = toMatrix6(msg->covariance);
    icp.has_information = true;
    icp.information = toMatrix6(msg->information);
    const CorrectionStep step = corrector_->correct(msg->previous_stamp.toSec(), msg->header.stamp.toSec(), icp,
                                                    [this](double t) { return odomPose(ros::Time(t)); });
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
                            describe(model_logged_).c_str());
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

    auto out = boost::make_shared<IncrementFusion>();
    out->header = msg->header;
    out->previous_stamp = msg->previous_stamp;
    out->encoder_increment = toTransformMsg(isometryFromIncrement(step.predicted_increment));
    out->icp_increment = msg->increment;
    out->fused_increment = toTransformMsg(isometryFromIncrement(fused.increment));
    out->motion = motionTypeName(fused.motion);
    out->icp_converged = msg->converged;
    out->icp_used = fused.icp_used;
    out->rejection = fused.rejection;
    out->mahalanobis2 = fused.mahalanobis2;
    out->constrained_directions = fused.constrained_directions;
    out->encoders_suspect = fused.encoders_suspect;
    fusion_pub_.publish(out);
  }

  // Fallback: ICP increments stopped arriving, or all were rejected: the encoders carry the pose.
  void diagnose(diagnostic_updater::DiagnosticStatusWrapper& s) {
    std::lock_guard<std::mutex> lock(mutex_);
    const ros::Time now = ros::Time::now();
    const auto age = [&](const ros::Time& t) { return t.isZero() ? -1.0 : (now - t).toSec(); };
    const double since_fused = age(stats_.last_fused), since_increment = age(stats_.last_increment);
    using diagnostic_msgs::DiagnosticStatus;
    if (stats_.last_increment.isZero())
      s.summary(DiagnosticStatus::WARN, "no ICP increments yet: encoders only (map -> odom held)");
    else if (since_increment > config_.fallback_after)
      s.summaryf(DiagnosticStatus::WARN, "no ICP increment for %.1f s: encoders only (fallback)", since_increment);
    else if (stats_.last_fused.isZero() || since_fused > config_.fallback_after)
      s.summary(DiagnosticStatus::WARN, "ICP increments rejected: encoders only (fallback): " + stats_.last_rejection);
    else if (!stats_.last_encoders_suspect.isZero() && age(stats_.last_encoders_suspect) <= config_.fallback_after)
      s.summary(DiagnosticStatus::WARN, "encoder fault suspected (they disagree with every good registration): "
                                        "ICP corrects them");
    else if (stats_.restarts > reported_restarts_)
      s.summary(DiagnosticStatus::WARN, "time went back (a looping bag?): the correction started over");
    else s.summary(DiagnosticStatus::OK, "correcting with ICP");
    reported_restarts_ = stats_.restarts;
    s.add("fallback to encoders", stats_.last_fused.isZero() || since_fused > config_.fallback_after);
    s.add("increments fused", stats_.fused);
    s.add("increments rejected", stats_.rejected);
    s.add("increments with the encoders suspect", stats_.encoders_suspect);
    s.add("restarts (time went back)", stats_.restarts);
    s.add("initial poses applied", stats_.initial_poses);
    s.add("last fused increment age [s]", since_fused);
    s.add("last rejection", stats_.last_rejection);
    s.add("last Mahalanobis distance^2", stats_.last_mahalanobis2);
    s.add("map -> odom published age [s]", age(last_publish_));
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
    Eigen::Isometry3d T_odom_base = Eigen::Isometry3d::Identity();
    const auto& p = odom->pose.pose;
    T_odom_base.translation() = Eigen::Vector3d(p.position.x, p.position.y, p.position.z);
    T_odom_base.linear() = Eigen::Quaterniond(p.orientation.w, p.orientation.x, p.orientation.y, p.orientation.z)
                               .normalized().toRotationMatrix();
    const Eigen::Isometry3d T_map_base = map_to_odom * T_odom_base;
    auto out = boost::make_shared<nav_msgs::Odometry>(*odom);
    out->header.frame_id = config_.map_frame;
    const geometry_msgs::Transform t = toTransformMsg(T_map_base);
    out->pose.pose.position.x = t.translation.x;
    out->pose.pose.position.y = t.translation.y;
    out->pose.pose.position.z = t.translation.z;
    out->pose.pose.orientation = t.rotation;
    toArray36(correction_covariance, out->pose.covariance);
    corrected_pub_.publish(out);
  }

  EkfCorrectionNodeConfig config_;
  std::mutex mutex_;
  std::unique_ptr<OdometryCorrector> corrector_;
  ros::Time last_publish_, last_sent_stamp_, last_odom_stamp_;
  struct Stats {
    size_t fused = 0, rejected = 0, restarts = 0, initial_poses = 0;
    ros::Time last_fused, last_increment;
    std::string last_rejection, last_learning_refusal;
    size_t encoders_suspect = 0;
    ros::Time last_encoders_suspect;
    double last_mahalanobis2 = 0.0;
  } stats_;
  size_t reported_restarts_ = 0;
  EncoderCalibration model_logged_;  // the learned geometry last logged  // stats_.restarts at the last diagnostics report
  std::unique_ptr<NodeletDiagnostics> diagnostics_;
  std::unique_ptr<tf2_ros::Buffer> tf_buffer_;
  std::unique_ptr<tf2_ros::TransformListener> tf_listener_;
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
