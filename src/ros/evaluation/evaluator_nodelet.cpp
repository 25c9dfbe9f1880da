// Records estimates (nav_msgs/Odometry topics) and the motion-capture ground truth by stamp,
// and on `~finish` evaluates each estimate against the truth: JSON figures, TUM trajectories,
// error-vs-distance CSV (the paper's Figs. 6 and 7 are plotted from those), and a latched
// TrajectoryErrors message per estimate on `evaluation/<name>`. With ~finish_on_shutdown it also
// evaluates when it is unloaded (replay.launch: the bag ended), unless ~finish already ran.
#include <nav_msgs/Odometry.h>
#include <sensor_msgs/PointCloud2.h>
#include <nodelet/nodelet.h>
#include <pluginlib/class_list_macros.hpp>
#include <ros/ros.h>
#include <std_srvs/Trigger.h>
#include <tf2/utils.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <map>
#include <mutex>
#include <sstream>

#include "wheelchair_nav/common/atomic_file.hpp"
#include "wheelchair_nav/common/same_named_members.hpp"
#include "wheelchair_nav/IcpIncrement.h"
#include "wheelchair_nav/IncrementFusion.h"
#include "wheelchair_nav/TrajectoryEvaluation.h"
#include "wheelchair_nav/common/percentile.hpp"
#include "wheelchair_nav/evaluation/trajectory_metrics.hpp"
#include "wheelchair_nav/evaluation/tum_io.hpp"
#include "wheelchair_nav/evaluation/evaluator_config_reader.hpp"
#include "wheelchair_nav/ros/common/guarded_callback.hpp"
#include "wheelchair_nav/ros/common/param_reader.hpp"

namespace wheelchair_nav {

/// Counts of the ICP-updated pipeline over a run.
struct PipelineStats {
  int frames_received = 0, frames_registered = 0, frames_rejected = 0, frames_fused = 0;
  std::vector<double> icp_ms;
  // NIS per constrained direction of the fused increments (mahalanobis2 / constrained_directions):
  // its sum and count over those with a finite mahalanobis2 (about 1 when the covariances fit).
  double nis_per_dof_sum = 0.0;
  int nis_count = 0;
};

class EvaluatorNodelet : public nodelet::Nodelet {
 public:
  ~EvaluatorNodelet() override {
    if (!config_.finish_on_shutdown) return;
    std::lock_guard<std::mutex> lock(mutex_);
    if (finished_) return;
    std::string message;
    // No messages: the node is going down. The files are what a replay leaves behind.
    if (evaluate(false, message)) NODELET_INFO("evaluator (at shutdown): %s", message.c_str());
  }

 private:
  struct Recording {
    std::string name;
    ros::Subscriber sub;
    ros::Publisher result_pub;
    std::vector<StampedPose2D> poses;
    size_t nonfinite = 0;  // poses with NaN or inf: counted, not evaluated
  };

