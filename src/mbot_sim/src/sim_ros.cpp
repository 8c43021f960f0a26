#include "sim_ros.h"

#include <geometry_msgs/Twist.h>
#include <mbot_firmware_bridge/ros_params.h>
#include <mbot_msgs/WheelPwm.h>
#include <rosgraph_msgs/Clock.h>
#include <std_msgs/Bool.h>

#include <chrono>
#include <cmath>
#include <sstream>
#include <thread>
#include <vector>

#include "msg_conversion.h"

namespace mbot_sim {
namespace {

// Reads a [left, right] list; absent keeps `value`. False with the reason otherwise.
template <typename T>
bool readPair(const ros::NodeHandle& nh, const std::string& key, std::array<T, 2>* value,
              std::string* why) {
  if (!nh.hasParam(key)) return true;
  std::vector<double> v;
  if (!nh.getParam(key, v) || v.size() != 2 || !std::isfinite(v[0]) || !std::isfinite(v[1])) {
    *why = "parameter '" + nh.resolveName(key) + "' must be a list of two numbers [left, right]";
    return false;
  }
  (*value)[0] = static_cast<T>(v[0]);
  (*value)[1] = static_cast<T>(v[1]);
  return true;
}

}  // namespace

bool readSimParameters(const ros::NodeHandle& pnh, SimulatorOptions* o, SimNodeOptions* n,
                       std::string* why) {
  std::string err;
  pnh.param("world", n->world, n->world);
  pnh.param("resolution", n->resolution, n->resolution);
  pnh.param("speedup", n->speedup, n->speedup);
  pnh.param("clock_rate", n->clock_rate, n->clock_rate);
  pnh.param("map_frame", n->map_frame, n->map_frame);
  pnh.param("base_frame", n->base_frame, n->base_frame);
  pnh.param("laser_frame", n->laser_frame, n->laser_frame);
  pnh.param("imu_frame", n->imu_frame, n->imu_frame);
  pnh.param("publish_world_map", n->publish_world_map, n->publish_world_map);
  if (!(std::isfinite(n->speedup) && n->speedup >= 0.0 && n->speedup <= 10000.0)) {
    *why = "parameter '~speedup' must be in [0, 10000] (0 = as fast as possible)";
    return false;
  }
  if (!(std::isfinite(n->clock_rate) && n->clock_rate >= 1.0 && n->clock_rate <= 100000.0)) {
    *why = "parameter '~clock_rate' must be in [1, 100000] Hz";
    return false;
  }
  if (!(n->resolution >= 0.005 && n->resolution <= 0.1)) {
    *why = "parameter '~resolution' must be in [0.005, 0.1] m";
    return false;
  }

  int seed = static_cast<int>(o->seed);
  pnh.param("seed", seed, seed);
  if (seed < 0) {
    *why = "parameter '~seed' must be >= 0";
    return false;
  }
  o->seed = static_cast<unsigned>(seed);
  pnh.param("physics_rate", o->physics_rate, o->physics_rate);
  pnh.param("firmware_rate", o->firmware_rate, o->firmware_rate);
  pnh.param("ground_truth_rate", o->ground_truth_rate, o->ground_truth_rate);
  pnh.param("cmd_timeout", o->cmd_timeout, o->cmd_timeout);
  pnh.param("max_linear", o->max_linear, o->max_linear);
  pnh.param("max_angular", o->max_angular, o->max_angular);
  pnh.param("start_x", o->start.x, o->start.x);
  pnh.param("start_y", o->start.y, o->start.y);
  pnh.param("start_yaw", o->start.yaw, o->start.yaw);

  // The true robot.
  RobotTruthOptions& t = o->truth;
  std::array<double, 2> sp{{t.motor[0].slope_pos, t.motor[1].slope_pos}};
  std::array<double, 2> ip{{t.motor[0].intercept_pos, t.motor[1].intercept_pos}};
  std::array<double, 2> sn{{t.motor[0].slope_neg, t.motor[1].slope_neg}};
  std::array<double, 2> in{{t.motor[0].intercept_neg, t.motor[1].intercept_neg}};
  if (!readPair(pnh, "motor_truth/slope_pos", &sp, why) ||
      !readPair(pnh, "motor_truth/intercept_pos", &ip, why) ||
      !readPair(pnh, "motor_truth/slope_neg", &sn, why) ||
      !readPair(pnh, "motor_truth/intercept_neg", &in, why) ||
      !readPair(pnh, "motor_truth/motor_wiring", &t.motor_wiring, why) ||
      !readPair(pnh, "motor_truth/encoder_wiring", &t.encoder_wiring, why) ||
      !readPair(pnh, "kinematics_truth/wheel_radius", &t.wheel_radius, why)) {
    return false;
  }
  double tau = t.motor[0].time_constant, noise = t.motor[0].speed_noise;
  pnh.param("motor_truth/time_constant", tau, tau);
  pnh.param("motor_truth/speed_noise", noise, noise);
  for (int i = 0; i < 2; ++i) {
    t.motor[i].slope_pos = sp[i];
    t.motor[i].intercept_pos = ip[i];
    t.motor[i].slope_neg = sn[i];
    t.motor[i].intercept_neg = in[i];
    t.motor[i].time_constant = tau;
    t.motor[i].speed_noise = noise;
  }
  pnh.param("kinematics_truth/track", t.track, t.track);
  pnh.param("ticks_per_rev", t.ticks_per_rev, t.ticks_per_rev);
  pnh.param("slip/base", t.slip.base, t.slip.base);
  pnh.param("slip/accel_threshold", t.slip.accel_threshold, t.slip.accel_threshold);
  pnh.param("slip/accel_gain", t.slip.accel_gain, t.slip.accel_gain);
  pnh.param("slip/turn_scrub", t.slip.turn_scrub, t.slip.turn_scrub);
  pnh.param("slip/noise", t.slip.noise, t.slip.noise);
  pnh.param("slip/noise_time_constant", t.slip.noise_time_constant, t.slip.noise_time_constant);
  pnh.param("slip/max", t.slip.max, t.slip.max);
  pnh.param("collision/enabled", t.collision, t.collision);
  pnh.param("collision/robot_radius", t.robot_radius, t.robot_radius);

  // Sensors.
  ImuOptions& imu = o->imu;
  pnh.param("imu/rate", imu.rate, imu.rate);
  pnh.param("imu/gyro_bias", imu.gyro_bias, imu.gyro_bias);
  pnh.param("imu/gyro_bias_walk", imu.gyro_bias_walk, imu.gyro_bias_walk);
  pnh.param("imu/gyro_noise", imu.gyro_noise, imu.gyro_noise);
  pnh.param("imu/accel_noise", imu.accel_noise, imu.accel_noise);
  pnh.param("imu/gravity", imu.gravity, imu.gravity);
  pnh.param("imu/provide_orientation", imu.provide_orientation, imu.provide_orientation);
  LidarOptions& l = o->lidar;
  pnh.param("lidar/enabled", o->lidar_enabled, o->lidar_enabled);
  pnh.param("lidar/beams", l.beams, l.beams);
  pnh.param("lidar/rate", l.rate, l.rate);
  pnh.param("lidar/range_min", l.range_min, l.range_min);
  pnh.param("lidar/range_max", l.range_max, l.range_max);
  pnh.param("lidar/range_noise", l.range_noise, l.range_noise);
  pnh.param("lidar/dropout_probability", l.dropout_probability, l.dropout_probability);
  pnh.param("lidar/x", l.mount.x, l.mount.x);
  pnh.param("lidar/y", l.mount.y, l.mount.y);
  pnh.param("lidar/yaw", l.mount.yaw, l.mount.yaw);

  // What the virtual firmware believes: the controller and the calibration file.
  if (!mbot_firmware_bridge::readControllerOptions(pnh, "controller", &o->controller, &err) ||
      !mbot_firmware_bridge::readCalibration(pnh, "calibration", &o->calibration, &err)) {
    *why = err;
    return false;
  }
  if (!o->valid(&err)) {
    *why = "invalid simulator parameter (private namespace '" + pnh.getNamespace() + "'): " + err;
    return false;
  }
  return true;
}

SimNode::SimNode(const ros::NodeHandle& nh, const ros::NodeHandle& pnh) : nh_(nh), pnh_(pnh) {
  nh_.setCallbackQueue(&queue_);
}

bool SimNode::init() {
  SimulatorOptions opts;
  std::string why;
  if (!readSimParameters(pnh_, &opts, &node_opts_, &why)) {
    ROS_FATAL_STREAM("mbot_sim: " << why);
    ros::shutdown();
    return false;
  }
  try {
    GridWorld world = makeWorld(node_opts_.world, node_opts_.resolution);
    ROS_INFO_STREAM("mbot_sim: world '" << world.name() << "' " << world.width() << " x "
                    << world.height() << " cells at " << world.resolution() << " m, "
                    << world.occupiedCount() << " occupied");
    sim_ = std::make_unique<Simulator>(opts, std::move(world));
  } catch (const std::exception& e) {
    ROS_FATAL_STREAM("mbot_sim: parameter '~world' ('" << node_opts_.world << "'): " << e.what());
    ros::shutdown();
    return false;
  }
  wheel_pub_ = nh_.advertise<mbot_msgs::WheelState>("wheel_state", 1000);
  imu_pub_ = nh_.advertise<sensor_msgs::Imu>("imu", 1000);
  scan_pub_ = nh_.advertise<sensor_msgs::LaserScan>("scan", 5);
  truth_pub_ = nh_.advertise<nav_msgs::Odometry>("ground_truth/odom", 20);
  collision_pub_ = nh_.advertise<std_msgs::Bool>("ground_truth/collision", 5, true);
  clock_pub_ = nh_.advertise<rosgraph_msgs::Clock>("/clock", 10);
  cmd_sub_ = nh_.subscribe("cmd_vel", 10, &SimNode::onCmdVel, this, ros::TransportHints().tcpNoDelay());
  pwm_sub_ = nh_.subscribe("motor_pwm_cmd", 10, &SimNode::onPwm, this, ros::TransportHints().tcpNoDelay());
  std_msgs::Bool b;
  b.data = false;
  collision_pub_.publish(b);
  if (node_opts_.publish_world_map) {
    // The world itself, for rviz and for scoring maps against it (latched, published once).
    map_pub_ = nh_.advertise<nav_msgs::OccupancyGrid>("ground_truth/map", 1, true);
    nav_msgs::OccupancyGrid map = toMsg(sim_->world(), node_opts_.map_frame);
    map.header.stamp = toRosTime(0.0);
    map.info.map_load_time = map.header.stamp;
    map_pub_.publish(map);
  }
  ROS_INFO_STREAM("mbot_sim: seed " << opts.seed << ", speedup "
                  << (node_opts_.speedup > 0.0 ? std::to_string(node_opts_.speedup) : "max")
                  << ", start (" << opts.start.x << ", " << opts.start.y << ", " << opts.start.yaw << ")");
  return true;
}

void SimNode::onCmdVel(const geometry_msgs::TwistConstPtr& msg) {
  const CommandResult r = sim_->commandVelocity(msg->linear.x, msg->angular.z);
  if (r == CommandResult::kRejected) {
    ROS_WARN_STREAM_THROTTLE(1.0, "mbot_sim: ignoring cmd_vel with a non-finite value (linear.x "
                                      << msg->linear.x << ", angular.z " << msg->angular.z << ")");
  } else if (r == CommandResult::kClamped) {
    ROS_WARN_STREAM_THROTTLE(1.0, "mbot_sim: cmd_vel (" << msg->linear.x << ", " << msg->angular.z
                                      << ") clamped to max_linear " << sim_->options().max_linear
                                      << " m/s, max_angular " << sim_->options().max_angular << " rad/s");
  }
}

void SimNode::onPwm(const mbot_msgs::WheelPwmConstPtr& msg) {
  const CommandResult r = sim_->commandPwm(msg->pwm[0], msg->pwm[1]);
  if (r == CommandResult::kRejected) {
    ROS_WARN_STREAM_THROTTLE(1.0, "mbot_sim: ignoring motor_pwm_cmd with a non-finite duty");
  } else if (r == CommandResult::kClamped) {
    ROS_WARN_STREAM_THROTTLE(1.0, "mbot_sim: motor_pwm_cmd (" << msg->pwm[0] << ", " << msg->pwm[1]
                                      << ") clamped to [-1, 1]");
  }
}

void SimNode::publishClock() {
  rosgraph_msgs::Clock c;
  c.clock = toRosTime(sim_->time());
  clock_pub_.publish(c);
}

void SimNode::publish(const SimOutputs& out) {
  for (const auto& s : out.wheel_states) wheel_pub_.publish(toMsg(s));
  for (const auto& s : out.imu) imu_pub_.publish(toMsg(s, node_opts_.imu_frame));
  for (const auto& s : out.scans) scan_pub_.publish(toMsg(s, node_opts_.laser_frame));
  for (const auto& s : out.ground_truth) {
    truth_pub_.publish(toMsg(s, node_opts_.map_frame, node_opts_.base_frame));
    if (s.collided != was_collided_) {
      was_collided_ = s.collided;
      std_msgs::Bool b;
      b.data = s.collided;
      collision_pub_.publish(b);
      if (s.collided) {
        ROS_WARN_STREAM_THROTTLE(1.0, "mbot_sim: the robot hit a wall at (" << s.pose.x << ", "
                                          << s.pose.y << ")");
      }
    }
  }
}

void SimNode::run() {
  using Clock = std::chrono::steady_clock;
  const int64_t step_ns = sim_->physicsStepNs();
  const int64_t clock_period_ns = static_cast<int64_t>(std::llround(1e9 / node_opts_.clock_rate));
  const double speedup = node_opts_.speedup;
  int64_t next_clock_ns = 0;
  Clock::time_point wall_ref = Clock::now();
  int64_t sim_ref_ns = sim_->timeNs();
  Clock::time_point report_wall = wall_ref;
  int64_t report_sim_ns = sim_ref_ns;
  SimOutputs out;
  publishClock();
  next_clock_ns += clock_period_ns;
  while (ros::ok()) {
    // Commands that arrived while the last step ran take effect now, at this simulated time.
    queue_.callAvailable(ros::WallDuration(0.0));
    out.clear();
    sim_->advanceTo(sim_->timeNs() + step_ns, &out);
    if (sim_->timeNs() >= next_clock_ns) {
      publishClock();
      next_clock_ns += clock_period_ns;
    }
    publish(out);
    const Clock::time_point now = Clock::now();
    if (speedup > 0.0) {
      const double ahead_s = (sim_->timeNs() - sim_ref_ns) * 1e-9 / speedup -
                             std::chrono::duration<double>(now - wall_ref).count();
      if (ahead_s > 0.0) {
        std::this_thread::sleep_for(std::chrono::duration<double>(ahead_s));
      } else if (ahead_s < -0.5) {
        ROS_WARN_STREAM_THROTTLE(10.0, "mbot_sim: cannot keep speedup " << speedup
                                           << " (CPU too slow); running as fast as possible");
        wall_ref = now;
        sim_ref_ns = sim_->timeNs();
      }
    }
    const double report_wall_s = std::chrono::duration<double>(now - report_wall).count();
    if (report_wall_s >= 10.0) {
      ROS_INFO_STREAM("mbot_sim: simulated time " << sim_->time() << " s, real-time factor "
                      << (sim_->timeNs() - report_sim_ns) * 1e-9 / report_wall_s);
      report_wall = now;
      report_sim_ns = sim_->timeNs();
    }
  }
}

}  // namespace mbot_sim
