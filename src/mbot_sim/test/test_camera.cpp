// The simulated camera (CameraRenderer, scenes, camera_info files, the URDF mount): geometry
// against the pinhole model, rendered tags detected by the real AprilTag detector with their
// corners where the pinhole model puts them, cone colours and silhouettes, world YAML scene
// keys, the built-in maze's objects, noise, exposure and motion blur.
#include <gtest/gtest.h>

extern "C" {
#include <apriltag/apriltag.h>
#include <apriltag/apriltag_pose.h>
#include <apriltag/tag36h11.h>
}

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "mbot_sim/camera_renderer.h"
#include "mbot_sim/scene.h"
#include "mbot_sim/world.h"

using namespace mbot_sim;  // NOLINT

namespace {

const std::string kDir = PACKAGE_DIR;

CameraRendererOptions cleanOptions() {
  CameraRendererOptions o;
  o.noise_sigma = 0.0;
  o.exposure_jitter = 0.0;
  o.exposure_time = 0.0;
  return o;
}

// A 8 x 8 m grid around the origin with nothing in it.
GridWorld emptyGrid() { return GridWorld(800, 800, 0.01, -4.0, -4.0); }

// Pixel of world point p for the camera `cam` (optical frame in the world); false if behind.
bool project(const Transform3& cam, const CameraIntrinsics& in, double px, double py, double pz, double* u,
             double* v) {
  const auto& R = cam.rotation;
  const double dx = px - cam.translation[0], dy = py - cam.translation[1], dz = pz - cam.translation[2];
  const double x = R[0] * dx + R[3] * dy + R[6] * dz, y = R[1] * dx + R[4] * dy + R[7] * dz,
               z = R[2] * dx + R[5] * dy + R[8] * dz;
  if (z <= 0) return false;
  *u = in.cx + in.fx * x / z;
  *v = in.cy + in.fy * y / z;
  return true;
}

struct Detection {
  int id;
  std::array<std::array<double, 2>, 4> p;
};

// Runs the real AprilTag 3 detector (tag36h11, full resolution) on the grey version of an rgb8
// image and calls fn(detection) for each tag found.
template <typename Fn>
void forEachDetection(const std::vector<uint8_t>& rgb, int w, int h, Fn&& fn) {
  std::vector<uint8_t> grey(static_cast<size_t>(w) * h);
  for (size_t i = 0; i < grey.size(); ++i) {
    grey[i] = static_cast<uint8_t>(std::lround(0.299 * rgb[3 * i] + 0.587 * rgb[3 * i + 1] + 0.114 * rgb[3 * i + 2]));
  }
  apriltag_family_t* tf = tag36h11_create();
  apriltag_detector_t* td = apriltag_detector_create();
  apriltag_detector_add_family(td, tf);
  td->quad_decimate = 1.0;
  td->quad_sigma = 0.0;
  td->refine_edges = 1;
  td->nthreads = 1;
  image_u8_t im{w, h, w, grey.data()};
  zarray_t* dets = apriltag_detector_detect(td, &im);
  for (int i = 0; i < zarray_size(dets); ++i) {
    apriltag_detection_t* det;
    zarray_get(dets, i, &det);
    fn(det);
  }
  apriltag_detections_destroy(dets);
  apriltag_detector_destroy(td);
  tag36h11_destroy(tf);
}

// The corners of a detection in the pinhole model's pixel convention. AprilTag puts pixel
// centres at (i + 0.5, j + 0.5) (AprilRobotics/apriltag#121); the pinhole model here, like
// OpenCV and camera_info, at integers: shift by half a pixel.
std::array<std::array<double, 2>, 4> corners(const apriltag_detection_t* det) {
  std::array<std::array<double, 2>, 4> p;
  for (int k = 0; k < 4; ++k) p[k] = {{det->p[k][0] - 0.5, det->p[k][1] - 0.5}};
  return p;
}

std::vector<Detection> detectTags(const std::vector<uint8_t>& rgb, int w, int h) {
  std::vector<Detection> out;
  forEachDetection(rgb, w, h, [&](apriltag_detection_t* det) { out.push_back(Detection{det->id, corners(det)}); });
  return out;
}

// A detection with libapriltag's pose estimate (estimate_tag_pose) of a tag of `size`: the
// tag's centre in the optical frame and its frame's z axis.
struct PoseDetection {
  int id;
  std::array<std::array<double, 2>, 4> p;
  std::array<double, 3> t;
  std::array<double, 3> z_axis;
};

std::vector<PoseDetection> detectTagPoses(const std::vector<uint8_t>& rgb, const CameraIntrinsics& in, double size) {
  std::vector<PoseDetection> out;
  forEachDetection(rgb, in.width, in.height, [&](apriltag_detection_t* det) {
    PoseDetection d;
    d.id = det->id;
    d.p = corners(det);
    // AprilTag's pixel centres are at +0.5: so is its principal point.
    apriltag_detection_info_t info{det, size, in.fx, in.fy, in.cx + 0.5, in.cy + 0.5};
    apriltag_pose_t pose;
    estimate_tag_pose(&info, &pose);
    for (int k = 0; k < 3; ++k) {
      d.t[k] = MATD_EL(pose.t, k, 0);
      d.z_axis[k] = MATD_EL(pose.R, k, 2);
    }
    // matd_destroy is not exported by Debian's libapriltag; in AprilTag 3.3 it is free() of the
    // one calloc'd block matd_create returns.
    std::free(pose.R);
    std::free(pose.t);
    out.push_back(d);
  });
  return out;
}

// World point p in the optical frame `cam`.
std::array<double, 3> toCamera(const Transform3& cam, double px, double py, double pz) {
  const auto& R = cam.rotation;
  const double dx = px - cam.translation[0], dy = py - cam.translation[1], dz = pz - cam.translation[2];
  return {{R[0] * dx + R[3] * dy + R[6] * dz, R[1] * dx + R[4] * dy + R[7] * dz, R[2] * dx + R[5] * dy + R[8] * dz}};
}

// Hue [deg] and saturation of an sRGB colour.
void hueSat(double r, double g, double b, double* hue, double* sat) {
  const double mx = std::max({r, g, b}), mn = std::min({r, g, b});
  *sat = mx > 0 ? (mx - mn) / mx : 0.0;
  if (mx == mn) {
    *hue = 0.0;
    return;
  }
  double h;
  if (mx == r) {
    h = 60.0 * std::fmod((g - b) / (mx - mn), 6.0);
  } else if (mx == g) {
    h = 60.0 * ((b - r) / (mx - mn) + 2.0);
  } else {
    h = 60.0 * ((r - g) / (mx - mn) + 4.0);
  }
  *hue = h < 0 ? h + 360.0 : h;
}

double hueDiff(double a, double b) {
  const double d = std::fmod(std::abs(a - b), 360.0);
  return std::min(d, 360.0 - d);
}

std::string writeFile(const std::string& name, const std::string& text) {
  const std::string path = "/tmp/mbot_sim_test_camera_" + name;
  std::ofstream(path) << text;
  return path;
}

const Transform3 kMount = CameraMount().baseToOptical();

}  // namespace

