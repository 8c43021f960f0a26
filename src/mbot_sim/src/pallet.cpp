#include "mbot_sim/pallet.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include "mbot_common/params.h"

namespace mbot_sim {
using mbot_common::Pose2D;

namespace {
constexpr double kInf = std::numeric_limits<double>::infinity();
constexpr int kTagIds = 587;  // tag36h11 (scene.h's kTag36h11Codes)

// Half extent of `r` projected on the unit axis (ux, uy).
inline double projectedRadius(const OrientedRect& r, double ux, double uy) {
  return r.hx * std::abs(ux * r.c + uy * r.s) + r.hy * std::abs(-ux * r.s + uy * r.c);
}
}  // namespace

OrientedRect OrientedRect::inFrame(const Pose2D& frame, double ox, double oy, double hx, double hy) {
  OrientedRect r;
  r.c = std::cos(frame.theta);
  r.s = std::sin(frame.theta);
  r.cx = frame.x + ox * r.c - oy * r.s;
  r.cy = frame.y + ox * r.s + oy * r.c;
  r.hx = hx;
  r.hy = hy;
  return r;
}

double OrientedRect::radius() const { return std::hypot(hx, hy); }

double rayRectDistance(const OrientedRect& r, double x, double y, double dx, double dy) {
  const double px = x - r.cx, py = y - r.cy;
  const double l[2] = {px * r.c + py * r.s, -px * r.s + py * r.c};
  const double d[2] = {dx * r.c + dy * r.s, -dx * r.s + dy * r.c};
  const double h[2] = {r.hx, r.hy};
  double t0 = -kInf, t1 = kInf;
  for (int a = 0; a < 2; ++a) {
    if (std::abs(d[a]) < 1e-15) {
      if (std::abs(l[a]) > h[a]) return kInf;
      continue;
    }
    double ta = (-h[a] - l[a]) / d[a], tb = (h[a] - l[a]) / d[a];
    if (ta > tb) std::swap(ta, tb);
    t0 = std::max(t0, ta);
    t1 = std::min(t1, tb);
  }
  if (t0 > t1 || t1 < 0.0) return kInf;
  return std::max(t0, 0.0);
}

double signedDistance(const OrientedRect& r, double x, double y) {
  const double px = x - r.cx, py = y - r.cy;
  const double qx = std::abs(px * r.c + py * r.s) - r.hx, qy = std::abs(-px * r.s + py * r.c) - r.hy;
  const double outside = std::hypot(std::max(qx, 0.0), std::max(qy, 0.0));
  return outside + std::min(std::max(qx, qy), 0.0);
}

double rectOverlap(const OrientedRect& a, const OrientedRect& b) {
  const double dx = b.cx - a.cx, dy = b.cy - a.cy;
  const double axes[4][2] = {{a.c, a.s}, {-a.s, a.c}, {b.c, b.s}, {-b.s, b.c}};
  double overlap = kInf;
  for (const auto& u : axes) {
    const double o = projectedRadius(a, u[0], u[1]) + projectedRadius(b, u[0], u[1]) - std::abs(dx * u[0] + dy * u[1]);
    overlap = std::min(overlap, o);
  }
  return overlap;
}

bool PalletSpec::valid(std::string* why) const {
  mbot_common::ParamCheck c(why);
  c.require(tag_id >= -1 && tag_id < kTagIds,
            "tag_id must be a tag36h11 id, 0..586, or -1 (no tag), got " + std::to_string(tag_id))
      .finite("x", x, "m")
      .finite("y", y, "m")
      .finite("yaw", yaw, "rad")
      .rangeOpenLow("width", width, 0.0, 10.0, "m")
      .rangeOpenLow("depth", depth, 0.0, 10.0, "m")
      .rangeOpenLow("height", height, 0.0, 10.0, "m")
      .require(pocket_width > 0.0 && pocket_width < width,
               "pocket_width must be in (0, width) m, got " + mbot_common::ParamRecorder::number(pocket_width))
      .require(pocket_height > 0.0 && pocket_height < height,
               "pocket_height must be in (0, height) m, got " + mbot_common::ParamRecorder::number(pocket_height))
      .require(tag_id < 0 || (tag_size > 0.0 && 1.25 * tag_size <= width && 1.25 * tag_size <= height - pocket_height),
               "tag_size must be > 0 and the tag with its white border (1.25 tag_size) must fit on the front face "
               "above the pocket (width, height - pocket_height), got " + mbot_common::ParamRecorder::number(tag_size))
      .range("load_duty", load_duty, 0.0, 1.0, "duty");
  return c.ok();
}

OrientedRect PalletSpec::footprint(const Pose2D& pose) const {
  return OrientedRect::inFrame(pose, 0.0, 0.0, 0.5 * depth, 0.5 * width);
}

std::array<OrientedRect, 2> PalletSpec::sideBlocks(const Pose2D& pose) const {
  const double side = 0.5 * (width - pocket_width);       // each block's width
  const double off = 0.5 * pocket_width + 0.5 * side;     // its centre line
  return {{OrientedRect::inFrame(pose, 0.0, -off, 0.5 * depth, 0.5 * side),
           OrientedRect::inFrame(pose, 0.0, off, 0.5 * depth, 0.5 * side)}};
}

bool ForkOptions::valid(std::string* why) const {
  mbot_common::ParamCheck c(why);
  c.range("forks/x", x, -1.0, 1.0, "m")
      .rangeOpenLow("forks/length", length, 0.0, 1.0, "m")
      .rangeOpenLow("forks/width", width, 0.0, 1.0, "m")
      .rangeOpenLow("forks/thickness", thickness, 0.0, 0.1, "m")
      .range("forks/base_height", base_height, 0.0, 0.5, "m")
      .range("forks/engage_depth", engage_depth, 0.0, length, "m");
  return c.ok();
}

OrientedRect ForkOptions::plate(const Pose2D& robot) const {
  return OrientedRect::inFrame(robot, x + 0.5 * length, 0.0, 0.5 * length, 0.5 * width);
}

bool forksEngaged(const ForkOptions& forks, const Pose2D& robot, const PalletSpec& pallet, const Pose2D& pallet_pose) {
  const Pose2D rel = mbot_common::between(pallet_pose, robot);  // the robot in the pallet's frame
  const double c = std::cos(rel.theta), s = std::sin(rel.theta);
  const double half_pocket = 0.5 * pallet.pocket_width + 1e-9;
  const double tip = forks.x + forks.length, back = forks.x, hw = 0.5 * forks.width;
  double tip_min = kInf, tip_max = -kInf;
  for (double bx : {back, tip}) {
    for (double by : {-hw, hw}) {
      const double px = rel.x + bx * c - by * s, py = rel.y + bx * s + by * c;
      if (std::abs(py) > half_pocket) return false;
      if (bx == tip) tip_min = std::min(tip_min, px), tip_max = std::max(tip_max, px);
    }
  }
  const double half_depth = 0.5 * pallet.depth;
  if (c < 0.0) return tip_max <= half_depth - forks.engage_depth + 1e-12;   // into the front face
  if (c > 0.0) return tip_min >= -half_depth + forks.engage_depth - 1e-12;  // into the back face
  return false;
}

}  // namespace mbot_sim
