#include "rig/bones.h"

#include "rig/skinning.h"
#include "util/error.h"

namespace synopsis {

double skeleton_size(const Skeleton& skeleton) {
  const WorldPose rest = rest_pose(skeleton);
  Eigen::Vector3d low = rest.positions[0], high = low;
  for (const Eigen::Vector3d& p : rest.positions) low = low.cwiseMin(p), high = high.cwiseMax(p);
  for (const Eigen::Vector3d& p : rest.end_sites) low = low.cwiseMin(p), high = high.cwiseMax(p);
  return (high - low).norm();
}

bool sits_on_parent(const Skeleton& skeleton, int joint, double size) {
  return skeleton.parents[joint] >= 0 && skeleton.offsets[joint].norm() <= kColocated * size;
}

std::vector<Bone> skeleton_bones(const Skeleton& skeleton, const WorldPose& pose) {
  SYNOPSIS_CHECK(skeleton.valid());
  SYNOPSIS_CHECK(static_cast<int>(pose.positions.size()) == skeleton.joint_count());
  const int n = skeleton.joint_count();
  const double size = skeleton_size(skeleton);
  const double shortest = kColocated * size;

  // Bone ends in the joint's own frame, so that "the same point" is judged on the skeleton, not
  // on a pose that might bring two different ends together.
  std::vector<std::vector<Bone>> by_joint(n);
  std::vector<std::vector<Eigen::Vector3d>> local_ends(n);
  auto add = [&](int j, int child, int site, const Eigen::Vector3d& offset, const Eigen::Vector3d& end) {
    if (offset.norm() <= shortest) return;
    for (const Eigen::Vector3d& e : local_ends[j])
      if ((e - offset).norm() <= shortest) return;
    local_ends[j].push_back(offset);
    Bone b;
    b.joint = j;
    b.child = child;
    b.end_site = site;
    b.start = pose.positions[j];
    b.end = end;
    by_joint[j].push_back(b);
  };
  for (int c = 1; c < n; ++c) add(skeleton.parents[c], c, -1, skeleton.offsets[c], pose.positions[c]);
  for (size_t e = 0; e < skeleton.end_sites.size(); ++e) {
    const EndSite& site = skeleton.end_sites[e];
    add(site.joint, -1, static_cast<int>(e), site.offset, pose.end_sites[e]);
  }

  std::vector<Bone> out;
  for (int j = 0; j < n; ++j) {
    int top = j;
    while (sits_on_parent(skeleton, top, size)) top = skeleton.parents[top];
    const int owner = top != j && by_joint[top].empty() ? top : -1;
    for (Bone& b : by_joint[j]) {
      b.owner = owner;
      out.push_back(b);
    }
  }
  return out;
}

}  // namespace synopsis
