// rawlog_to_bag IN.rawlog OUT.bag [--ground-truth GT.txt] [--scan-topic /scan]
// Converts an MRPT rawlog with 2D laser scans and odometry (action-observation format: robot
// movement actions between sensory frames, or observation-only with CObservationOdometry) into
// a bag with scan (frame laser), odom + tf odom -> base_link (integrated odometry), tf_static
// base_link -> laser (the scan's sensor pose) and, with a ground-truth file (lines
// "t x y phi"), ground_truth/odom (frame map, child base_link).
#include <geometry_msgs/TransformStamped.h>
#include <mrpt/obs/CActionCollection.h>
#include <mrpt/obs/CActionRobotMovement2D.h>
#include <mrpt/obs/CObservation2DRangeScan.h>
#include <mrpt/obs/CObservationOdometry.h>
#include <mrpt/obs/CRawlog.h>
#include <mrpt/obs/CSensoryFrame.h>
#include <mrpt/poses/CPose2D.h>
#include <nav_msgs/Odometry.h>
#include <rosbag/bag.h>
#include <sensor_msgs/LaserScan.h>
#include <tf2_msgs/TFMessage.h>

#include <cmath>
#include <cstdio>
#include <fstream>
#include <limits>
#include <sstream>

#include "mbot_common/ros/msg_conversion.h"
#include "mbot_common/tool_args.h"

namespace {

struct Writer {
  rosbag::Bag bag;
  std::string scan_topic = "/scan";
  size_t scans = 0, odoms = 0, truths = 0;
  bool laser_written = false;

  void odom(const ros::Time& t, const mrpt::poses::CPose2D& p, const char* topic, const char* frame, bool with_tf) {
    nav_msgs::Odometry o;
    o.header.stamp = t;
    o.header.frame_id = frame;
    o.child_frame_id = "base_link";
    o.pose.pose.position.x = p.x();
    o.pose.pose.position.y = p.y();
    o.pose.pose.orientation = mbot_common::quaternionFromYaw(p.phi());
    bag.write(topic, t, o);
    if (with_tf) {
      tf2_msgs::TFMessage tf;
      geometry_msgs::TransformStamped x;
      x.header = o.header;
      x.child_frame_id = "base_link";
      x.transform.translation.x = p.x();
      x.transform.translation.y = p.y();
      x.transform.rotation = o.pose.pose.orientation;
      tf.transforms.push_back(x);
      bag.write("/tf", t, tf);
    }
  }

  void scan(const ros::Time& t, const mrpt::obs::CObservation2DRangeScan& s) {
    if (!laser_written) {
      tf2_msgs::TFMessage tf;
      geometry_msgs::TransformStamped x;
      x.header.stamp = t;
      x.header.frame_id = "base_link";
      x.child_frame_id = "laser";
      x.transform.translation.x = s.sensorPose.x();
      x.transform.translation.y = s.sensorPose.y();
      x.transform.translation.z = s.sensorPose.z();
      x.transform.rotation = mbot_common::quaternionFromYaw(s.sensorPose.yaw());
      tf.transforms.push_back(x);
      bag.write("/tf_static", t, tf);
      laser_written = true;
    }
    const size_t n = s.getScanSize();
    sensor_msgs::LaserScan m;
    m.header.stamp = t;
    m.header.frame_id = "laser";
    const double inc = n > 1 ? s.aperture / static_cast<double>(n - 1) : 0.0;
    m.angle_min = static_cast<float>(-0.5 * s.aperture);
    m.angle_max = static_cast<float>(0.5 * s.aperture);
    m.angle_increment = static_cast<float>(inc);
    m.range_min = 0.0f;
    m.range_max = s.maxRange;
    m.ranges.resize(n);
    for (size_t i = 0; i < n; ++i) {
      const size_t src = s.rightToLeft ? i : n - 1 - i;
      const float r = s.getScanRange(src);
      // Invalid (no echo) readings become +Inf: REP 117 "no return".
      m.ranges[i] = s.getScanRangeValidity(src) && std::isfinite(r) && r > 0.0f ? r : std::numeric_limits<float>::infinity();
    }
    bag.write(scan_topic, t, m);
    ++scans;
  }
};

}  // namespace

