// The simulated wheelchair lab: physics, wheel encoders, two Kinects, motion capture, /clock.
// It stands in for the real platform so that every estimate can be measured against truth.
// Faults are injected on a schedule (`faults`: "type:start:duration", FaultSchedule) or by the
// set_*_dropout services.
#include <geometry_msgs/TransformStamped.h>
#include <geometry_msgs/Twist.h>
#include <nav_msgs/Odometry.h>
#include <nodelet/nodelet.h>
#include <pluginlib/class_list_macros.hpp>
#include <ros/ros.h>
#include <rosgraph_msgs/Clock.h>
#include <sensor_msgs/CameraInfo.h>
#include <sensor_msgs/Image.h>
#include <sensor_msgs/JointState.h>
#include <sensor_msgs/image_encodings.h>
#include <std_srvs/SetBool.h>
#include <tf2/LinearMath/Quaternion.h>
#include <tf2_eigen/tf2_eigen.h>
#include <tf2_ros/static_transform_broadcaster.h>
#include <tf2_ros/transform_broadcaster.h>
#include <topic_tools/shape_shifter.h>

#include <algorithm>
#include <atomic>
#include <chrono>
#include <condition_variable>
#include <cstring>
#include <limits>
#include <memory>
#include <mutex>
#include <random>
#include <sstream>
#include <thread>

#include "wheelchair_nav/WheelEncoders.h"
#include "wheelchair_nav/common/chair_profile.hpp"
#include "wheelchair_nav/simulation/fault_schedule.hpp"
#include "wheelchair_nav/simulation/simulated_kinect.hpp"
#include "wheelchair_nav/simulation/simulated_wheelchair.hpp"
#include "wheelchair_nav/localization/encoder/tick_counter.hpp"
#include "wheelchair_nav/simulation/triangle_mesh.hpp"
#include "wheelchair_nav/simulation/world.hpp"
#include "wheelchair_nav/ros/common/package_directory.hpp"
#include "wheelchair_nav/ros/common/param_reader.hpp"

namespace wheelchair_nav {

struct SimulatorConfig {
  std::string world_file;
  uint64_t seed = 1;
  double real_time_factor = 1.0;  // 0: as fast as possible
  double physics_rate = 600.0;    // Hz; a common multiple of the sensor rates
  double encoder_rate = 100.0;
  double ground_truth_rate = 120.0;
  double camera_rate = 30.0;
  double clock_rate = 200.0;  // Hz of /clock messages: every subscriber wakes for each one
  bool cameras_enabled = true;
  int encoder_counter_bits = 32;
  int64_t encoder_initial_ticks = 0;  // counters start here (tests start them near a wrap)
  // encoder_output: wheel_encoders (counters), joint_states (the wheel angles in rad, as a
  // ros_control robot's joint_state_controller publishes them) or both.
  bool publish_wheel_encoders = true, publish_joint_states = false;
  std::string left_wheel_joint = "left_wheel_joint", right_wheel_joint = "right_wheel_joint";
  // Cameras whose mount (base -> link -> optical) goes on /tf with each of their frames, as some
  // drivers publish it, instead of on /tf_static.
  std::vector<std::string> extrinsics_on_tf;
  double glitch_time = -1.0;          // s of sim time; < 0: no injected glitch
  int64_t glitch_ticks = 100000;
  double mocap_position_noise = 0.0003;  // m
  double mocap_yaw_noise = 0.0005;       // rad
  std::string base_frame = "base_link";
  std::string mocap_frame = "mocap";
  std::string mocap_body_frame = "wheelchair";
  // The odometry's map frame sits at the start pose in the mocap frame: published (static) so
  // that rviz draws the truth with the estimates. Empty: not published.
  std::string map_frame = "map";
  std::string platform_file;
  PlatformModel platform;  // the truth: what the floor does and where the Kinects really are
  // The chair profile: what the chair's software is told. Its Kinect mounts are the extrinsics
  // published on tf_static (what a URDF on a real chair would give); they may differ from the
  // platform's, with which the Kinects are rendered.
  std::string chair_file;
  ChairProfile chair;
  // Lockstep: after each camera frame, wait (up to lockstep_timeout wall seconds) until every
  // topic in lockstep_topics has published a message stamped at or after that frame, so that an
  // offline run processes every frame however slow its consumers are.
  bool lockstep = false;
  std::vector<std::string> lockstep_topics;
  double lockstep_timeout = 1.0;
  FaultSchedule faults;
};

class SimulatorNodelet : public nodelet::Nodelet {
 public:
  ~SimulatorNodelet() override {
    running_ = false;
    if (thread_.joinable()) thread_.join();
  }