// (1) A wall 0.92 m straight ahead of the camera spans exactly the rows the pinhole model
// predicts in every column; background above, floor below.
TEST(CameraGeometry, WallAheadSpansThePinholeRows) {
  GridWorld g = emptyGrid();
  for (int cy = 0; cy < g.height(); ++cy) {
    for (int cx = 500; cx < g.width(); ++cx) g.setOccupied(cx, cy, true);  // x >= 1.0 m
  }
  Scene scene;
  const CameraRendererOptions opts = cleanOptions();
  CameraRenderer r(opts, g, scene);
  std::vector<uint8_t> rgb, labels;
  const Transform3 cam = cameraPoseInWorld({0.0, 0.0, 0.0}, kMount);
  r.render(cam, 0.0, &rgb, &labels);
  const CameraIntrinsics& in = opts.intrinsics;
  const double depth = 1.0 - 0.08, cz = 0.10, wh = scene.wall_height;
  const double v_top = in.cy + in.fy * (cz - wh) / depth;  // 157.98
  const double v_bot = in.cy + in.fy * cz / depth;         // 293.85
  const int first = static_cast<int>(std::ceil(v_top)), last = static_cast<int>(std::floor(v_bot));
  for (int u = 0; u < in.width; u += 7) {
    int top = -1, bottom = -1;
    for (int v = 0; v < in.height; ++v) {
      const auto l = static_cast<PixelLabel>(labels[v * in.width + u]);
      if (l == PixelLabel::kWall) {
        if (top < 0) top = v;
        bottom = v;
      }
    }
    ASSERT_GE(top, 0) << "column " << u;
    EXPECT_NEAR(top, first, 1) << "column " << u;
    EXPECT_NEAR(bottom, last, 1) << "column " << u;
    for (int v = 0; v < top; ++v) {
      ASSERT_EQ(labels[v * in.width + u], static_cast<uint8_t>(PixelLabel::kBackground)) << u << "," << v;
      const uint8_t* px = &rgb[(v * in.width + u) * 3];
      ASSERT_EQ(px[0], opts.background_colour.r);
      ASSERT_EQ(px[2], opts.background_colour.b);
    }
    for (int v = top; v <= bottom; ++v) ASSERT_EQ(labels[v * in.width + u], static_cast<uint8_t>(PixelLabel::kWall));
    for (int v = bottom + 1; v < in.height; ++v) {
      ASSERT_EQ(labels[v * in.width + u], static_cast<uint8_t>(PixelLabel::kFloor)) << u << "," << v;
    }
  }
  // The wall (white-ish) is brighter than the floor below it and differs from the background.
  const uint8_t* wall = &rgb[(220 * in.width + 320) * 3];
  const uint8_t* floor = &rgb[(400 * in.width + 320) * 3];
  EXPECT_GT(std::abs((wall[0] + wall[1] + wall[2]) - (floor[0] + floor[1] + floor[2])), 30);
  EXPECT_GT(std::abs(wall[0] - opts.background_colour.r), 40);
  EXPECT_LT(std::max({wall[0], wall[1], wall[2]}) - std::min({wall[0], wall[1], wall[2]}), 15);  // grey-white
}

// The same wall seen by a camera pitched down (the general per-pixel path) still has its top
// edge where the pinhole model puts it.
TEST(CameraGeometry, PitchedCameraUsesTheGeneralPathConsistently) {
  GridWorld g = emptyGrid();
  for (int cy = 0; cy < g.height(); ++cy) {
    for (int cx = 500; cx < g.width(); ++cx) g.setOccupied(cx, cy, true);
  }
  Scene scene;
  CameraRendererOptions opts = cleanOptions();
  CameraRenderer r(opts, g, scene);
  CameraMount mount;
  mount.pitch = 0.2;
  const Transform3 cam = cameraPoseInWorld({0.0, 0.0, 0.0}, mount.baseToOptical());
  std::vector<uint8_t> rgb, labels;
  r.render(cam, 0.0, &rgb, &labels);
  const CameraIntrinsics& in = opts.intrinsics;
  for (int u : {40, 320, 600}) {
    // Where the wall's top edge crosses this column: solve along the column numerically.
    double best_v = -1, best_err = 1e9;
    // A point on the wall top (x = 1, z = 0.25) projecting to this column: scan y.
    for (double y = -3.0; y <= 3.0; y += 0.0005) {
      double pu, pv;
      if (!project(cam, in, 1.0, y, scene.wall_height, &pu, &pv)) continue;
      if (std::abs(pu - u) < best_err) best_err = std::abs(pu - u), best_v = pv;
    }
    ASSERT_LT(best_err, 0.5);
    int top = -1;
    for (int v = 0; v < in.height && top < 0; ++v) {
      if (labels[v * in.width + u] == static_cast<uint8_t>(PixelLabel::kWall)) top = v;
    }
    EXPECT_NEAR(top, std::ceil(best_v), 1) << "column " << u;
  }
}

// (2) Rendered tags at known poses (free-standing and on a wall face, near and small far ones,
// yawed and offset) are detected by the AprilTag 3 detector with the right id and their four
// corners within 0.5 px of the pinhole projection of the true black-square corners.
TEST(CameraTags, DetectedWithTheRightIdAndCorners) {
  struct Case {
    SceneTag tag;
    mbot_common::Pose2D robot;
    double min_width_px;
  };
  std::vector<Case> cases;
  cases.push_back({{0, 0.08, 0.60, 0.00, 0.10, M_PI}, {0, 0, 0}, 60});          // straight ahead, 0.52 m
  cases.push_back({{7, 0.08, 0.90, 0.15, 0.12, M_PI - 0.5}, {0, 0, 0}, 30});    // yawed 29 deg, offset
  cases.push_back({{42, 0.08, 1.30, -0.10, 0.10, M_PI + 0.3}, {0, 0, 0}, 30});  // small and far: ~32 px
  cases.push_back({{586, 0.10, 0.0, 0.0, 0.08, -M_PI / 2}, {0.1, -0.7, 1.9}, 30});  // robot turned
  cases.push_back({{311, 0.06, 0.45, 0.05, 0.09, M_PI + 0.2}, {0, 0, 0.1}, 30});

  for (const Case& c : cases) {
    GridWorld g = emptyGrid();
    Scene scene;
    scene.tags.push_back(c.tag);
    CameraRendererOptions opts;  // default noise and exposure: a realistic image
    opts.exposure_time = 0.0;
    CameraRenderer r(opts, g, scene);
    const Transform3 cam = cameraPoseInWorld(c.robot, kMount);
    std::vector<uint8_t> rgb;
    r.render(cam, 0.0, &rgb);
    const auto dets = detectTags(rgb, opts.intrinsics.width, opts.intrinsics.height);
    ASSERT_EQ(dets.size(), 1u) << "tag " << c.tag.id;
    EXPECT_EQ(dets[0].id, c.tag.id);
    // True corners of the black square.
    const double hs = 0.5 * c.tag.size;
    const double rx = -std::sin(c.tag.yaw), ry = std::cos(c.tag.yaw);
    std::vector<std::array<double, 2>> truth;
    double umin = 1e9, umax = -1e9;
    for (double sx : {-1.0, 1.0}) {
      for (double sz : {-1.0, 1.0}) {
        double u, v;
        ASSERT_TRUE(project(cam, opts.intrinsics, c.tag.x + sx * hs * rx, c.tag.y + sx * hs * ry, c.tag.z + sz * hs, &u,
                            &v));
        truth.push_back({{u, v}});
        umin = std::min(umin, u), umax = std::max(umax, u);
      }
    }
    EXPECT_GE(umax - umin, c.min_width_px) << "tag " << c.tag.id;
    std::vector<bool> used(4, false);
    for (const auto& p : dets[0].p) {
      int best = -1;
      double best_d = 1e9;
      for (int k = 0; k < 4; ++k) {
        const double d = std::hypot(p[0] - truth[k][0], p[1] - truth[k][1]);
        if (d < best_d) best_d = d, best = k;
      }
      EXPECT_LT(best_d, 0.5) << "tag " << c.tag.id << " corner (" << p[0] << ", " << p[1] << ")";
      EXPECT_FALSE(used[best]) << "tag " << c.tag.id << ": two corners at one true corner";
      used[best] = true;
    }
  }
}