int main(int argc, char** argv) {
  try {
    mbot_common::ToolArgs a(argc, argv);
    const std::string gt_path = a.take("--ground-truth");
    Writer w;
    w.scan_topic = a.take("--scan-topic", w.scan_topic);
    const auto pos = a.positional();
    if (pos.size() != 2) {
      std::fprintf(stderr, "usage: rawlog_to_bag IN.rawlog OUT.bag [--ground-truth GT.txt] [--scan-topic /scan]\n");
      return 1;
    }
    mrpt::obs::CRawlog log;
    std::fprintf(stderr, "rawlog_to_bag: loading %s ...\n", pos[0].c_str());
    if (!log.loadFromRawLogFile(pos[0])) throw std::runtime_error("cannot load rawlog '" + pos[0] + "'");
    w.bag.open(pos[1], rosbag::bagmode::Write);
    mrpt::poses::CPose2D odom;  // integrated odometry
    double last_t = 0.0;
    size_t skipped = 0;
    for (size_t i = 0; i < log.size(); ++i) {
      if (i % 100 == 0 || i + 1 == log.size()) std::fprintf(stderr, "\rentry %zu / %zu", i + 1, log.size());
      switch (log.getType(i)) {
        case mrpt::obs::CRawlog::etActionCollection: {
          const auto acts = log.getAsAction(i);
          const auto mv = acts->getBestMovementEstimation();
          if (mv) odom = odom + mv->poseChange->getMeanVal();
          break;
        }
        case mrpt::obs::CRawlog::etSensoryFrame: {
          const auto sf = log.getAsObservations(i);
          for (const auto& o : *sf) {
            auto scan = std::dynamic_pointer_cast<mrpt::obs::CObservation2DRangeScan>(o);
            if (!scan) continue;
            double t = mrpt::Clock::toDouble(scan->timestamp);
            if (!(t > last_t)) t = last_t + 1e-3;  // bags need increasing, positive times
            last_t = t;
            const ros::Time rt(t);
            w.odom(rt, odom, "/odom", "odom", true);
            ++w.odoms;
            w.scan(rt, *scan);
          }
          break;
        }
        case mrpt::obs::CRawlog::etObservation: {
          const auto o = log.getAsObservation(i);
          double t = mrpt::Clock::toDouble(o->timestamp);
          if (!(t > last_t)) t = last_t + 1e-3;
          if (auto od = std::dynamic_pointer_cast<mrpt::obs::CObservationOdometry>(o)) {
            odom = od->odometry;
            last_t = t;
            w.odom(ros::Time(t), odom, "/odom", "odom", true);
            ++w.odoms;
          } else if (auto scan = std::dynamic_pointer_cast<mrpt::obs::CObservation2DRangeScan>(o)) {
            last_t = t;
            w.scan(ros::Time(t), *scan);
          } else {
            ++skipped;
          }
          break;
        }
        default:
          ++skipped;
      }
    }
    std::fprintf(stderr, "\n");
    if (!gt_path.empty()) {
      std::ifstream in(gt_path);
      if (!in) throw std::runtime_error("cannot open ground-truth file '" + gt_path + "'");
      std::string line;
      int lineno = 0;
      while (std::getline(in, line)) {
        ++lineno;
        if (line.empty() || line[0] == '#' || line[0] == '%') continue;
        std::istringstream s(line);
        double t, x, y, phi;
        if (!(s >> t >> x >> y >> phi) || !std::isfinite(t) || t <= 0.0) {
          throw std::runtime_error(gt_path + ":" + std::to_string(lineno) + ": expected 't x y phi', got '" + line + "'");
        }
        w.odom(ros::Time(t), mrpt::poses::CPose2D(x, y, phi), "/ground_truth/odom", "map", false);
        ++w.truths;
      }
    }
    w.bag.close();
    std::printf("rawlog_to_bag: %s -> %s: %zu entries, %zu scans, %zu odometry poses, %zu ground-truth poses, %zu other entries skipped\n",
                pos[0].c_str(), pos[1].c_str(), log.size(), w.scans, w.odoms, w.truths, skipped);
    return w.scans > 0 ? 0 : 2;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "rawlog_to_bag: error: %s\n", e.what());
    return 1;
  }
}
