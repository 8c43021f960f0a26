#include "mapping_ros.h"

#include <tf2/exceptions.h>

#include <cmath>
#include <sstream>

#include "mbot_mapping/map_io.h"
#include "mbot_mapping/msg_conversion.h"

namespace mbot_mapping {

bool readMappingParameters(const ros::NodeHandle& pnh, MappingNodeOptions* o, std::string* why) {
  auto& g = o->mapper.grid;
  auto& in = o->mapper.insert;
  pnh.param("resolution", g.resolution, g.resolution);
  pnh.param("width", g.width, g.width);
  pnh.param("height", g.height, g.height);
  pnh.param("origin_x", g.origin_x, g.origin_x);
  pnh.param("origin_y", g.origin_y, g.origin_y);
  pnh.param("grow", g.grow, g.grow);
  pnh.param("grow_margin", g.grow_margin, g.grow_margin);
  pnh.param("max_cells", g.max_cells, g.max_cells);
  pnh.param("hit_odds", in.hit_odds, in.hit_odds);
  pnh.param("miss_odds", in.miss_odds, in.miss_odds);
  pnh.param("max_range", in.max_range, in.max_range);
  pnh.param("inf_clears", in.inf_clears, in.inf_clears);
  std::string ray = rayMethodName(in.ray_method);
  pnh.param("ray_method", ray, ray);
  pnh.param("step_cells", in.step_cells, in.step_cells);
  pnh.param("deskew", o->mapper.deskew, o->mapper.deskew);
  pnh.param("pose_source", o->pose_source, o->pose_source);
  pnh.param("pose_topic", o->pose_topic, o->pose_topic);
  pnh.param("map_frame", o->map_frame, o->map_frame);
  pnh.param("base_frame", o->base_frame, o->base_frame);
  pnh.param("publish_rate", o->publish_rate, o->publish_rate);
  pnh.param("pose_wait", o->pose_wait, o->pose_wait);
  pnh.param("pose_tolerance", o->pose_tolerance, o->pose_tolerance);
  pnh.param("probability", o->values.probability, o->values.probability);
  pnh.param("log_odds_scale", o->values.log_odds_scale, o->values.log_odds_scale);
  pnh.param("save_path", o->save_path, o->save_path);
  std::ostringstream m;
  std::string w;
  if (!parseRayMethod(ray, &in.ray_method)) {
    m << "~ray_method must be bresenham or step, got '" << ray << "'";
  } else if (!g.valid(&w) || !in.valid(&w)) {
    m << "~" << w;
  } else if (o->pose_source != "tf" && o->pose_source != "topic") {
    m << "~pose_source must be tf or topic, got '" << o->pose_source << "'";
  } else if (o->pose_source == "topic" && o->pose_topic.empty()) {
    m << "~pose_topic must be a topic name when ~pose_source is topic";
  } else if (o->map_frame.empty() || o->base_frame.empty()) {
    m << "~map_frame and ~base_frame must be non-empty frame names";
  } else if (!(o->publish_rate > 0.0 && o->publish_rate <= 100.0)) {
    m << "~publish_rate must be in (0, 100] Hz, got " << o->publish_rate;
  } else if (!(o->pose_wait >= 0.0 && o->pose_wait <= 10.0)) {
    m << "~pose_wait must be in [0, 10] s, got " << o->pose_wait;
  } else if (!(o->pose_tolerance >= 0.0 && o->pose_tolerance <= 1.0)) {
    m << "~pose_tolerance must be in [0, 1] s, got " << o->pose_tolerance;
  } else if (!(o->values.log_odds_scale > 0.0 && o->values.log_odds_scale <= 10.0)) {
    m << "~log_odds_scale must be in (0, 10], got " << o->values.log_odds_scale;
  } else {
    return true;
  }
  *why = m.str();
  return false;
}

MappingNode::MappingNode(const ros::NodeHandle& nh, const ros::NodeHandle& pnh) : nh_(nh), pnh_(pnh) {}

bool MappingNode::init() {
  std::string why;
  if (!readMappingParameters(pnh_, &opts_, &why)) {
    ROS_FATAL("mapping_node: invalid parameter: %s", why.c_str());
    return false;
  }
  mapper_ = std::make_unique<Mapper>(opts_.mapper);
  tf_listener_ = std::make_unique<tf2_ros::TransformListener>(tf_buffer_, nh_);
  map_pub_ = nh_.advertise<nav_msgs::OccupancyGrid>("map", 1, true);
  scan_sub_ = nh_.subscribe("scan", 20, &MappingNode::onScan, this);
  if (opts_.pose_source == "topic") pose_sub_ = nh_.subscribe(opts_.pose_topic, 200, &MappingNode::onPose, this);
  save_srv_ = nh_.advertiseService("save_map", &MappingNode::onSave, this);
  publish_timer_ = nh_.createTimer(ros::Duration(1.0 / opts_.publish_rate), [this](const ros::TimerEvent&) { publishMap(); });
  pending_timer_ = nh_.createTimer(ros::Duration(0.05), [this](const ros::TimerEvent&) { processPending(); });
  ROS_INFO("mapping_node: %s at %.3f m, poses from %s, de-skew %s, hit %d miss %d, max range %.2f m",
           opts_.mapper.grid.grow ? "growing grid" : "fixed grid", opts_.mapper.grid.resolution,
           opts_.pose_source == "tf" ? ("tf " + opts_.map_frame + " -> " + opts_.base_frame).c_str()
                                     : pose_sub_.getTopic().c_str(),
           opts_.mapper.deskew ? "on" : "off", opts_.mapper.insert.hit_odds, opts_.mapper.insert.miss_odds,
           opts_.mapper.insert.max_range);
  return true;
}

void MappingNode::onPose(const nav_msgs::OdometryConstPtr& msg) {
  const Pose2D p = poseFromRos(msg->pose.pose);
  if (!history_.add(msg->header.stamp.toSec(), p)) {
    ROS_WARN_THROTTLE(5.0, "mapping_node: pose on %s at t = %.3f ignored (non-finite, or not newer than the last)",
                      pose_sub_.getTopic().c_str(), msg->header.stamp.toSec());
  }
  processPending();
}

void MappingNode::onScan(const sensor_msgs::LaserScanConstPtr& msg) {
  if (msg->ranges.empty() || !std::isfinite(msg->angle_min) || !std::isfinite(msg->angle_increment) ||
      !std::isfinite(msg->time_increment) || !std::isfinite(msg->range_min) || !std::isfinite(msg->range_max)) {
    ROS_WARN_THROTTLE(5.0, "mapping_node: scan at t = %.3f dropped: no ranges or a non-finite angle/time/range field",
                      msg->header.stamp.toSec());
    ++dropped_;
    return;
  }
  pending_.push_back(msg);
  while (pending_.size() > 50) {
    pending_.pop_front();
    ++dropped_;
    ROS_WARN_THROTTLE(5.0, "mapping_node: more than 50 scans wait for poses; dropping the oldest");
  }
  processPending();
}

bool MappingNode::poseAt(const ros::Time& t, Pose2D* p) {
  if (opts_.pose_source == "topic") return history_.at(t.toSec(), p, opts_.pose_tolerance);
  try {
    const auto x = tf_buffer_.lookupTransform(opts_.map_frame, opts_.base_frame, t);
    *p = poseFromRos(x.transform);
    return std::isfinite(p->x) && std::isfinite(p->y) && std::isfinite(p->theta);
  } catch (const tf2::TransformException&) {
    return false;
  }
}

bool MappingNode::laserPose(const std::string& frame, Pose2D* p) {
  if (have_laser_ && frame == laser_frame_) {
    *p = base_to_laser_;
    return true;
  }
  try {
    const auto x = tf_buffer_.lookupTransform(opts_.base_frame, frame, ros::Time(0));
    base_to_laser_ = poseFromRos(x.transform);
    laser_frame_ = frame;
    have_laser_ = true;
    *p = base_to_laser_;
    ROS_INFO("mapping_node: laser %s on %s at (%.3f, %.3f, %.3f rad)", frame.c_str(), opts_.base_frame.c_str(), p->x,
             p->y, p->theta);
    return true;
  } catch (const tf2::TransformException& e) {
    ROS_WARN_THROTTLE(5.0, "mapping_node: no tf %s -> %s: %s; scan dropped", opts_.base_frame.c_str(), frame.c_str(),
                      e.what());
    return false;
  }
}

void MappingNode::processPending() {
  while (!pending_.empty()) {
    const auto msg = pending_.front();
    const LaserScanData scan = fromRos(*msg);
    const ros::Time t0 = msg->header.stamp;
    const ros::Time t1 = t0 + ros::Duration(scan.endTime() - scan.stamp);
    Pose2D a, b, laser;
    if (poseAt(t0, &a) && poseAt(t1, &b)) {
      pending_.pop_front();
      if (!laserPose(msg->header.frame_id, &laser)) {
        ++dropped_;
        continue;
      }
      const InsertStats st = mapper_->addScan(scan, a, b, laser);
      if (st.clipped > 0) {
        ROS_WARN_THROTTLE(10.0, "mapping_node: %zu beams left the fixed-size grid (see ~grow, ~max_cells)", st.clipped);
      }
      continue;
    }
    if ((ros::Time::now() - t1).toSec() > opts_.pose_wait) {
      pending_.pop_front();
      ++dropped_;
      ROS_WARN_THROTTLE(5.0, "mapping_node: no pose covering the scan at t = %.3f .. %.3f within %.2f s; dropped (%zu so far)",
                        t0.toSec(), t1.toSec(), opts_.pose_wait, dropped_);
      continue;
    }
    break;  // wait for newer poses
  }
}

void MappingNode::publishMap() {
  nav_msgs::OccupancyGrid msg = toRos(toOccupancyMap(mapper_->grid(), opts_.values), opts_.map_frame);
  msg.header.stamp = ros::Time::now();
  msg.info.map_load_time = msg.header.stamp;
  map_pub_.publish(msg);
}

bool MappingNode::onSave(std_srvs::Trigger::Request&, std_srvs::Trigger::Response& res) {
  std::string path = opts_.save_path;
  pnh_.getParam("save_path", path);
  try {
    saveAnyMap(mapper_->grid(), path);
    res.success = true;
    res.message = "saved " + std::to_string(mapper_->scanCount()) + " scans' map to " + path;
    ROS_INFO("mapping_node: %s", res.message.c_str());
  } catch (const std::exception& e) {
    res.success = false;
    res.message = e.what();
    ROS_ERROR("mapping_node: save_map failed: %s", e.what());
  }
  return true;
}

}  // namespace mbot_mapping
