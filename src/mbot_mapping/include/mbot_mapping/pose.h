// Transition header: the 2D pose types now live in mbot_common (mbot_common/pose2d.h,
// mbot_common/pose_history.h). These names keep mbot_mapping's users compiling while they move
// to the mbot_common names; no definitions here.
#pragma once

#include "mbot_common/pose2d.h"
#include "mbot_common/pose_history.h"

namespace mbot_mapping {
using mbot_common::compose;
using mbot_common::interpolate;
using mbot_common::Pose2D;
using mbot_common::PoseHistory;
using mbot_common::wrapAngle;
}  // namespace mbot_mapping
