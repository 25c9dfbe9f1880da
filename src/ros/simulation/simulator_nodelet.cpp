// The simulated wheelchair lab: physics, wheel encoders, two Kinects, motion capture, /clock.
// It stands in for the real platform so that every estimate can be measured against truth.
// Faults are injected on a schedule (`faults`: "type:start:duration", FaultInjector) or by the
// set_*_dropout services. The core does the deciding (SimulationScheduler: what is due at a
// physics step; FaultInjector: what the faults do; LockstepGate: waiting for the consumers);
// this nodelet wires it to ROS and runs the loop on a thread of its own.
#include <geometry_msgs/Twist.h>
#include <nodelet/nodelet.h>
#include <pluginlib/class_list_macros.hpp>
#include <ros/ros.h>
#include <rosgraph_msgs/Clock.h>
#include <std_srvs/SetBool.h>
#include <tf2_eigen/tf2_eigen.h>
#include <tf2_ros/static_transform_broadcaster.h>
#include <tf2_ros/transform_broadcaster.h>

#include <algorithm>
#include <atomic>
#include <chrono>
#include <memory>
#include <mutex>
#include <string>
#include <thread>

#include "wheelchair_nav/ros/common/package_directory.hpp"
#include "wheelchair_nav/ros/common/guarded_callback.hpp"
#include "wheelchair_nav/ros/common/param_reader.hpp"
#include "wheelchair_nav/ros/simulation/ground_truth_publisher.hpp"
#include "wheelchair_nav/ros/simulation/lockstep_followers.hpp"
#include "wheelchair_nav/ros/simulation/simulated_depth_camera.hpp"
#include "wheelchair_nav/ros/simulation/simulated_encoder_publisher.hpp"
#include "wheelchair_nav/simulation/fault_injector.hpp"
#include "wheelchair_nav/simulation/sensor_clock.hpp"
#include "wheelchair_nav/simulation/simulated_wheelchair.hpp"
#include "wheelchair_nav/simulation/simulation_scheduler.hpp"
#include "wheelchair_nav/simulation/simulator_config_reader.hpp"
#include "wheelchair_nav/simulation/triangle_mesh.hpp"
#include "wheelchair_nav/simulation/world.hpp"

namespace wheelchair_nav {
namespace {

/// A sample taken now as a driver on `clock` stamps it: the clock runs on physics time (an
/// injected clock jump, t - t_physics, goes on top); arrival in physics time. Exactly t by default.
SensorClock::Sample driverSample(SensorClock& clock, double t_physics, double t) {
  SensorClock::Sample s = clock.sample(t_physics);
  s.stamp = clock.params().exact() ? t : s.stamp + (t - t_physics);
  return s;
}

}  // namespace

class SimulatorNodelet : public nodelet::Nodelet {
 public:
  ~SimulatorNodelet() override {
    running_ = false;
    if (thread_.joinable()) thread_.join();
  }

 private:
  // Threads: run() (the simulation) owns everything below but the command (command_mutex_),
  // the two service flags (atomics) and the lockstep stamps (LockstepGate's own lock), which
  // the nodelet's callbacks set.
  struct Camera {
    std::unique_ptr<SimulatedDepthCamera> camera;
    std::vector<geometry_msgs::TransformStamped> extrinsics_on_tf;  // sent with each frame
    SensorClock clock;  // its driver's stamps (camera_latency, ...)
  };

