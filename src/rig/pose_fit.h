// pose_fit.h — the pose of a skeleton whose bones point where a set of target points says.
//
// Given a target point for every joint (and, where known, for end sites), finds the local
// rotations that turn every bone of the skeleton towards the segment between its two targets;
// the bone lengths stay the skeleton's. Used to put a motion skeleton into a character mesh's
// bind pose (an A-pose, say) from the mesh's joint reference points.
//
// Top-down, each joint's world orientation is the rotation that best turns its bones — its own
// and those of the joints sitting on it (bones.h), as they point in the rest pose — onto their
// target directions, weighted by rest length: Wahba's problem, solved by SVD. With one bone (or
// only parallel ones) it is the smallest rotation that aligns it, so the twist about the bone
// follows the parent's; with none, the joint keeps its parent's orientation. A joint's own bone is
// aligned exactly when it is its only one; the co-located joints that share a point (cgspeed's
// Hips, LHipJoint, RHipJoint, LowerBack) are solved in turn, so each of their bones ends up exact.
// A bone whose targets coincide, or whose end has no target, gives no direction.
#pragma once

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <optional>
#include <vector>

#include "motion/kinematics.h"
#include "motion/skeleton.h"

namespace synopsis {

struct PoseTargets {
  std::vector<std::optional<Eigen::Vector3d>> joints;     // one per joint
  std::vector<std::optional<Eigen::Vector3d>> end_sites;  // one per Skeleton::end_sites entry
};

// Local rotations, one per joint (the root's is its world orientation). SYNOPSIS_CHECK: the
// targets have one entry per joint and end site.
std::vector<Eigen::Quaterniond> fit_rotations(const Skeleton& skeleton, const PoseTargets& targets);

// The world pose with these local rotations, the rest offsets, and the root at `root`.
WorldPose pose_with_rotations(const Skeleton& skeleton, const std::vector<Eigen::Quaterniond>& rotations,
                              const Eigen::Vector3d& root);

}  // namespace synopsis
