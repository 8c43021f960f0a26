// ApproachController in closed loop with an ideal unicycle and perfect tag sightings:
// convergence from lateral / yaw offsets, never past the standoff line, no oscillation, the tag
// carried by odometry through a short gap, stop after tag_timeout.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <vector>

#include "mbot_forklift/approach_controller.h"
#include "plants.h"

using namespace mbot_forklift;
using mbot_common::Pose2D;
using mbot_forklift::testing::Unicycle;

namespace {

constexpr double kDt = 0.02;
constexpr double kDeg = M_PI / 180.0;

struct Result {
  ApproachStatus status = ApproachStatus::kNoTag;
  double time = 0.0;
  double min_normal_distance = 1e9;  // robot position along the tag's normal [m]
  int lateral_sign_changes = 0;
  double max_abs_heading = 0.0;      // heading relative to the approach axis after the first second [rad]
  Pose2D final_in_tag;               // the robot in the tag's frame
  double max_v = 0.0, max_w = 0.0, min_v = 0.0;
};

// The tag at `tag` (world = odom), the robot starting at `start`. `visible(t)` says whether the
// camera delivers a sighting at time t.
template <typename Visible>
Result simulate(const ApproachOptions& o, const Pose2D& tag, const Pose2D& start, Visible visible, double max_time = 40.0) {
  ApproachController c(o);
  Unicycle robot;
  robot.pose = start;
  Result r;
  int last_sign = 0;
  for (double t = 0.0; t < max_time; t += kDt) {
    if (visible(t)) c.observeTag(t, mbot_common::between(robot.pose, tag), robot.pose);
    const ApproachCommand cmd = c.update(t, robot.pose);
    r.status = cmd.status;
    r.time = t;
    if (cmd.status != ApproachStatus::kApproaching) break;
    r.max_v = std::max(r.max_v, cmd.v);
    r.min_v = std::min(r.min_v, cmd.v);
    r.max_w = std::max(r.max_w, std::abs(cmd.w));
    robot.step(cmd.v, cmd.w, kDt);
    const Pose2D in_tag = mbot_common::between(tag, robot.pose);
    r.min_normal_distance = std::min(r.min_normal_distance, in_tag.x);
    const double lateral = cmd.errors.lateral;
    const int s = lateral > 1e-4 ? 1 : (lateral < -1e-4 ? -1 : 0);
    if (s != 0 && last_sign != 0 && s != last_sign) ++r.lateral_sign_changes;
    if (s != 0) last_sign = s;
    if (t > 1.0) r.max_abs_heading = std::max(r.max_abs_heading, std::abs(cmd.errors.yaw));
  }
  r.final_in_tag = mbot_common::between(tag, robot.pose);
  return r;
}

const Pose2D kTag{1.5, 0.2, M_PI + 0.1};  // ahead, its face towards the robot's start, a little turned

// A start pose `ahead` m before the standoff along the normal, `lateral` m across, heading
// `yaw` off the approach direction.
Pose2D startPose(const ApproachOptions& o, double ahead, double lateral, double yaw) {
  return mbot_common::compose(kTag, Pose2D{o.standoff + ahead, lateral, M_PI + yaw});
}

}  // namespace

// 36 starts: 0.3 / 0.6 / 1.0 m before the standoff line, lateral +-0.5 / 0.25 / 0 m, yaw +-30 / 0 deg.
// The law itself: perfect sightings all around, so without the view constraint (some of these
// starts swing the tag out of any real camera's view: KeepsTheTagInTheCamerasViewFromObliqueStarts).
TEST(ApproachController, ConvergesFromLateralAndYawOffsetsWithoutOvershootOrOscillation) {
  ApproachOptions o;
  o.max_tag_bearing = 0.0;
  int cases = 0;
  for (double ahead : {0.3, 0.6, 1.0}) {
    for (double lateral : {0.5, -0.5, 0.25, 0.0}) {
      for (double yaw : {30 * kDeg, -30 * kDeg, 0.0}) {
        SCOPED_TRACE(::testing::Message() << "ahead " << ahead << " lateral " << lateral << " yaw " << yaw / kDeg);
        const Result r = simulate(o, kTag, startPose(o, ahead, lateral, yaw), [](double) { return true; });
        ++cases;
        ASSERT_EQ(r.status, ApproachStatus::kAligned) << approachStatusName(r.status);
        // At the standoff pose: along the normal, across it, facing the tag.
        EXPECT_NEAR(r.final_in_tag.x, o.standoff, 0.01);
        EXPECT_NEAR(r.final_in_tag.y, 0.0, 0.01);
        EXPECT_LE(std::abs(mbot_common::angleDiff(r.final_in_tag.theta, M_PI)), 2 * kDeg);
        // Never past the standoff line.
        EXPECT_GE(r.min_normal_distance, o.standoff - 0.002);
        // No oscillation: the lateral error changes sign at most once, the heading stays bounded.
        EXPECT_LE(r.lateral_sign_changes, 1);
        // From 0.3 m before the line with 0.5 m to the side the goal is 59 deg off the axis: the
        // robot turns almost sideways there (89 deg), but never away from the tag.
        EXPECT_LT(r.max_abs_heading, (ahead >= 0.6 ? 75 : 90) * kDeg);
        // Forward only, within the limits.
        EXPECT_GE(r.min_v, 0.0);
        EXPECT_LE(r.max_v, o.max_linear + 1e-12);
        EXPECT_LE(r.max_w, o.max_angular + 1e-12);
        EXPECT_LT(r.time, 25.0);
      }
    }
  }
  EXPECT_EQ(cases, 36);
}