  void onInit() override {
    ros::NodeHandle& nh = getNodeHandle();
    try {
      config_ = readSimulatorConfig(ParamReader(getPrivateNodeHandle()), packageDirectory());
      world_ = loadWorldYaml(config_.world_file);
    } catch (const std::exception& e) {
      NODELET_FATAL("simulator: %s", e.what());
      throw;
    }
    const Pose2D start{world_.start_pose.x(), world_.start_pose.y(), world_.start_pose.z()};
    chair_ = std::make_unique<SimulatedWheelchair>(config_.platform, start, config_.seed);
    faults_ = std::make_unique<FaultInjector>(config_.faults, SimulationScheduler::kStartTime, config_.glitch_time,
                                              config_.glitch_ticks);
    encoder_clock_ = SensorClock(config_.encoder_clock, config_.seed * 1000 + 999);

    clock_pub_ = nh.advertise<rosgraph_msgs::Clock>("/clock", 10);
    encoders_ = std::make_unique<SimulatedEncoderPublisher>(nh, config_);
    truth_ = std::make_unique<GroundTruthPublisher>(nh, config_);
    cmd_sub_ = callbacks_.subscribe(nh, "cmd_vel", 10, &SimulatorNodelet::onCommand, this);
    // Fault injection: the encoders fall silent (a loose cable) until called with false.
    dropout_srv_ = advertiseFaultSwitch("set_encoder_dropout", encoders_silent_, "encoders silent", "encoders publishing");
    // ... or stamp their readings 5 s ahead (a driver's clock off; encoder_future_stamp on demand).
    future_stamp_srv_ = advertiseFaultSwitch("set_encoder_future_stamp", encoders_ahead_,
                                             "encoder readings stamped 5 s ahead", "encoder readings on time");
    // ... and the Kinects lose depth (all pixels without a return) until called with false.
    depth_dropout_srv_ = advertiseFaultSwitch("set_depth_dropout", depth_lost_, "depth lost", "depth back");

    std::vector<geometry_msgs::TransformStamped> map_transform;
    if (!config_.map_frame.empty()) {
      Eigen::Isometry3d T_mocap_map = Eigen::Isometry3d::Identity();
      T_mocap_map.translation() << start.x, start.y, 0.0;
      T_mocap_map.linear() = Eigen::AngleAxisd(start.yaw, Eigen::Vector3d::UnitZ()).toRotationMatrix();
      geometry_msgs::TransformStamped tf = tf2::eigenToTransform(T_mocap_map);
      tf.header.frame_id = config_.mocap_frame;
      tf.child_frame_id = config_.map_frame;
      map_transform.push_back(tf);
    }
    std::vector<geometry_msgs::TransformStamped> camera_extrinsics;  // on tf_static
    if (config_.cameras_enabled) {
      const TriangleMesh mesh = triangulateWorld(world_);
      uint64_t camera_seed = config_.seed * 1000;
      for (const CameraMount& mount : config_.platform.cameras) {
        const CameraMount* told = config_.chair.camera(mount.name);  // present: readSimulatorConfig checked
        ++camera_seed;
        Camera cam{std::make_unique<SimulatedDepthCamera>(nh, mesh, mount, *told, config_.base_frame, camera_seed), {},
                   SensorClock(config_.camera_clock, camera_seed)};
        if (const std::string difference = cam.camera->mountDifference(); !difference.empty())
          NODELET_INFO("simulator: %s", difference.c_str());
        auto& extrinsics = config_.extrinsicsOnTf(mount.name) ? cam.extrinsics_on_tf : camera_extrinsics;
        for (const auto& tf : cam.camera->extrinsics(ros::Time(0))) extrinsics.push_back(tf);
        cameras_.push_back(std::move(cam));
      }
    }
    if (config_.lockstep)
      lockstep_ = std::make_unique<LockstepFollowers>(
          nh, config_.lockstep_topics, [this](const std::string& topic, const std::string& type) {
            NODELET_ERROR("simulator: lockstep topic %s (%s) has no header: it cannot pace the simulation",
                          topic.c_str(), type.c_str());
          });
    // Extrinsics as a real robot's URDF would give them (static, latched); with an
    // extrinsic_late fault only mocap -> map now: the camera extrinsics come when it ends.
    static_broadcaster_ = std::make_unique<tf2_ros::StaticTransformBroadcaster>();
    if (!config_.extrinsics_on_tf.empty()) broadcaster_ = std::make_unique<tf2_ros::TransformBroadcaster>();
    static_transforms_ = map_transform;
    static_transforms_.insert(static_transforms_.end(), camera_extrinsics.begin(), camera_extrinsics.end());
    const auto& now = faults_->extrinsicsWithheld() ? map_transform : static_transforms_;
    if (!now.empty()) static_broadcaster_->sendTransform(now);
    for (const Fault& f : config_.faults.faults())
      NODELET_WARN("simulator: fault scheduled: %s at %.1f s for %.1f s", toString(f.type), f.start, f.duration);

    NODELET_INFO("simulator: world '%s' (%zu boxes, %zu cylinders), seed %lu, rate %.2f, %zu cameras",
                 world_.name.c_str(), world_.boxes.size(), world_.cylinders.size(),
                 static_cast<unsigned long>(config_.seed), config_.real_time_factor, cameras_.size());
    running_ = true;
    thread_ = std::thread(&SimulatorNodelet::run, this);
  }

