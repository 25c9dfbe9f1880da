// The drive watchdog (DriveWatchdog) between the controller's `cmd_vel` and the drive's
// `drive/cmd_vel`: the drive gets the controller's command while it is fresh and zero after
// `timeout` of silence, sent at `rate` whether or not the controller speaks. It is meant to run
// in a process of its own (launch/drive_watchdog.launch: `nodelet standalone`), never in the
// stack's manager, so that a crash of that manager cannot take it down: a real drive connects
// to `drive/cmd_vel`, not to `cmd_vel`.
//
// Threads: the command callback, the timer and the diagnostics share the nodelet's
// single-threaded queue.
#include <geometry_msgs/Twist.h>
#include <nodelet/nodelet.h>
#include <pluginlib/class_list_macros.hpp>
#include <ros/ros.h>

#include <memory>

#include "wheelchair_nav/control/drive_watchdog_config_reader.hpp"
#include "wheelchair_nav/ros/common/guarded_callback.hpp"
#include "wheelchair_nav/ros/common/nodelet_diagnostics.hpp"
#include "wheelchair_nav/ros/common/package_directory.hpp"
#include "wheelchair_nav/ros/common/param_reader.hpp"

namespace wheelchair_nav {

class DriveWatchdogNodelet : public nodelet::Nodelet {
 private:
  void onInit() override {
    ros::NodeHandle& nh = getNodeHandle();
    const DriveWatchdogConfig config = readConfigOrFail(getPrivateNodeHandle(), "drive_watchdog", [](const ParamReader& p) {
      return readDriveWatchdogConfig(p, packageDirectory());
    });
    watchdog_ = std::make_unique<DriveWatchdog>(config);
    drive_pub_ = nh.advertise<geometry_msgs::Twist>("drive/cmd_vel", 10);
    // A callback that threw sends the drive a zero: the last command must not stand.
    const auto stop = [this] { drive_pub_.publish(geometry_msgs::Twist()); };
    command_sub_ = callbacks_.subscribe(nh, "cmd_vel", 10, &DriveWatchdogNodelet::onCommand, this);
    timer_ = callbacks_.timer(nh, "watch", ros::Duration(1.0 / config.rate), &DriveWatchdogNodelet::onTimer, this, stop);
    // The ROS-time timer stops with the clock (its source crashed, a paused bag): a wall-clock
    // watch sends the zero then.
    clock_watch_ = callbacks_.wallTimer(nh, "clock watch", ros::WallDuration(1.0 / config.rate),
                                        &DriveWatchdogNodelet::onClockWatch, this);
    diagnostics_ = std::make_unique<NodeletDiagnostics>(nh, getPrivateNodeHandle(), getName());
    diagnostics_->add("drive watchdog", [this](diagnostic_updater::DiagnosticStatusWrapper& s) { diagnose(s); });
    callbacks_.addTo(*diagnostics_);
    NODELET_INFO("drive_watchdog: %s -> %s, zero after %.2f s without a command, sent at %.0f Hz",
                 command_sub_.getTopic().c_str(), drive_pub_.getTopic().c_str(), config.timeout, config.rate);
  }

  void onCommand(const geometry_msgs::Twist::ConstPtr& msg) {
    watchdog_->observe({msg->linear.x, msg->angular.z}, ros::Time::now().toSec());
    send(ros::Time::now());  // no added latency: the drive gets a fresh command at once
  }

  void onTimer(const ros::TimerEvent& event) { send(event.current_real); }

  void onClockWatch(const ros::WallTimerEvent&) {
    if (!watchdog_->clockStoodStill(ros::Time::now().toSec(), ros::WallTime::now().toSec())) return;
    NODELET_ERROR("drive_watchdog: ROS time has stood still for %.2f s (wall) while the chair moved: zero sent to "
                  "the drive (the clock's source died or paused)", watchdog_->config().timeout);
    drive_pub_.publish(geometry_msgs::Twist());
  }

  void send(const ros::Time& now) {
    const DriveCommand out = watchdog_->output(now.toSec());
    if (watchdog_->justStoppedAMovingChair())
      NODELET_ERROR("drive_watchdog: %s while the chair was commanded %.2f m/s, %.2f rad/s: zero sent to the drive "
                    "(is the controller or its nodelet manager gone?)",
                    watchdog_->reason().c_str(), watchdog_->lastPassed().linear, watchdog_->lastPassed().angular);
    else if (watchdog_->stoppedAMovingChair())
      NODELET_ERROR_THROTTLE(5.0, "drive_watchdog: %s: zero sent to the drive", watchdog_->reason().c_str());
    geometry_msgs::Twist twist;
    twist.linear.x = out.linear;
    twist.angular.z = out.angular;
    drive_pub_.publish(twist);
  }

  // Zero after a zero command is an idle controller (OK); in place of a moving one, the
  // controller went silent under a person (ERROR until a fresh command passes).
  void diagnose(diagnostic_updater::DiagnosticStatusWrapper& s) {
    using diagnostic_msgs::DiagnosticStatus;
    if (watchdog_->passing()) s.summary(DiagnosticStatus::OK, "passing the controller's commands");
    else if (watchdog_->stoppedAMovingChair())
      s.summary(DiagnosticStatus::ERROR, "zero to the moving chair: " + watchdog_->reason());
    else s.summary(DiagnosticStatus::OK, "zero to the drive: " + watchdog_->reason());
    s.add("command age [s]", watchdog_->commandAge());
    s.add("timeout [s]", watchdog_->config().timeout);
    s.add("timeouts", watchdog_->timeouts());
    s.add("last passed linear [m/s]", watchdog_->lastPassed().linear);
    s.add("last passed angular [rad/s]", watchdog_->lastPassed().angular);
  }

  CallbackGuard callbacks_{"drive_watchdog"};
  std::unique_ptr<DriveWatchdog> watchdog_;
  ros::Publisher drive_pub_;
  ros::Subscriber command_sub_;
  ros::Timer timer_;
  ros::WallTimer clock_watch_;
  std::unique_ptr<NodeletDiagnostics> diagnostics_;
};

}  // namespace wheelchair_nav

PLUGINLIB_EXPORT_CLASS(wheelchair_nav::DriveWatchdogNodelet, nodelet::Nodelet)
