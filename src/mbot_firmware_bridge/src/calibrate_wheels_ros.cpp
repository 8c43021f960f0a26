#include "calibrate_wheels_ros.h"

#include <mbot_msgs/WheelPwm.h>

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <iomanip>
#include <sstream>

#include "mbot_common/ros/ros_params.h"

namespace mbot_firmware_bridge {

CalibrateWheelsRos::CalibrateWheelsRos(ros::NodeHandle nh, ros::NodeHandle pnh) : nh_(nh), pnh_(pnh) {
  CalibrateWheelsConfig config;
  if (!mbot_common::readRosParams(pnh_, "calibrate_wheels", &config, readCalibrateWheelsConfig<mbot_common::RosParams&>))
    return;
  opts_ = config.tool;
  output_ = opts_.outputPath();
  start_ = config.calibration;
  kinematics_ = config.kinematics;
  pwm_pub_ = nh_.advertise<mbot_msgs::WheelPwm>("motor_pwm_cmd", 10);
  wheel_sub_ = nh_.subscribe("wheel_state", 500, &CalibrateWheelsRos::onWheelState, this,
                             ros::TransportHints().tcpNoDelay());
  imu_sub_ = nh_.subscribe("imu", 500, &CalibrateWheelsRos::onImu, this, ros::TransportHints().tcpNoDelay());
  ok_ = true;
}

void CalibrateWheelsRos::onWheelState(const mbot_msgs::WheelState::ConstPtr& msg) {
  std::lock_guard<std::mutex> lock(mutex_);
  ++total_wheel_;
  if (!(msg->delta_time > 0.0f) || !std::isfinite(msg->delta_time)) return;
  for (int i = 0; i < 2; ++i) acc_ticks_[i] += encoder_corr_[i] * static_cast<int64_t>(msg->delta_ticks[i]);
  acc_dt_ += msg->delta_time;
  ++acc_wheel_;
}

void CalibrateWheelsRos::onImu(const sensor_msgs::Imu::ConstPtr& msg) {
  std::lock_guard<std::mutex> lock(mutex_);
  ++total_imu_;
  if (!std::isfinite(msg->angular_velocity.z)) return;
  acc_gyro_ += msg->angular_velocity.z;
  ++acc_imu_;
}

void CalibrateWheelsRos::command(const std::array<double, 2>& duty) {
  mbot_msgs::WheelPwm m;
  m.header.stamp = ros::Time::now();
  // The receiver applies the polarities it loaded; pre-correct for what we found.
  for (int i = 0; i < 2; ++i) m.pwm[i] = static_cast<float>(motor_corr_[i] * duty[i]);
  pwm_pub_.publish(m);
}

bool CalibrateWheelsRos::hold(const std::array<double, 2>& duty, double duration, Measurement* m) {
  const ros::Time start = ros::Time::now();
  const ros::Time half = start + ros::Duration(0.5 * duration);
  const ros::Time end = start + ros::Duration(duration);
  bool measuring = false;
  ros::Rate rate(opts_.command_rate);
  while (ros::ok()) {
    const ros::Time now = ros::Time::now();
    if (!measuring && now >= half) {
      std::lock_guard<std::mutex> lock(mutex_);
      acc_ticks_ = {{0, 0}};
      acc_dt_ = acc_gyro_ = 0.0;
      acc_wheel_ = acc_imu_ = 0;
      measuring = true;
    }
    if (now >= end) break;
    command(duty);
    rate.sleep();
  }
  if (!ros::ok()) return false;
  std::lock_guard<std::mutex> lock(mutex_);
  m->wheel_samples = acc_wheel_;
  m->imu_samples = acc_imu_;
  m->ticks = acc_ticks_;
  m->yaw_rate = acc_imu_ > 0 ? acc_gyro_ / acc_imu_ : std::nan("");
  for (int i = 0; i < 2; ++i)
    m->speed[i] = acc_dt_ > 0.0 ? 2.0 * M_PI * acc_ticks_[i] / (opts_.ticks_per_rev * acc_dt_) : std::nan("");
  return acc_wheel_ > 0;
}

bool CalibrateWheelsRos::waitForData() {
  const ros::WallTime deadline = ros::WallTime::now() + ros::WallDuration(opts_.data_timeout);
  while (ros::ok() && ros::WallTime::now() < deadline) {
    {
      std::lock_guard<std::mutex> lock(mutex_);
      if (total_wheel_ > 0 && total_imu_ > 0 && pwm_pub_.getNumSubscribers() > 0 &&
          !ros::Time::now().isZero())
        return true;
    }
    ros::WallDuration(0.05).sleep();
  }
  ROS_ERROR("calibrate_wheels: no wheel_state/imu or no motor_pwm_cmd subscriber within %.1f s",
            opts_.data_timeout);
  return false;
}

bool CalibrateWheelsRos::sweepRun(int run, std::array<WheelCalibration, 2>* fit) {
  // Spin in place: left forward with right backward, then the reverse; each wheel sees both
  // directions and the robot stays where it is.
  std::array<std::vector<SweepPoint>, 2> pts;
  const int n = static_cast<int>(std::floor(opts_.max_duty / opts_.duty_step + 1e-9));
  for (int dir : {1, -1}) {
    for (int k = 0; k <= n; ++k) {
      const double d = k * opts_.duty_step;
      const std::array<double, 2> duty{{dir * d, -dir * d}};
      Measurement m;
      if (!hold(duty, opts_.step_duration, &m)) return false;
      {
        std::lock_guard<std::mutex> lock(mutex_);
        ++step_;
      }
      for (int i = 0; i < 2; ++i) pts[i].push_back({duty[i], m.speed[i]});
      ROS_INFO("calibrate_wheels: [%3d/%3d] run %d/%d duty L %+.2f R %+.2f -> speed L %+7.3f R %+7.3f rad/s",
               step_, total_steps_, run + 1, opts_.runs, duty[0], duty[1], m.speed[0], m.speed[1]);
    }
    Measurement stop;
    if (!hold({{0.0, 0.0}}, opts_.pause, &stop)) return false;
  }
  for (int i = 0; i < 2; ++i) {
    std::string why;
    (*fit)[i] = start_[i];
    if (!fitWheel(pts[i], &(*fit)[i], &why, opts_.min_speed)) {
      ROS_ERROR("calibrate_wheels: run %d, %s wheel: %s", run + 1, i == kLeft ? "left" : "right", why.c_str());
      return false;
    }
  }
  return true;
}

void CalibrateWheelsRos::printTable(const std::vector<RobotCalibration>& fits) const {
  std::ostringstream t;
  t << "\nWheel calibration over " << fits.size() << " runs (duty = slope * w + intercept, w in rad/s)\n"
    << "wheel  dir   slope mean   slope var    intercept mean  intercept var\n";
  for (int i = 0; i < 2; ++i) {
    for (int side = 0; side < 2; ++side) {
      std::vector<double> s, c;
      for (const auto& f : fits) {
        s.push_back(side == 0 ? f[i].slope_pos : f[i].slope_neg);
        c.push_back(side == 0 ? f[i].intercept_pos : f[i].intercept_neg);
      }
      const MeanVariance ms = meanVariance(s), mc = meanVariance(c);
      t << std::left << std::setw(7) << (i == kLeft ? "left" : "right") << std::setw(6)
        << (side == 0 ? "fwd" : "back") << std::right << std::fixed << std::setprecision(5)
        << std::setw(10) << ms.mean << std::scientific << std::setprecision(2) << std::setw(13)
        << ms.variance << std::fixed << std::setprecision(5) << std::setw(14) << mc.mean
        << std::scientific << std::setprecision(2) << std::setw(16) << mc.variance << "\n";
    }
  }
  ROS_INFO_STREAM(t.str());
}

void CalibrateWheelsRos::setPhase(int level, const std::string& text) {
  std::lock_guard<std::mutex> lock(mutex_);
  phase_level_ = level;
  phase_ = text;
}

void CalibrateWheelsRos::diagnostics(diagnostic_updater::DiagnosticStatusWrapper& st) {
  std::lock_guard<std::mutex> lock(mutex_);
  st.summary(static_cast<unsigned char>(phase_level_), phase_);
  st.add("step", std::to_string(step_) + " of " + std::to_string(total_steps_));
  st.add("output", output_);
}

bool CalibrateWheelsRos::run() {
  using diagnostic_msgs::DiagnosticStatus;
  diagnostics_.start(nh_, "motors", "calibration", this, &CalibrateWheelsRos::diagnostics);
  if (!waitForData()) {
    setPhase(DiagnosticStatus::ERROR, "no wheel_state / imu or no motor_pwm_cmd subscriber");
    return false;
  }
  setPhase(DiagnosticStatus::OK, "polarity test");
  const int n = static_cast<int>(std::floor(opts_.max_duty / opts_.duty_step + 1e-9));
  total_steps_ = opts_.runs * 2 * (n + 1);
  ROS_INFO("calibrate_wheels: polarity test, then %d runs of %d steps of %.2f s; output %s",
           opts_.runs, 2 * (n + 1), opts_.step_duration, output_.c_str());
  bool ok = true;
  Measurement m;
  // (i) Polarity, one wheel at a time at +polarity_duty.
  for (int w : {kLeft, kRight}) {
    std::array<double, 2> duty{{0.0, 0.0}};
    duty[w] = opts_.polarity_duty;
    if (!hold(duty, opts_.polarity_duration, &m)) { ok = false; break; }
    const PolarityCheck c = checkPolarity(static_cast<Wheel>(w), m.yaw_rate,
                                          static_cast<double>(m.ticks[w]), opts_.min_yaw_rate);
    Measurement stop;
    hold({{0.0, 0.0}}, opts_.pause, &stop);
    if (!c.ok) {
      ROS_ERROR("calibrate_wheels: polarity: %s", c.why.c_str());
      ok = false;
      break;
    }
    {
      std::lock_guard<std::mutex> lock(mutex_);
      motor_corr_[w] = c.motor_correction;
      encoder_corr_[w] = c.encoder_correction;
    }
    ROS_INFO("calibrate_wheels: %s wheel alone at %+.2f: yaw rate %+.3f rad/s, counts %+ld -> "
             "motor polarity x%d, encoder polarity x%d",
             w == kLeft ? "left" : "right", opts_.polarity_duty, m.yaw_rate,
             static_cast<long>(m.ticks[w]), c.motor_correction, c.encoder_correction);
  }
  // (ii) + (iii) sweeps.
  std::vector<RobotCalibration> fits;
  for (int r = 0; ok && r < opts_.runs; ++r) {
    RobotCalibration f;
    setPhase(DiagnosticStatus::OK, "sweep run " + std::to_string(r + 1) + " of " + std::to_string(opts_.runs));
    if (!sweepRun(r, &f)) { ok = false; break; }
    fits.push_back(f);
  }
  for (int i = 0; i < 5; ++i) { command({{0.0, 0.0}}); ros::WallDuration(0.01).sleep(); }
  if (!ok) {
    ROS_ERROR("calibrate_wheels: FAILED; nothing written");
    setPhase(DiagnosticStatus::ERROR, "FAILED; nothing written (see the log)");
    return false;
  }
  printTable(fits);
  RobotCalibration out = start_;
  for (int i = 0; i < 2; ++i) {
    out[i].motor_polarity = start_[i].motor_polarity * motor_corr_[i];
    out[i].encoder_polarity = start_[i].encoder_polarity * encoder_corr_[i];
    std::vector<double> sp, ip, sn, in;
    for (const auto& f : fits) {
      sp.push_back(f[i].slope_pos);
      ip.push_back(f[i].intercept_pos);
      sn.push_back(f[i].slope_neg);
      in.push_back(f[i].intercept_neg);
    }
    out[i].slope_pos = meanVariance(sp).mean;
    out[i].intercept_pos = meanVariance(ip).mean;
    out[i].slope_neg = meanVariance(sn).mean;
    out[i].intercept_neg = meanVariance(in).mean;
  }
  std::string why;
  if (!calibrationValid(out, &why)) {
    ROS_ERROR("calibrate_wheels: result is not a valid calibration (%s); nothing written", why.c_str());
    setPhase(diagnostic_msgs::DiagnosticStatus::ERROR, "not a valid calibration: " + why);
    return false;
  }
  std::ostringstream comment;
  comment << "Wheel calibration written by calibrate_wheels: mean of " << fits.size()
          << " runs.\nEach key is [left, right]; speeds rad/s, duties [-1..1], forward positive."
          << (kinematics_.hasWheelRadius() || kinematics_.hasTrack()
                  ? "\nwheel_radius / track: the starting calibration's odometry calibration, unchanged."
                  : "");
  const std::string tmp = output_ + ".tmp";
  {
    std::ofstream f(tmp);
    f << calibrationToYaml(out, comment.str(), kinematics_);
    if (!f) {
      ROS_ERROR("calibrate_wheels: cannot write %s", tmp.c_str());
      return false;
    }
  }
  if (std::rename(tmp.c_str(), output_.c_str()) != 0) {
    ROS_ERROR("calibrate_wheels: cannot rename %s to %s", tmp.c_str(), output_.c_str());
    return false;
  }
  setPhase(diagnostic_msgs::DiagnosticStatus::OK, "done: wrote " + output_);
  ROS_INFO("calibrate_wheels: done. polarities motor [%d, %d] encoder [%d, %d]; wrote %s",
           out[0].motor_polarity, out[1].motor_polarity, out[0].encoder_polarity,
           out[1].encoder_polarity, output_.c_str());
  return true;
}

}  // namespace mbot_firmware_bridge