 private:
  struct CameraChannel {
    CameraMount mount;
    std::unique_ptr<SimulatedKinect> kinect;
    ros::Publisher image_pub, info_pub;
    std::vector<uint8_t> last_data;  // for the frozen-frame fault
    std::vector<geometry_msgs::TransformStamped> extrinsics_on_tf;  // sent with each frame (extrinsics_on_tf)
  };

  void onInit() override {
    ros::NodeHandle& nh = getNodeHandle();
    const ParamReader params(getPrivateNodeHandle());
    try {
      config_ = readConfig(params);
      world_ = loadWorldYaml(config_.world_file);
    } catch (const std::exception& e) {
      NODELET_FATAL("simulator: %s", e.what());
      throw;
    }
    chair_ = std::make_unique<SimulatedWheelchair>(
        config_.platform, Pose2D{world_.start_pose.x(), world_.start_pose.y(), world_.start_pose.z()},
        config_.seed);
    mocap_rng_.seed(config_.seed * 7919 + 13);

    clock_pub_ = nh.advertise<rosgraph_msgs::Clock>("/clock", 10);
    if (config_.publish_wheel_encoders) encoder_pub_ = nh.advertise<WheelEncoders>("wheel_encoders", 50);
    if (config_.publish_joint_states) joint_state_pub_ = nh.advertise<sensor_msgs::JointState>("joint_states", 50);
    truth_pub_ = nh.advertise<nav_msgs::Odometry>("ground_truth", 50);
    cmd_sub_ = nh.subscribe("cmd_vel", 10, &SimulatorNodelet::onCommand, this);
    // Fault injection: the encoders fall silent (a loose cable) until called with false.
    dropout_srv_ = getPrivateNodeHandle().advertiseService("set_encoder_dropout", &SimulatorNodelet::onEncoderDropout, this);
    // ... and the Kinects lose depth (all pixels without a return) until called with false.
    depth_dropout_srv_ = getPrivateNodeHandle().advertiseService("set_depth_dropout", &SimulatorNodelet::onDepthDropout, this);

    std::vector<geometry_msgs::TransformStamped> static_transforms;
    if (!config_.map_frame.empty()) {
      Eigen::Isometry3d T_mocap_map = Eigen::Isometry3d::Identity();
      T_mocap_map.translation() << world_.start_pose.x(), world_.start_pose.y(), 0.0;
      T_mocap_map.linear() = Eigen::AngleAxisd(world_.start_pose.z(), Eigen::Vector3d::UnitZ()).toRotationMatrix();
      static_transforms.push_back(toTransform(T_mocap_map, config_.mocap_frame, config_.map_frame, ros::Time(0)));
    }
    if (config_.cameras_enabled) {
      const TriangleMesh mesh = triangulateWorld(world_);
      uint64_t camera_seed = config_.seed * 1000;
      for (const CameraMount& mount : config_.platform.cameras) {
        CameraChannel ch;
        ch.mount = mount;
        ch.kinect = std::make_unique<SimulatedKinect>(mesh, mount.intrinsics, mount.noise, mount.T_base_link,
                                                      ++camera_seed);
        ch.image_pub = nh.advertise<sensor_msgs::Image>(mount.name + "/depth/image_raw", 2);
        ch.info_pub = nh.advertise<sensor_msgs::CameraInfo>(mount.name + "/depth/camera_info", 2);
        const CameraMount* told = config_.chair.camera(mount.name);  // present: readConfig checked
        logMountDifference(mount, *told);
        std::vector<geometry_msgs::TransformStamped>& extrinsics =
            isIn(mount.name, config_.extrinsics_on_tf) ? ch.extrinsics_on_tf : static_transforms;
        extrinsics.push_back(toTransform(told->T_base_link, config_.base_frame, mount.name + "_link", ros::Time(0)));
        extrinsics.push_back(
            toTransform(linkToOptical(), mount.name + "_link", mount.name + "_depth_optical_frame", ros::Time(0)));
        cameras_.push_back(std::move(ch));
      }
    }
    if (config_.lockstep) {
      for (const std::string& topic : config_.lockstep_topics) {
        auto follower = std::make_unique<LockstepFollower>();
        LockstepFollower* raw = follower.get();
        follower->sub = nh.subscribe<topic_tools::ShapeShifter>(
            topic, 10, [this, raw](const topic_tools::ShapeShifter::ConstPtr& m) { onLockstepMessage(*raw, *m); });
        follower->topic = topic;
        lockstep_.push_back(std::move(follower));
      }
    }
    // Extrinsics as a real robot's URDF would give them (static, latched).
    static_broadcaster_ = std::make_unique<tf2_ros::StaticTransformBroadcaster>();
    if (!config_.extrinsics_on_tf.empty()) broadcaster_ = std::make_unique<tf2_ros::TransformBroadcaster>();
    static_transforms_ = static_transforms;
    extrinsics_late_ = false;
    for (const Fault& f : config_.faults.faults())
      if (f.type == FaultType::kExtrinsicLate) extrinsics_late_ = true;
    if (extrinsics_late_) {
      // Only mocap -> map now: the camera extrinsics come when the fault ends.
      std::vector<geometry_msgs::TransformStamped> now;
      for (const auto& tf : static_transforms)
        if (tf.header.frame_id == config_.mocap_frame) now.push_back(tf);
      if (!now.empty()) static_broadcaster_->sendTransform(now);
    } else if (!static_transforms.empty()) {
      static_broadcaster_->sendTransform(static_transforms);
    }
    for (const Fault& f : config_.faults.faults())
      NODELET_WARN("simulator: fault scheduled: %s at %.1f s for %.1f s", toString(f.type), f.start, f.duration);

    NODELET_INFO("simulator: world '%s' (%zu boxes, %zu cylinders), seed %lu, rate %.2f, %zu cameras",
                 world_.name.c_str(), world_.boxes.size(), world_.cylinders.size(),
                 static_cast<unsigned long>(config_.seed), config_.real_time_factor, cameras_.size());
    running_ = true;
    thread_ = std::thread(&SimulatorNodelet::run, this);
  }

