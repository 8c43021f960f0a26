#include "ros_glue.h"

#include <algorithm>
#include <cmath>

#include "mbot_common/ros/msg_conversion.h"

namespace mbot_planner {

using mbot_common::GridGeometry;

namespace {
geometry_msgs::Point pointMsg(const Point2& p) {
  geometry_msgs::Point m;
  m.x = std::isfinite(p.x) ? p.x : 0.0;
  m.y = std::isfinite(p.y) ? p.y : 0.0;
  return m;
}
}  // namespace

nav_msgs::Path pathToMsg(const std::vector<Point2>& path, const std::string& frame, const ros::Time& stamp) {
  nav_msgs::Path msg;
  msg.header.frame_id = frame;
  msg.header.stamp = stamp;
  double yaw = 0.0;
  for (size_t i = 0; i < path.size(); ++i) {
    if (i + 1 < path.size()) {
      const double dx = path[i + 1].x - path[i].x, dy = path[i + 1].y - path[i].y;
      if (std::hypot(dx, dy) > 1e-9) yaw = std::atan2(dy, dx);
    }
    geometry_msgs::PoseStamped p;
    p.header = msg.header;
    p.pose.position.x = path[i].x;
    p.pose.position.y = path[i].y;
    p.pose.orientation = mbot_common::quaternionFromYaw(yaw);
    msg.poses.push_back(p);
  }
  return msg;
}

bool pathFromMsg(const nav_msgs::Path& msg, std::vector<Point2>* path, std::string* why) {
  path->clear();
  for (size_t i = 0; i < msg.poses.size(); ++i) {
    const auto& p = msg.poses[i].pose.position;
    if (!std::isfinite(p.x) || !std::isfinite(p.y)) {
      *why = "pose " + std::to_string(i) + " is not finite";
      path->clear();
      return false;
    }
    path->push_back({p.x, p.y});
  }
  return true;
}

nav_msgs::OccupancyGrid inflatedZoneToMsg(const ObstacleDistanceGrid& grid, const std::vector<int8_t>& map_values,
                                          double radius, double margin, const std::string& frame, const ros::Time& stamp) {
  const auto& d = grid.distances();
  std::vector<int8_t> data(d.size(), 0);
  for (size_t i = 0; i < d.size(); ++i) {
    if (i < map_values.size() && map_values[i] < 0) {
      data[i] = -1;
    } else if (d[i] < radius) {
      data[i] = 100;
    } else if (d[i] < radius + margin) {
      data[i] = 50;
    }
  }
  return mbot_common::gridToRos(grid.geometry(), data, frame, stamp);
}

nav_msgs::OccupancyGrid distanceGridToMsg(const ObstacleDistanceGrid& grid, double display_max,
                                          const std::string& frame, const ros::Time& stamp) {
  const auto& d = grid.distances();
  std::vector<int8_t> data(d.size());
  for (size_t i = 0; i < d.size(); ++i) {
    const double v = 100.0 * (1.0 - std::min(1.0, d[i] / display_max));
    data[i] = static_cast<int8_t>(std::lround(v));
  }
  return mbot_common::gridToRos(grid.geometry(), data, frame, stamp);
}

uint8_t planStatusError(PlanError e) {
  using S = mbot_msgs::PlanStatus;
  switch (e) {
    case PlanError::kNone: return S::NONE;
    case PlanError::kStartOutsideMap: return S::START_OUTSIDE_MAP;
    case PlanError::kGoalOutsideMap: return S::GOAL_OUTSIDE_MAP;
    case PlanError::kStartNotSafe: return S::START_NOT_SAFE;
    case PlanError::kGoalNotSafe: return S::GOAL_NOT_SAFE;
    case PlanError::kNoPath: return S::NO_PATH;
    case PlanError::kTimeout: return S::TIMEOUT;
  }
  return S::NO_PATH;
}

std::string planStatusErrorName(uint8_t error) {
  using S = mbot_msgs::PlanStatus;
  switch (error) {
    case S::NONE: return "";
    case S::START_OUTSIDE_MAP: return planErrorName(PlanError::kStartOutsideMap);
    case S::GOAL_OUTSIDE_MAP: return planErrorName(PlanError::kGoalOutsideMap);
    case S::START_NOT_SAFE: return planErrorName(PlanError::kStartNotSafe);
    case S::GOAL_NOT_SAFE: return planErrorName(PlanError::kGoalNotSafe);
    case S::NO_PATH: return planErrorName(PlanError::kNoPath);
    case S::TIMEOUT: return planErrorName(PlanError::kTimeout);
    case S::NO_MAP: return "NoMap";
    case S::NO_ROBOT_POSE: return "NoRobotPose";
    case S::WRONG_FRAME: return "WrongFrame";
  }
  return "Unknown";
}

mbot_msgs::PlanStatus planStatusToMsg(const PlanResult& r, const std::string& source, double time_ms,
                                      const std::string& frame, const ros::Time& stamp) {
  mbot_msgs::PlanStatus s;
  s.header.frame_id = frame;
  s.header.stamp = stamp;
  s.source = source;
  s.found = r.found();
  s.error = planStatusError(r.error);
  s.error_name = planStatusErrorName(s.error);
  s.message = r.message;
  s.start = pointMsg(r.start);
  s.goal = pointMsg(r.goal);
  s.waypoints = static_cast<uint32_t>(r.path.size());
  s.length_m = r.length_m;
  s.min_clearance_m = r.found() ? r.min_clearance_m : 0.0;
  s.expansions = static_cast<uint32_t>(std::max(0, r.expansions));
  s.time_ms = time_ms;
  s.start_adjusted = r.start_adjusted;
  s.goal_adjusted = r.goal_adjusted;
  return s;
}

mbot_msgs::PlanStatus nodeFailureStatus(uint8_t error, const std::string& message, const std::string& source,
                                        const Point2& start, const Point2& goal, const std::string& frame,
                                        const ros::Time& stamp) {
  mbot_msgs::PlanStatus s;
  s.header.frame_id = frame;
  s.header.stamp = stamp;
  s.source = source;
  s.found = false;
  s.error = error;
  s.error_name = planStatusErrorName(error);
  s.message = message;
  s.start = pointMsg(start);
  s.goal = pointMsg(goal);
  return s;
}

}  // namespace mbot_planner