  void onInit() override {
    ros::NodeHandle& nh = getNodeHandle();
    config_ = readConfigOrFail(getPrivateNodeHandle(), "evaluator", &readEvaluatorConfig<ParamReader>);
    truth_sub_ = nh.subscribe<nav_msgs::Odometry>(config_.ground_truth_topic, 500,
                                                  callbacks_.wrap("ground truth", [this](const nav_msgs::Odometry::ConstPtr& m) { record(m, truth_); }));
    // The subscriptions' callbacks may run before this loop ends, and record() walks recordings_.
    std::unique_lock<std::mutex> recordings_lock(mutex_);
    for (const auto& [name, topic, frame] : config_.estimates) {
      auto rec = std::make_unique<Recording>();
      rec->name = name;
      Recording* raw = rec.get();
      rec->sub = nh.subscribe<nav_msgs::Odometry>(topic, 500, callbacks_.wrap(topic, [this, raw](const nav_msgs::Odometry::ConstPtr& m) {
        record(m, raw->poses, &raw->nonfinite);
      }));
      rec->result_pub = nh.advertise<TrajectoryEvaluation>("evaluation/" + name, 1, true);
      recordings_.push_back(std::move(rec));
    }
    recordings_lock.unlock();
    if (!config_.cloud_topic.empty())
      cloud_sub_ = nh.subscribe<sensor_msgs::PointCloud2>(config_.cloud_topic, 5, callbacks_.wrap("cloud", [this](const sensor_msgs::PointCloud2::ConstPtr&) {
        std::lock_guard<std::mutex> lock(mutex_);
        ++stats_.frames_received;
      }));
    if (!config_.icp_increment_topic.empty())
      icp_sub_ = nh.subscribe<IcpIncrement>(config_.icp_increment_topic, 50, callbacks_.wrap("icp increment", [this](const IcpIncrement::ConstPtr& m) {
        std::lock_guard<std::mutex> lock(mutex_);
        if (m->converged) ++stats_.frames_registered;
        stats_.icp_ms.push_back(m->processing_ms);
      }));
    if (!config_.fusion_topic.empty())
      fusion_sub_ = nh.subscribe<IncrementFusion>(config_.fusion_topic, 50, callbacks_.wrap("fusion", [this](const IncrementFusion::ConstPtr& m) {
        std::lock_guard<std::mutex> lock(mutex_);
        ++(m->icp_used ? stats_.frames_fused : stats_.frames_rejected);
        if (m->icp_used && std::isfinite(m->mahalanobis2) && m->constrained_directions > 0) {
          stats_.nis_per_dof_sum += m->mahalanobis2 / m->constrained_directions;
          ++stats_.nis_count;
        }
      }));
    finish_srv_ = callbacks_.service(getPrivateNodeHandle(), "finish", &EvaluatorNodelet::onFinish, this);
    NODELET_INFO("evaluator: %zu estimates against %s", recordings_.size(), config_.ground_truth_topic.c_str());
  }

  void record(const nav_msgs::Odometry::ConstPtr& msg, std::vector<StampedPose2D>& into, size_t* nonfinite = nullptr) {
    std::lock_guard<std::mutex> lock(mutex_);
    const double t = msg->header.stamp.toSec();
    const auto& q = msg->pose.pose;
    if (!std::isfinite(q.position.x) || !std::isfinite(q.position.y) || !std::isfinite(q.orientation.z) ||
        !std::isfinite(q.orientation.w)) {
      if (nonfinite) ++*nonfinite;
      NODELET_ERROR_THROTTLE(1.0, "evaluator: a non-finite pose at %.3f", t);
      return;
    }
    if (!into.empty() && t < into.back().t) {
      NODELET_WARN_THROTTLE(1.0, "evaluator: time jumped back by %.3f s: restarting the recording", into.back().t - t);
      truth_.clear();
      for (auto& rec : recordings_) rec->poses.clear();
      stats_ = PipelineStats{};
      finished_ = false;
    }
    if (!into.empty() && t == into.back().t) return;
    const auto& p = msg->pose.pose;
    into.push_back({t, Pose2D{p.position.x, p.position.y, tf2::getYaw(p.orientation)}});
  }

  bool onFinish(std_srvs::Trigger::Request&, std_srvs::Trigger::Response& res) {
    std::lock_guard<std::mutex> lock(mutex_);
    res.success = evaluate(true, res.message);
    return true;
  }

