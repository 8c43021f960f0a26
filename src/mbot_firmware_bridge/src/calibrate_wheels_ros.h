// ROS glue of calibrate_wheels: drives the motors open loop through motor_pwm_cmd, measures
// wheel speeds from wheel_state and the turn direction from imu, fits the calibration.
#pragma once

#include <mbot_msgs/WheelState.h>
#include <ros/ros.h>
#include <sensor_msgs/Imu.h>

#include <array>
#include <mutex>
#include <string>
#include <vector>

#include "calibrate_wheels_options.h"
#include "mbot_common/ros/node_diagnostics.h"
#include "mbot_firmware_bridge/wheel_calibration.h"
#include "mbot_firmware_bridge/wheel_calibration_fit.h"

namespace mbot_firmware_bridge {

class CalibrateWheelsRos {
 public:
  CalibrateWheelsRos(ros::NodeHandle nh, ros::NodeHandle pnh);
  bool ok() const { return ok_; }
  /// Runs the whole procedure (blocking; callbacks must be served by a spinner). Returns
  /// false when a phase failed; the motors are stopped either way.
  bool run();

 private:
  struct Measurement {
    std::array<double, 2> speed{{0, 0}};  ///< forward wheel speeds [rad/s]
    std::array<int64_t, 2> ticks{{0, 0}}; ///< forward counts
    double yaw_rate = 0.0;                ///< mean gyro z [rad/s]
    int wheel_samples = 0, imu_samples = 0;
  };
  void onWheelState(const mbot_msgs::WheelState::ConstPtr& msg);
  void onImu(const sensor_msgs::Imu::ConstPtr& msg);
  /// Holds forward duties for `duration` and measures over its second half.
  bool hold(const std::array<double, 2>& duty, double duration, Measurement* m);
  void command(const std::array<double, 2>& duty);
  bool sweepRun(int run, std::array<WheelCalibration, 2>* fit);
  bool waitForData();
  void printTable(const std::vector<RobotCalibration>& fits) const;
  /// The phase the diagnostics report (any thread).
  void setPhase(int level, const std::string& text);
  /// diagnostics: the phase, step / total steps.
  void diagnostics(diagnostic_updater::DiagnosticStatusWrapper& st);

  ros::NodeHandle nh_, pnh_;
  bool ok_ = false;
  CalibrateWheelsOptions opts_;
  std::string output_;  ///< the calibration file to write (opts_.outputPath())
  RobotCalibration start_;
  KinematicCalibration kinematics_;  ///< kept from the starting calibration (UMBmark's keys)
  std::array<int, 2> motor_corr_{{1, 1}}, encoder_corr_{{1, 1}};

  std::mutex mutex_;
  std::array<int64_t, 2> acc_ticks_{{0, 0}};
  double acc_dt_ = 0.0, acc_gyro_ = 0.0;
  int acc_wheel_ = 0, acc_imu_ = 0;
  int64_t total_wheel_ = 0, total_imu_ = 0;

  int step_ = 0, total_steps_ = 0;
  int phase_level_ = 0;
  std::string phase_ = "waiting for wheel_state and imu";
  mbot_common::NodeDiagnostics diagnostics_;
  ros::Publisher pwm_pub_;
  ros::Subscriber wheel_sub_, imu_sub_;
};

}  // namespace mbot_firmware_bridge
