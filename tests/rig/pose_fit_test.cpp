#include "rig/pose_fit.h"

#include <gtest/gtest.h>

#include "rig/bones.h"
#include "rig/skinning.h"

namespace synopsis {
namespace {

Eigen::Quaterniond turn(double angle, const Eigen::Vector3d& axis) {
  return Eigen::Quaterniond(Eigen::AngleAxisd(angle, axis.normalized()));
}

// root with a zero-length hub carrying two legs and a spine, like cgspeed's Hips.
Skeleton body() {
  Skeleton s;
  s.names = {"root", "hub_l", "thigh_l", "shin_l", "hub_r", "thigh_r", "shin_r", "spine", "chest"};
  s.parents = {-1, 0, 1, 2, 0, 4, 5, 0, 7};
  s.offsets = {Eigen::Vector3d(0, 10, 0),    Eigen::Vector3d::Zero(),  Eigen::Vector3d(1, -1, 0.3),
               Eigen::Vector3d(0.5, -4, 0),  Eigen::Vector3d::Zero(),  Eigen::Vector3d(-1, -1, 0.3),
               Eigen::Vector3d(-0.5, -4, 0), Eigen::Vector3d(0, 2, 0), Eigen::Vector3d(0, 2, 0.2)};
  s.end_sites = {{3, Eigen::Vector3d(0, -4, 0.5)}, {6, Eigen::Vector3d(0, -4, 0.5)}, {8, Eigen::Vector3d(0, 1.5, 0)}};
  return s;
}

PoseTargets targets_of(const Skeleton& s, const WorldPose& pose) {
  PoseTargets t;
  for (const Eigen::Vector3d& p : pose.positions) t.joints.emplace_back(p);
  for (const Eigen::Vector3d& p : pose.end_sites) t.end_sites.emplace_back(p);
  EXPECT_EQ(static_cast<int>(t.joints.size()), s.joint_count());
  return t;
}

TEST(PoseFit, RecoversAPoseFromItsOwnJointPositions) {
  const Skeleton s = body();
  std::vector<Eigen::Quaterniond> truth(s.joint_count(), Eigen::Quaterniond::Identity());
  truth[0] = turn(0.7, {0.2, 1, 0.1});
  truth[2] = turn(0.9, {1, 0, 0});
  truth[3] = turn(-1.2, {1, 0.1, 0});
  truth[5] = turn(-0.4, {0, 0, 1});
  truth[7] = turn(0.3, {1, 0, 1});
  truth[8] = turn(-0.5, {0, 1, 0});
  const WorldPose posed = pose_with_rotations(s, truth, Eigen::Vector3d(3, 4, 5));
  const std::vector<Eigen::Quaterniond> fitted = fit_rotations(s, targets_of(s, posed));
  const WorldPose again = pose_with_rotations(s, fitted, Eigen::Vector3d(3, 4, 5));
  // Every bone points the same way again (twist about a lone bone is free, so compare points).
  for (int j = 0; j < s.joint_count(); ++j) EXPECT_LT((again.positions[j] - posed.positions[j]).norm(), 1e-9) << j;
  for (size_t e = 0; e < s.end_sites.size(); ++e)
    EXPECT_LT((again.end_sites[e] - posed.end_sites[e]).norm(), 1e-9) << e;
}

TEST(PoseFit, TurnsBonesTowardsTargetsOfOtherProportions) {
  const Skeleton s = body();
  PoseTargets t = targets_of(s, rest_pose(s));
  // A longer, forward-leaning chest and a shin pointing straight down, twice as long.
  *t.joints[8] = *t.joints[7] + Eigen::Vector3d(0, 3, 1);
  *t.end_sites[0] = *t.joints[3] + Eigen::Vector3d(0, -8, 0);
  const WorldPose fitted = pose_with_rotations(s, fit_rotations(s, t), s.offsets[0]);
  const Eigen::Vector3d chest = fitted.positions[8] - fitted.positions[7];
  EXPECT_NEAR(chest.norm(), s.offsets[8].norm(), 1e-9);  // lengths stay the skeleton's
  EXPECT_GT(chest.normalized().dot(Eigen::Vector3d(0, 3, 1).normalized()), 1 - 1e-9);
  const Eigen::Vector3d shin = fitted.end_sites[0] - fitted.positions[3];
  EXPECT_GT(shin.normalized().dot(-Eigen::Vector3d::UnitY()), 1 - 1e-9);
}

TEST(PoseFit, ABoneWithoutATargetKeepsItsParentsOrientation) {
  const Skeleton s = body();
  PoseTargets t = targets_of(s, rest_pose(s));
  *t.joints[8] = *t.joints[7] + Eigen::Vector3d(0, 2, -2);  // the spine leans back
  t.end_sites[2].reset();                                   // the chest's end site: unknown
  const std::vector<Eigen::Quaterniond> local = fit_rotations(s, t);
  EXPECT_LT(local[8].angularDistance(Eigen::Quaterniond::Identity()), 1e-12);
  EXPECT_GT(local[7].angularDistance(Eigen::Quaterniond::Identity()), 0.1);
}

}  // namespace
}  // namespace synopsis
