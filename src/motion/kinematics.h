// kinematics.h — forward kinematics: world positions and orientations of every joint.
//
// World transform of joint j = world(parent) * translate(translation(f, j)) * rotate(rotation(f, j)).
// Computed in one pass over the parents-before-children order.
#pragma once

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <vector>

#include "motion/motion.h"
#include "motion/skeleton.h"

namespace synopsis {

struct WorldPose {
  std::vector<Eigen::Vector3d> positions;        // per joint
  std::vector<Eigen::Quaterniond> orientations;  // per joint: joint frame -> world
  std::vector<Eigen::Vector3d> end_sites;        // per Skeleton::end_sites entry
};

// Fills `pose` for one frame (reusing its storage).
void forward_kinematics(const Skeleton& skeleton, const Motion& motion, int frame, WorldPose* pose);
WorldPose forward_kinematics(const Skeleton& skeleton, const Motion& motion, int frame);

// World positions of every joint for every frame, [frame * joint_count + joint]. Parallel over frames.
std::vector<Eigen::Vector3d> joint_positions(const Skeleton& skeleton, const Motion& motion);

// The rest pose: what a Motion holds for a joint without channels, every local rotation identity
// and every translation the joint's offset (the root at offsets[0]).
WorldPose rest_pose(const Skeleton& skeleton);
// A pose's vertical (y) extent over its joints and end sites.
double vertical_extent(const WorldPose& pose);
// The rest pose's vertical extent: a Y-up skeleton's standing height.
double rest_height(const Skeleton& skeleton);

}  // namespace synopsis
