#include "rig/pose_fit.h"

#include <Eigen/SVD>

#include "rig/bones.h"
#include "rig/skinning.h"
#include "util/error.h"

namespace synopsis {

namespace {

// The rotation R minimising sum w |R a_i - b_i|^2 (unit a_i, b_i), or nullopt when the a_i do
// not span a plane (then only the smallest aligning rotation is determined).
std::optional<Eigen::Matrix3d> wahba(const std::vector<Eigen::Vector3d>& a, const std::vector<Eigen::Vector3d>& b,
                                     const std::vector<double>& w) {
  Eigen::Matrix3d m = Eigen::Matrix3d::Zero();
  for (size_t i = 0; i < a.size(); ++i) m += w[i] * b[i] * a[i].transpose();
  const Eigen::JacobiSVD<Eigen::Matrix3d> svd(m, Eigen::ComputeFullU | Eigen::ComputeFullV);
  const Eigen::Vector3d s = svd.singularValues();
  if (!(s[1] > 1e-3 * s[0])) return std::nullopt;
  Eigen::Matrix3d d = Eigen::Matrix3d::Identity();
  d(2, 2) = (svd.matrixU() * svd.matrixV().transpose()).determinant() < 0 ? -1 : 1;
  return svd.matrixU() * d * svd.matrixV().transpose();
}

}  // namespace

std::vector<Eigen::Quaterniond> fit_rotations(const Skeleton& skeleton, const PoseTargets& targets) {
  const int n = skeleton.joint_count();
  SYNOPSIS_CHECK(static_cast<int>(targets.joints.size()) == n);
  SYNOPSIS_CHECK_EQ(targets.end_sites.size(), skeleton.end_sites.size());
  const double size = skeleton_size(skeleton);
  const std::vector<Bone> bones = skeleton_bones(skeleton, rest_pose(skeleton));

  // Whether joint k is j or sits on j through zero-length links only.
  auto rides_on = [&](int k, int j) {
    while (k != j && sits_on_parent(skeleton, k, size)) k = skeleton.parents[k];
    return k == j;
  };

  std::vector<Eigen::Quaterniond> world(n), local(n);
  for (int j = 0; j < n; ++j) {
    const Eigen::Quaterniond parent =
        skeleton.parents[j] >= 0 ? world[skeleton.parents[j]] : Eigen::Quaterniond::Identity();
    // Rest orientations are all identity, so a bone's rest vector is its direction in the frame
    // of every joint of its group until those joints turn.
    std::vector<Eigen::Vector3d> from, to;
    std::vector<double> weight;
    for (const Bone& b : bones) {
      if (!rides_on(b.joint, j)) continue;
      const std::optional<Eigen::Vector3d>& start = targets.joints[b.joint];
      const std::optional<Eigen::Vector3d>& end =
          b.child >= 0 ? targets.joints[b.child] : targets.end_sites[b.end_site];
      if (!start || !end || (*end - *start).norm() <= kColocated * size) continue;
      from.push_back(parent * (b.end - b.start).normalized());
      to.push_back((*end - *start).normalized());
      weight.push_back(b.length());
    }
    Eigen::Quaterniond turn = Eigen::Quaterniond::Identity();
    if (const std::optional<Eigen::Matrix3d> r = from.size() >= 2 ? wahba(from, to, weight) : std::nullopt) {
      turn = Eigen::Quaterniond(*r);
    } else if (!from.empty()) {
      Eigen::Vector3d a = Eigen::Vector3d::Zero(), b = Eigen::Vector3d::Zero();
      for (size_t i = 0; i < from.size(); ++i) a += weight[i] * from[i], b += weight[i] * to[i];
      turn = Eigen::Quaterniond::FromTwoVectors(a, b);
    }
    world[j] = (turn * parent).normalized();
    local[j] = (parent.conjugate() * world[j]).normalized();
  }
  return local;
}

WorldPose pose_with_rotations(const Skeleton& skeleton, const std::vector<Eigen::Quaterniond>& rotations,
                              const Eigen::Vector3d& root) {
  SYNOPSIS_CHECK(static_cast<int>(rotations.size()) == skeleton.joint_count());
  Motion m(1, skeleton.joint_count(), 1.0);
  for (int j = 0; j < skeleton.joint_count(); ++j) {
    m.translation(0, j) = j == 0 ? root : skeleton.offsets[j];
    m.rotation(0, j) = rotations[j];
  }
  return forward_kinematics(skeleton, m, 0);
}

}  // namespace synopsis
