// Conversions between the simulator core's samples and ROS messages (ROS glue). wheel_state,
// imu and odometry are filled by mbot_firmware_bridge's helpers (the same topics as the robot),
// the world map by mbot_common's gridToRos.
#pragma once

#include <mbot_msgs/ConeArray.h>
#include <mbot_msgs/LiftEncoder.h>
#include <mbot_msgs/PalletArray.h>
#include <mbot_msgs/WheelState.h>
#include <nav_msgs/OccupancyGrid.h>
#include <nav_msgs/Odometry.h>
#include <ros/time.h>
#include <sensor_msgs/CameraInfo.h>
#include <sensor_msgs/Imu.h>
#include <sensor_msgs/LaserScan.h>
#include <visualization_msgs/MarkerArray.h>

#include <string>
#include <vector>

#include "mbot_sim/camera_renderer.h"
#include "mbot_sim/simulator.h"

namespace mbot_sim {

ros::Time toRosTime(double t);
mbot_msgs::WheelState toMsg(const WheelStateSample& s);
sensor_msgs::Imu toMsg(const ImuSample& s, const std::string& frame);
sensor_msgs::LaserScan toMsg(const LidarScan& s, const std::string& frame);
nav_msgs::Odometry toMsg(const GroundTruthSample& s, const std::string& frame,
                         const std::string& child_frame);
/// The world as an occupancy grid stamped `stamp`: 100 where occupied, 0 elsewhere (the world
/// has no unknown).
nav_msgs::OccupancyGrid toMsg(const GridWorld& world, const std::string& frame, const ros::Time& stamp);
/// camera/camera_info from a camera_calibration file (binning 0, full-image ROI), unstamped.
sensor_msgs::CameraInfo toMsg(const CameraInfoFile& info, const std::string& frame);
/// forklift/lift_encoder.
mbot_msgs::LiftEncoder toMsg(const LiftEncoderSample& s);
/// ground_truth/pallets: pallet i of `specs` (id i, its tag) at `s.pallets[i]`; pose.position.z
/// is its lift (the footprint's centre on its underside).
mbot_msgs::PalletArray toMsg(const PalletSample& s, const std::vector<PalletSpec>& specs, const std::string& frame);
/// The scene's cones (ground truth: colour name, base centre at z = 0, confidence 1, 0 sightings).
mbot_msgs::ConeArray conesToMsg(const std::vector<SceneCone>& cones, const std::string& frame, const ros::Time& stamp);
/// ground_truth/pallet_markers: per pallet a wood-coloured CUBE (namespace "pallets", id i) and
/// a TEXT_VIEW_FACING label above it ("pallets_text", "pallet i tag t", "carried" when carried).
visualization_msgs::MarkerArray palletMarkers(const std::vector<PalletState>& states,
                                              const std::vector<PalletSpec>& specs, const std::string& frame,
                                              const ros::Time& stamp);

}  // namespace mbot_sim
