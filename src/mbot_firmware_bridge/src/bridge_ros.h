// ROS glue of mbot_bridge_node: the serial link to the MBot Classic's Pico firmware.
#pragma once

#include <geometry_msgs/Twist.h>
#include <mbot_msgs/ResetOdometry.h>
#include <mbot_msgs/WheelPwm.h>
#include <ros/ros.h>
#include <std_msgs/Float32.h>
#include <std_srvs/Trigger.h>

#include <array>
#include <limits>
#include <memory>
#include <string>

#include "bridge_options.h"
#include "mbot_firmware_bridge/firmware_conversions.h"
#include "mbot_firmware_bridge/lift_channel.h"
#include "mbot_firmware_bridge/serial_port.h"
#include "mbot_firmware_bridge/serial_protocol.h"
#include "mbot_firmware_bridge/wheel_controller.h"

#include "mbot_common/ros/node_diagnostics.h"

namespace mbot_firmware_bridge {

class BridgeRos {
 public:
  BridgeRos(ros::NodeHandle nh, ros::NodeHandle pnh);
  bool ok() const { return ok_; }

 private:
  enum class Drive { kIdle, kTwist, kPwm };

  void onCmdVel(const geometry_msgs::Twist::ConstPtr& msg);
  void onMotorPwm(const mbot_msgs::WheelPwm::ConstPtr& msg);
  void onLiftPwm(const std_msgs::Float32::ConstPtr& msg);
  bool onResetOdometry(mbot_msgs::ResetOdometry::Request& req,
                       mbot_msgs::ResetOdometry::Response& res);
  bool onResetEncoders(std_srvs::Trigger::Request& req, std_srvs::Trigger::Response& res);

  void onReadTimer(const ros::WallTimerEvent&);
  void onReconnectTimer(const ros::WallTimerEvent&);
  void onTimesyncTimer(const ros::WallTimerEvent&);
  void onWatchdogTimer(const ros::WallTimerEvent&);
  void onStatsTimer(const ros::WallTimerEvent&);
  /// diagnostics: the serial link (connection, frames and rejections per second, last frame's
  /// age) and the battery (ANALOG_IN voltage).
  void linkDiagnostics(diagnostic_updater::DiagnosticStatusWrapper& st);
  void batteryDiagnostics(diagnostic_updater::DiagnosticStatusWrapper& st);
  void handleAnalog(const serial::Analog& a);

  void handle(const serial::Packet& p);
  void handleEncoders(const serial::Encoders& e);
  void handleImu(const serial::Imu& m);
  void publishFirmwareOdom(const serial::Pose2D& p);

  template <typename T>
  bool send(serial::Topic topic, const T& msg);
  void sendStop();
  /// MOTOR_PWM_CMD with the forward wheel duties and the lift's current duty in slot 2.
  void sendMotorPwm(const std::array<double, 2>& wheel_duty);
  void tryConnect();
  void disconnect(const std::string& why);
  static int64_t utimeNow();
  static double steadyNow() { return ros::SteadyTime::now().toSec(); }

  ros::NodeHandle nh_, pnh_;
  bool ok_ = false;
  BridgeOptions opts_;
  RobotCalibration cal_;
  std::unique_ptr<WheelController> controller_;
  bool host_mode_ = false;

  SerialPort port_;
  serial::FrameDecoder decoder_;
  uint64_t last_reported_rejections_ = 0, last_reported_frames_ = 0;
  uint64_t invalid_payloads_ = 0;
  std::string last_connect_error_;

  // Latest telemetry.
  serial::MotorVel motor_vel_;
  serial::MotorPwm motor_pwm_;
  serial::Twist2D vel_;
  bool have_motor_vel_ = false, have_motor_pwm_ = false;
  double gyro_z_ = 0.0;

  // Commands.
  Drive drive_ = Drive::kIdle;
  bool stopped_ = true;
  ros::SteadyTime last_cmd_;
  double target_v_ = 0.0, target_w_ = 0.0;
  std::array<double, 2> command_velocity_{{0.0, 0.0}};
  std::array<double, 2> pwm_duty_{{0.0, 0.0}};  ///< the latest motor_pwm_cmd (forward duty)
  std::unique_ptr<LiftDutyCommand> lift_;       ///< forklift/lift_pwm (refuses all in firmware mode)

  ros::Publisher wheel_pub_, imu_pub_, odom_pub_, lift_pub_, battery_pub_;
  mbot_common::NodeDiagnostics diagnostics_;
  double last_frame_ = -1.0;  ///< steady time of the last decoded frame [s]; -1: none yet
  double battery_volts_ = std::numeric_limits<double>::quiet_NaN();
  double battery_time_ = -1.0;  ///< steady time of the last ANALOG_IN [s]
  uint64_t diag_frames_ = 0, diag_rejected_ = 0, diag_skipped_ = 0;  ///< counters at the last diagnostics
  double diag_time_ = -1.0;
  ros::Subscriber cmd_sub_, pwm_sub_, lift_sub_;
  ros::ServiceServer reset_odom_srv_, reset_enc_srv_;
  ros::WallTimer read_timer_, reconnect_timer_, timesync_timer_, watchdog_timer_, stats_timer_;
};

}  // namespace mbot_firmware_bridge
