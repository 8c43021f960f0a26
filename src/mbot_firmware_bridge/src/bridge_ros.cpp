#include "bridge_ros.h"

#include <mbot_msgs/LiftEncoder.h>
#include <mbot_msgs/WheelState.h>
#include <nav_msgs/Odometry.h>
#include <sensor_msgs/BatteryState.h>
#include <sensor_msgs/Imu.h>

#include <chrono>
#include <cmath>

#include "mbot_common/ros/ros_params.h"
#include "mbot_firmware_bridge/ros/msg_conversion.h"

namespace mbot_firmware_bridge {

BridgeRos::BridgeRos(ros::NodeHandle nh, ros::NodeHandle pnh) : nh_(nh), pnh_(pnh) {
  BridgeNodeConfig config;
  if (!mbot_common::readRosParams(pnh_, "mbot_bridge", &config, readBridgeNodeConfig<mbot_common::RosParams&>)) return;
  opts_ = config.bridge;
  cal_ = config.calibration;
  const BridgeOptions& o = opts_;
  const WheelControllerOptions& copts = config.controller;
  host_mode_ = o.control_mode == "host";
  controller_ = std::make_unique<WheelController>(copts, cal_);
  // In firmware mode any MOTOR_PWM_CMD would switch the stock firmware to PWM mode: the lift is
  // a host-mode channel.
  lift_ = std::make_unique<LiftDutyCommand>(config.lift, o.cmd_timeout, host_mode_);

  wheel_pub_ = nh_.advertise<mbot_msgs::WheelState>("wheel_state", 50);
  imu_pub_ = nh_.advertise<sensor_msgs::Imu>("imu", 50);
  odom_pub_ = nh_.advertise<nav_msgs::Odometry>("firmware_odom", 20);
  lift_pub_ = nh_.advertise<mbot_msgs::LiftEncoder>("forklift/lift_encoder", 50);
  battery_pub_ = nh_.advertise<sensor_msgs::BatteryState>("battery_state", 5);
  diagnostics_.start(nh_, "mbot_pico " + o.port, "serial link", this, &BridgeRos::linkDiagnostics);
  diagnostics_.updater.add("battery", this, &BridgeRos::batteryDiagnostics);
  cmd_sub_ = nh_.subscribe("cmd_vel", 10, &BridgeRos::onCmdVel, this, ros::TransportHints().tcpNoDelay());
  pwm_sub_ = nh_.subscribe("motor_pwm_cmd", 10, &BridgeRos::onMotorPwm, this,
                           ros::TransportHints().tcpNoDelay());
  lift_sub_ = nh_.subscribe("forklift/lift_pwm", 10, &BridgeRos::onLiftPwm, this, ros::TransportHints().tcpNoDelay());
  reset_odom_srv_ = nh_.advertiseService("reset_odometry", &BridgeRos::onResetOdometry, this);
  reset_enc_srv_ = nh_.advertiseService("reset_encoders", &BridgeRos::onResetEncoders, this);

  read_timer_ = nh_.createWallTimer(ros::WallDuration(1.0 / o.read_rate), &BridgeRos::onReadTimer, this);
  reconnect_timer_ = nh_.createWallTimer(ros::WallDuration(o.reconnect_period),
                                         &BridgeRos::onReconnectTimer, this);
  timesync_timer_ = nh_.createWallTimer(ros::WallDuration(1.0 / o.timesync_rate),
                                        &BridgeRos::onTimesyncTimer, this);
  watchdog_timer_ = nh_.createWallTimer(ros::WallDuration(0.01), &BridgeRos::onWatchdogTimer, this);
  stats_timer_ = nh_.createWallTimer(ros::WallDuration(o.stats_period), &BridgeRos::onStatsTimer, this);
  ok_ = true;
  ROS_INFO("mbot_bridge: port %s, control mode %s, cmd_timeout %.2f s, limits %.2f m/s %.2f rad/s, "
           "polarities motor [%d, %d] encoder [%d, %d]; lift (slot 2) motor %d encoder %d%s",
           o.port.c_str(), o.control_mode.c_str(), o.cmd_timeout, o.limits.max_linear,
           o.limits.max_angular, cal_[kLeft].motor_polarity, cal_[kRight].motor_polarity,
           cal_[kLeft].encoder_polarity, cal_[kRight].encoder_polarity, config.lift.motor_polarity,
           config.lift.encoder_polarity, host_mode_ ? "" : " (forklift/lift_pwm refused in control mode firmware)");
  tryConnect();
}

int64_t BridgeRos::utimeNow() {
  return std::chrono::duration_cast<std::chrono::microseconds>(
             std::chrono::system_clock::now().time_since_epoch()).count();
}

template <typename T>
bool BridgeRos::send(serial::Topic topic, const T& msg) {
  if (!port_.isOpen()) return false;
  std::string why;
  if (!port_.write(serial::encode(topic, msg), &why)) {
    disconnect("write failed: " + why);
    return false;
  }
  return true;
}

void BridgeRos::tryConnect() {
  std::string why;
  if (!port_.open(opts_.port, opts_.baud, &why)) {
    if (why != last_connect_error_) ROS_WARN("mbot_bridge: cannot open %s (%s); retrying every %.1f s",
                                             opts_.port.c_str(), why.c_str(), opts_.reconnect_period);
    last_connect_error_ = why;
    return;
  }
  last_connect_error_.clear();
  decoder_.reset();
  have_motor_vel_ = have_motor_pwm_ = false;
  ROS_INFO("mbot_bridge: connected to %s", opts_.port.c_str());
  serial::Timestamp t;
  t.utime = utimeNow();
  send(serial::Topic::kTimesync, t);
  sendStop();
}

void BridgeRos::disconnect(const std::string& why) {
  if (!port_.isOpen()) return;
  port_.close();
  decoder_.reset();
  ROS_WARN("mbot_bridge: lost %s (%s); reconnecting every %.1f s", opts_.port.c_str(), why.c_str(),
           opts_.reconnect_period);
}

void BridgeRos::onReconnectTimer(const ros::WallTimerEvent&) {
  if (port_.isOpen()) {
    if (!port_.stillPresent()) disconnect("device vanished");
    return;
  }
  tryConnect();
}

void BridgeRos::onTimesyncTimer(const ros::WallTimerEvent&) {
  serial::Timestamp t;
  t.utime = utimeNow();
  send(serial::Topic::kTimesync, t);
}

void BridgeRos::onReadTimer(const ros::WallTimerEvent&) {
  if (!port_.isOpen()) return;
  uint8_t buf[4096];
  std::vector<serial::Packet> packets;
  for (int i = 0; i < 16; ++i) {  // at most 64 KiB per tick
    std::string why;
    const ssize_t n = port_.read(buf, sizeof(buf), &why);
    if (n < 0) {
      disconnect(why);
      break;
    }
    if (n == 0) break;
    decoder_.feed(buf, static_cast<size_t>(n), &packets);
  }
  for (const serial::Packet& p : packets) handle(p);
}

void BridgeRos::handle(const serial::Packet& p) {
  using serial::Topic;
  last_frame_ = steadyNow();
  switch (static_cast<Topic>(p.topic)) {
    case Topic::kEncoders: {
      serial::Encoders e;
      if (serial::parse(p.payload, &e)) handleEncoders(e);
      break;
    }
    case Topic::kImu: {
      serial::Imu m;
      if (serial::parse(p.payload, &m)) handleImu(m);
      break;
    }
    case Topic::kMotorVel:
      have_motor_vel_ = serial::parse(p.payload, &motor_vel_);
      break;
    case Topic::kMotorPwm:
      have_motor_pwm_ = serial::parse(p.payload, &motor_pwm_);
      break;
    case Topic::kVel:
      serial::parse(p.payload, &vel_);
      break;
    case Topic::kOdometry: {
      serial::Pose2D pose;
      if (serial::parse(p.payload, &pose)) publishFirmwareOdom(pose);
      break;
    }
    case Topic::kAnalogIn: {
      serial::Analog a;
      if (serial::parse(p.payload, &a)) handleAnalog(a);
      break;
    }
    default:
      ROS_WARN_THROTTLE(5.0, "mbot_bridge: ignoring host->firmware topic %s received from the firmware",
                        serial::topicName(p.topic));
  }
}

void BridgeRos::handleEncoders(const serial::Encoders& e) {
  const ros::Time stamp = ros::Time::now();
  const double now = steadyNow();
  const WheelTelemetry t = toWheelTelemetry(e, have_motor_vel_ ? &motor_vel_ : nullptr,
                                            have_motor_pwm_ ? &motor_pwm_ : nullptr, cal_);
  if (host_mode_ && drive_ == Drive::kTwist && !stopped_) {
    if (t.delta_time > 0.0) {
      const std::array<double, 2> measured{{wheelSpeed(t.delta_ticks[0], t.delta_time, opts_.ticks_per_rev),
                                            wheelSpeed(t.delta_ticks[1], t.delta_time, opts_.ticks_per_rev)}};
      const auto duty = controller_->update(target_v_, target_w_, measured, gyro_z_, t.delta_time);
      command_velocity_ = controller_->wheelTargets();
      sendMotorPwm(duty);
    } else {
      ROS_WARN_THROTTLE(5.0, "mbot_bridge: ENCODERS with delta_time_us %d <= 0; control step skipped",
                        e.delta_time_us);
    }
  } else if (lift_->active(now)) {
    // The lift is driven without the wheel controller (wheels idle or open-loop): MOTOR_PWM_CMD
    // still goes out at the control rate, so a new lift duty is applied within one step.
    const bool open_loop = drive_ == Drive::kPwm && !stopped_;
    sendMotorPwm(open_loop ? pwm_duty_ : std::array<double, 2>{{0.0, 0.0}});
  }
  WheelTelemetry out = t;
  out.command_velocity = command_velocity_;
  wheel_pub_.publish(wheelStateToMsg(out, stamp));
  lift_pub_.publish(liftEncoderToMsg(toLiftTelemetry(e, lift_->options(), lift_->duty(now)), stamp));
}

void BridgeRos::handleImu(const serial::Imu& m) {
  bool finite = true;
  for (int i = 0; i < 3; ++i) finite = finite && std::isfinite(m.gyro[i]) && std::isfinite(m.accel[i]);
  if (!finite) {
    ++invalid_payloads_;
    ROS_WARN_THROTTLE(5.0, "mbot_bridge: IMU frame with non-finite gyro/accel dropped (%lu so far)",
                      static_cast<unsigned long>(invalid_payloads_));
    return;
  }
  gyro_z_ = m.gyro[2];
  sensor_msgs::Imu imu = imuToMsg(ros::Time::now(), opts_.imu_frame, {{m.gyro[0], m.gyro[1], m.gyro[2]}},
                                  {{m.accel[0], m.accel[1], m.accel[2]}}, opts_.gyro_variance, opts_.accel_variance);
  // angles_quat is [w, x, y, z]; not a rotation: no orientation estimate (REP 145).
  setImuOrientationWxyz({{m.angles_quat[0], m.angles_quat[1], m.angles_quat[2], m.angles_quat[3]}},
                        opts_.orientation_variance, &imu);
  imu_pub_.publish(imu);
}

void BridgeRos::publishFirmwareOdom(const serial::Pose2D& p) {
  if (!std::isfinite(p.x) || !std::isfinite(p.y) || !std::isfinite(p.theta)) {
    ++invalid_payloads_;
    ROS_WARN_THROTTLE(5.0, "mbot_bridge: ODOMETRY frame with non-finite pose dropped");
    return;
  }
  nav_msgs::Odometry o = odometryToMsg(ros::Time::now(), opts_.odom_frame, opts_.base_frame, {p.x, p.y, p.theta},
                                       std::isfinite(vel_.vx) ? vel_.vx : 0.0, std::isfinite(vel_.wz) ? vel_.wz : 0.0);
  // The firmware reports no uncertainty: a fixed, documented guess.
  setDiagonalCovariance(1e-3, 1e-3, &o);
  odom_pub_.publish(o);
}

void BridgeRos::sendMotorPwm(const std::array<double, 2>& wheel_duty) {
  send(serial::Topic::kMotorPwmCmd,
       toMotorPwmCommand(wheel_duty, cal_, lift_->duty(steadyNow()), lift_->options(), utimeNow()));
}

void BridgeRos::sendStop() {
  target_v_ = target_w_ = 0.0;
  command_velocity_ = {{0.0, 0.0}};
  pwm_duty_ = {{0.0, 0.0}};
  controller_->reset();
  if (!host_mode_ && drive_ != Drive::kPwm) {
    serial::Twist2D z;
    z.utime = utimeNow();
    send(serial::Topic::kVelCmd, z);
  } else {
    sendMotorPwm({{0.0, 0.0}});  // a lift still commanded keeps its duty in slot 2
  }
}

void BridgeRos::onCmdVel(const geometry_msgs::Twist::ConstPtr& msg) {
  double v, w;
  if (!limitTwist(msg->linear.x, msg->angular.z, opts_.limits, &v, &w)) {
    ROS_WARN_THROTTLE(2.0, "mbot_bridge: cmd_vel with NaN/Inf (linear.x %g, angular.z %g) rejected",
                      msg->linear.x, msg->angular.z);
    return;
  }
  if (v != msg->linear.x || w != msg->angular.z) {
    ROS_WARN_THROTTLE(5.0, "mbot_bridge: cmd_vel (%.3f, %.3f) clamped to (%.3f, %.3f)",
                      msg->linear.x, msg->angular.z, v, w);
  }
  if (drive_ != Drive::kTwist) controller_->reset();
  drive_ = Drive::kTwist;
  stopped_ = false;
  last_cmd_ = ros::SteadyTime::now();
  target_v_ = v;
  target_w_ = w;
  if (!host_mode_) {
    command_velocity_ = controller_->wheelSpeedsForTwist(v, w);
    serial::Twist2D t;
    t.utime = utimeNow();
    t.vx = static_cast<float>(v);
    t.wz = static_cast<float>(w);
    send(serial::Topic::kVelCmd, t);
  }
}

void BridgeRos::onMotorPwm(const mbot_msgs::WheelPwm::ConstPtr& msg) {
  if (!std::isfinite(msg->pwm[0]) || !std::isfinite(msg->pwm[1])) {
    ROS_WARN_THROTTLE(2.0, "mbot_bridge: motor_pwm_cmd with NaN/Inf rejected");
    return;
  }
  drive_ = Drive::kPwm;
  stopped_ = false;
  last_cmd_ = ros::SteadyTime::now();
  command_velocity_ = {{0.0, 0.0}};
  pwm_duty_ = {{msg->pwm[0], msg->pwm[1]}};
  sendMotorPwm(pwm_duty_);
}

void BridgeRos::onLiftPwm(const std_msgs::Float32::ConstPtr& msg) {
  switch (lift_->set(msg->data, steadyNow())) {
    case LiftCommandStatus::kRefused:
      ROS_ERROR_THROTTLE(5.0, "mbot_bridge: forklift/lift_pwm refused: control_mode is 'firmware', where the lift "
                              "cannot be driven (slot 2 needs MOTOR_PWM_CMD, and the stock firmware switches to PWM "
                              "mode on any MOTOR_PWM_CMD, which would stop the wheels' velocity control); nothing "
                              "sent, forklift/lift_encoder duty stays 0. The lift needs control_mode:=host");
      break;
    case LiftCommandStatus::kNonFinite:
      ROS_WARN_THROTTLE(2.0, "mbot_bridge: forklift/lift_pwm with NaN/Inf (%g) rejected", msg->data);
      break;
    case LiftCommandStatus::kClamped:
      ROS_WARN_THROTTLE(5.0, "mbot_bridge: forklift/lift_pwm %.3f clamped to [-1, 1]", msg->data);
      break;
    case LiftCommandStatus::kApplied:
      break;
  }
}

void BridgeRos::onWatchdogTimer(const ros::WallTimerEvent&) {
  const double now = steadyNow();
  const double lift_age = lift_->age(now);
  const bool lift_timed_out = lift_->checkTimeout(now);
  if (lift_timed_out) {
    ROS_WARN_THROTTLE(5.0, "mbot_bridge: last forklift/lift_pwm is %.2f s old (> ~cmd_timeout %.2f s): lift duty 0",
                      lift_age, opts_.cmd_timeout);
  }
  const bool wheels_running = drive_ != Drive::kIdle && !stopped_;
  const double age = (ros::SteadyTime::now() - last_cmd_).toSec();
  if (wheels_running && age > opts_.cmd_timeout) {
    ROS_WARN_THROTTLE(5.0, "mbot_bridge: last %s is %.2f s old (> ~cmd_timeout %.2f s): stopping",
                      drive_ == Drive::kPwm ? "motor_pwm_cmd" : "cmd_vel", age, opts_.cmd_timeout);
    sendStop();  // slot 2 carries the lift's duty: still commanded, or 0
    stopped_ = true;
  } else if (lift_timed_out) {
    // The last MOTOR_PWM_CMD carried the lift's duty: zero slot 2. Open-loop wheels keep their
    // duties; a running wheel controller sends slot 2 = 0 with its next step; with the wheels
    // idle this is the single zero command.
    if (!wheels_running) {
      sendStop();
    } else if (drive_ == Drive::kPwm) {
      sendMotorPwm(pwm_duty_);
    }
  }
}

bool BridgeRos::onResetOdometry(mbot_msgs::ResetOdometry::Request& req,
                                mbot_msgs::ResetOdometry::Response& res) {
  if (!std::isfinite(req.x) || !std::isfinite(req.y) || !std::isfinite(req.theta)) {
    res.success = false;
    res.message = "x, y and theta must be finite";
    return true;
  }
  serial::Pose2D p;
  p.utime = utimeNow();
  p.x = static_cast<float>(req.x);
  p.y = static_cast<float>(req.y);
  p.theta = static_cast<float>(req.theta);
  res.success = send(serial::Topic::kOdometryReset, p);
  res.message = res.success ? "ODOMETRY_RESET sent" : "not connected to " + opts_.port;
  return true;
}

bool BridgeRos::onResetEncoders(std_srvs::Trigger::Request&, std_srvs::Trigger::Response& res) {
  serial::Encoders e;
  e.utime = utimeNow();
  res.success = send(serial::Topic::kEncodersReset, e);
  res.message = res.success ? "ENCODERS_RESET sent" : "not connected to " + opts_.port;
  return true;
}

void BridgeRos::handleAnalog(const serial::Analog& a) {
  const double v = a.volts[static_cast<size_t>(opts_.battery_channel)];
  if (!std::isfinite(v)) {
    ROS_WARN_THROTTLE(5.0, "mbot_bridge: ANALOG_IN channel %d is not finite: battery reading ignored", opts_.battery_channel);
    return;
  }
  battery_volts_ = v;
  battery_time_ = steadyNow();
  sensor_msgs::BatteryState b;
  b.header.stamp = ros::Time::now();
  b.voltage = static_cast<float>(v);
  b.current = b.charge = b.capacity = b.design_capacity = b.percentage = std::numeric_limits<float>::quiet_NaN();
  b.temperature = std::numeric_limits<float>::quiet_NaN();
  b.power_supply_status = sensor_msgs::BatteryState::POWER_SUPPLY_STATUS_UNKNOWN;
  b.power_supply_health = sensor_msgs::BatteryState::POWER_SUPPLY_HEALTH_UNKNOWN;
  b.power_supply_technology = sensor_msgs::BatteryState::POWER_SUPPLY_TECHNOLOGY_UNKNOWN;
  b.present = true;
  battery_pub_.publish(b);
}

void BridgeRos::linkDiagnostics(diagnostic_updater::DiagnosticStatusWrapper& st) {
  using diagnostic_msgs::DiagnosticStatus;
  const serial::DecoderStats& s = decoder_.stats();
  const double now = steadyNow();
  const double dt = diag_time_ < 0.0 ? 0.0 : now - diag_time_;
  const uint64_t frames = s.frames - diag_frames_, rejected = s.rejected() - diag_rejected_,
                 skipped = s.skipped_bytes - diag_skipped_;
  diag_frames_ = s.frames;
  diag_rejected_ = s.rejected();
  diag_skipped_ = s.skipped_bytes;
  diag_time_ = now;
  const double age = last_frame_ < 0.0 ? -1.0 : now - last_frame_;
  st.add("port", opts_.port);
  st.add("connected", port_.isOpen() ? "true" : "false");
  st.add("control mode", opts_.control_mode);
  st.addf("frames per second", "%.1f", dt > 0.0 ? frames / dt : 0.0);
  st.addf("rejected frames per second", "%.1f", dt > 0.0 ? rejected / dt : 0.0);
  st.addf("skipped bytes per second", "%.1f", dt > 0.0 ? skipped / dt : 0.0);
  st.add("frames", std::to_string(s.frames));
  st.add("rejected frames", std::to_string(s.rejected()));
  st.add("invalid payloads", std::to_string(invalid_payloads_));
  st.addf("last frame age s", "%.3f", age);
  if (!port_.isOpen()) {
    st.summaryf(DiagnosticStatus::ERROR, "not connected to %s: %s", opts_.port.c_str(), last_connect_error_.c_str());
  } else if (age < 0.0 || age > opts_.link_timeout) {
    st.summaryf(DiagnosticStatus::ERROR, "no frame from the firmware for %s (link_timeout %.2f s)",
                age < 0.0 ? "ever" : (std::to_string(age) + " s").c_str(), opts_.link_timeout);
  } else if (rejected > 0) {
    st.summaryf(DiagnosticStatus::WARN, "%lu frames rejected in the last %.1f s (garbage on the line?)",
                static_cast<unsigned long>(rejected), dt);
  } else {
    st.summary(DiagnosticStatus::OK, "ok");
  }
}

void BridgeRos::batteryDiagnostics(diagnostic_updater::DiagnosticStatusWrapper& st) {
  using diagnostic_msgs::DiagnosticStatus;
  st.add("channel", std::to_string(opts_.battery_channel));
  st.addf("voltage", "%.2f", battery_volts_);
  st.addf("warn below", "%.2f", opts_.battery_warn_voltage);
  const double age = battery_time_ < 0.0 ? -1.0 : steadyNow() - battery_time_;
  st.addf("reading age s", "%.1f", age);
  if (battery_time_ < 0.0) {
    st.summary(DiagnosticStatus::STALE, "no ANALOG_IN reading yet");
  } else if (age > 5.0) {
    st.summaryf(DiagnosticStatus::STALE, "last ANALOG_IN %.1f s ago", age);
  } else if (battery_volts_ < opts_.battery_warn_voltage) {
    st.summaryf(DiagnosticStatus::WARN, "battery low: %.2f V (warn below %.2f V)", battery_volts_, opts_.battery_warn_voltage);
  } else {
    st.summaryf(DiagnosticStatus::OK, "%.2f V", battery_volts_);
  }
}

void BridgeRos::onStatsTimer(const ros::WallTimerEvent&) {
  const serial::DecoderStats& s = decoder_.stats();
  if (s.frames == last_reported_frames_ && s.rejected() == last_reported_rejections_) return;
  if (s.rejected() > last_reported_rejections_) {
    ROS_WARN("mbot_bridge: serial stats: %s; invalid payloads %lu", s.summary().c_str(),
             static_cast<unsigned long>(invalid_payloads_));
  } else {
    ROS_INFO("mbot_bridge: serial stats: %s; invalid payloads %lu", s.summary().c_str(),
             static_cast<unsigned long>(invalid_payloads_));
  }
  last_reported_frames_ = s.frames;
  last_reported_rejections_ = s.rejected();
}

}  // namespace mbot_firmware_bridge