// A tag placed on a wall face (1.5 mm in front) is drawn in front of the wall and detected.
TEST(CameraTags, TagOnAWallFaceIsVisibleAndDetected) {
  GridWorld g = emptyGrid();
  for (int cy = 0; cy < g.height(); ++cy) {
    for (int cx = 480; cx < g.width(); ++cx) g.setOccupied(cx, cy, true);  // x >= 0.8 m
  }
  Scene scene;
  scene.tags.push_back(tagOnWall(g, 5, 0.08, 0.10, 0.0, 0.05, 0.0));
  EXPECT_NEAR(scene.tags[0].x, 0.8 - 0.0015, 1e-9);
  EXPECT_NEAR(scene.tags[0].y, 0.05, 1e-9);
  EXPECT_NEAR(std::abs(scene.tags[0].yaw), M_PI, 1e-9);
  CameraRendererOptions opts;
  CameraRenderer r(opts, g, scene);
  std::vector<uint8_t> rgb, labels;
  r.render(cameraPoseInWorld({0.0, 0.0, 0.0}, kMount), 0.0, &rgb, &labels);
  const auto dets = detectTags(rgb, 640, 480);
  ASSERT_EQ(dets.size(), 1u);
  EXPECT_EQ(dets[0].id, 5);
  double u, v;
  ASSERT_TRUE(project(cameraPoseInWorld({0.0, 0.0, 0.0}, kMount), opts.intrinsics, scene.tags[0].x, 0.05, 0.10, &u, &v));
  EXPECT_EQ(labels[std::lround(v) * 640 + std::lround(u)], static_cast<uint8_t>(PixelLabel::kTag));
}

// The pattern is libapriltag's: the outer ring white, the next ring black, and codes differ.
TEST(CameraTags, PatternsComeFromTheFamily) {
  const auto p0 = tag36h11Pattern(0), p1 = tag36h11Pattern(1);
  for (int k = 0; k < 10; ++k) {
    EXPECT_EQ(p0[k], 1);
    EXPECT_EQ(p0[90 + k], 1);
    EXPECT_EQ(p0[k * 10], 1);
    EXPECT_EQ(p0[k * 10 + 9], 1);
  }
  for (int k = 1; k < 9; ++k) {
    EXPECT_EQ(p0[10 + k], 0);
    EXPECT_EQ(p0[80 + k], 0);
    EXPECT_EQ(p0[k * 10 + 1], 0);
    EXPECT_EQ(p0[k * 10 + 8], 0);
  }
  EXPECT_NE(p0, p1);
  EXPECT_THROW(tag36h11Pattern(587), std::invalid_argument);
}

// (3) A cone of each colour 0.92 m ahead: its pixels have the paint's hue, and the silhouette's
// bottom and apex rows are the projection's (+-1 px). The axis projects onto the centre of
// pixel column 320: a tip between two columns covers under half of each for the first rows.
TEST(CameraCones, EachColourHasItsHueAndProjectedSilhouette) {
  for (ConeColour colour : allConeColours()) {
    GridWorld g = emptyGrid();
    Scene scene;
    SceneCone cone;
    cone.colour = colour;
    cone.x = 1.0;
    cone.y = -0.5 / 500.0 * (1.0 - 0.08);  // u = 320.0
    scene.cones.push_back(cone);
    CameraRendererOptions opts;
    opts.exposure_jitter = 0.0;
    CameraRenderer r(opts, g, scene);
    std::vector<uint8_t> rgb;
    const Transform3 cam = cameraPoseInWorld({0.0, 0.0, 0.0}, kMount);
    r.render(cam, 0.0, &rgb);
    const Rgb paint = coneColourRgb(colour);
    double paint_hue, paint_sat;
    hueSat(paint.r, paint.g, paint.b, &paint_hue, &paint_sat);
    int top = 10000, bottom = -1;
    std::vector<double> hues;
    for (int v = 0; v < 480; ++v) {
      for (int u = 0; u < 640; ++u) {
        const uint8_t* px = &rgb[(v * 640 + u) * 3];
        double h, s;
        hueSat(px[0], px[1], px[2], &h, &s);
        if (s > 0.3 && hueDiff(h, paint_hue) < 25.0) {
          top = std::min(top, v);
          bottom = std::max(bottom, v);
          hues.push_back(h);
        }
      }
    }
    ASSERT_GT(hues.size(), 500u) << coneColourName(colour);
    // The hue of the cone's pixels: the median within 6 degrees of the paint's.
    std::vector<double> diffs;
    for (double h : hues) diffs.push_back(hueDiff(h, paint_hue));
    std::nth_element(diffs.begin(), diffs.begin() + diffs.size() / 2, diffs.end());
    EXPECT_LT(diffs[diffs.size() / 2], 6.0) << coneColourName(colour);
    const double depth_apex = 1.0 - 0.08, depth_front = depth_apex - cone.radius;
    const double v_apex = opts.intrinsics.cy + opts.intrinsics.fy * (0.10 - cone.height) / depth_apex;
    const double v_base = opts.intrinsics.cy + opts.intrinsics.fy * 0.10 / depth_front;
    EXPECT_NEAR(top, v_apex, 1.0) << coneColourName(colour);
    EXPECT_NEAR(bottom, v_base, 1.0) << coneColourName(colour);
    // Nothing saturated elsewhere: the floor (s ~0.2) and the background (0.14) are not.
    int outside = 0;
    for (int v = 0; v < 480; ++v) {
      for (int u = 0; u < 640; ++u) {
        const uint8_t* px = &rgb[(v * 640 + u) * 3];
        double h, s;
        hueSat(px[0], px[1], px[2], &h, &s);
        if (s > 0.3 && (v < top - 1 || v > bottom + 1)) ++outside;
      }
    }
    EXPECT_EQ(outside, 0) << coneColourName(colour);
  }
}

// A cone behind a wall is hidden; in front of a wall it is drawn.
TEST(CameraCones, DepthTestedAgainstWalls) {
  GridWorld g = emptyGrid();
  for (int cy = 0; cy < g.height(); ++cy) {
    for (int cx = 450; cx < 460; ++cx) g.setOccupied(cx, cy, true);  // a wall at x in [0.5, 0.6)
  }
  Scene scene;
  SceneCone behind, front;
  behind.x = 1.0;
  front.x = 0.4;
  front.y = 0.0;
  behind.y = 0.0;
  front.colour = ConeColour::kBlue;
  scene.cones = {behind};
  CameraRendererOptions opts = cleanOptions();
  std::vector<uint8_t> rgb, labels;
  {
    CameraRenderer r(opts, g, scene);
    r.render(cameraPoseInWorld({0.0, 0.0, 0.0}, kMount), 0.0, &rgb, &labels);
    EXPECT_EQ(std::count(labels.begin(), labels.end(), static_cast<uint8_t>(PixelLabel::kCone)), 0);
  }
  scene.cones = {front};
  CameraRenderer r(opts, g, scene);
  r.render(cameraPoseInWorld({0.0, 0.0, 0.0}, kMount), 0.0, &rgb, &labels);
  EXPECT_GT(std::count(labels.begin(), labels.end(), static_cast<uint8_t>(PixelLabel::kCone)), 1000);
}