  /// A fault switch, the private service `name` (std_srvs/SetBool): `flag` follows the calls,
  /// and the reply and the log say what it now is (`on` or `off`).
  ros::ServiceServer advertiseFaultSwitch(const std::string& name, std::atomic<bool>& flag, const std::string& on,
                                          const std::string& off) {
    const boost::function<bool(std_srvs::SetBool::Request&, std_srvs::SetBool::Response&)> callback = callbacks_.wrap(
        name, [this, &flag, on, off](std_srvs::SetBool::Request& req, std_srvs::SetBool::Response& res) {
          flag = req.data;
          res.success = true;
          res.message = req.data ? on : off;
          NODELET_WARN("simulator: fault injection: %s", res.message.c_str());
          return true;
        });
    return getPrivateNodeHandle().advertiseService(name, callback);
  }

  void onCommand(const geometry_msgs::Twist::ConstPtr& msg) {
    std::lock_guard<std::mutex> lock(command_mutex_);
    pending_command_ = *msg;
    has_pending_command_ = true;
  }

  // The simulation loop: fixed physics steps; each sensor fires on its own period.
  void run() {
    const SimulationScheduler schedule(config_.rates);
    const double dt = schedule.dt();
    const double t0 = SimulationScheduler::kStartTime;
    auto wall_start = std::chrono::steady_clock::now();
    double last_frame_t = -1.0;
    for (int64_t step = 0; running_ && ros::ok(); ++step) {
      const double t_physics = schedule.physicsTime(step);
      const double since_start = t_physics - t0;
      const FaultInjector::StepEvents events = faults_->beginStep(t_physics, since_start);
      if (events.clock_jumped_back)
        NODELET_WARN("simulator: fault injection: clock jumps back to %.3f s", t_physics + faults_->clockOffset());
      if (events.pause_wall_s > 0.0) {
        NODELET_WARN("simulator: fault injection: simulation paused for %.1f s (wall)", events.pause_wall_s);
        const std::chrono::duration<double> pause(events.pause_wall_s);
        std::this_thread::sleep_for(pause);
        wall_start += std::chrono::duration_cast<std::chrono::steady_clock::duration>(pause);
      }
      if (events.release_extrinsics) {
        NODELET_WARN("simulator: fault injection: camera extrinsics published now (%.1f s)", since_start);
        static_broadcaster_->sendTransform(static_transforms_);
      }
      // Physics runs on t_physics; everything published carries t (the injected clock).
      const double t = t_physics + faults_->clockOffset();
      {
        std::lock_guard<std::mutex> lock(command_mutex_);
        if (has_pending_command_) {
          chair_->command(t_physics, pending_command_.linear.x, pending_command_.angular.z);
          has_pending_command_ = false;
        }
      }
      if (step > 0) chair_->step(t_physics - dt, dt);
      const ros::Time stamp(t);
      const SimulationScheduler::Due due =
          schedule.due(step, faults_->schedule().active(FaultType::kDepthBurst, since_start));
      if (due.clock) {
        rosgraph_msgs::Clock clock;
        clock.clock = stamp;
        clock_pub_.publish(clock);
      }
      faults_->trackLeftWheel(chair_->leftTicks(), since_start);
      if (due.encoders && !encoders_silent_ && !faults_->encodersDropped(since_start)) {
        const double encoder_stamp = driverSample(encoder_clock_, t_physics, t).stamp;  // t unless encoder_jitter
        const SimulatedEncoderReading reading = faults_->encoderReading(
            encoder_stamp, chair_->leftTicks(), chair_->rightTicks(), t_physics, since_start, encoders_ahead_);
        encoders_->publishJointStates(reading);
        if (config_.publish_wheel_encoders) encoders_->publishCounters(faults_->encoderSendOrder(reading, since_start));
      }
      if (due.ground_truth)
        truth_->publish(stamp, chair_->truePose(), chair_->linearVelocity(), chair_->angularVelocity());
      for (Camera& cam : cameras_) cam.camera->release(t_physics);  // the frames that arrive now (latency)
      if (due.camera && !cameras_.empty()) {
        // Pipelined: the consumers of the previous frame need the encoder readings that follow
        // it (odometry at the frame's stamp), so wait for them one frame later (with a latency:
        // for the last frame that has arrived).
        const double awaited_t = config_.camera_clock.exact() ? last_frame_t : lastSentFrameStamp();
        if (lockstep_ && awaited_t >= 0.0 && !lockstep_->waitFor(awaited_t, config_.lockstep_timeout))
          NODELET_WARN_THROTTLE(5.0, "simulator: lockstep consumers did not process the frame at %.3f s within %.1f s; going on",
                                awaited_t, config_.lockstep_timeout);
        for (Camera& cam : cameras_) {
          // Exposed now; the driver stamps it on arrival (exactly now by default), or it is lost.
          const SensorClock::Sample frame = driverSample(cam.clock, t_physics, t);
          if (!frame.delivered) continue;
          const ros::Time frame_stamp(frame.stamp);
          // Before the image, with its stamp: as a driver sends its frames' transforms.
          if (!cam.extrinsics_on_tf.empty() && !faults_->extrinsicsWithheld()) {
            for (auto& tf : cam.extrinsics_on_tf) tf.header.stamp = frame_stamp;
            broadcaster_->sendTransform(cam.extrinsics_on_tf);
          }
          cam.camera->publish(frame_stamp, chair_->truePose(), *faults_, since_start, depth_lost_, t_physics,
                              frame.arrival);
        }
        last_frame_t = t;
      }
      if (config_.real_time_factor > 0.0)
        std::this_thread::sleep_until(wall_start + std::chrono::duration<double>(
                                                       schedule.wallDeadline(step, config_.real_time_factor)));
    }
  }

