#include "odometry_ros.h"

#include <geometry_msgs/TransformStamped.h>
#include <nav_msgs/Odometry.h>

#include <algorithm>
#include <cmath>

#include "mbot_common/ros/msg_conversion.h"
#include "mbot_common/ros/ros_params.h"
#include "mbot_firmware_bridge/ros/msg_conversion.h"

namespace mbot_firmware_bridge {
namespace {

// Variance given to the axes a planar robot does not move in (z, roll, pitch; vy, vz, wx, wy).
constexpr double kPlanarVariance = 1e-6;

}  // namespace

OdometryRos::OdometryRos(ros::NodeHandle nh, ros::NodeHandle pnh) : nh_(nh), pnh_(pnh) {
  OdometryNodeConfig config;
  if (!mbot_common::readRosParams(pnh_, "odometry", &config, readOdometryNodeConfig<mbot_common::RosParams&>)) return;
  opts_ = config.odometry;
  node_opts_ = config.node;
  checker_ = WheelSampleChecker(node_opts_.max_wheel_speed / (2.0 * M_PI) * opts_.ticks_per_rev);
  odo_ = std::make_unique<DiffDriveOdometry>(opts_);

  odom_pub_ = nh_.advertise<nav_msgs::Odometry>("odom", 50);
  if (node_opts_.publish_tf) tf_ = std::make_unique<tf2_ros::TransformBroadcaster>();
  wheel_sub_ = nh_.subscribe("wheel_state", 500, &OdometryRos::onWheelState, this,
                             ros::TransportHints().tcpNoDelay());
  if (opts_.use_gyro) {
    imu_sub_ = nh_.subscribe("imu", 500, &OdometryRos::onImu, this,
                             ros::TransportHints().tcpNoDelay());
  }
  reset_srv_ = nh_.advertiseService("reset_odometry", &OdometryRos::onReset, this);
  diagnostics_.start(nh_, "none", "odometry", this, &OdometryRos::diagnostics);
  // Flushes the last wheel samples when the messages stop (nothing else would trigger it).
  flush_timer_ = nh_.createWallTimer(ros::WallDuration(std::max(node_opts_.gyro_max_latency, 0.01)),
                                     [this](const ros::WallTimerEvent&) { processPending(); });
  ok_ = true;
  const std::string mode = !opts_.use_gyro ? "encoders only"
                           : opts_.alwaysGyro() ? "gyro heading always (while healthy)"
                                                : "gyrodometry, threshold " + std::to_string(opts_.gyro_threshold) + " rad/s";
  ROS_INFO("odometry: %s, wheel radius %.6f / %.6f m (%s), track %.6f m (%s), %d ticks/rev, %s -> %s%s, "
           "publishing %s",
           mode.c_str(), opts_.radius(kLeft), opts_.radius(kRight),
           opts_.calibration.hasWheelRadius() ? "calibration" : "nominal", opts_.effectiveTrack(),
           opts_.calibration.hasTrack() ? "calibration" : "nominal", opts_.ticks_per_rev,
           node_opts_.odom_frame.c_str(), node_opts_.base_frame.c_str(),
           node_opts_.publish_tf ? " (tf)" : " (no tf)", odom_pub_.getTopic().c_str());
}

void OdometryRos::diagnostics(diagnostic_updater::DiagnosticStatusWrapper& st) {
  using diagnostic_msgs::DiagnosticStatus;
  const ros::WallTime now = ros::WallTime::now();
  const double dt = diag_time_.isZero() ? 0.0 : (now - diag_time_).toSec();
  const int64_t steps = steps_ - diag_steps_, bad_imu = gyro_nan_ + gyro_late_ - diag_bad_imu_;
  diag_steps_ = steps_;
  diag_bad_imu_ = gyro_nan_ + gyro_late_;
  diag_time_ = now;
  st.add("mode", !opts_.use_gyro ? "encoders only" : opts_.alwaysGyro() ? "gyro always" : "gyrodometry");
  st.add("steps", std::to_string(steps_));
  st.addf("steps per second", "%.1f", dt > 0.0 ? steps / dt : 0.0);
  st.addf("gyro share", "%.3f", steps_ > 0 ? static_cast<double>(gyro_steps_) / steps_ : 0.0);
  st.addf("gyro bias rad/s", "%.5f", odo_ ? odo_->gyroBias() : 0.0);
  st.addf("gyro bias sigma rad/s", "%.5f", odo_ ? odo_->gyroBiasSigma() : 0.0);
  st.add("imu samples not finite", std::to_string(gyro_nan_));
  st.add("imu samples out of order", std::to_string(gyro_late_));
  if (steps_ == 0) {
    st.summary(DiagnosticStatus::WARN, "no wheel_state yet");
  } else if (dt > 0.0 && steps == 0) {
    st.summaryf(DiagnosticStatus::WARN, "no wheel_state for %.1f s", dt);
  } else if (opts_.use_gyro && bad_imu > 0) {
    st.summaryf(DiagnosticStatus::WARN, "%ld imu samples rejected in the last second", static_cast<long>(bad_imu));
  } else {
    st.summary(DiagnosticStatus::OK, "ok");
  }
}

void OdometryRos::onImu(const sensor_msgs::Imu::ConstPtr& msg) {
  const double gz = msg->angular_velocity.z;
  if (!std::isfinite(gz)) {
    ++gyro_nan_;
    ROS_WARN_THROTTLE(5.0, "odometry: imu angular_velocity.z is not finite (%ld such samples); "
                           "ignored", static_cast<long>(gyro_nan_));
  }
  const ros::Time stamp = msg->header.stamp.isZero() ? ros::Time::now() : msg->header.stamp;
  if (stamp.toSec() < gyro_.covered() - kTimeJump) restartAfterTimeJump("imu", stamp);
  if (!gyro_.add(stamp.toSec(), gz)) {
    ++gyro_late_;
    ROS_WARN_THROTTLE(5.0, "odometry: imu sample at %.3f is older than the newest (%.3f); "
                           "ignored (%ld such samples)",
                      stamp.toSec(), gyro_.covered(), static_cast<long>(gyro_late_));
  }
  processPending();
}

void OdometryRos::onWheelState(const mbot_msgs::WheelState::ConstPtr& msg) {
  WheelSample s;
  const ros::Time stamp = msg->header.stamp.isZero() ? ros::Time::now() : msg->header.stamp;
  s.stamp = stamp.toSec();
  for (int i = 0; i < 2; ++i) {
    s.ticks[i] = msg->ticks[i];
    s.delta_ticks[i] = msg->delta_ticks[i];
  }
  s.delta_time = msg->delta_time;
  if (s.stamp < last_wheel_stamp_ - kTimeJump) restartAfterTimeJump("wheel_state", stamp);
  last_wheel_stamp_ = std::max(last_wheel_stamp_, s.stamp);
  const WheelSampleChecker::Result chk = checker_.check(s);
  if (chk.status != WheelSampleChecker::Status::kOk) {
    ROS_WARN_THROTTLE(2.0, "odometry: wheel_state at %.3f: %s%s", s.stamp,
                      WheelSampleChecker::name(chk.status),
                      chk.integrate() ? "" : "; sample skipped");
  }
  if (!chk.integrate()) return;
  pending_.push_back({stamp, chk, ros::WallTime::now()});
  processPending();
}

void OdometryRos::restartAfterTimeJump(const char* topic, const ros::Time& stamp) {
  ROS_WARN("odometry: %s stamp %.3f is more than %.1f s before the newest; time jumped back "
           "(a bag looping?): restarting the odometry at the origin",
           topic, stamp.toSec(), kTimeJump);
  checker_.reset();
  gyro_.clear();
  pending_.clear();
  odo_->reset();
  last_wheel_stamp_ = -std::numeric_limits<double>::infinity();
  last_publish_stamp_ = -std::numeric_limits<double>::infinity();
}

void OdometryRos::processPending() {
  // Wall time: in a simulation faster than real time a bound in sim time would be too short.
  const ros::WallTime now = ros::WallTime::now();
  while (!pending_.empty()) {
    const PendingStep& p = pending_.front();
    const double t = p.stamp.toSec();
    // Wait for the imu to cover this step's interval, but not longer than the latency bound
    // (a silent imu must not stop the odometry). The size bound only caps the memory: it must
    // not cut the latency bound short when wheel steps arrive fast (a bag played at 4x).
    const bool waited_enough = (now - p.arrived).toSec() > node_opts_.gyro_max_latency ||
                               pending_.size() > kMaxPendingSteps;
    if (opts_.use_gyro && gyro_.covered() < t && !waited_enough) break;
    const double gyro = opts_.use_gyro ? gyro_.mean(t - p.chk.dt, t, node_opts_.gyro_timeout)
                                       : std::numeric_limits<double>::quiet_NaN();
    if (opts_.use_gyro && !std::isfinite(gyro)) {
      ROS_WARN_THROTTLE(5.0, "odometry: no valid imu sample within ~gyro_timeout (%.3f s) of "
                             "the wheel_state at %.3f; using the encoders' heading",
                        node_opts_.gyro_timeout, t);
    }
    const OdometryStepResult r = odo_->update(p.chk.delta[0], p.chk.delta[1], p.chk.dt, gyro);
    const ros::Time stamp = p.stamp;
    pending_.pop_front();
    if (!r.accepted) continue;
    ++steps_;
    if (r.used_gyro) ++gyro_steps_;
    ROS_INFO_THROTTLE(30.0, "odometry: %ld steps, %.1f%% with the gyro's heading; gyro bias "
                            "%.5f +- %.5f rad/s from %ld still samples",
                      static_cast<long>(steps_), 100.0 * gyro_steps_ / steps_, odo_->gyroBias(),
                      odo_->gyroBiasSigma(), static_cast<long>(odo_->biasSamples()));
    // publish_rate: skip steps closer than its period to the last published one (1% slack, so
    // 220 Hz steps give a steady 50 Hz rather than alternating gaps).
    if (node_opts_.publish_rate > 0.0 && stamp.toSec() - last_publish_stamp_ < 0.99 / node_opts_.publish_rate &&
        stamp.toSec() >= last_publish_stamp_) {
      continue;
    }
    last_publish_stamp_ = stamp.toSec();
    publish(stamp);
  }
}

void OdometryRos::publish(const ros::Time& stamp) {
  const mbot_common::Pose2D& p = odo_->pose();
  nav_msgs::Odometry o = odometryToMsg(stamp, node_opts_.odom_frame, node_opts_.base_frame, p,
                                       odo_->linearVelocity(), odo_->angularVelocity());
  const Covariance3& c = odo_->poseCovariance();
  const int idx[3] = {0, 1, 5};  // x, y, yaw in the 6x6 (x y z roll pitch yaw)
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) o.pose.covariance[6 * idx[i] + idx[j]] = c[3 * i + j];
  o.pose.covariance[6 * 2 + 2] = o.pose.covariance[6 * 3 + 3] = o.pose.covariance[6 * 4 + 4] =
      kPlanarVariance;
  const Covariance2& t = odo_->twistCovariance();
  o.twist.covariance[0] = t[0];
  o.twist.covariance[5] = t[1];
  o.twist.covariance[30] = t[2];
  o.twist.covariance[35] = t[3];
  for (int k : {1, 2, 3, 4}) o.twist.covariance[6 * k + k] = kPlanarVariance;
  odom_pub_.publish(o);

  if (tf_) {
    tf_->sendTransform(mbot_common::transformStampedToRos(p, o.header.frame_id, node_opts_.base_frame, o.header.stamp));
  }
}

bool OdometryRos::onReset(mbot_msgs::ResetOdometry::Request& req,
                          mbot_msgs::ResetOdometry::Response& res) {
  if (!std::isfinite(req.x) || !std::isfinite(req.y) || !std::isfinite(req.theta)) {
    res.success = false;
    res.message = "x, y and theta must be finite";
    ROS_WARN("odometry: reset_odometry rejected: %s", res.message.c_str());
    return true;
  }
  pending_.clear();  // motion before the reset is not applied after it
  last_publish_stamp_ = -std::numeric_limits<double>::infinity();  // the reset pose goes out at once
  odo_->reset({req.x, req.y, req.theta});
  res.success = true;
  res.message = "odometry pose set";
  ROS_INFO("odometry: pose reset to (%.3f, %.3f, %.3f)", req.x, req.y, req.theta);
  return true;
}

}  // namespace mbot_firmware_bridge
