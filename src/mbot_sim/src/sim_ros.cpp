#include "sim_ros.h"

#include <geometry_msgs/Twist.h>
#include <mbot_msgs/WheelPwm.h>
#include <ros/package.h>
#include <rosgraph_msgs/Clock.h>
#include <sensor_msgs/Image.h>
#include <std_msgs/Bool.h>
#include <std_msgs/Float32.h>

#include <boost/make_shared.hpp>
#include <chrono>
#include <cmath>
#include <limits>
#include <thread>

#include "mbot_common/ros/ros_params.h"
#include "msg_conversion.h"

namespace mbot_sim {

SimNode::SimNode(const ros::NodeHandle& nh, const ros::NodeHandle& pnh) : nh_(nh), pnh_(pnh) {
  nh_.setCallbackQueue(&queue_);
}

SimNode::~SimNode() { stopCamera(); }

bool SimNode::init() {
  SimNodeConfig config;
  if (!mbot_common::readRosParams(pnh_, "mbot_sim", &config, readSimNodeConfig<mbot_common::RosParams&>)) {
    ros::shutdown();
    return false;
  }
  node_opts_ = config.node;
  const SimulatorOptions& opts = config.sim;
  GridWorld world;
  try {
    world = makeWorld(node_opts_.world, node_opts_.resolution, config.maze, node_opts_.unknown_is_wall);
    ROS_INFO_STREAM("mbot_sim: world '" << world.name() << "' " << world.width() << " x "
                    << world.height() << " cells at " << world.resolution() << " m, "
                    << world.occupiedCount() << " occupied");
    scene_ = makeScene(node_opts_.world, world);
  } catch (const std::exception& e) {
    ROS_FATAL_STREAM("mbot_sim: parameter '~world' ('" << node_opts_.world << "'): " << e.what());
    ros::shutdown();
    return false;
  }
  if (!node_opts_.scene_file.empty()) {
    try {
      addSceneObjects(loadSceneYaml(node_opts_.scene_file, "scene file"), &scene_);
    } catch (const std::exception& e) {
      ROS_FATAL_STREAM("mbot_sim: parameter '~scene_file': " << e.what());
      ros::shutdown();
      return false;
    }
  }
  try {
    sim_ = std::make_unique<Simulator>(opts, std::move(world), scene_.pallets);
  } catch (const std::exception& e) {
    ROS_FATAL_STREAM("mbot_sim: cannot start in world '" << node_opts_.world << "'"
                     << (node_opts_.scene_file.empty() ? "" : " with scene file '" + node_opts_.scene_file + "'")
                     << ": " << e.what());
    ros::shutdown();
    return false;
  }
  if (!scene_.pallets.empty()) {
    ROS_INFO_STREAM("mbot_sim: " << scene_.pallets.size() << " pallets (ground_truth/pallets)");
  }
  if (config.camera.enabled && !initCamera(config.camera, opts.seed)) {
    ros::shutdown();
    return false;
  }
  wheel_pub_ = nh_.advertise<mbot_msgs::WheelState>("wheel_state", 1000);
  imu_pub_ = nh_.advertise<sensor_msgs::Imu>("imu", 1000);
  scan_pub_ = nh_.advertise<sensor_msgs::LaserScan>("scan", 5);
  truth_pub_ = nh_.advertise<nav_msgs::Odometry>("ground_truth/odom", 20);
  collision_pub_ = nh_.advertise<std_msgs::Bool>("ground_truth/collision", 5, true);
  diagnostics_ = std::make_unique<diagnostic_updater::Updater>(nh_, pnh_);
  diagnostics_->setHardwareID("simulator");
  diagnostics_->add("simulator", this, &SimNode::diagnostics);
  clearance_pub_ = nh_.advertise<std_msgs::Float32>("ground_truth/clearance", 20);
  clock_pub_ = nh_.advertise<rosgraph_msgs::Clock>("/clock", 10);
  cmd_sub_ = nh_.subscribe("cmd_vel", 10, &SimNode::onCmdVel, this, ros::TransportHints().tcpNoDelay());
  pwm_sub_ = nh_.subscribe("motor_pwm_cmd", 10, &SimNode::onPwm, this, ros::TransportHints().tcpNoDelay());
  lift_sub_ = nh_.subscribe("forklift/lift_pwm", 10, &SimNode::onLiftPwm, this, ros::TransportHints().tcpNoDelay());
  lift_pub_ = nh_.advertise<mbot_msgs::LiftEncoder>("forklift/lift_encoder", 100);
  lift_height_pub_ = nh_.advertise<std_msgs::Float32>("ground_truth/lift_height", 20);
  pallets_pub_ = nh_.advertise<mbot_msgs::PalletArray>("ground_truth/pallets", 20);
  markers_pub_ = nh_.advertise<visualization_msgs::MarkerArray>("ground_truth/pallet_markers", 1, true);
  // Every cone of the scene (the world's and the scene file's), latched once: the truth for
  // missions and tests that score the cone detector.
  cones_pub_ = nh_.advertise<mbot_msgs::ConeArray>("ground_truth/cones", 1, true);
  cones_pub_.publish(conesToMsg(scene_.cones, node_opts_.map_frame, toRosTime(0.0)));
  markers_shown_ = sim_->palletStates();
  markers_pub_.publish(palletMarkers(markers_shown_, sim_->pallets(), node_opts_.map_frame, toRosTime(0.0)));
  std_msgs::Bool b;
  b.data = false;
  collision_pub_.publish(b);
  if (node_opts_.publish_world_map) {
    // The world itself, for rviz and for scoring maps against it (latched, published once).
    map_pub_ = nh_.advertise<nav_msgs::OccupancyGrid>("ground_truth/map", 1, true);
    map_pub_.publish(toMsg(sim_->world(), node_opts_.map_frame, toRosTime(0.0)));
  }
  ROS_INFO_STREAM("mbot_sim: seed " << opts.seed << ", speedup "
                  << (node_opts_.speedup > 0.0 ? std::to_string(node_opts_.speedup) : "max")
                  << ", start (" << opts.start.x << ", " << opts.start.y << ", " << opts.start.theta << ")");
  return true;
}

bool SimNode::initCamera(const CameraNodeOptions& opts, int seed) {
  camera_opts_ = opts;
  const std::string path =
      opts.info_file.empty() ? ros::package::getPath("mbot_sim") + "/config/camera_info.yaml" : opts.info_file;
  CameraInfoFile info;
  try {
    info = loadCameraInfoYaml(path);
  } catch (const std::exception& e) {
    ROS_FATAL_STREAM("mbot_sim: parameter '~camera_info_file': " << e.what());
    return false;
  }
  // The mount: the URDF's camera joints when robot_description is set (as robot_state_publisher
  // publishes them), else ~camera_x, camera_y, camera_z, camera_pitch.
  camera_mount_ = opts.mount.baseToOptical();
  std::string key, urdf;
  if (nh_.searchParam("robot_description", key) && nh_.getParam(key, urdf)) {
    try {
      camera_mount_ = cameraFromUrdf(urdf);
      ROS_INFO_STREAM("mbot_sim: camera mount from " << key << ": camera_optical at (" << camera_mount_.translation[0]
                      << ", " << camera_mount_.translation[1] << ", " << camera_mount_.translation[2]
                      << ") on base_link");
    } catch (const std::exception& e) {
      ROS_WARN_STREAM("mbot_sim: " << key << " has no usable camera joints (" << e.what()
                      << "); using ~camera_x, camera_y, camera_z, camera_pitch");
    }
  }
  CameraRendererOptions ro = opts.render;
  ro.intrinsics = info.intrinsics;
  ro.seed = seed;
  try {
    renderer_ = std::make_unique<CameraRenderer>(ro, sim_->world(), scene_);
  } catch (const std::exception& e) {
    ROS_FATAL_STREAM("mbot_sim: camera: " << e.what());
    return false;
  }
  camera_info_ = toMsg(info, opts.frame);
  image_pub_ = nh_.advertise<sensor_msgs::Image>("camera/image_raw", 2);
  info_pub_ = nh_.advertise<sensor_msgs::CameraInfo>("camera/camera_info", 10);
  ROS_INFO_STREAM("mbot_sim: camera " << info.intrinsics.width << " x " << info.intrinsics.height << " at "
                  << opts.rate << " Hz (" << path << "), " << scene_.tags.size() << " tags, " << scene_.cones.size()
                  << " cones, walls " << scene_.wall_height << " m high");
  return true;
}

void SimNode::stepCamera() {
  const int64_t due = static_cast<int64_t>(std::llround(camera_index_ * 1e9 / camera_opts_.rate));
  if (sim_->timeNs() < due) return;
  ++camera_index_;
  const ros::Time stamp = toRosTime(sim_->time());
  if (image_pub_.getNumSubscribers() > 0) {
    // The ground-truth pose at the stamp (the simulator has just stepped to this instant), for
    // the render thread; the physics goes on while it renders. Every frame is rendered: wait
    // while the previous one is still in progress.
    CameraFrame frame;
    frame.stamp = stamp;
    frame.camera = cameraPoseInWorld(sim_->pose(), camera_mount_);
    frame.yaw_rate = sim_->yawRate();
    frame.pallets = sim_->palletStates();
    std::unique_lock<std::mutex> lock(camera_mutex_);
    camera_cv_.wait(lock, [this] { return !camera_busy_; });
    camera_frame_ = frame;
    camera_busy_ = true;
    camera_cv_.notify_all();
  }
  camera_info_.header.stamp = stamp;
  info_pub_.publish(camera_info_);
}

void SimNode::cameraLoop() {
  std::unique_lock<std::mutex> lock(camera_mutex_);
  while (true) {
    camera_cv_.wait(lock, [this] { return camera_busy_ || camera_stop_; });
    if (!camera_busy_) return;  // stopped with nothing pending
    const CameraFrame frame = camera_frame_;
    lock.unlock();
    boost::shared_ptr<sensor_msgs::Image> img = boost::make_shared<sensor_msgs::Image>();
    img->header.stamp = frame.stamp;
    img->header.frame_id = camera_opts_.frame;
    img->width = static_cast<uint32_t>(renderer_->options().intrinsics.width);
    img->height = static_cast<uint32_t>(renderer_->options().intrinsics.height);
    img->encoding = "rgb8";
    img->is_bigendian = 0;
    img->step = img->width * 3;
    try {
      renderer_->render(frame.camera, frame.yaw_rate, &img->data, nullptr, &frame.pallets);
      image_pub_.publish(img);
    } catch (const std::exception& e) {
      ROS_ERROR_STREAM_THROTTLE(1.0, "mbot_sim: camera frame at " << frame.stamp << " not published: " << e.what());
    }
    lock.lock();
    camera_busy_ = false;
    camera_cv_.notify_all();
  }
}

void SimNode::stopCamera() {
  if (!camera_thread_.joinable()) return;
  {
    std::lock_guard<std::mutex> lock(camera_mutex_);
    camera_stop_ = true;
  }
  camera_cv_.notify_all();
  camera_thread_.join();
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

void SimNode::onLiftPwm(const std_msgs::Float32ConstPtr& msg) {
  const CommandResult r = sim_->commandLift(msg->data);
  if (r == CommandResult::kRejected) {
    ROS_WARN_STREAM_THROTTLE(1.0, "mbot_sim: ignoring forklift/lift_pwm with a non-finite duty (" << msg->data << ")");
  } else if (r == CommandResult::kClamped) {
    ROS_WARN_STREAM_THROTTLE(1.0, "mbot_sim: forklift/lift_pwm duty " << msg->data << " clamped to [-1, 1]");
  }
}

std::string SimNode::describeContact(const Contact& c) const {
  auto pallet = [this](int i) {
    std::string s = "pallet " + std::to_string(i);
    if (i >= 0 && i < static_cast<int>(sim_->pallets().size()) && sim_->pallets()[i].tag_id >= 0) {
      s += " (tag " + std::to_string(sim_->pallets()[i].tag_id) + ")";
    }
    return s;
  };
  switch (c.kind) {
    case ContactKind::kBody: return "the robot hit " + pallet(c.pallet);
    case ContactKind::kForks: return "the forks hit " + pallet(c.pallet);
    case ContactKind::kCarriedWall: return "the carried " + pallet(c.pallet) + " hit a wall";
    case ContactKind::kCarriedPallet: return "the carried " + pallet(c.pallet) + " hit " + pallet(c.other);
    default: return "the robot hit a wall";
  }
}

void SimNode::publishClock() {
  rosgraph_msgs::Clock c;
  c.clock = toRosTime(sim_->time());
  clock_pub_.publish(c);
}

void SimNode::diagnostics(diagnostic_updater::DiagnosticStatusWrapper& st) {
  using diagnostic_msgs::DiagnosticStatus;
  const double speedup = node_opts_.speedup;
  st.addf("simulated time s", "%.2f", sim_->time());
  st.addf("real-time factor", "%.2f", diag_rtf_);
  st.add("target speed-up", speedup > 0.0 ? std::to_string(speedup) : std::string("as fast as possible"));
  st.add("contacts", std::to_string(collisions_));
  st.add("in contact", was_collided_ ? "true" : "false");
  if (was_collided_) {
    st.summary(DiagnosticStatus::WARN, "the robot touches an obstacle");
  } else if (speedup > 0.0 && diag_rtf_ < 0.8 * speedup) {
    st.summaryf(DiagnosticStatus::WARN, "real-time factor %.2f, below the speed-up %.2f (CPU too slow)", diag_rtf_, speedup);
  } else {
    st.summaryf(DiagnosticStatus::OK, "real-time factor %.2f", diag_rtf_);
  }
}

void SimNode::publish(const SimOutputs& out) {
  for (const auto& s : out.wheel_states) wheel_pub_.publish(toMsg(s));
  for (const auto& s : out.imu) imu_pub_.publish(toMsg(s, node_opts_.imu_frame));
  for (const auto& s : out.scans) scan_pub_.publish(toMsg(s, node_opts_.laser_frame));
  for (const auto& s : out.ground_truth) {
    truth_pub_.publish(toMsg(s, node_opts_.map_frame, node_opts_.base_frame));
    // The true distance to the nearest wall, the measure the collision check uses (exact
    // distance transform, robot centre's cell to the nearest occupied cell). +Inf (no wall)
    // is published as the largest float: never NaN or Inf on a topic.
    std_msgs::Float32 c;
    const double clearance = sim_->world().clearance(s.pose.x, s.pose.y);
    c.data = std::isfinite(clearance) ? static_cast<float>(clearance) : std::numeric_limits<float>::max();
    clearance_pub_.publish(c);
    if (s.collided != was_collided_) {
      was_collided_ = s.collided;
      std_msgs::Bool b;
      b.data = s.collided;
      collision_pub_.publish(b);
      if (s.collided) {
        ++collisions_;
        ROS_WARN_STREAM_THROTTLE(1.0, "mbot_sim: " << describeContact(s.contact) << " at (" << s.pose.x << ", "
                                          << s.pose.y << ")");
      }
    }
    std_msgs::Float32 h;
    h.data = static_cast<float>(s.lift_height);
    lift_height_pub_.publish(h);
  }
  for (const auto& s : out.lift_encoder) lift_pub_.publish(toMsg(s));
  for (const auto& s : out.pallets) {
    pallets_pub_.publish(toMsg(s, sim_->pallets(), node_opts_.map_frame));
    // The latched markers follow the pallets: refreshed when one moved or changed state.
    bool moved = false;
    for (size_t i = 0; i < s.pallets.size() && !moved; ++i) {
      const PalletState& a = s.pallets[i];
      const PalletState& b = markers_shown_[i];
      moved = a.carried != b.carried || a.lift != b.lift || a.pose.x != b.pose.x || a.pose.y != b.pose.y ||
              a.pose.theta != b.pose.theta;
    }
    if (moved) {
      markers_shown_ = s.pallets;
      markers_pub_.publish(palletMarkers(markers_shown_, sim_->pallets(), node_opts_.map_frame, toRosTime(s.stamp)));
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
  Clock::time_point report_wall = wall_ref, diag_wall = wall_ref;
  int64_t report_sim_ns = sim_ref_ns, diag_sim_ns = sim_ref_ns;
  SimOutputs out;
  // The camera renders and publishes on its own thread (stepCamera hands it the frames).
  if (renderer_ && !camera_thread_.joinable()) camera_thread_ = std::thread(&SimNode::cameraLoop, this);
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
    if (renderer_) stepCamera();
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
    const double diag_wall_s = std::chrono::duration<double>(now - diag_wall).count();
    if (diag_wall_s >= 1.0) {
      diag_rtf_ = (sim_->timeNs() - diag_sim_ns) * 1e-9 / diag_wall_s;
      diag_wall = now;
      diag_sim_ns = sim_->timeNs();
      diagnostics_->force_update();
    }
    const double report_wall_s = std::chrono::duration<double>(now - report_wall).count();
    if (report_wall_s >= 10.0) {
      ROS_INFO_STREAM("mbot_sim: simulated time " << sim_->time() << " s, real-time factor "
                      << (sim_->timeNs() - report_sim_ns) * 1e-9 / report_wall_s);
      report_wall = now;
      report_sim_ns = sim_->timeNs();
    }
  }
  stopCamera();
}

}  // namespace mbot_sim
