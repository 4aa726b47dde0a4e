#include "pipeline/motion_diff.h"

#include <Eigen/Geometry>
#include <cmath>
#include <gtest/gtest.h>

#include "test_paths.h"
#include "util/error.h"

namespace synopsis {
namespace {

const Clip& walk() {
  static const Clip clip = load_clip(testing::test_mocap("cmu_02_01_walk.bvh"));
  return clip;
}

MotionDiffOptions options(int k = 5) {
  MotionDiffOptions o;
  o.key_poses.selection.poses = k;
  return o;
}

// A copy of `clip` whose frame k is the original's frame source(k).
template <typename Source>
Clip retimed(const Clip& clip, int frames, Source source) {
  Clip out = clip;
  const int joints = clip.motion.joint_count;
  out.motion = Motion(frames, joints, clip.motion.frame_time);
  for (int k = 0; k < frames; ++k)
    for (int j = 0; j < joints; ++j) {
      out.motion.translation(k, j) = clip.motion.translation(source(k), j);
      out.motion.rotation(k, j) = clip.motion.rotation(source(k), j);
    }
  return out;
}

std::string joint_name(const Clip& clip, int joint) { return clip.skeleton.names[static_cast<size_t>(joint)]; }

TEST(MotionDiff, AClipAgreesWithItselfEverywhere) {
  const MotionDiff d = diff_motions(walk(), walk(), options());
  ASSERT_EQ(d.poses.size(), 5u);
  EXPECT_FALSE(d.differs());
  for (const PoseDifference& p : d.poses) {
    EXPECT_EQ(p.b_frame, p.a.frame);
    EXPECT_EQ(p.offset, 0.0);
    EXPECT_EQ(p.max_distance, 0.0);
    EXPECT_EQ(p.joints.size(), static_cast<size_t>(walk().skeleton.joint_count()));
  }
}

TEST(MotionDiff, ARetimedCopyAgreesAndTheOffsetsAreFound) {
  // The first second played at half speed (every frame twice), the rest as it was.
  const Clip& a = walk();
  const int slow = static_cast<int>(std::lround(1.0 / a.motion.frame_time));
  const auto source = [slow](int k) { return k < 2 * slow ? k / 2 : k - slow; };
  const Clip b = retimed(a, a.motion.frame_count + slow, source);
  const MotionDiff d = diff_motions(a, b, options());
  EXPECT_FALSE(d.differs());
  for (const PoseDifference& p : d.poses) {
    EXPECT_EQ(source(p.b_frame), p.a.frame) << "rank " << p.a.rank;
    EXPECT_EQ(p.max_distance, 0.0);
    const double expected = (p.a.frame < slow ? 2 * p.a.frame : p.a.frame + slow) * a.motion.frame_time - p.a.time;
    EXPECT_NEAR(p.offset, expected, 1.01 * a.motion.frame_time) << "rank " << p.a.rank;
  }
}

TEST(MotionDiff, ALongerTakeIsMatchedInsideIt) {
  const Clip& a = walk();
  const int lead = 60;  // B holds the first pose for half a second before the take
  const Clip b = retimed(a, a.motion.frame_count + lead, [lead](int k) { return std::max(0, k - lead); });
  const MotionDiff d = diff_motions(a, b, options());
  EXPECT_FALSE(d.differs());
  for (const PoseDifference& p : d.poses) EXPECT_EQ(p.b_frame, p.a.frame + lead);
}

TEST(MotionDiff, OneJointTurnedForASecondIsThatPoseAndThatJoint) {
  const Clip& a = walk();
  const MotionDiff same = diff_motions(a, a, options());
  const int centre = same.poses.front().a.frame;  // rank 1
  const int half = static_cast<int>(std::lround(0.5 / a.motion.frame_time));
  Clip b = a;
  const int arm = a.skeleton.find("RightArm");
  ASSERT_GE(arm, 0);
  const Eigen::Quaterniond turn(Eigen::AngleAxisd(30.0 * 3.14159265358979323846 / 180.0, Eigen::Vector3d::UnitX()));
  for (int f = std::max(0, centre - half); f <= std::min(a.motion.frame_count - 1, centre + half); ++f)
    b.motion.rotation(f, arm) = b.motion.rotation(f, arm) * turn;

  const MotionDiff d = diff_motions(a, b, options());
  EXPECT_TRUE(d.differs());
  for (const PoseDifference& p : d.poses) {
    const bool inside = std::abs(p.a.frame - centre) <= half;
    if (p.a.rank == 1) {
      EXPECT_TRUE(inside);
    }
    EXPECT_EQ(p.differs, inside) << "rank " << p.a.rank << " frame " << p.a.frame;
    if (!inside) continue;
    const JointDifference& turned = p.joints[static_cast<size_t>(p.most_rotated)];
    EXPECT_EQ(joint_name(a, turned.joint_a), "RightArm");
    EXPECT_NEAR(turned.rotation, 30.0, 1e-6);
    // What moved most hangs below the arm: the forearm, the hand or a finger.
    int below = p.joints[static_cast<size_t>(p.worst)].joint_a;
    while (below >= 0 && below != arm) below = a.skeleton.parents[static_cast<size_t>(below)];
    EXPECT_EQ(below, arm) << joint_name(a, p.joints[static_cast<size_t>(p.worst)].joint_a);
    EXPECT_EQ(p.b_frame, p.a.frame);
  }
}

TEST(MotionDiff, AnotherClipDiffers) {
  const Clip jumps = load_clip(testing::test_mocap("cmu_01_01_playground_forward_jumps.bvh"));
  const MotionDiff d = diff_motions(walk(), jumps, options());
  EXPECT_TRUE(d.differs());
}

TEST(MotionDiff, RefusesAnotherSkeletonAndBadTolerances) {
  const Clip asf = load_clip(testing::test_mocap("cmu_07_01_walk.amc"));
  try {
    diff_motions(walk(), asf, options());
    FAIL();
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("diff compares two takes of one skeleton"), std::string::npos) << e.what();
  }
  MotionDiffOptions o = options();
  o.tolerance = -1;
  EXPECT_THROW(diff_motions(walk(), walk(), o), InputError);
  o = options();
  o.time_tolerance = std::nan("");
  EXPECT_THROW(diff_motions(walk(), walk(), o), InputError);
}

TEST(MotionDiff, ATimeToleranceCountsAMomentFoundLate) {
  const Clip& a = walk();
  const int lead = 60;
  const Clip b = retimed(a, a.motion.frame_count + lead, [lead](int k) { return std::max(0, k - lead); });
  MotionDiffOptions o = options();
  o.time_tolerance = 0.25;  // B's moments are 0.5 s late
  EXPECT_TRUE(diff_motions(a, b, o).differs());
  o.time_tolerance = 1.0;
  EXPECT_FALSE(diff_motions(a, b, o).differs());
}

}  // namespace
}  // namespace synopsis
