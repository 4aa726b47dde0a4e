// Any humanoid hierarchy renders as one body standing on its floor: the real clips of other
// conventions (tests/data/mocap-other) and hand-built skeletons for the cases they lack.
#include <algorithm>
#include <cmath>
#include <gtest/gtest.h>
#include <limits>
#include <string>
#include <vector>

#include "illustrate/strobe.h"
#include "motion/clip.h"
#include "motion/kinematics.h"
#include "rig/mannequin.h"
#include "scene/material_file.h"
#include "test_paths.h"
#include "test_skeletons.h"

namespace synopsis {
namespace {

// A frame standing on the floor: its joints span at least 0.85 of the standing height (which
// counts the end sites too), and its lowest joint is nearest the floor (convention.h floor_height).
int grounded_standing_frame(const Clip& clip) {
  const double floor = floor_height(clip.skeleton, clip.motion);
  int best = -1;
  double best_gap = std::numeric_limits<double>::infinity();
  WorldPose pose;
  for (int f = 0; f < clip.motion.frame_count; ++f) {
    forward_kinematics(clip.skeleton, clip.motion, f, &pose);
    double lo = std::numeric_limits<double>::infinity(), hi = -lo;
    for (const Eigen::Vector3d& p : pose.positions) lo = std::min(lo, p.y()), hi = std::max(hi, p.y());
    if (hi - lo < 0.85 * clip.convention.standing_height) continue;
    if (std::abs(lo - floor) < best_gap) best_gap = std::abs(lo - floor), best = f;
  }
  return best;
}

struct Silhouette {
  int pixels = 0, pieces = 0;
  std::vector<int> sizes;  // pixels per piece, by label
  int left = 1 << 30, right = -1, top = 1 << 30, bottom = -1;
};

// The pixels whose front-most instance is the pose, and how many 8-connected pieces they make.
Silhouette silhouette(const Frame& frame, int id) {
  Silhouette s;
  std::vector<int> label(frame.id.size(), 0);
  std::vector<size_t> stack;
  for (size_t i = 0; i < frame.id.size(); ++i) {
    if (frame.id[i] != id) continue;
    const int x = static_cast<int>(i % frame.width), y = static_cast<int>(i / frame.width);
    ++s.pixels, s.left = std::min(s.left, x), s.right = std::max(s.right, x);
    s.top = std::min(s.top, y), s.bottom = std::max(s.bottom, y);
    if (label[i]) continue;
    label[i] = ++s.pieces;
    s.sizes.push_back(0);
    for (stack = {i}; !stack.empty();) {
      const size_t at = stack.back();
      stack.pop_back();
      ++s.sizes.back();
      const int ax = static_cast<int>(at % frame.width), ay = static_cast<int>(at / frame.width);
      for (int dy = -1; dy <= 1; ++dy)
        for (int dx = -1; dx <= 1; ++dx) {
          const int nx = ax + dx, ny = ay + dy;
          if (nx < 0 || ny < 0 || nx >= frame.width || ny >= frame.height) continue;
          const size_t n = frame.index(nx, ny);
          if (frame.id[n] == id && !label[n]) label[n] = s.pieces, stack.push_back(n);
        }
    }
  }
  return s;
}

double luminance(const Frame& frame, size_t i) {
  return 0.2126 * frame.rgba[4 * i] + 0.7152 * frame.rgba[4 * i + 1] + 0.0722 * frame.rgba[4 * i + 2];
}

// One pose of `clip` on its own, seen by the automatic camera; checks the three promises.
void expect_one_upright_grounded_body(const Clip& clip) {
  const int frame = grounded_standing_frame(clip);
  ASSERT_GE(frame, 0) << "no standing frame";
  SCOPED_TRACE("frame " + std::to_string(frame));
  const Rig rig = make_mannequin(clip.skeleton);
  const std::vector<KeyPose> pose = {{1, frame, frame * clip.motion.frame_time, 1.0, 0}};
  SceneSpec spec;
  const RenderedStrobe r =
      render_strobe(clip, pose, rig, strobe_look(spec), PictureSettings{240, 320, 1, false}, default_materials());
  const Silhouette s = silhouette(r.frame, frame);
  ASSERT_GT(s.pixels, 2000);
  std::string sizes;
  for (int n : s.sizes) sizes.append(" ").append(std::to_string(n));  // not " " + s: GCC 12 -Wrestrict
  EXPECT_EQ(s.pieces, 1) << "the body falls apart into pieces of" << sizes << " pixels";
  EXPECT_GT(s.bottom - s.top, s.right - s.left) << "a standing body is taller than wide";

  // Its shadow: floor right under the feet is darker than the floor's brightest.
  double brightest = 0;
  for (size_t i = 0; i < r.frame.id.size(); ++i)
    if (r.frame.id[i] < 0 && std::isfinite(r.frame.depth[i])) brightest = std::max(brightest, luminance(r.frame, i));
  double darkest_below = std::numeric_limits<double>::infinity();
  for (int x = s.left; x <= s.right; ++x) {
    if (r.frame.id[r.frame.index(x, s.bottom)] != frame) continue;
    for (int y = s.bottom + 1; y <= std::min(r.frame.height - 1, s.bottom + 2); ++y) {
      const size_t i = r.frame.index(x, y);
      if (r.frame.id[i] < 0 && std::isfinite(r.frame.depth[i]))
        darkest_below = std::min(darkest_below, luminance(r.frame, i));
    }
  }
  ASSERT_TRUE(std::isfinite(darkest_below)) << "no floor under the lowest pixels";
  EXPECT_LT(darkest_below, 0.7 * brightest) << "the feet do not touch their shadow";
}

class OtherConventions : public ::testing::TestWithParam<const char*> {};

TEST_P(OtherConventions, RenderAsOneUprightBodyOnItsShadow) {
  expect_one_upright_grounded_body(
      load_clip(testing::source_path(std::string("tests/data/mocap-other/") + GetParam())));
}

INSTANTIATE_TEST_SUITE_P(AnySkeleton, OtherConventions,
                         ::testing::Values("animdrawings_fair_forward_jump_zup.bvh",
                                           "animdrawings_rokoko_video_dance_kicks.bvh",
                                           "makehuman_zombie_walk_zup_root.bvh", "optitrack_arena_boxing_knockdown.bvh",
                                           "perception_neuron_turn_6ch_all_joints.bvh",
                                           "pymo_figure8_walk_inches.bvh"));

// Hand-built: a clip as load_clip() would give it, with no reference frame.
Clip hand_built(const testing::Awkwardness& a) {
  Clip clip;
  clip.skeleton = testing::humanoid(a);
  clip.motion = testing::wobble(clip.skeleton, 30, 7);
  clip.convention = settle_convention(UpAxis::kAuto, &clip.skeleton, &clip.motion);
  return clip;
}

TEST(AnySkeleton, ZeroLengthLinksAndFingersAtOneJoint) {
  expect_one_upright_grounded_body(hand_built({.zero_length_links = true, .fingers = true}));
}

TEST(AnySkeleton, HelperJointsAtEveryLimbBone) {
  expect_one_upright_grounded_body(hand_built({.helper_joints = true}));
}

TEST(AnySkeleton, ARootAboveTheHips) { expect_one_upright_grounded_body(hand_built({.root_above_hips = true})); }

TEST(AnySkeleton, AllAtOnce) {
  expect_one_upright_grounded_body(
      hand_built({.zero_length_links = true, .helper_joints = true, .root_above_hips = true, .fingers = true}));
}

}  // namespace
}  // namespace synopsis