// (4) Views of the built-in maze with its tags removed (nothing but walls and floor): no
// detection anywhere. With the tags, the start view detects tag 0 (the control).
TEST(CameraTags, WallsOnlyGiveNoDetection) {
  const GridWorld g = makeBuiltinWorld("maze", 0.01);
  Scene scene = builtinScene("maze", g);
  CameraRendererOptions opts;
  {
    CameraRenderer r(opts, g, scene);
    std::vector<uint8_t> rgb;
    r.render(cameraPoseInWorld({0.0, 0.0, 0.0}, kMount), 0.0, &rgb);
    const auto dets = detectTags(rgb, 640, 480);
    ASSERT_EQ(dets.size(), 1u);
    EXPECT_EQ(dets[0].id, 0);
  }
  scene.tags.clear();
  CameraRenderer r(opts, g, scene);
  const std::vector<mbot_common::Pose2D> poses = {{0, 0, 0},       {0, 0, M_PI / 2}, {0.6, -0.6, 1.2}, {1.2, 0, -0.4},
                                                  {1.8, -1.2, 0.3}, {2.4, 1.2, 3.5},  {0.6, 1.2, -2.0}, {1.8, 0.6, 2.2}};
  for (const auto& p : poses) {
    std::vector<uint8_t> rgb;
    r.render(cameraPoseInWorld(p, kMount), 0.0, &rgb);
    EXPECT_TRUE(detectTags(rgb, 640, 480).empty()) << "pose " << p.x << " " << p.y << " " << p.theta;
  }
}

// Wall patches and floor marks are drawn with their colours where they are.
TEST(CameraDistractors, PatchesAndMarksAreDrawn) {
  GridWorld g = emptyGrid();
  for (int cy = 0; cy < g.height(); ++cy) {
    for (int cx = 500; cx < g.width(); ++cx) g.setOccupied(cx, cy, true);
  }
  Scene scene;
  WallPatch p;
  p.x = 0.9985;
  p.y = 0.0;
  p.z = 0.15;
  p.yaw = M_PI;
  p.width = 0.2;
  p.height = 0.1;
  p.colour = {220, 40, 40};
  scene.wall_patches.push_back(p);
  FloorMark m;
  m.x = 0.5;
  m.y = 0.0;
  m.width = 0.1;
  m.length = 0.2;
  m.colour = {40, 40, 220};
  scene.floor_marks.push_back(m);
  CameraRendererOptions opts = cleanOptions();
  CameraRenderer r(opts, g, scene);
  std::vector<uint8_t> rgb, labels;
  const Transform3 cam = cameraPoseInWorld({0.0, 0.0, 0.0}, kMount);
  r.render(cam, 0.0, &rgb, &labels);
  double u, v;
  ASSERT_TRUE(project(cam, opts.intrinsics, p.x, p.y, p.z, &u, &v));
  size_t i = std::lround(v) * 640 + std::lround(u);
  EXPECT_EQ(labels[i], static_cast<uint8_t>(PixelLabel::kWallPatch));
  EXPECT_GT(rgb[3 * i], 2 * rgb[3 * i + 1]);
  ASSERT_TRUE(project(cam, opts.intrinsics, m.x, m.y, 0.0, &u, &v));
  i = std::lround(v) * 640 + std::lround(u);
  EXPECT_EQ(labels[i], static_cast<uint8_t>(PixelLabel::kFloorMark));
  EXPECT_GT(rgb[3 * i + 2], 2 * rgb[3 * i]);
  // Just outside the mark along its length: floor.
  ASSERT_TRUE(project(cam, opts.intrinsics, m.x + 0.12, m.y, 0.0, &u, &v));
  EXPECT_EQ(labels[std::lround(v) * 640 + std::lround(u)], static_cast<uint8_t>(PixelLabel::kFloor));
}

// Noise is Gaussian with the configured sigma, exposure gains vary around 1 with the jitter,
// a seed gives the same frames, another seed others.
TEST(CameraEffects, NoiseExposureAndDeterminism) {
  const GridWorld g = makeBuiltinWorld("maze", 0.01);
  const Scene scene = builtinScene("maze", g);
  const Transform3 cam = cameraPoseInWorld({0.6, -0.6, M_PI / 2}, kMount);
  CameraRendererOptions clean = cleanOptions();
  CameraRenderer rc(clean, g, scene);
  std::vector<uint8_t> ref;
  rc.render(cam, 0.0, &ref);
  CameraRendererOptions noisy = clean;
  noisy.noise_sigma = 2.0;
  CameraRenderer rn(noisy, g, scene);
  std::vector<uint8_t> img;
  rn.render(cam, 0.0, &img);
  double sum = 0, sum2 = 0;
  size_t n = 0;
  for (size_t i = 0; i < img.size(); ++i) {
    if (ref[i] < 10 || ref[i] > 245) continue;  // away from clamping
    const double d = static_cast<double>(img[i]) - ref[i];
    sum += d, sum2 += d * d, ++n;
  }
  const double mean = sum / n, sd = std::sqrt(sum2 / n - mean * mean);
  EXPECT_NEAR(mean, 0.0, 0.05);
  EXPECT_NEAR(sd, std::sqrt(4.0 + 1.0 / 12.0), 0.1);  // sigma 2 plus the rounding to integers

  // Exposure: the gain of frame k is the mean ratio to the clean image.
  CameraRendererOptions expo = clean;
  expo.exposure_jitter = 0.05;
  CameraRenderer re(expo, g, scene);
  std::vector<double> gains;
  for (int k = 0; k < 60; ++k) {
    re.render(cam, 0.0, &img);
    double a = 0, b = 0;
    for (size_t i = 0; i < img.size(); ++i) {
      if (ref[i] > 20 && ref[i] < 160) a += img[i], b += ref[i];
    }
    gains.push_back(a / b);
  }
  double gm = 0, gs = 0;
  for (double x : gains) gm += x / gains.size();
  for (double x : gains) gs += (x - gm) * (x - gm) / (gains.size() - 1);
  EXPECT_NEAR(gm, 1.0, 0.025);
  EXPECT_NEAR(std::sqrt(gs), 0.05, 0.02);

  // Determinism.
  CameraRendererOptions def;
  CameraRenderer a(def, g, scene), b(def, g, scene);
  std::vector<uint8_t> ia, ib;
  a.render(cam, 0.0, &ia);
  b.render(cam, 0.0, &ib);
  EXPECT_EQ(ia, ib);
  a.render(cam, 0.0, &ia);  // frame 1 differs from frame 0
  EXPECT_NE(ia, ib);
  def.seed = 2;
  CameraRenderer c(def, g, scene);
  c.render(cam, 0.0, &ia);
  EXPECT_NE(ia, ib);
}