TEST(ApproachController, StartingOnTheLineWithALateralOffsetIsMisaligned) {
  const ApproachOptions o;
  const Result r = simulate(o, kTag, startPose(o, 0.0, 0.05, 0.0), [](double) { return true; });
  EXPECT_EQ(r.status, ApproachStatus::kMisaligned);
  EXPECT_NEAR(r.final_in_tag.x, o.standoff, 1e-9);  // it did not move forward
}

TEST(ApproachController, AYawErrorOnTheLineIsFixedInPlace) {
  const ApproachOptions o;
  const Result r = simulate(o, kTag, startPose(o, 0.002, 0.003, 10 * kDeg), [](double) { return true; });
  ASSERT_EQ(r.status, ApproachStatus::kAligned);
  EXPECT_LE(std::abs(mbot_common::angleDiff(r.final_in_tag.theta, M_PI)), 0.5 * o.yaw_tolerance + 1e-9);
  EXPECT_NEAR(r.final_in_tag.x, o.standoff + 0.002, 1e-9);
}

TEST(ApproachController, ABriefGapIsBridgedByOdometry) {
  const ApproachOptions o;
  // Sightings until 3 s, none for 1.5 s (< tag_timeout), then again.
  ApproachController c(o);
  Unicycle robot;
  robot.pose = startPose(o, 0.8, 0.4, 20 * kDeg);
  bool drove_in_gap = false;
  double max_estimate_error = 0.0;
  ApproachStatus status = ApproachStatus::kNoTag;
  for (double t = 0.0; t < 40.0; t += kDt) {
    const bool gap = t >= 3.0 && t < 4.5;
    if (!gap) c.observeTag(t, mbot_common::between(robot.pose, kTag), robot.pose);
    const ApproachCommand cmd = c.update(t, robot.pose);
    status = cmd.status;
    if (gap) {
      EXPECT_EQ(cmd.status, ApproachStatus::kApproaching);
      EXPECT_NEAR(cmd.since_seen, t - (3.0 - kDt), 1e-6);
      drove_in_gap = drove_in_gap || cmd.v > 0.01;
      // The carried estimate is the true relative pose as the robot moves.
      const Pose2D est = c.tagInBase(robot.pose), truth = mbot_common::between(robot.pose, kTag);
      max_estimate_error = std::max(max_estimate_error, std::hypot(est.x - truth.x, est.y - truth.y));
    }
    if (status != ApproachStatus::kApproaching) break;
    robot.step(cmd.v, cmd.w, kDt);
  }
  EXPECT_TRUE(drove_in_gap);
  EXPECT_LT(max_estimate_error, 1e-9);
  ASSERT_EQ(status, ApproachStatus::kAligned);
  const Pose2D f = mbot_common::between(kTag, robot.pose);
  EXPECT_NEAR(f.x, o.standoff, 0.01);
  EXPECT_NEAR(f.y, 0.0, 0.01);
}

