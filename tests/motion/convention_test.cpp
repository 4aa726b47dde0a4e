#include "motion/convention.h"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <string>

#include "motion/clip.h"
#include "motion/kinematics.h"
#include "test_paths.h"
#include "test_skeletons.h"
#include "util/error.h"

namespace synopsis {
namespace {

using Eigen::Quaterniond;
using Eigen::Vector3d;

using testing::humanoid;
using testing::wobble;

double max_distance(const std::vector<Vector3d>& a, const std::vector<Vector3d>& b) {
  double d = 0;
  for (size_t i = 0; i < a.size(); ++i) d = std::max(d, (a[i] - b[i]).norm());
  return d;
}

TEST(Convention, UpIsWhereTheUpperBodyIsWhicheverAxisTheFileUses) {
  Skeleton s = humanoid();
  Motion m = wobble(s, 40, 1);
  EXPECT_EQ(detect_up(s, m), Vector3d::UnitY());
  // The same clip written Z-up (Y-up turned a quarter about X), then -X up.
  turn_clip(Quaterniond(Eigen::AngleAxisd(std::numbers::pi / 2, Vector3d::UnitX())), &s, &m);
  EXPECT_EQ(detect_up(s, m), Vector3d::UnitZ());
  turn_clip(Quaterniond(Eigen::AngleAxisd(-std::numbers::pi / 2, Vector3d::UnitY())), &s, &m);
  EXPECT_EQ(detect_up(s, m), -Vector3d::UnitX());
}

TEST(Convention, AHierarchyThatNeverBranchesIsTakenAsYUp) {
  Skeleton s;
  s.names = {"a", "b"}, s.parents = {-1, 0}, s.offsets = {Vector3d::Zero(), Vector3d(0, 0, 1)};
  EXPECT_EQ(detect_up(s, wobble(s, 3, 2)), Vector3d::UnitY());
}

TEST(Convention, TurningMovesEveryWorldPointByTheTurn) {
  const Skeleton s = humanoid();
  const Motion m = wobble(s, 10, 3);
  Skeleton ts = s;
  Motion tm = m;
  const Quaterniond q(Eigen::AngleAxisd(-std::numbers::pi / 2, Vector3d::UnitX()));
  turn_clip(q, &ts, &tm);
  for (int f = 0; f < m.frame_count; ++f) {
    const WorldPose a = forward_kinematics(s, m, f), b = forward_kinematics(ts, tm, f);
    for (size_t j = 0; j < a.positions.size(); ++j) EXPECT_LT((q * a.positions[j] - b.positions[j]).norm(), 1e-12);
    for (size_t e = 0; e < a.end_sites.size(); ++e) EXPECT_LT((q * a.end_sites[e] - b.end_sites[e]).norm(), 1e-12);
  }
}

TEST(Convention, RebasingKeepsEveryFrameAndMakesTheRestPoseTheBindFrame) {
  Skeleton s = humanoid();
  // Position channels on a non-root joint, varying over time, must survive too.
  Motion m = wobble(s, 12, 4);
  for (int f = 0; f < m.frame_count; ++f) m.translation(f, 3) += Vector3d(0, 0.01 * (f - 5), 0);
  Skeleton rs = s;
  Motion rm = m;
  rebase_rest_pose(5, &rs, &rm);
  for (int f = 0; f < m.frame_count; ++f) {
    const WorldPose a = forward_kinematics(s, m, f), b = forward_kinematics(rs, rm, f);
    EXPECT_LT(max_distance(a.positions, b.positions), 1e-12) << "frame " << f;
    EXPECT_LT(max_distance(a.end_sites, b.end_sites), 1e-12) << "frame " << f;
  }
  // The new rest pose is frame 5's shape, the root at its offset.
  const WorldPose bind = forward_kinematics(s, m, 5), rest = rest_pose(rs);
  for (int j = 0; j < s.joint_count(); ++j)
    EXPECT_LT(((bind.positions[j] - bind.positions[0]) - (rest.positions[j] - rest.positions[0])).norm(), 1e-12)
        << s.names[j];
}

TEST(Convention, UnitsFromTheStandingHeight) {
  EXPECT_EQ(guess_units(1.7).name, "metres");
  EXPECT_EQ(guess_units(17).name, "decimetres");
  EXPECT_EQ(guess_units(30).name, "CMU ASF units (1/0.45 inch)");
  EXPECT_EQ(guess_units(66).name, "inches");
  EXPECT_EQ(guess_units(170).name, "centimetres");
  EXPECT_EQ(guess_units(1700).name, "millimetres");
  EXPECT_EQ(guess_units(45).name, "unknown");
  EXPECT_EQ(guess_units(45).metres_per_unit, 0.0);
}

TEST(Convention, UpAxisNames) {
  EXPECT_EQ(up_axis_named("auto"), UpAxis::kAuto);
  EXPECT_EQ(up_axis_named("y"), UpAxis::kY);
  EXPECT_EQ(up_axis_named("z"), UpAxis::kZ);
  EXPECT_THROW(up_axis_named("Z"), InputError);
}

// The six real clips of other conventions (tests/data/mocap-other/SOURCES.md says what each is).
struct Expected {
  const char* file;
  Vector3d file_up;
  const char* units;
  bool rebased;
  double metres;  // standing height, to 0.1 m
};

TEST(Convention, TheOtherConventionsClipsAreSettled) {
  const std::vector<Expected> clips = {
      {"animdrawings_fair_forward_jump_zup.bvh", Vector3d::UnitZ(), "unknown", false, 1.75},
      {"animdrawings_rokoko_video_dance_kicks.bvh", Vector3d::UnitY(), "centimetres", true, 1.64},
      {"makehuman_zombie_walk_zup_root.bvh", Vector3d::UnitZ(), "decimetres", false, 1.59},
      {"optitrack_arena_boxing_knockdown.bvh", Vector3d::UnitY(), "centimetres", false, 1.68},
      {"perception_neuron_turn_6ch_all_joints.bvh", Vector3d::UnitY(), "centimetres", false, 1.72},
      {"pymo_figure8_walk_inches.bvh", Vector3d::UnitY(), "inches", false, 1.51},
  };
  for (const Expected& e : clips) {
    SCOPED_TRACE(e.file);
    const Clip clip = load_clip(testing::source_path(std::string("tests/data/mocap-other/") + e.file));
    EXPECT_EQ(clip.convention.file_up, e.file_up);
    EXPECT_TRUE(clip.convention.up_detected);
    EXPECT_EQ(clip.convention.units.name, e.units);
    EXPECT_EQ(clip.convention.rest_frame >= 0, e.rebased);
    EXPECT_NEAR(clip.convention.standing_height * clip.convention.metres_per_unit, e.metres, 0.01);
    // Only the OptiTrack file holds more than it declares: one line, read past with a warning.
    EXPECT_EQ(clip.warnings.size(), std::string(e.file).starts_with("optitrack") ? 1u : 0u);
    // The rest pose the mannequin is built in is a standing body, Y-up.
    EXPECT_GT(rest_height(clip.skeleton), 0.8 * clip.convention.standing_height);
  }
}

TEST(Convention, TheFlagOverridesDetection) {
  LoadOptions o;
  o.up = UpAxis::kY;
  const Clip clip = load_clip(testing::source_path("tests/data/mocap-other/makehuman_zombie_walk_zup_root.bvh"), o);
  EXPECT_EQ(clip.convention.file_up, Vector3d::UnitY());
  EXPECT_FALSE(clip.convention.up_detected);
}

}  // namespace
}  // namespace synopsis
