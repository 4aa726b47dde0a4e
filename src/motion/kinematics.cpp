#include "motion/kinematics.h"

#include <algorithm>

#include "util/error.h"
#include "util/parallel.h"

namespace synopsis {

void forward_kinematics(const Skeleton& skeleton, const Motion& motion, int frame, WorldPose* pose) {
  SYNOPSIS_CHECK_EQ(skeleton.joint_count(), motion.joint_count);
  SYNOPSIS_CHECK(frame >= 0 && frame < motion.frame_count);
  const int n = skeleton.joint_count();
  pose->positions.resize(n);
  pose->orientations.resize(n);
  for (int j = 0; j < n; ++j) {
    const Eigen::Vector3d& t = motion.translation(frame, j);
    const Eigen::Quaterniond& r = motion.rotation(frame, j);
    const int p = skeleton.parents[j];
    if (p < 0) {
      pose->positions[j] = t;
      pose->orientations[j] = r;
    } else {
      pose->positions[j] = pose->positions[p] + pose->orientations[p] * t;
      pose->orientations[j] = pose->orientations[p] * r;
    }
  }
  pose->end_sites.resize(skeleton.end_sites.size());
  for (size_t e = 0; e < skeleton.end_sites.size(); ++e) {
    const EndSite& site = skeleton.end_sites[e];
    pose->end_sites[e] = pose->positions[site.joint] + pose->orientations[site.joint] * site.offset;
  }
}

WorldPose forward_kinematics(const Skeleton& skeleton, const Motion& motion, int frame) {
  WorldPose pose;
  forward_kinematics(skeleton, motion, frame, &pose);
  return pose;
}

std::vector<Eigen::Vector3d> joint_positions(const Skeleton& skeleton, const Motion& motion) {
  const int n = skeleton.joint_count();
  std::vector<Eigen::Vector3d> out(static_cast<size_t>(motion.frame_count) * n);
  parallel_for(motion.frame_count, [&](int begin, int end) {
    WorldPose pose;
    for (int f = begin; f < end; ++f) {
      forward_kinematics(skeleton, motion, f, &pose);
      std::copy(pose.positions.begin(), pose.positions.end(), out.begin() + static_cast<ptrdiff_t>(f) * n);
    }
  });
  return out;
}

WorldPose rest_pose(const Skeleton& skeleton) {
  Motion rest(1, skeleton.joint_count(), 1.0);
  for (int j = 0; j < skeleton.joint_count(); ++j) rest.translation(0, j) = skeleton.offsets[j];
  return forward_kinematics(skeleton, rest, 0);
}

double vertical_extent(const WorldPose& pose) {
  double low = pose.positions[0].y(), high = low;
  for (const Eigen::Vector3d& p : pose.positions) low = std::min(low, p.y()), high = std::max(high, p.y());
  for (const Eigen::Vector3d& p : pose.end_sites) low = std::min(low, p.y()), high = std::max(high, p.y());
  return high - low;
}

double rest_height(const Skeleton& skeleton) { return vertical_extent(rest_pose(skeleton)); }

}  // namespace synopsis