TEST(ApproachController, TheTagEstimateIsCarriedInOdomWithDrift) {
  // Odometry that disagrees with the world by a fixed offset: the controller only ever sees
  // odom, so it converges in odom to the same relative pose.
  const ApproachOptions o;
  const Pose2D odom_from_world{0.3, -0.7, 0.8};
  ApproachController c(o);
  Unicycle robot;  // world
  robot.pose = startPose(o, 0.7, -0.3, -15 * kDeg);
  ApproachStatus status = ApproachStatus::kNoTag;
  for (double t = 0.0; t < 40.0 && status != ApproachStatus::kAligned; t += kDt) {
    const Pose2D odom = mbot_common::compose(odom_from_world, robot.pose);
    if (std::fmod(t, 0.2) < kDt / 2) c.observeTag(t, mbot_common::between(robot.pose, kTag), odom);  // 5 Hz camera
    const ApproachCommand cmd = c.update(t, odom);
    status = cmd.status;
    robot.step(cmd.v, cmd.w, kDt);
  }
  ASSERT_EQ(status, ApproachStatus::kAligned);
  const Pose2D f = mbot_common::between(kTag, robot.pose);
  EXPECT_NEAR(f.x, o.standoff, 0.01);
  EXPECT_NEAR(f.y, 0.0, 0.01);
  const Pose2D tag_odom = c.tagInOdom(), expect = mbot_common::compose(odom_from_world, kTag);
  EXPECT_NEAR(tag_odom.x, expect.x, 1e-9);
  EXPECT_NEAR(tag_odom.y, expect.y, 1e-9);
}

TEST(ApproachController, StopsWhenTheTagIsLostLongerThanTheTimeout) {
  const ApproachOptions o;
  ApproachController c(o);
  Unicycle robot;
  robot.pose = startPose(o, 1.0, 0.3, 0.0);
  double lost_at = -1.0;
  for (double t = 0.0; t < 10.0; t += kDt) {
    if (t < 2.0) c.observeTag(t, mbot_common::between(robot.pose, kTag), robot.pose);
    const ApproachCommand cmd = c.update(t, robot.pose);
    if (cmd.status == ApproachStatus::kLost) {
      if (lost_at < 0.0) lost_at = t;
      EXPECT_EQ(cmd.v, 0.0);
      EXPECT_EQ(cmd.w, 0.0);
    } else {
      EXPECT_EQ(cmd.status, ApproachStatus::kApproaching);
      EXPECT_LE(t, 2.0 - kDt + o.tag_timeout + 1e-6);
    }
    robot.step(cmd.v, cmd.w, kDt);
  }
  // The last sighting was at the last step before 2 s.
  EXPECT_NEAR(lost_at, 2.0 - kDt + o.tag_timeout + kDt, kDt + 1e-6);
  // A new sighting resumes.
  c.observeTag(10.0, mbot_common::between(robot.pose, kTag), robot.pose);
  EXPECT_EQ(c.update(10.0, robot.pose).status, ApproachStatus::kApproaching);
}

TEST(ApproachController, WithoutATagItStays) {
  ApproachController c;
  const ApproachCommand cmd = c.update(0.0, Pose2D{});
  EXPECT_EQ(cmd.status, ApproachStatus::kNoTag);
  EXPECT_EQ(cmd.v, 0.0);
  EXPECT_EQ(cmd.w, 0.0);
  EXPECT_FALSE(c.hasTag());
  c.observeTag(0.0, Pose2D{std::nan(""), 0, 0}, Pose2D{});  // a non-finite sighting is dropped
  EXPECT_FALSE(c.hasTag());
}

TEST(ApproachController, StandoffPoseIsInFrontOfTheFaceFacingIt) {
  ApproachOptions o;
  o.standoff = 0.3;
  ApproachController c(o);
  c.observeTag(0.0, Pose2D{1.0, 0.0, M_PI}, Pose2D{0.5, 0.5, M_PI / 2});  // robot facing +y in odom
  const Pose2D tag = c.tagInOdom(), s = c.standoffInOdom();
  EXPECT_NEAR(tag.x, 0.5, 1e-12);
  EXPECT_NEAR(tag.y, 1.5, 1e-12);
  EXPECT_NEAR(s.x, 0.5, 1e-12);
  EXPECT_NEAR(s.y, 1.2, 1e-12);
  EXPECT_NEAR(s.theta, M_PI / 2, 1e-12);
  const ApproachErrors e = c.errors(Pose2D{0.5, 0.5, M_PI / 2});
  EXPECT_NEAR(e.distance, 0.7, 1e-12);
  EXPECT_NEAR(e.lateral, 0.0, 1e-12);
  EXPECT_NEAR(e.yaw, 0.0, 1e-12);
}