  /// Evaluates every estimate, writes the files, publishes the results if `publish`; false and
  /// the reason in `message` when the files cannot be written. Caller holds the mutex.
  bool evaluate(bool publish, std::string& message) {
    std::ostringstream json;
    json << "{\n  \"experiment\": " << config_.metadata_json;
    bool first_figures = true;
    std::ostringstream summary;
    const bool files = !config_.output_dir.empty();
    try {
      if (files) {
        std::filesystem::create_directories(config_.output_dir);
        writeTumTrajectory(config_.output_dir + "/" + config_.prefix + "_truth.tum", truth_);
      }
      for (auto& rec : recordings_) {
        const Evaluation eval = evaluateTrajectory(truth_, rec->poses, config_.rpe_segment_m);
        const TrajectoryErrors& e = eval.errors;
        if (first_figures) {
          json << ",\n  \"distance_m\": " << e.distance_m << ",\n  \"rotation_deg\": " << e.rotation_deg;
          first_figures = false;
        }
        json << ",\n  \"" << rec->name << "\": " << trajectoryErrorsToJson(e, 2);
        if (files) {
          const std::string base = config_.output_dir + "/" + config_.prefix + "_" + rec->name;
          writeTumTrajectory(base + ".tum", eval.aligned_estimate);
          writeErrorSeriesCsv(base + "_errors.csv", eval.series);
        }
        if (publish) rec->result_pub.publish(toMessage(rec->name, e));
        summary << rec->name << ": " << e.final_pos_err_m << " m (" << e.pos_err_pct << " %), "
                << e.heading_err_deg << " deg (" << e.heading_err_pct << " %); ";
      }
      json << ",\n  \"nonfinite_samples\": {";
      for (size_t i = 0; i < recordings_.size(); ++i)
        json << (i ? ", " : "") << "\"" << recordings_[i]->name << "\": " << recordings_[i]->nonfinite;
      json << "}";
      json << statsJson();
      json << "\n}\n";
      const std::string json_path =
          !config_.json_path.empty() ? config_.json_path : (files ? config_.output_dir + "/" + config_.prefix + ".json" : "");
      if (!json_path.empty()) writeFileAtomically(json_path, json.str());  // FileSaveError saying why
    } catch (const std::exception& e) {
      message = e.what();
      NODELET_ERROR("evaluator: %s", e.what());
      return false;
    }
    finished_ = true;
    message = summary.str();
    if (publish) NODELET_INFO("evaluator: %s", message.c_str());
    return true;
  }

  // JSON members for the pipeline statistics that were recorded (caller holds the mutex).
  std::string statsJson() const {
    std::ostringstream out;
    if (!config_.cloud_topic.empty()) out << ",\n  \"frames_received\": " << stats_.frames_received;
    if (!config_.icp_increment_topic.empty()) {
      out << ",\n  \"frames_registered\": " << stats_.frames_registered;
      // No results: 0 rather than NaN, which JSON cannot hold.
      const auto ms = [&](double q) { return stats_.icp_ms.empty() ? 0.0 : percentile(stats_.icp_ms, q); };
      out << ",\n  \"icp\": {\"ms_p50\": " << ms(0.5) << ", \"ms_p95\": " << ms(0.95)
          << ", \"results\": " << stats_.icp_ms.size() << "}";
    }
    // Ratios without a denominator are null (JSON has no NaN).
    if (!config_.cloud_topic.empty() && !config_.icp_increment_topic.empty()) {
      out << ",\n  \"frames_ratio\": ";
      if (stats_.frames_received > 0)
        out << static_cast<double>(stats_.frames_registered) / stats_.frames_received;
      else
        out << "null";
    }
    if (!config_.fusion_topic.empty()) {
      out << ",\n  \"frames_rejected\": " << stats_.frames_rejected << ",\n  \"frames_fused\": " << stats_.frames_fused;
      out << ",\n  \"nis_per_dof\": ";
      if (stats_.nis_count > 0)
        out << stats_.nis_per_dof_sum / stats_.nis_count;
      else
        out << "null";
    }
    return out.str();
  }

  static TrajectoryEvaluation toMessage(const std::string& name, const TrajectoryErrors& e) {
    TrajectoryEvaluation m;
    m.header.stamp = ros::Time::now();
    m.estimate = name;
    WHEELCHAIR_NAV_COPY_SAME_NAMED(e, m, distance_m, rotation_deg, final_pos_err_m, pos_err_pct, max_pos_err_m,
                                   heading_err_deg, heading_err_pct, max_heading_err_deg, ate_rmse_m, rpe_trans_per_m,
                                   rpe_rot_deg_per_m, samples);
    return m;
  }

  EvaluatorConfig config_;
  CallbackGuard callbacks_{"evaluator"};
  std::mutex mutex_;
  std::vector<StampedPose2D> truth_;
  std::vector<std::unique_ptr<Recording>> recordings_;
  PipelineStats stats_;
  bool finished_ = false;
  ros::Subscriber truth_sub_, cloud_sub_, icp_sub_, fusion_sub_;
  ros::ServiceServer finish_srv_;
};

}  // namespace wheelchair_nav

PLUGINLIB_EXPORT_CLASS(wheelchair_nav::EvaluatorNodelet, nodelet::Nodelet)