  static SimulatorConfig readConfig(const ParamReader& p) {
    SimulatorConfig c;
    const std::string package = packageDirectory();  // the default files' directory
    c.world_file = p.nonEmpty("world_file", package + "/worlds/mocap_lab.yaml");
    c.seed = static_cast<uint64_t>(p.get("seed", 1));
    c.real_time_factor = p.nonNegative("rate", 1.0);
    c.physics_rate = p.positive("physics_rate", 600.0);
    c.encoder_rate = p.positive("encoder_rate", 100.0);
    c.ground_truth_rate = p.positive("ground_truth_rate", 120.0);
    c.camera_rate = p.positive("camera_rate", 30.0);
    c.clock_rate = p.positive("clock_rate", 200.0);
    for (const auto& [name, rate] : {std::pair<const char*, double>{"encoder_rate", c.encoder_rate},
                                     {"ground_truth_rate", c.ground_truth_rate}, {"camera_rate", c.camera_rate},
                                     {"clock_rate", c.clock_rate}})
      if (rate > c.physics_rate) p.fail(name, "must not exceed physics_rate");
    c.cameras_enabled = p.get("cameras_enabled", true);
    c.encoder_counter_bits = p.get("encoder_counter_bits", 32);
    if (c.encoder_counter_bits < 8 || c.encoder_counter_bits > 32) p.fail("encoder_counter_bits", "must be in [8, 32]");
    c.encoder_initial_ticks = static_cast<int64_t>(p.get("encoder_initial_ticks", 0.0));
    const std::string output = p.get<std::string>("encoder_output", "wheel_encoders");
    if (output != "wheel_encoders" && output != "joint_states" && output != "both")
      p.fail("encoder_output", "must be wheel_encoders, joint_states or both, got '" + output + "'");
    c.publish_wheel_encoders = output != "joint_states";
    c.publish_joint_states = output != "wheel_encoders";
    c.left_wheel_joint = p.nonEmpty("left_wheel_joint", c.left_wheel_joint);
    c.right_wheel_joint = p.nonEmpty("right_wheel_joint", c.right_wheel_joint);
    if (c.left_wheel_joint == c.right_wheel_joint)
      p.fail("right_wheel_joint", "must differ from left_wheel_joint (both '" + c.left_wheel_joint + "')");
    c.glitch_time = p.get("glitch_time", -1.0);
    c.glitch_ticks = static_cast<int64_t>(p.get("glitch_ticks", 100000.0));
    c.mocap_position_noise = p.nonNegative("mocap_position_noise", c.mocap_position_noise);
    c.mocap_yaw_noise = p.nonNegative("mocap_yaw_noise", c.mocap_yaw_noise);
    c.lockstep = p.get("lockstep", false);
    c.lockstep_topics = p.get<std::vector<std::string>>("lockstep_topics", {});
    c.lockstep_timeout = p.positive("lockstep_timeout", c.lockstep_timeout);
    if (c.lockstep && c.lockstep_topics.empty()) p.fail("lockstep_topics", "must name at least one topic when lockstep is on");
    c.base_frame = p.nonEmpty("base_frame", c.base_frame);
    c.mocap_frame = p.nonEmpty("mocap_frame", c.mocap_frame);
    c.mocap_body_frame = p.nonEmpty("mocap_body_frame", c.mocap_body_frame);
    c.map_frame = p.get("map_frame", c.map_frame);
    ParamReader::requireUniqueFrames(
        {{"base_frame", c.base_frame}, {"mocap_frame", c.mocap_frame}, {"mocap_body_frame", c.mocap_body_frame}});
    if (c.map_frame == c.base_frame || c.map_frame == c.mocap_frame || c.map_frame == c.mocap_body_frame)
      p.fail("map_frame", "'" + c.map_frame + "' is the same frame as another *_frame parameter");
    c.platform_file = p.nonEmpty("platform_file", package + "/config/platform_paper.yaml");
    c.platform = loadPlatformYaml(c.platform_file);
    c.chair_file = p.nonEmpty("chair_file", package + "/config/chairs/paper.yaml");
    c.chair = loadChairProfile(c.chair_file);
    if (c.cameras_enabled)
      for (const CameraMount& mount : c.platform.cameras)
        if (!c.chair.camera(mount.name))
          p.fail("chair_file", "'" + c.chair_file + "' has no mount for the camera '" + mount.name +
                                   "' the platform renders (platform_file '" + c.platform_file + "')");
    c.extrinsics_on_tf = p.get<std::vector<std::string>>("extrinsics_on_tf", {});
    for (const std::string& name : c.extrinsics_on_tf) {
      bool rendered = false;
      for (const CameraMount& mount : c.platform.cameras) rendered = rendered || mount.name == name;
      if (!rendered || !c.cameras_enabled)
        p.fail("extrinsics_on_tf", "'" + name + "' is not a camera the simulator renders (cameras_enabled " +
                                       (c.cameras_enabled ? "true" : "false") + ", platform_file '" + c.platform_file + "')");
    }
    std::vector<Fault> faults;
    for (const std::string& spec : p.get<std::vector<std::string>>("faults", {})) {
      try {
        faults.push_back(parseFault(spec));
      } catch (const std::invalid_argument& e) {
        p.fail("faults", e.what());
      }
    }
    c.faults = FaultSchedule(std::move(faults));
    return c;
  }

