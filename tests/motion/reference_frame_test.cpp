#include "motion/reference_frame.h"

#include <cmath>
#include <filesystem>
#include <gtest/gtest.h>
#include <random>

#include "motion/bvh.h"
#include "test_paths.h"

namespace synopsis {
namespace {

// A hip with two legs of two bones each, body size about 2.
Skeleton legs() {
  Skeleton s;
  s.names = {"hips", "left_thigh", "left_shin", "right_thigh", "right_shin"};
  s.parents = {-1, 0, 1, 0, 3};
  s.offsets = {Eigen::Vector3d(0, 1, 0), Eigen::Vector3d(0.2, 0, 0), Eigen::Vector3d(0, -0.5, 0),
               Eigen::Vector3d(-0.2, 0, 0), Eigen::Vector3d(0, -0.5, 0)};
  s.end_sites = {{2, Eigen::Vector3d(0, -0.5, 0)}, {4, Eigen::Vector3d(0, -0.5, 0)}};
  return s;
}

void set_pose(const Skeleton& s, Motion* m, int frame, double swing) {
  for (int j = 0; j < s.joint_count(); ++j) {
    m->translation(frame, j) = s.offsets[j];
    m->rotation(frame, j) = Eigen::Quaterniond(Eigen::AngleAxisd(j == 0 ? 0.0 : swing, Eigen::Vector3d::UnitX()));
  }
}

// Walking-like swings: at most ~1.5 degrees per frame.
Motion swinging(const Skeleton& s, int frames) {
  Motion m(frames, s.joint_count(), 1.0 / 120);
  for (int f = 0; f < frames; ++f) set_pose(s, &m, f, 0.5 * std::sin(0.05 * f));
  return m;
}

Motion without_first_frame(const Motion& m) {
  Motion out(m.frame_count - 1, m.joint_count, m.frame_time);
  const auto skip = static_cast<ptrdiff_t>(m.joint_count);
  std::copy(m.translations.begin() + skip, m.translations.end(), out.translations.begin());
  std::copy(m.rotations.begin() + skip, m.rotations.end(), out.rotations.begin());
  return out;
}

TEST(ReferenceFrame, SmoothMotionHasNone) {
  const Skeleton s = legs();
  EXPECT_EQ(detect_reference_frame(s, swinging(s, 400)), std::nullopt);
}

TEST(ReferenceFrame, AJumpIntoTheMotionIsFound) {
  const Skeleton s = legs();
  Motion m = swinging(s, 400);
  set_pose(s, &m, 0, -1.2);  // legs kicked far back
  EXPECT_EQ(detect_reference_frame(s, m), 0);
  EXPECT_EQ(detect_reference_frame(s, without_first_frame(m)), std::nullopt);
}

TEST(ReferenceFrame, NeedsThreeFrames) {
  const Skeleton s = legs();
  Motion m = swinging(s, 3);
  set_pose(s, &m, 0, -1.2);
  EXPECT_EQ(detect_reference_frame(s, m), 0);
  EXPECT_EQ(detect_reference_frame(s, without_first_frame(m)), std::nullopt);
  EXPECT_EQ(detect_reference_frame(s, Motion(1, s.joint_count(), 1.0)), std::nullopt);
}

TEST(ReferenceFrame, StillMotionAfterADifferentFirstPose) {
  const Skeleton s = legs();
  Motion m(50, s.joint_count(), 1.0 / 30);
  for (int f = 0; f < 50; ++f) set_pose(s, &m, f, 0.0);
  EXPECT_EQ(detect_reference_frame(s, m), std::nullopt);
  set_pose(s, &m, 0, 0.01);  // moves the feet by ~1% of the body size: too small to be a reference pose
  EXPECT_EQ(detect_reference_frame(s, m), std::nullopt);
  set_pose(s, &m, 0, 0.8);
  EXPECT_EQ(detect_reference_frame(s, m), 0);
}

// A few glitched frames inside the comparison window must not hide the jump.
TEST(ReferenceFrame, RareGlitchesDoNotHideTheJump) {
  const Skeleton s = legs();
  Motion m = swinging(s, 400);
  set_pose(s, &m, 0, -1.2);
  set_pose(s, &m, 50, 1.5);
  set_pose(s, &m, 120, -1.5);
  EXPECT_EQ(detect_reference_frame(s, m), 0);
}

// When every frame jumps, the first jump is nothing special.
TEST(ReferenceFrame, ErraticMotionHasNone) {
  const Skeleton s = legs();
  Motion m(300, s.joint_count(), 1.0 / 120);
  std::mt19937 random(7);
  std::uniform_real_distribution<double> swing(-1.5, 1.5);
  for (int f = 0; f < 300; ++f) set_pose(s, &m, f, swing(random));
  EXPECT_EQ(detect_reference_frame(s, m), std::nullopt);
}

// The root's translation counts too: a frame 0 far from where the motion starts is a jump.
TEST(ReferenceFrame, RootDisplacementCounts) {
  const Skeleton s = legs();
  Motion m = swinging(s, 200);
  for (int f = 0; f < 200; ++f) m.translation(f, 0) += Eigen::Vector3d(0.01 * f, 0, 0);
  EXPECT_EQ(detect_reference_frame(s, m), std::nullopt);
  m.translation(0, 0) += Eigen::Vector3d(0, 0, 1.0);
  EXPECT_EQ(detect_reference_frame(s, m), 0);
}

// Every cgspeed development clip starts with its T-pose; without it, the motion starts at frame 1
// and nothing must be detected.
TEST(ReferenceFrame, EveryDevelopmentClip) {
  int clips = 0;
  for (const auto& entry : std::filesystem::directory_iterator(testing::test_mocap(""))) {
    if (entry.path().extension() != ".bvh") continue;
    ++clips;
    const BvhData data = read_bvh(entry.path().string());
    EXPECT_EQ(detect_reference_frame(data.skeleton, data.motion), 0) << entry.path();
    EXPECT_EQ(detect_reference_frame(data.skeleton, without_first_frame(data.motion)), std::nullopt) << entry.path();
  }
  EXPECT_EQ(clips, 9);
}

}  // namespace
}  // namespace synopsis
