// Odometry action model (rot1-trans-rot2, BotLab report / Probabilistic Robotics 5.4).
// Core library: no ROS headers.
#pragma once

#include <random>
#include <string>

#include "mbot_common/pose2d.h"
#include "mbot_localization/particle.h"

namespace mbot_localization {

struct ActionModelOptions {
  double k1 = 0.002;        ///< rotation noise variance per radian of rotation [rad^2/rad], >= 0
  double k2 = 0.025;        ///< translation noise variance per metre travelled [m^2/m], >= 0
  double rot_floor = 0.002;  ///< std floor added to each rotation noise [rad], >= 0
  double trans_floor = 0.001;  ///< std floor added to the translation noise [m], >= 0
  bool cross_terms = false;  ///< add rotation noise from translation and vice versa
  double k_rot_from_trans = 0.01;   ///< rotation variance per metre [rad^2/m] (cross term), >= 0
  double k_trans_from_rot = 0.0005;  ///< translation variance per radian [m^2/rad] (cross term), >= 0
  double min_trans = 0.0025;  ///< no update below this translation ... [m], >= 0
  double min_rot = 0.02;      ///< ... and this rotation [rad], >= 0
  bool valid(std::string* why) const;
};

/// Odometry increment between two odometry poses, decomposed as rot1, trans, rot2. A backward
/// motion (|rot1| > pi/2) is represented with negative trans and rot1 turned by pi.
struct OdometryIncrement {
  double rot1 = 0.0;
  double trans = 0.0;
  double rot2 = 0.0;
};
OdometryIncrement decompose(const mbot_common::Pose2D& from, const mbot_common::Pose2D& to);

class ActionModel {
 public:
  /// Throws std::invalid_argument when the options are invalid.
  explicit ActionModel(const ActionModelOptions& opts = ActionModelOptions());
  const ActionModelOptions& options() const { return opts_; }

  /// Feeds a new odometry pose. Returns true when the motion since the last applied pose is at
  /// least min_trans or min_rot (then `increment()` holds it and the caller should apply it);
  /// false: nothing to apply (the first call only stores the pose).
  bool update(const mbot_common::Pose2D& odom);
  /// Forgets the stored odometry pose (the next update only stores).
  void reset() { have_ = false; }
  const OdometryIncrement& increment() const { return inc_; }
  /// Noise standard deviations for the increment: rot1, trans, rot2.
  void noiseStd(const OdometryIncrement& inc, double* s_rot1, double* s_trans, double* s_rot2) const;
  /// Samples a new pose for one particle pose given the increment.
  mbot_common::Pose2D sample(const mbot_common::Pose2D& p, const OdometryIncrement& inc, std::mt19937& rng) const;
  /// Moves every particle by the stored increment (after update() returned true).
  void apply(ParticleSet* particles, std::mt19937& rng) const;

 private:
  ActionModelOptions opts_;
  bool have_ = false;
  mbot_common::Pose2D last_;
  OdometryIncrement inc_;
};

}  // namespace mbot_localization