  static bool isIn(const std::string& name, const std::vector<std::string>& names) {
    return std::find(names.begin(), names.end(), name) != names.end();
  }

  /// The extrinsics published are the chair profile's; say so when they are not the truth.
  void logMountDifference(const CameraMount& truth, const CameraMount& told) const {
    const Eigen::Isometry3d error = told.T_base_link.inverse() * truth.T_base_link;
    const double metres = error.translation().norm();
    const double degrees = Eigen::AngleAxisd(error.linear()).angle() * 180.0 / M_PI;
    if (metres > 1e-6 || degrees > 1e-4)
      NODELET_INFO("simulator: %s: the chair profile's mount (published on tf_static) is %.3f m / %.3f deg off the "
                   "platform's true one (rendered)", truth.name.c_str(), metres, degrees);
  }

  static geometry_msgs::TransformStamped toTransform(const Eigen::Isometry3d& T, const std::string& parent,
                                                     const std::string& child, const ros::Time& stamp) {
    geometry_msgs::TransformStamped msg = tf2::eigenToTransform(T);
    msg.header.frame_id = parent;
    msg.header.stamp = stamp;
    msg.child_frame_id = child;
    return msg;
  }

  struct LockstepFollower {
    std::string topic;
    ros::Subscriber sub;
    double last_stamp = -1.0;
    bool warned_no_header = false;
  };

