#include "motion/motion.h"

namespace synopsis {

Motion::Motion(int frames, int joints, double frame_time_seconds)
    : frame_time(frame_time_seconds),
      frame_count(frames),
      joint_count(joints),
      translations(static_cast<size_t>(frames) * static_cast<size_t>(joints), Eigen::Vector3d::Zero()),
      rotations(static_cast<size_t>(frames) * static_cast<size_t>(joints), Eigen::Quaterniond::Identity()) {}

}  // namespace synopsis