// Motion blur spreads a vertical edge over |yaw rate| * exposure * fx pixels.
TEST(CameraEffects, MotionBlurWidthFollowsTheYawRate) {
  GridWorld g = emptyGrid();
  Scene scene;
  WallPatch p;  // a dark square in front of the camera, free-standing
  p.x = 1.0;
  p.z = 0.10;
  p.yaw = M_PI;
  p.width = 0.3;
  p.height = 0.3;
  p.colour = {0, 0, 0};
  scene.wall_patches.push_back(p);
  CameraRendererOptions opts = cleanOptions();
  opts.exposure_time = 0.008;
  CameraRenderer r(opts, g, scene);
  const Transform3 cam = cameraPoseInWorld({0.0, 0.0, 0.0}, kMount);
  auto edgeWidth = [&](double yaw_rate) {
    std::vector<uint8_t> rgb;
    r.render(cam, yaw_rate, &rgb);
    // Row 180 (background above the horizon) across the patch's left edge: pixels between
    // 10 % and 90 % of the step.
    const int v = 180;
    const double bg = rgb[(v * 640 + 5) * 3], dark = rgb[(v * 640 + 320) * 3];
    int n = 0;
    for (int u = 0; u < 640; ++u) {
      const double x = rgb[(v * 640 + u) * 3];
      if (x < bg - 0.1 * (bg - dark) && x > dark + 0.1 * (bg - dark)) ++n;
    }
    return n / 2.0;  // two edges
  };
  EXPECT_LE(edgeWidth(0.0), 1.0);
  const double w = edgeWidth(2.0);  // 2 rad/s * 8 ms * 500 px = 8 px box: 80 % of it is 6.4 px
  EXPECT_NEAR(w, 0.8 * 8.0, 1.0);
}

// (7) A pallet's tag (on its front face, 1.5 mm in front, centred across, at (pocket_height +
// height) / 2) is detected from 0.8-1.5 m and at the standoff (the robot 0.25 m from the face),
// head-on, offset and with the pallet turned, with the right id, all four corners within 0.5 px
// of the projected true corners and libapriltag's pose estimate at the true tag centre (2 % of
// the range + 2 mm) facing the true normal (2 deg where that is well conditioned, 15 deg
// head-on from afar); a lifted pallet's tag is higher by the lift.
TEST(CameraPallets, TagDetectedFromAfarAndAtTheStandoffWithItsPose) {
  struct Case {
    double range;      // robot base to the front face along the face's normal [m]
    double offset;     // robot across the face [m]
    double turn;       // the pallet turned from facing the robot [rad]
    double lift;       // [m]
  };
  const std::vector<Case> cases = {{0.25, 0.0, 0.0, 0.0},  {0.8, 0.0, 0.0, 0.0},   {1.0, 0.1, 0.0, 0.0},
                                   {1.25, -0.1, 0.3, 0.0}, {1.5, 0.0, 0.0, 0.0},   {1.0, 0.0, -0.35, 0.0},
                                   {0.8, 0.0, 0.0, 0.04},  {0.25, 0.0, 0.0, 0.03}};
  for (const Case& c : cases) {
    GridWorld g = emptyGrid();
    Scene scene;
    PalletSpec p;
    p.tag_id = 17;
    p.yaw = M_PI + c.turn;  // the front face toward the robot (at x < 0), turned
    p.x = 1.0 + 0.5 * p.depth * std::cos(c.turn);
    p.y = -0.5 * p.depth * std::sin(c.turn);
    scene.pallets.push_back(p);
    CameraRendererOptions opts;  // default noise and exposure
    CameraRenderer r(opts, g, scene);
    // The robot on the face's normal through its centre (range along it), offset across, facing the face.
    const double nx = std::cos(p.yaw), ny = std::sin(p.yaw);  // the face's outward normal
    const double fx = p.x + 0.5 * p.depth * nx, fy = p.y + 0.5 * p.depth * ny;  // the face's centre
    const double rx = fx + c.range * nx - c.offset * ny, ry = fy + c.range * ny + c.offset * nx;
    const mbot_common::Pose2D robot{rx, ry, std::atan2(fy - ry, fx - rx)};
    const Transform3 cam = cameraPoseInWorld(robot, kMount);
    std::vector<PalletState> states(1);
    states[0].pose = p.restingPose();
    states[0].lift = c.lift;
    std::vector<uint8_t> rgb;
    r.render(cam, 0.0, &rgb, nullptr, &states);
    const std::string what = "range " + std::to_string(c.range) + " offset " + std::to_string(c.offset) + " turn " +
                             std::to_string(c.turn) + " lift " + std::to_string(c.lift);
    const auto dets = detectTagPoses(rgb, opts.intrinsics, p.tag_size);
    ASSERT_EQ(dets.size(), 1u) << what;
    EXPECT_EQ(dets[0].id, 17) << what;
    // The true tag: centre, right axis (-sin yaw, cos yaw), up.
    const double tx = fx + 0.0015 * nx, ty = fy + 0.0015 * ny, tz = c.lift + 0.5 * (p.pocket_height + p.height);
    const double hs = 0.5 * p.tag_size, ax = -ny, ay = nx;
    std::vector<std::array<double, 2>> truth;
    for (double sx : {-1.0, 1.0}) {
      for (double sz : {-1.0, 1.0}) {
        double u, v;
        ASSERT_TRUE(project(cam, opts.intrinsics, tx + sx * hs * ax, ty + sx * hs * ay, tz + sz * hs, &u, &v));
        truth.push_back({{u, v}});
      }
    }
    for (const auto& q : dets[0].p) {
      double best = 1e9;
      for (const auto& t : truth) best = std::min(best, std::hypot(q[0] - t[0], q[1] - t[1]));
      EXPECT_LT(best, 0.5) << what << " corner (" << q[0] << ", " << q[1] << ")";
    }
    const auto centre = toCamera(cam, tx, ty, tz);
    const double dist = std::sqrt(centre[0] * centre[0] + centre[1] * centre[1] + centre[2] * centre[2]);
    for (int k = 0; k < 3; ++k) EXPECT_NEAR(dets[0].t[k], centre[k], 0.02 * dist + 0.002) << what << " axis " << k;
    const auto n0 = toCamera(cam, 0.0, 0.0, 0.0), n1 = toCamera(cam, nx, ny, 0.0);
    const double cosang = std::abs((n1[0] - n0[0]) * dets[0].z_axis[0] + (n1[1] - n0[1]) * dets[0].z_axis[1] +
                                   (n1[2] - n0[2]) * dets[0].z_axis[2]);
    // A small tag seen head-on is poorly conditioned in its tilt (planar PnP: a tenth of a pixel
    // on the corners tilts a 25-45 px tag by degrees, 4-11 deg here at 0.8-1.5 m); at the standoff
    // and with the face turned away it is well conditioned (under 0.3 deg here).
    const bool conditioned = c.range < 0.3 || std::abs(c.turn) > 0.3;
    EXPECT_GT(cosang, std::cos((conditioned ? 2.0 : 15.0) * M_PI / 180.0)) << what;
  }
}