  // The stamp of any message whose definition starts with a Header: its first 12 bytes on
  // the wire are seq, stamp.sec, stamp.nsec.
  void onLockstepMessage(LockstepFollower& follower, const topic_tools::ShapeShifter& msg) {
    std::istringstream definition(msg.getMessageDefinition());
    std::string line;
    while (std::getline(definition, line) && (line.empty() || line[0] == '#')) {
    }
    if (line.rfind("Header header", 0) != 0 || msg.size() < 12) {
      if (!follower.warned_no_header)
        NODELET_ERROR("simulator: lockstep topic %s (%s) has no header: it cannot pace the simulation",
                      follower.topic.c_str(), msg.getDataType().c_str());
      follower.warned_no_header = true;
      return;
    }
    std::vector<uint8_t> buffer(msg.size());
    ros::serialization::OStream stream(buffer.data(), buffer.size());
    msg.write(stream);
    uint32_t sec = 0, nsec = 0;
    std::memcpy(&sec, buffer.data() + 4, 4);
    std::memcpy(&nsec, buffer.data() + 8, 4);
    {
      std::lock_guard<std::mutex> lock(lockstep_mutex_);
      follower.last_stamp = std::max(follower.last_stamp, sec + 1e-9 * nsec);
    }
    lockstep_cv_.notify_all();
  }

  // Waits until every followed topic that has a publisher has caught up with `t`.
  void waitForConsumers(double t) {
    std::unique_lock<std::mutex> lock(lockstep_mutex_);
    const auto caught_up = [this, t] {
      for (const auto& f : lockstep_)
        if (f->sub.getNumPublishers() > 0 && f->last_stamp < t - 1e-6) return false;
      return true;
    };
    if (!lockstep_cv_.wait_for(lock, std::chrono::duration<double>(config_.lockstep_timeout), caught_up))
      NODELET_WARN_THROTTLE(5.0, "simulator: lockstep consumers did not process the frame at %.3f s within %.1f s; going on",
                            t, config_.lockstep_timeout);
  }

  bool onEncoderDropout(std_srvs::SetBool::Request& req, std_srvs::SetBool::Response& res) {
    encoders_silent_ = req.data;
    res.success = true;
    res.message = req.data ? "encoders silent" : "encoders publishing";
    NODELET_WARN("simulator: fault injection: %s", res.message.c_str());
    return true;
  }

  bool onDepthDropout(std_srvs::SetBool::Request& req, std_srvs::SetBool::Response& res) {
    depth_lost_ = req.data;
    res.success = true;
    res.message = req.data ? "depth lost" : "depth back";
    NODELET_WARN("simulator: fault injection: %s", res.message.c_str());
    return true;
  }

  void onCommand(const geometry_msgs::Twist::ConstPtr& msg) {
    std::lock_guard<std::mutex> lock(command_mutex_);
    pending_command_ = *msg;
    has_pending_command_ = true;
  }

