#include "motion/kinematics.h"

#include <gtest/gtest.h>
#include <numbers>

#include "util/error.h"

namespace synopsis {
namespace {

constexpr double kTolerance = 1e-12;
constexpr double kQuarterTurn = std::numbers::pi / 2;

Eigen::Quaterniond turn(double angle, const Eigen::Vector3d& axis) {
  return Eigen::Quaterniond(Eigen::AngleAxisd(angle, axis));
}

void expect_near(const Eigen::Vector3d& actual, const Eigen::Vector3d& expected) {
  EXPECT_LT((actual - expected).norm(), kTolerance)
      << "actual " << actual.transpose() << ", expected " << expected.transpose();
}

// root -> elbow -> wrist, with an end site (the fingertip) on the wrist.
Skeleton chain() {
  Skeleton s;
  s.names = {"root", "elbow", "wrist"};
  s.parents = {-1, 0, 1};
  s.offsets = {Eigen::Vector3d(0, 0, 0), Eigen::Vector3d(1, 0, 0), Eigen::Vector3d(0, 1, 0)};
  s.end_sites = {{2, Eigen::Vector3d(1, 0, 0)}};
  return s;
}

TEST(ForwardKinematics, RestPoseAddsOffsets) {
  const Skeleton s = chain();
  Motion m(1, 3, 1.0);
  for (int j = 0; j < 3; ++j) m.translation(0, j) = s.offsets[j];
  const WorldPose pose = forward_kinematics(s, m, 0);
  expect_near(pose.positions[0], {0, 0, 0});
  expect_near(pose.positions[1], {1, 0, 0});
  expect_near(pose.positions[2], {1, 1, 0});
  ASSERT_EQ(pose.end_sites.size(), 1u);
  expect_near(pose.end_sites[0], {2, 1, 0});
}

// Root at (1,2,3) turned 90 degrees about Z; elbow turned 90 degrees about X; the wrist carries a
// translation beyond its offset (offset (0,1,0) + position channel (0,1,0)). By hand: Rz maps
// x->y, y->-x; Rz*Rx maps x->y, y->z, z->x.
TEST(ForwardKinematics, ChainOfQuarterTurnsWithANonRootTranslation) {
  const Skeleton s = chain();
  Motion m(1, 3, 1.0);
  m.translation(0, 0) = {1, 2, 3};
  m.rotation(0, 0) = turn(kQuarterTurn, Eigen::Vector3d::UnitZ());
  m.translation(0, 1) = s.offsets[1];
  m.rotation(0, 1) = turn(kQuarterTurn, Eigen::Vector3d::UnitX());
  m.translation(0, 2) = {0, 2, 0};
  const WorldPose pose = forward_kinematics(s, m, 0);

  expect_near(pose.positions[0], {1, 2, 3});
  expect_near(pose.positions[1], {1, 3, 3});  // (1,2,3) + Rz (1,0,0)
  expect_near(pose.positions[2], {1, 3, 5});  // (1,3,3) + Rz Rx (0,2,0)
  expect_near(pose.end_sites[0], {1, 4, 5});  // (1,3,5) + Rz Rx (1,0,0)

  Eigen::Matrix3d elbow;  // columns: where the elbow's x, y and z axes point in the world
  elbow << 0, 0, 1,       //
      1, 0, 0,            //
      0, 1, 0;
  EXPECT_LT((pose.orientations[1].toRotationMatrix() - elbow).norm(), kTolerance);
  EXPECT_LT((pose.orientations[2].toRotationMatrix() - elbow).norm(), kTolerance);  // wrist adds no turn
  EXPECT_LT(pose.orientations[0].angularDistance(turn(kQuarterTurn, Eigen::Vector3d::UnitZ())), kTolerance);
}

// A root with two children: each branch follows its own parent, not the previous joint.
TEST(ForwardKinematics, BranchesFollowTheirOwnParent) {
  Skeleton s;
  s.names = {"hips", "left", "left_knee", "right"};
  s.parents = {-1, 0, 1, 0};
  s.offsets = {Eigen::Vector3d::Zero(), Eigen::Vector3d(1, 0, 0), Eigen::Vector3d(0, -2, 0), Eigen::Vector3d(-1, 0, 0)};
  s.end_sites = {{2, Eigen::Vector3d(0, -1, 0)}, {3, Eigen::Vector3d(0, -3, 0)}};
  Motion m(1, 4, 1.0);
  for (int j = 0; j < 4; ++j) m.translation(0, j) = s.offsets[j];
  m.rotation(0, 1) = turn(kQuarterTurn, Eigen::Vector3d::UnitX());   // swings the left leg towards -z
  m.rotation(0, 3) = turn(-kQuarterTurn, Eigen::Vector3d::UnitZ());  // swings the right leg outwards (-x)
  const WorldPose pose = forward_kinematics(s, m, 0);
  expect_near(pose.positions[1], {1, 0, 0});
  expect_near(pose.positions[2], {1, 0, -2});
  expect_near(pose.end_sites[0], {1, 0, -3});
  expect_near(pose.positions[3], {-1, 0, 0});
  expect_near(pose.end_sites[1], {-4, 0, 0});
}

TEST(ForwardKinematics, FramesAreIndependentAndJointPositionsMatchPerFrameResults) {
  const Skeleton s = chain();
  Motion m(3, 3, 0.5);
  for (int f = 0; f < 3; ++f) {
    for (int j = 0; j < 3; ++j) m.translation(f, j) = s.offsets[j];
    m.translation(f, 0) = {double(f), 0, 0};
    m.rotation(f, 1) = turn(f * kQuarterTurn, Eigen::Vector3d::UnitZ());
  }
  const std::vector<Eigen::Vector3d> all = joint_positions(s, m);
  ASSERT_EQ(all.size(), 9u);
  expect_near(all[0 * 3 + 2], {1, 1, 0});
  expect_near(all[1 * 3 + 2], {1, 0, 0});   // (1,0,0) + (1,0,0) + Rz90 (0,1,0)
  expect_near(all[2 * 3 + 2], {3, -1, 0});  // (2,0,0) + (1,0,0) + Rz180 (0,1,0)
  for (int f = 0; f < 3; ++f) {
    const WorldPose pose = forward_kinematics(s, m, f);
    for (int j = 0; j < 3; ++j) EXPECT_EQ(all[f * 3 + j], pose.positions[j]);
  }
}

// Joints are stored parents first, so FK is one loop: a chain as deep as the BVH limit is fine.
TEST(ForwardKinematics, DeepChainNeedsNoRecursion) {
  constexpr int kDepth = 100000;
  Skeleton s;
  Motion m(1, kDepth, 1.0);
  for (int j = 0; j < kDepth; ++j) {
    s.names.push_back(std::to_string(j));
    s.parents.push_back(j - 1);
    s.offsets.emplace_back(0, j == 0 ? 0 : 1, 0);
    m.translation(0, j) = s.offsets[j];
  }
  const WorldPose pose = forward_kinematics(s, m, 0);
  expect_near(pose.positions.back(), {0, kDepth - 1, 0});
}

TEST(ForwardKinematics, MismatchedMotionIsAnInternalError) {
  const Skeleton s = chain();
  EXPECT_THROW(forward_kinematics(s, Motion(1, 2, 1.0), 0), InternalError);
  EXPECT_THROW(forward_kinematics(s, Motion(1, 3, 1.0), 1), InternalError);
}

}  // namespace
}  // namespace synopsis