// The pallet's box: wood faces shaded by their normal, the pocket opening dark, labelled
// kPallet; without states the pallet stands at its resting pose; hidden behind a wall.
TEST(CameraPallets, BoxFacesPocketAndOcclusion) {
  GridWorld g = emptyGrid();
  Scene scene;
  PalletSpec p;
  p.tag_id = 3;
  p.x = 1.06;
  p.yaw = M_PI;  // front face at x = 1.0 facing the robot at the origin
  scene.pallets.push_back(p);
  CameraRendererOptions opts = cleanOptions();
  std::vector<uint8_t> rgb, labels;
  const Transform3 cam = cameraPoseInWorld({0.5, 0.0, 0.0}, kMount);  // 0.5 m from the face
  {
    CameraRenderer r(opts, g, scene);
    r.render(cam, 0.0, &rgb, &labels);  // resting pose
    double u, v;
    // The pocket opening (centre of the front face at z = pocket_height / 2).
    ASSERT_TRUE(project(cam, opts.intrinsics, 1.0 - 0.0005, 0.0, 0.015, &u, &v));
    size_t i = std::lround(v) * 640 + std::lround(u);
    EXPECT_EQ(labels[i], static_cast<uint8_t>(PixelLabel::kPallet));
    EXPECT_LT(rgb[3 * i], 50);
    // Wood beside the tag (0.08 m across, 0.1 m up): reddish brown.
    ASSERT_TRUE(project(cam, opts.intrinsics, 1.0, 0.08, 0.1, &u, &v));
    i = std::lround(v) * 640 + std::lround(u);
    EXPECT_EQ(labels[i], static_cast<uint8_t>(PixelLabel::kPallet));
    EXPECT_GT(rgb[3 * i], rgb[3 * i + 1] + 20);
    EXPECT_GT(rgb[3 * i + 1], rgb[3 * i + 2] + 20);
    ASSERT_TRUE(project(cam, opts.intrinsics, 1.0, 0.0, 0.075, &u, &v));
    EXPECT_EQ(labels[std::lround(v) * 640 + std::lround(u)], static_cast<uint8_t>(PixelLabel::kTag));
    // Nothing of it above its top (0.12 m) at its face.
    ASSERT_TRUE(project(cam, opts.intrinsics, 1.0, 0.08, 0.125, &u, &v));
    EXPECT_NE(labels[std::lround(v) * 640 + std::lround(u)], static_cast<uint8_t>(PixelLabel::kPallet));
    // Turned 45 deg about its centre: two vertical faces, shaded differently.
    std::vector<PalletState> turned(1);
    turned[0].pose = {1.06, 0.0, M_PI + M_PI / 4};
    std::vector<uint8_t> rgb2, labels2;
    r.render(cam, 0.0, &rgb2, &labels2, &turned);
    // The front face beside the tag and the side face turned toward the camera (normal -y axis).
    const double c45 = std::cos(M_PI + M_PI / 4), s45 = std::sin(M_PI + M_PI / 4);
    std::vector<int> reds;
    for (const auto& q : {std::array<double, 2>{{0.06 * c45 - 0.08 * s45, 0.06 * s45 + 0.08 * c45}},
                          std::array<double, 2>{{0.10 * s45, -0.10 * c45}}}) {
      ASSERT_TRUE(project(cam, opts.intrinsics, 1.06 + q[0], q[1], 0.11, &u, &v));
      const size_t k = std::lround(v) * 640 + std::lround(u);
      EXPECT_EQ(labels2[k], static_cast<uint8_t>(PixelLabel::kPallet)) << q[0] << " " << q[1];
      reds.push_back(rgb2[3 * k]);
    }
    EXPECT_GT(std::abs(reds[0] - reds[1]), 3);
  }
  // Behind a wall: not drawn.
  for (int cy = 0; cy < g.height(); ++cy) {
    for (int cx = 480; cx < 490; ++cx) g.setOccupied(cx, cy, true);  // x in [0.8, 0.9)
  }
  CameraRenderer r(opts, g, scene);
  r.render(cam, 0.0, &rgb, &labels);
  EXPECT_EQ(std::count(labels.begin(), labels.end(), static_cast<uint8_t>(PixelLabel::kPallet)), 0);
  EXPECT_EQ(std::count(labels.begin(), labels.end(), static_cast<uint8_t>(PixelLabel::kTag)), 0);
}

// (5) The scene keys of a world YAML, and malformed entries naming the key and the index.
TEST(SceneYaml, EveryKeyParses) {
  const std::string path = writeFile("world.yaml",
                                     "image: none.pgm\nresolution: 0.05\norigin: [0, 0, 0]\n"
                                     "wall_height: 0.3\ncone_height: 0.2\ncone_radius: 0.06\n"
                                     "tags:\n  - {id: 3, size: 0.1, x: 1.0, y: 2.0, z: 0.12, yaw: 1.5}\n"
                                     "  - {id: 586, size: 0.05, x: -1, y: 0, z: 0.1, yaw: 0}\n"
                                     "cones:\n  - {colour: violet, x: 0.5, y: -0.5}\n"
                                     "  - {colour: orange, x: 1.5, y: 0.5, height: 0.1, radius: 0.03}\n"
                                     "wall_patches:\n  - {x: 1, y: 1, z: 0.1, yaw: 3.14, width: 0.2, height: 0.1, colour: [250, 0, 10]}\n"
                                     "floor_marks:\n  - {x: 0.2, y: 0.3, width: 0.05, length: 0.4, yaw: 0.7, colour: [0, 0, 255]}\n");
  const Scene s = loadSceneYaml(path);
  EXPECT_DOUBLE_EQ(s.wall_height, 0.3);
  EXPECT_DOUBLE_EQ(s.cone_height, 0.2);
  EXPECT_DOUBLE_EQ(s.cone_radius, 0.06);
  ASSERT_EQ(s.tags.size(), 2u);
  EXPECT_EQ(s.tags[0].id, 3);
  EXPECT_DOUBLE_EQ(s.tags[0].size, 0.1);
  EXPECT_DOUBLE_EQ(s.tags[0].x, 1.0);
  EXPECT_DOUBLE_EQ(s.tags[0].y, 2.0);
  EXPECT_DOUBLE_EQ(s.tags[0].z, 0.12);
  EXPECT_DOUBLE_EQ(s.tags[0].yaw, 1.5);
  EXPECT_EQ(s.tags[1].id, 586);
  ASSERT_EQ(s.cones.size(), 2u);
  EXPECT_EQ(s.cones[0].colour, ConeColour::kViolet);
  EXPECT_DOUBLE_EQ(s.cones[0].height, 0.2);  // the world's default
  EXPECT_DOUBLE_EQ(s.cones[0].radius, 0.06);
  EXPECT_EQ(s.cones[1].colour, ConeColour::kOrange);
  EXPECT_DOUBLE_EQ(s.cones[1].x, 1.5);
  EXPECT_DOUBLE_EQ(s.cones[1].height, 0.1);
  EXPECT_DOUBLE_EQ(s.cones[1].radius, 0.03);
  ASSERT_EQ(s.wall_patches.size(), 1u);
  EXPECT_DOUBLE_EQ(s.wall_patches[0].width, 0.2);
  EXPECT_DOUBLE_EQ(s.wall_patches[0].yaw, 3.14);
  EXPECT_EQ(s.wall_patches[0].colour.r, 250);
  EXPECT_EQ(s.wall_patches[0].colour.b, 10);
  ASSERT_EQ(s.floor_marks.size(), 1u);
  EXPECT_DOUBLE_EQ(s.floor_marks[0].length, 0.4);
  EXPECT_DOUBLE_EQ(s.floor_marks[0].yaw, 0.7);
  EXPECT_EQ(s.floor_marks[0].colour.b, 255);
  // makeScene reads the same file; a map without scene keys has the defaults and no objects.
  EXPECT_EQ(makeScene(path, emptyGrid()).tags.size(), 2u);
  const Scene none = loadSceneYaml(writeFile("plain.yaml", "image: x.pgm\nresolution: 0.05\norigin: [0, 0, 0]\n"));
  EXPECT_DOUBLE_EQ(none.wall_height, 0.25);
  EXPECT_DOUBLE_EQ(none.cone_height, 0.15);
  EXPECT_DOUBLE_EQ(none.cone_radius, 0.05);
  EXPECT_TRUE(none.tags.empty() && none.cones.empty() && none.wall_patches.empty() && none.floor_marks.empty());
}