  // The simulation loop: fixed physics steps; each sensor fires on its own period.
  void run() {
    const double dt = 1.0 / config_.physics_rate;
    const auto period = [this](double rate) { return static_cast<int64_t>(std::llround(config_.physics_rate / rate)); };
    const int64_t encoder_every = period(config_.encoder_rate);
    const int64_t truth_every = period(config_.ground_truth_rate);
    const int64_t camera_every = period(config_.camera_rate);
    const int64_t clock_every = period(config_.clock_rate);
    auto wall_start = std::chrono::steady_clock::now();
    const double t0 = 1.0;  // sim time starts at 1 s: ros::Time(0) means "latest" in tf
    bool glitch_sent = false;
    double last_frame_t = -1.0;

    FaultSchedule& faults = config_.faults;
    for (int64_t step = 0; running_ && ros::ok(); ++step) {
      const double t_physics = t0 + step * dt;
      const double since_start = t_physics - t0;
      if (faults.fire(FaultType::kClockBack, since_start)) {
        // Every stamp from here on is 10 s earlier (never before the start: time stays > 0).
        clock_offset_ -= std::min(10.0, t_physics + clock_offset_ - t0);
        NODELET_WARN("simulator: fault injection: clock jumps back to %.3f s", t_physics + clock_offset_);
      }
      if (faults.fire(FaultType::kClockPause, since_start)) {
        const double pause = pauseLength(since_start);
        NODELET_WARN("simulator: fault injection: simulation paused for %.1f s (wall)", pause);
        std::this_thread::sleep_for(std::chrono::duration<double>(pause));
        wall_start += std::chrono::duration_cast<std::chrono::steady_clock::duration>(std::chrono::duration<double>(pause));
      }
      if (extrinsics_late_ && !faults.active(FaultType::kExtrinsicLate, since_start)) {
        NODELET_WARN("simulator: fault injection: camera extrinsics published now (%.1f s)", since_start);
        static_broadcaster_->sendTransform(static_transforms_);
        extrinsics_late_ = false;
      }
      // Physics runs on t_physics; everything published carries t (the injected clock).
      const double t = t_physics + clock_offset_;
      {
        std::lock_guard<std::mutex> lock(command_mutex_);
        if (has_pending_command_) {
          chair_->command(t_physics, pending_command_.linear.x, pending_command_.angular.z);
          has_pending_command_ = false;
        }
      }
      if (step > 0) chair_->step(t_physics - dt, dt);
      const ros::Time stamp(t);

      if (step % clock_every == 0) {
        rosgraph_msgs::Clock clock;
        clock.clock = stamp;
        clock_pub_.publish(clock);
      }

      if (faults.active(FaultType::kEncoderStuckWheel, since_start))
        left_ticks_lost_ += chair_->leftTicks() - last_left_ticks_;
      last_left_ticks_ = chair_->leftTicks();
      if (step % encoder_every == 0 && !encoders_silent_ && !faults.active(FaultType::kEncoderDropout, since_start)) {
        bool glitch = !glitch_sent && config_.glitch_time >= 0.0 && t_physics >= t0 + config_.glitch_time;
        glitch_sent = glitch_sent || glitch;
        glitch = faults.fire(FaultType::kEncoderJump, since_start) || glitch;
        publishEncoders(stamp, glitch, faults.active(FaultType::kEncoderOutOfOrder, since_start));
      }
      if (step % truth_every == 0) publishGroundTruth(stamp);
      // A burst: frames at about three times the rate.
      const bool burst = faults.active(FaultType::kDepthBurst, since_start);
      const int64_t frame_every = burst ? std::max<int64_t>(1, camera_every / 3) : camera_every;
      if (step % frame_every == 0 && !cameras_.empty()) {
        // Pipelined: the consumers of the previous frame need the encoder readings that follow
        // it (odometry at the frame's stamp), so wait for them one frame later.
        if (config_.lockstep && last_frame_t >= 0.0) waitForConsumers(last_frame_t);
        for (CameraChannel& ch : cameras_) {
          // Before the image, with its stamp: as a driver sends its frames' transforms.
          if (!ch.extrinsics_on_tf.empty() && !extrinsics_late_) {
            for (auto& tf : ch.extrinsics_on_tf) tf.header.stamp = stamp;
            broadcaster_->sendTransform(ch.extrinsics_on_tf);
          }
          publishDepth(ch, stamp, since_start);
        }
        last_frame_t = t;
      }

      if (config_.real_time_factor > 0.0) {
        const auto due = wall_start + std::chrono::duration<double>((step + 1) * dt / config_.real_time_factor);
        std::this_thread::sleep_until(due);
      }
    }
  }

