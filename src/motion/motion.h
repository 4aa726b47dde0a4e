// motion.h — the animation of a Skeleton: one local transform per joint per frame.
//
// Every joint's local transform is translation(f, j) then rotation(f, j): a point p in joint j's
// frame sits at translation + rotation * p in its parent's frame. translation is the skeleton's
// rest offset with any position channels in place of its coordinates (for the root: its position
// in the world), so joints without position channels simply repeat their offset. Rotations are unit quaternions.
// Frames are every frame of the file's motion section, numbered from 0 as in the file; a leading
// reference pose (see reference_frame.h) is kept here and skipped later by the analysis.
#pragma once

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <vector>

namespace synopsis {

struct Motion {
  double frame_time = 0.0;  // seconds between frames, > 0
  int frame_count = 0;
  int joint_count = 0;
  std::vector<Eigen::Vector3d> translations;  // [frame * joint_count + joint]
  std::vector<Eigen::Quaterniond> rotations;  // [frame * joint_count + joint], unit length

  Motion() = default;
  Motion(int frames, int joints, double frame_time_seconds);

  Eigen::Vector3d& translation(int frame, int joint) { return translations[index(frame, joint)]; }
  const Eigen::Vector3d& translation(int frame, int joint) const { return translations[index(frame, joint)]; }
  Eigen::Quaterniond& rotation(int frame, int joint) { return rotations[index(frame, joint)]; }
  const Eigen::Quaterniond& rotation(int frame, int joint) const { return rotations[index(frame, joint)]; }

  double duration() const { return frame_count > 1 ? (frame_count - 1) * frame_time : 0.0; }
  double frame_rate() const { return 1.0 / frame_time; }

 private:
  size_t index(int frame, int joint) const {
    return static_cast<size_t>(frame) * static_cast<size_t>(joint_count) + static_cast<size_t>(joint);
  }
};

}  // namespace synopsis
