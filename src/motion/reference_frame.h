// reference_frame.h — finding a leading reference pose that is not part of the motion.
//
// cgspeed's CMU BVH files carry a T-pose in frame 0; the capture starts at frame 1. Such a frame is
// recognised by being discontinuous with the motion: the pose change from frame 0 to frame 1 is
// far larger than any change between later consecutive frames (see the .cpp for the exact rule).
#pragma once

#include <optional>

#include "motion/motion.h"
#include "motion/skeleton.h"

namespace synopsis {

// The index of a leading reference frame (always 0 when found), or nullopt.
std::optional<int> detect_reference_frame(const Skeleton& skeleton, const Motion& motion);

}  // namespace synopsis