  /// `out_of_order`: readings go out in swapped pairs (each held until the next is sent first).
  /// The joint states (if on) carry the same readings as angles, unwrapped; the out-of-order
  /// fault swaps only the counter readings.
  void publishEncoders(const ros::Time& stamp, bool glitch, bool out_of_order) {
    const int64_t extra = glitch ? config_.glitch_ticks : 0;
    const int64_t left = chair_->leftTicks() - left_ticks_lost_ + config_.encoder_initial_ticks + extra;
    const int64_t right = chair_->rightTicks() + config_.encoder_initial_ticks;
    if (config_.publish_joint_states) publishJointStates(stamp, left, right);
    if (!config_.publish_wheel_encoders) return;
    auto msg = boost::make_shared<WheelEncoders>();
    msg->header.stamp = stamp;
    msg->header.frame_id = config_.base_frame;
    const int bits = config_.encoder_counter_bits;
    // The hardware reports the low `bits` bits; the int32 field carries them two's-complement.
    msg->left_ticks = static_cast<int32_t>(static_cast<uint32_t>(wrapTicks(left, bits)));
    msg->right_ticks = static_cast<int32_t>(static_cast<uint32_t>(wrapTicks(right, bits)));
    msg->ticks_per_revolution = static_cast<uint32_t>(config_.platform.ticks_per_revolution);
    if (out_of_order && !held_encoders_) {
      held_encoders_ = msg;
      return;
    }
    encoder_pub_.publish(msg);
    if (held_encoders_) encoder_pub_.publish(held_encoders_);
    held_encoders_.reset();
  }

  void publishJointStates(const ros::Time& stamp, int64_t left_ticks, int64_t right_ticks) {
    auto msg = boost::make_shared<sensor_msgs::JointState>();
    msg->header.stamp = stamp;
    msg->name = {config_.left_wheel_joint, config_.right_wheel_joint};
    const double rad_per_tick = 2.0 * M_PI / config_.platform.ticks_per_revolution;
    msg->position = {rad_per_tick * static_cast<double>(left_ticks), rad_per_tick * static_cast<double>(right_ticks)};
    joint_state_pub_.publish(msg);
  }

  double pauseLength(double since_start) const {
    for (const Fault& f : config_.faults.faults())
      if (f.type == FaultType::kClockPause && since_start >= f.start) return f.duration;
    return 0.0;
  }

  void publishGroundTruth(const ros::Time& stamp) {
    std::normal_distribution<double> normal(0.0, 1.0);
    const Pose2D& pose = chair_->truePose();
    auto msg = boost::make_shared<nav_msgs::Odometry>();
    msg->header.stamp = stamp;
    msg->header.frame_id = config_.mocap_frame;
    msg->child_frame_id = config_.mocap_body_frame;
    msg->pose.pose.position.x = pose.x + config_.mocap_position_noise * normal(mocap_rng_);
    msg->pose.pose.position.y = pose.y + config_.mocap_position_noise * normal(mocap_rng_);
    tf2::Quaternion q;
    q.setRPY(0.0, 0.0, pose.yaw + config_.mocap_yaw_noise * normal(mocap_rng_));
    msg->pose.pose.orientation.x = q.x();
    msg->pose.pose.orientation.y = q.y();
    msg->pose.pose.orientation.z = q.z();
    msg->pose.pose.orientation.w = q.w();
    const double pos_var = config_.mocap_position_noise * config_.mocap_position_noise;
    msg->pose.covariance[0] = msg->pose.covariance[7] = msg->pose.covariance[14] = pos_var;
    msg->pose.covariance[21] = msg->pose.covariance[28] = msg->pose.covariance[35] =
        config_.mocap_yaw_noise * config_.mocap_yaw_noise;
    msg->twist.twist.linear.x = chair_->linearVelocity();
    msg->twist.twist.angular.z = chair_->angularVelocity();
    truth_pub_.publish(msg);
  }