  /// The latest stamp of a frame that has arrived (been published), over the cameras; -1: none yet.
  double lastSentFrameStamp() const {
    double latest = -1.0;
    for (const Camera& cam : cameras_) latest = std::max(latest, cam.camera->lastSentStamp());
    return latest;
  }

  SimulatorConfig config_;
  CallbackGuard callbacks_{"simulator"};
  World world_;
  std::unique_ptr<SimulatedWheelchair> chair_;
  std::unique_ptr<FaultInjector> faults_;
  SensorClock encoder_clock_{SensorClockParams{}, 0};  // the encoders' driver (encoder_jitter)
  std::vector<Camera> cameras_;
  std::unique_ptr<SimulatedEncoderPublisher> encoders_;
  std::unique_ptr<GroundTruthPublisher> truth_;
  std::unique_ptr<LockstepFollowers> lockstep_;
  ros::Publisher clock_pub_;
  ros::Subscriber cmd_sub_;
  ros::ServiceServer dropout_srv_, future_stamp_srv_, depth_dropout_srv_;
  std::atomic<bool> depth_lost_{false};
  std::atomic<bool> encoders_silent_{false}, encoders_ahead_{false};
  std::unique_ptr<tf2_ros::StaticTransformBroadcaster> static_broadcaster_;
  std::unique_ptr<tf2_ros::TransformBroadcaster> broadcaster_;  // extrinsics_on_tf
  std::vector<geometry_msgs::TransformStamped> static_transforms_;  // mocap -> map, the camera extrinsics
  std::mutex command_mutex_;
  geometry_msgs::Twist pending_command_;
  bool has_pending_command_ = false;
  std::atomic<bool> running_{false};
  std::thread thread_;
};

}  // namespace wheelchair_nav

PLUGINLIB_EXPORT_CLASS(wheelchair_nav::SimulatorNodelet, nodelet::Nodelet)