TEST(ApproachController, InvalidGainsAreRejected) {
  ApproachOptions o;
  std::string why;
  EXPECT_TRUE(o.valid(&why)) << why;
  o.k_alpha = o.k_rho;  // the stability condition k_alpha > k_rho
  EXPECT_FALSE(o.valid(&why));
  EXPECT_NE(why.find("k_alpha"), std::string::npos) << why;
  o = ApproachOptions();
  o.k_beta = 0.1;
  EXPECT_FALSE(o.valid(&why));
  EXPECT_NE(why.find("k_beta"), std::string::npos) << why;
  EXPECT_THROW(ApproachController{o}, std::invalid_argument);
}

// Starts like the pick benchmark's: the tag face 0.8-1.5 m ahead, +-30 deg of bearing, its face
// turned +-30 deg; a camera with the simulator's view (+-0.57 rad, 0.08 m ahead of base_link).
// The view constraint keeps the tag in sight all the way (never lost, its outer edge's bearing
// from the camera never further out than at the start or max_tag_bearing, + 0.02 rad); without it
// some of these starts lose the tag.
TEST(ApproachController, KeepsTheTagInTheCamerasViewFromObliqueStarts) {
  const double kHalfFov = 0.57, kCameraX = 0.08;
  auto run = [&](const ApproachOptions& o, double dist, double bearing, double yaw_off, double* max_bearing,
                 double* start_edge) {
    // SEARCH turns in place until the tag is in view: start with it at most 0.45 rad off.
    const Pose2D start{0.0, 0.0, bearing - std::max(-0.45, std::min(0.45, bearing))};
    const double face_yaw = bearing + M_PI + yaw_off;
    const Pose2D tag{dist * std::cos(bearing), dist * std::sin(bearing), face_yaw};
    ApproachController c(o);
    Unicycle robot;
    robot.pose = start;
    *max_bearing = 0.0;
    ApproachStatus status = ApproachStatus::kNoTag;
    for (double t = 0.0; t < 60.0; t += kDt) {
      const Pose2D rel = mbot_common::between(robot.pose, tag);
      const double b = std::atan2(rel.y, rel.x - kCameraX);
      // The tag's outer edge (a 0.07 m tag with its border: 0.0875 m wide) must be in the image.
      const double edge = std::abs(b) + std::atan2(0.044, std::hypot(rel.y, rel.x - kCameraX));
      const Pose2D cam_in_tag = mbot_common::between(tag, robot.pose);
      const bool seen = rel.x - kCameraX > 0.1 && edge < kHalfFov && cam_in_tag.x > 0.0;
      if (t == 0.0) *start_edge = edge;
      if (t > 0.0 && c.hasTag()) *max_bearing = std::max(*max_bearing, edge);
      if (seen) c.observeTag(t, rel, robot.pose);
      const ApproachCommand cmd = c.update(t, robot.pose);
      status = cmd.status;
      if (status != ApproachStatus::kApproaching && status != ApproachStatus::kNoTag) break;
      robot.step(cmd.v, cmd.w, kDt);
    }
    return status;
  };
  ApproachOptions with;
  ApproachOptions without;
  without.max_tag_bearing = 0.0;
  int lost_without = 0, n = 0;
  for (double dist : {0.8, 1.15, 1.5}) {
    for (double bearing : {-30.0, 0.0, 30.0}) {
      for (double yaw_off : {-30.0, 0.0, 30.0}) {
        SCOPED_TRACE(::testing::Message() << "face " << dist << " m, bearing " << bearing << " deg, yaw " << yaw_off << " deg");
        double max_b = 0.0, edge0 = 0.0;
        const ApproachStatus s = run(with, dist, bearing * kDeg, yaw_off * kDeg, &max_b, &edge0);
        EXPECT_TRUE(s == ApproachStatus::kAligned || s == ApproachStatus::kMisaligned) << approachStatusName(s);
        // Never further out than where SEARCH left it or the limit.
        EXPECT_LT(max_b, std::max(edge0, with.max_tag_bearing) + 0.02);
        double unused = 0.0;
        if (run(without, dist, bearing * kDeg, yaw_off * kDeg, &unused, &edge0) == ApproachStatus::kLost) ++lost_without;
        ++n;
      }
    }
  }
  EXPECT_GT(lost_without, 0) << "no start needs the view constraint: the test shows nothing";
  std::printf("view constraint: %d of %d starts lose the tag without it\n", lost_without, n);
}