  void publishDepth(CameraChannel& ch, const ros::Time& stamp, double since_start) {
    if (ch.image_pub.getNumSubscribers() == 0 && ch.info_pub.getNumSubscribers() == 0) return;
    const FaultSchedule& faults = config_.faults;
    const auto active = [&](FaultType type) { return faults.active(type, since_start); };
    const CameraIntrinsics& K = ch.kinect->intrinsics();
    std::string frame = ch.mount.name + "_depth_optical_frame";
    ros::Time image_stamp = stamp;
    if (active(FaultType::kDepthWrongFrame)) frame = "no_such_camera_frame";
    if (active(FaultType::kDepthFutureStamp)) image_stamp += ros::Duration(5.0);
    if (active(FaultType::kDepthPastStamp)) image_stamp = ros::Time(std::max(0.001, stamp.toSec() - 30.0));

    auto image = boost::make_shared<sensor_msgs::Image>();
    image->header.stamp = image_stamp;
    image->header.frame_id = frame;
    image->width = K.width;
    image->height = K.height;
    image->encoding = sensor_msgs::image_encodings::TYPE_16UC1;
    image->is_bigendian = 0;
    image->step = K.width * sizeof(uint16_t);
    if (active(FaultType::kDepthFrozen) && !ch.last_data.empty()) {
      image->data = ch.last_data;  // the camera keeps sending its last frame
    } else if (active(FaultType::kDepthNan)) {
      image->encoding = sensor_msgs::image_encodings::TYPE_32FC1;
      image->step = K.width * sizeof(float);
      const std::vector<float> nan(static_cast<size_t>(K.width) * K.height, std::numeric_limits<float>::quiet_NaN());
      image->data.resize(nan.size() * sizeof(float));
      std::memcpy(image->data.data(), nan.data(), image->data.size());
    } else if (active(FaultType::kDepthEmpty)) {
      image->width = image->height = image->step = 0;
    } else {
      const std::vector<uint16_t>& depth = ch.kinect->capture(chair_->truePose());
      image->data.resize(depth.size() * sizeof(uint16_t));
      if (depth_lost_ || active(FaultType::kDepthDropout)) std::fill(image->data.begin(), image->data.end(), 0);
      else std::memcpy(image->data.data(), depth.data(), image->data.size());
      ch.last_data = image->data;
    }

    auto info = boost::make_shared<sensor_msgs::CameraInfo>();
    info->header = image->header;
    info->width = K.width;
    info->height = K.height;
    info->distortion_model = "plumb_bob";
    info->D.assign(5, 0.0);
    info->K = {K.fx, 0, K.cx, 0, K.fy, K.cy, 0, 0, 1};
    info->R = {1, 0, 0, 0, 1, 0, 0, 0, 1};
    info->P = {K.fx, 0, K.cx, 0, 0, K.fy, K.cy, 0, 0, 0, 1, 0};
    ch.info_pub.publish(info);
    ch.image_pub.publish(image);
  }

  SimulatorConfig config_;
  World world_;
  std::unique_ptr<SimulatedWheelchair> chair_;
  std::vector<CameraChannel> cameras_;
  std::mt19937_64 mocap_rng_;
  ros::Publisher clock_pub_, encoder_pub_, joint_state_pub_, truth_pub_;
  ros::Subscriber cmd_sub_;
  ros::ServiceServer dropout_srv_, depth_dropout_srv_;
  std::atomic<bool> depth_lost_{false};
  std::atomic<bool> encoders_silent_{false};
  std::unique_ptr<tf2_ros::StaticTransformBroadcaster> static_broadcaster_;
  std::unique_ptr<tf2_ros::TransformBroadcaster> broadcaster_;  // extrinsics_on_tf
  std::vector<geometry_msgs::TransformStamped> static_transforms_;
  bool extrinsics_late_ = false;
  double clock_offset_ = 0.0;        // s added to every stamp (the clock-back fault)
  int64_t left_ticks_lost_ = 0;      // ticks the stuck left encoder did not count
  int64_t last_left_ticks_ = 0;
  WheelEncoders::Ptr held_encoders_;  // the reading held back by the out-of-order fault
  std::mutex command_mutex_;
  geometry_msgs::Twist pending_command_;
  bool has_pending_command_ = false;
  std::vector<std::unique_ptr<LockstepFollower>> lockstep_;
  std::mutex lockstep_mutex_;
  std::condition_variable lockstep_cv_;
  std::atomic<bool> running_{false};
  std::thread thread_;
};

}  // namespace wheelchair_nav

PLUGINLIB_EXPORT_CLASS(wheelchair_nav::SimulatorNodelet, nodelet::Nodelet)