TEST(SceneYaml, MalformedEntriesNameTheKeyAndIndex) {
  const std::string head = "image: none.pgm\nresolution: 0.05\norigin: [0, 0, 0]\n";
  const std::vector<std::pair<std::string, std::string>> bad = {
      {"tags:\n  - {id: 1, size: 0.1, x: 0, y: 0, z: 0.1, yaw: 0}\n  - {id: 2, size: 0.1, x: 0, y: 0, z: 0.1}\n",
       "'tags' entry 1"},
      {"tags:\n  - {id: 587, size: 0.1, x: 0, y: 0, z: 0.1, yaw: 0}\n", "'tags' entry 0"},
      {"tags:\n  - {id: 1, size: -0.1, x: 0, y: 0, z: 0.1, yaw: 0}\n", "'tags' entry 0: field 'size'"},
      {"tags:\n  - {id: one, size: 0.1, x: 0, y: 0, z: 0.1, yaw: 0}\n", "'tags' entry 0: field 'id'"},
      {"tags:\n  - {id: 1, size: 0.1, x: 0, y: 0, z: 0.1, yaw: 0, pitch: 1}\n", "'tags' entry 0: unknown field 'pitch'"},
      {"tags: 3\n", "'tags' must be a list"},
      {"cones:\n  - {colour: purple, x: 0, y: 0}\n", "'cones' entry 0: field 'colour'"},
      {"cones:\n  - {colour: red, x: 0, y: 0}\n  - {colour: red, x: 0}\n", "'cones' entry 1: missing field 'y'"},
      {"cones:\n  - {colour: red, x: 0, y: 0, height: 0}\n", "'cones' entry 0: field 'height'"},
      {"wall_patches:\n  - {x: 1, y: 1, z: 0.1, yaw: 0, width: 0.2, height: 0.1, colour: [250, 0]}\n",
       "'wall_patches' entry 0: field 'colour'"},
      {"wall_patches:\n  - {x: 1, y: 1, z: 0.1, yaw: 0, width: 0.2, height: 0.1, colour: [256, 0, 0]}\n",
       "'wall_patches' entry 0: field 'colour'"},
      {"floor_marks:\n  - {x: 0, y: 0, width: 0.1, colour: [1, 2, 3]}\n", "'floor_marks' entry 0: missing field 'length'"},
      {"floor_marks:\n  - [0, 0]\n", "'floor_marks' entry 0: expected a mapping"},
      {"wall_height: -1\n", "'wall_height'"},
      {"cone_height: tall\n", "'cone_height'"},
      {"cone_radius: 0\n", "'cone_radius'"},
  };
  for (const auto& [text, expect] : bad) {
    const std::string path = writeFile("bad.yaml", head + text);
    try {
      loadSceneYaml(path);
      ADD_FAILURE() << "no error for: " << text;
    } catch (const WorldError& e) {
      const std::string msg = e.what();
      EXPECT_NE(msg.find(path), std::string::npos) << msg;
      EXPECT_NE(msg.find(expect), std::string::npos) << "expected '" << expect << "' in: " << msg;
    }
  }
}

// (6) The built-in maze's tags lie on wall faces (occupied just behind, free just in front,
// 1.5 mm off the face) and its six cones stand in free space >= 0.2 m from every wall, at the
// default resolution and a coarse one.
TEST(SceneBuiltin, MazeTagsOnWallFacesConesWithClearance) {
  for (double res : {0.01, 0.05}) {
    const GridWorld g = makeBuiltinWorld("maze", res);
    const Scene s = builtinScene("maze", g);
    ASSERT_EQ(s.tags.size(), 4u);
    for (size_t k = 0; k < s.tags.size(); ++k) {
      const SceneTag& t = s.tags[k];
      EXPECT_EQ(t.id, static_cast<int>(k));
      EXPECT_DOUBLE_EQ(t.size, 0.08);
      EXPECT_DOUBLE_EQ(t.z, 0.10);
      const double nx = std::cos(t.yaw), ny = std::sin(t.yaw);
      EXPECT_NEAR(std::abs(nx) + std::abs(ny), 1.0, 1e-9) << "axis-aligned face";
      int cx, cy;
      ASSERT_TRUE(g.worldToCell(t.x - (0.0015 + 0.25 * res) * nx, t.y - (0.0015 + 0.25 * res) * ny, &cx, &cy));
      EXPECT_TRUE(g.occupied(cx, cy)) << "tag " << t.id << " at res " << res;
      ASSERT_TRUE(g.worldToCell(t.x + 0.25 * res * nx, t.y + 0.25 * res * ny, &cx, &cy));
      EXPECT_FALSE(g.occupied(cx, cy)) << "tag " << t.id;
      // 1.5 mm from the face: the ray along -normal hits the wall after 1.5 mm.
      EXPECT_NEAR(g.castRay(t.x, t.y, t.yaw + M_PI, 1.0), 0.0015, 1e-9) << "tag " << t.id;
      // The whole tag (white border) is on that face: occupied behind each of its side edges.
      const double half = 0.5 * t.size * 10.0 / 8.0;
      for (double side : {-1.0, 1.0}) {
        const double ex = t.x - side * half * ny, ey = t.y + side * half * nx;
        EXPECT_NEAR(g.castRay(ex, ey, t.yaw + M_PI, 1.0), 0.0015, 1e-9) << "tag " << t.id << " edge";
      }
    }
    ASSERT_EQ(s.cones.size(), 6u);
    std::vector<int> seen(6, 0);
    for (const SceneCone& c : s.cones) {
      ++seen[static_cast<int>(c.colour)];
      double clearance = 1e9;
      for (int cy = 0; cy < g.height(); ++cy) {
        for (int cx = 0; cx < g.width(); ++cx) {
          if (!g.occupied(cx, cy)) continue;
          const double x0 = g.originX() + cx * res, y0 = g.originY() + cy * res;
          const double dx = std::max({x0 - c.x, 0.0, c.x - (x0 + res)});
          const double dy = std::max({y0 - c.y, 0.0, c.y - (y0 + res)});
          clearance = std::min(clearance, std::hypot(dx, dy));
        }
      }
      EXPECT_GE(clearance, 0.2) << coneColourName(c.colour) << " at res " << res;
      EXPECT_DOUBLE_EQ(c.height, 0.15);
      EXPECT_DOUBLE_EQ(c.radius, 0.05);
    }
    for (int n : seen) EXPECT_EQ(n, 1);
  }
  EXPECT_TRUE(builtinScene("empty", makeBuiltinWorld("empty", 0.05)).tags.empty());
  EXPECT_TRUE(makeScene("convex", makeBuiltinWorld("convex", 0.05)).cones.empty());
}

