// bones.h — the pieces of a skeleton that carry geometry, and the joints that move them.
//
// A bone runs from joint j to one of its children or end sites and moves with j's frame. A link
// shorter than kColocated times the skeleton's size is no bone: the child sits on its parent
// (cgspeed's LHipJoint on Hips, Neck and both shoulders on Spine1, the finger joints on the
// hand; ASF's hip joints and lower back on the root). Children that start at one point give one
// bone (an ASF thorax ends where the neck and both clavicles begin).
//
// Owners. A joint with no bone of its own (cgspeed's Hips, Spine1, LeftHand) still turns its
// co-located children, and the body around it should follow it rather than them: the first half
// of a bone whose joint sits on such an ancestor belongs to that ancestor, its `owner`. So the
// half of LHipJoint -> LeftUpLeg near the pelvis moves with Hips, and of Neck -> Neck1 (in a
// cgspeed file the neck starts low in the chest) the chest half moves with Spine1.
//
// Names are never looked at, so this fits any skeleton.
#pragma once

#include <Eigen/Core>
#include <vector>

#include "motion/kinematics.h"
#include "motion/skeleton.h"

namespace synopsis {

inline constexpr double kColocated = 1e-3;

struct Bone {
  int joint = -1;                                   // the joint whose frame moves the bone
  int owner = -1;                                   // the joint that owns the first half (see above), or -1
  int child = -1;                                   // the joint it ends at, or -1 when it ends at an end site
  int end_site = -1;                                // index into Skeleton::end_sites, or -1
  Eigen::Vector3d start = Eigen::Vector3d::Zero();  // in the pose the bones were taken from
  Eigen::Vector3d end = Eigen::Vector3d::Zero();
  double length() const { return (end - start).norm(); }
};

// The diagonal of the bounding box of the rest pose's joints and end sites.
double skeleton_size(const Skeleton& skeleton);

// Whether `joint` sits on its parent (its offset is below kColocated x size).
bool sits_on_parent(const Skeleton& skeleton, int joint, double size);

// Every bone, by joint, children before end sites; positions from `pose`.
std::vector<Bone> skeleton_bones(const Skeleton& skeleton, const WorldPose& pose);

}  // namespace synopsis