// Each maze tag is detected from a pose in the maze that looks at it.
TEST(SceneBuiltin, MazeTagsAreSeenFromTheMaze) {
  const GridWorld g = makeBuiltinWorld("maze", 0.01);
  const Scene s = builtinScene("maze", g);
  CameraRendererOptions opts;
  CameraRenderer r(opts, g, s);
  const std::vector<std::pair<int, mbot_common::Pose2D>> views = {
      {0, {-0.1, 0.0, 0.0}}, {1, {0.6, -0.6, M_PI / 2}}, {2, {1.8, -1.2, 0.0}}, {3, {1.2, 0.2, -M_PI / 2}}};
  for (const auto& [id, pose] : views) {
    std::vector<uint8_t> rgb;
    r.render(cameraPoseInWorld(pose, kMount), 0.0, &rgb);
    const auto dets = detectTags(rgb, 640, 480);
    ASSERT_EQ(dets.size(), 1u) << "tag " << id;
    EXPECT_EQ(dets[0].id, id);
  }
}

// The shipped camera_info.yaml is the intrinsics' defaults; bad files name the key.
TEST(CameraInfo, ShippedFileIsTheDefaultAndBadFilesNameTheKey) {
  const CameraInfoFile f = loadCameraInfoYaml(kDir + "/config/camera_info.yaml");
  const CameraInfoFile d = defaultCameraInfo();
  EXPECT_EQ(f.intrinsics.width, 640);
  EXPECT_EQ(f.intrinsics.height, 480);
  EXPECT_EQ(f.intrinsics.width, d.intrinsics.width);
  EXPECT_EQ(f.intrinsics.height, d.intrinsics.height);
  EXPECT_DOUBLE_EQ(f.intrinsics.fx, 500.0);
  EXPECT_DOUBLE_EQ(f.intrinsics.fy, 500.0);
  EXPECT_DOUBLE_EQ(f.intrinsics.cx, 319.5);
  EXPECT_DOUBLE_EQ(f.intrinsics.cy, 239.5);
  EXPECT_EQ(f.camera_name, d.camera_name);
  EXPECT_EQ(f.distortion_model, "plumb_bob");
  EXPECT_EQ(f.distortion, d.distortion);
  EXPECT_EQ(f.camera_matrix, d.camera_matrix);
  EXPECT_EQ(f.rectification_matrix, d.rectification_matrix);
  EXPECT_EQ(f.projection_matrix, d.projection_matrix);

  std::ifstream in(kDir + "/config/camera_info.yaml");
  std::stringstream ss;
  ss << in.rdbuf();
  const std::string good = ss.str();
  auto replaced = [&](const std::string& from, const std::string& to) {
    std::string t = good;
    const size_t p = t.find(from);
    EXPECT_NE(p, std::string::npos) << from;
    return t.replace(p, from.size(), to);
  };
  const std::vector<std::pair<std::string, std::string>> bad = {
      {replaced("image_width: 640", "image_widht: 640"), "image_width"},
      {replaced("image_height: 480", "image_height: -4"), "image_height"},
      {replaced("data: [0.0, 0.0, 0.0, 0.0, 0.0]", "data: [0.1, 0.0, 0.0, 0.0, 0.0]"), "distortion_coefficients"},
      {replaced("rows: 3\n  cols: 4", "rows: 4\n  cols: 3"), "projection_matrix"},
      {replaced("distortion_model: plumb_bob", "distortion_model: fisheye_x"), "distortion_model"},
      {"image_width: 640\n", "image_height"},
  };
  for (const auto& [text, key] : bad) {
    const std::string path = writeFile("info.yaml", text);
    try {
      loadCameraInfoYaml(path);
      ADD_FAILURE() << "no error for key " << key;
    } catch (const CameraError& e) {
      EXPECT_NE(std::string(e.what()).find(path), std::string::npos) << e.what();
      EXPECT_NE(std::string(e.what()).find(key), std::string::npos) << e.what();
    }
  }
  EXPECT_THROW(loadCameraInfoYaml("/nonexistent/camera.yaml"), CameraError);
}

// The mount's defaults (the node's camera_x, camera_y, camera_z, camera_pitch) are the URDF's
// camera_joint and camera_optical_joint: read both and compare.
TEST(CameraMount, DefaultsEqualTheUrdf) {
  std::ifstream in(kDir + "/../mbot_bringup/urdf/mbot_classic.urdf");
  ASSERT_TRUE(in.good());
  std::stringstream ss;
  ss << in.rdbuf();
  const Transform3 urdf = cameraFromUrdf(ss.str());
  const Transform3 def = CameraMount().baseToOptical();
  for (int k = 0; k < 3; ++k) EXPECT_NEAR(urdf.translation[k], def.translation[k], 1e-12);
  for (int k = 0; k < 9; ++k) EXPECT_NEAR(urdf.rotation[k], def.rotation[k], 1e-5);  // the URDF's 1.5708
  // Optical convention: z forward (+x of base_link), x right (-y), y down (-z).
  EXPECT_NEAR(def.rotation[0 * 3 + 2], 1.0, 1e-12);
  EXPECT_NEAR(def.rotation[1 * 3 + 0], -1.0, 1e-12);
  EXPECT_NEAR(def.rotation[2 * 3 + 1], -1.0, 1e-12);
  EXPECT_DOUBLE_EQ(def.translation[0], 0.08);
  EXPECT_DOUBLE_EQ(def.translation[2], 0.10);
  // A pitched, moved camera in a URDF is read as such; a missing joint names the link.
  const std::string moved =
      "<robot name='r'><!-- <joint name='old'><child link='camera_link'/></joint> -->"
      "<joint name='camera_joint' type='fixed'><parent link='base_link'/><child link='camera_link'/>"
      "<origin xyz='0.1 0.02 0.2' rpy='0 0.3 0'/></joint>"
      "<joint name='camera_optical_joint' type='fixed'><parent link='camera_link'/><child link='camera_optical'/>"
      "<origin rpy='-1.5707963267948966 0 -1.5707963267948966'/></joint></robot>";
  CameraMount m;
  m.x = 0.1;
  m.y = 0.02;
  m.z = 0.2;
  m.pitch = 0.3;
  const Transform3 a = cameraFromUrdf(moved), b = m.baseToOptical();
  for (int k = 0; k < 9; ++k) EXPECT_NEAR(a.rotation[k], b.rotation[k], 1e-12);
  for (int k = 0; k < 3; ++k) EXPECT_NEAR(a.translation[k], b.translation[k], 1e-12);
  try {
    cameraFromUrdf("<robot name='r'><joint name='j'><parent link='base_link'/><child link='laser'/></joint></robot>");
    ADD_FAILURE() << "no error";
  } catch (const CameraError& e) {
    EXPECT_NE(std::string(e.what()).find("camera_link"), std::string::npos) << e.what();
  }
  EXPECT_THROW(cameraFromUrdf("<robot><joint name='j'><parent link='base_link'/><child link='camera_link'/>"
                              "<origin xyz='0.1 0.2'/></joint></robot>"),
               CameraError);
}

TEST(CameraOptions, InvalidOptionsAreRejected) {
  CameraRendererOptions o;
  std::string why;
  EXPECT_TRUE(o.valid(&why)) << why;
  o.noise_sigma = -1;
  EXPECT_FALSE(o.valid(&why));
  EXPECT_NE(why.find("camera_noise_sigma"), std::string::npos) << why;
  o = CameraRendererOptions();
  o.exposure_time = 0.5;
  EXPECT_FALSE(o.valid(&why));
  EXPECT_NE(why.find("camera_exposure_time"), std::string::npos) << why;
  o = CameraRendererOptions();
  o.intrinsics.fx = 0;
  GridWorld g = emptyGrid();
  Scene s;
  EXPECT_THROW(CameraRenderer(o, g, s), std::invalid_argument);
}
