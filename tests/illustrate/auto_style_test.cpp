// The default style on real clips (render_job.h "auto", layout_choice.h): a walk stays a strobe,
// a jump on the spot is laid out with every pose shown, and the thumbnail follows the same rule;
// the laid-out row gets a picture as tall as it needs, so its figures are large.
#include <algorithm>
#include <gtest/gtest.h>

#include "illustrate/render_job.h"
#include "test_paths.h"

namespace synopsis {
namespace {

SceneSpec clip_scene(const std::string& clip, Style style, int width, int height) {
  SceneSpec s;
  s.clip = testing::source_path(clip);
  s.style = style;
  s.image.width = width;
  s.image.height = height;
  s.image.spp = 1;
  s.outline = false;
  return s;
}

const std::string kInPlace = "scenes/clips/cmu_49_03_jump_up_down_hop_one_foot.bvh";
const std::string kTravels = "scenes/clips/cmu_131_04_start_hop_stop.bvh";

// The share of the picture's height the figures' union box takes.
double height_used(const RenderJobResult& r) {
  int y0 = r.page.height, y1 = 0;
  for (const PoseReport& p : r.report.poses) {
    if (!p.bbox) continue;
    y0 = std::min(y0, (*p.bbox)[1]);
    y1 = std::max(y1, (*p.bbox)[3]);
  }
  return static_cast<double>(y1 - y0) / r.page.height;
}

TEST(AutoStyle, AMotionThatTravelsIsAStrobe) {
  const RenderJobResult r = run_render_job(clip_scene(kTravels, Style::kAuto, 320, 120), {});
  ASSERT_TRUE(r.choice.has_value());
  EXPECT_FALSE(r.choice->laid_out) << r.choice->why();
  EXPECT_LE(4 * r.choice->left_out, r.choice->asked);
  EXPECT_FALSE(r.layout.has_value());
  ASSERT_EQ(r.decisions.size(), 7u + 4u) << "the strobe's candidates and verdicts";
  SceneSpec strobe = clip_scene(kTravels, Style::kStrobe, 320, 120);
  EXPECT_EQ(run_render_job(strobe, {}).page.panels[0].frame.rgba, r.page.panels[0].frame.rgba)
      << "auto's strobe is the strobe";
}

TEST(AutoStyle, AJumpOnTheSpotIsLaidOutWithEveryPoseShown) {
  const RenderJobResult r = run_render_job(clip_scene(kInPlace, Style::kAuto, 320, 180), {});
  ASSERT_TRUE(r.choice.has_value());
  EXPECT_TRUE(r.choice->laid_out) << r.choice->why();
  EXPECT_GE(r.choice->left_out, 2);
  EXPECT_GT(r.choice->overlap, 0.3);
  ASSERT_TRUE(r.layout.has_value());
  EXPECT_TRUE(r.decisions.empty());
  EXPECT_EQ(r.key_poses.poses.size(), 7u) << "the K poses, no extra candidates";
  EXPECT_EQ(r.report.poses.size(), 7u);
  EXPECT_LT(r.report.total_overlap, 0.05);
  SceneSpec expanded = clip_scene(kInPlace, Style::kExpanded, 320, 180);
  EXPECT_EQ(run_render_job(expanded, {}).page.panels[0].frame.rgba, r.page.panels[0].frame.rgba)
      << "auto's layout is the expanded style";
}

TEST(AutoStyle, ThumbnailsShowTheirPosesWhereTheStrobeWouldBuryThem) {
  const RenderJobResult r = run_render_job(clip_scene(kInPlace, Style::kThumbnail, 0, 0), {});
  ASSERT_TRUE(r.choice.has_value());
  EXPECT_TRUE(r.choice->laid_out) << r.choice->why();
  EXPECT_EQ(r.page.width, 320);
  EXPECT_EQ(r.page.height, 180) << "thumbnails keep their size, for contact sheets";
  ASSERT_EQ(r.report.poses.size(), 3u);
  for (const PoseReport& p : r.report.poses) {
    ASSERT_TRUE(p.bbox.has_value()) << p.rank;
    EXPECT_EQ(p.opacity == 1.0f, p.rank == 1) << "rank 1 and its ghosts, side by side";
  }
  const RenderJobResult walk = run_render_job(clip_scene(kTravels, Style::kThumbnail, 0, 0), {});
  ASSERT_TRUE(walk.choice.has_value());
  EXPECT_FALSE(walk.choice->laid_out) << walk.choice->why();
}

TEST(AutoStyle, ALaidOutRowGetsAPictureAsTallAsItNeeds) {
  SceneSpec scene = clip_scene("scenes/clips/cmu_49_08_cartwheels.bvh", Style::kExpanded, 640, 0);
  const RenderJobResult fitted = run_render_job(scene, {});
  EXPECT_EQ(fitted.page.width, 640);
  EXPECT_LT(fitted.page.height, 360) << "seven cartwheels side by side make a wide row";
  EXPECT_GE(fitted.page.height, 160);
  EXPECT_GT(height_used(fitted), 0.75);
  scene.image.height = 360;
  const RenderJobResult asked = run_render_job(scene, {});
  EXPECT_EQ(asked.page.height, 360) << "a height asked for is kept";
  EXPECT_LT(height_used(asked), height_used(fitted));
}

TEST(AutoStyle, ExtraPosesLookLikeTheLaterRanksTheyAre) {
  const RenderJobResult r = run_render_job(clip_scene(kTravels, Style::kStrobe, 320, 120), {});
  int extras = 0;
  for (const PoseReport& p : r.report.poses)
    if (p.rank > 7) {
      ++extras;
      EXPECT_LT(p.opacity, 1.0f) << "rank " << p.rank;
    }
  EXPECT_GT(extras, 0) << "the strobe found free space for some";
  for (const PoseDecision& d : r.decisions)
    if (d.candidate >= 7) {
      EXPECT_NE(d.state, PoseState::kOpaque);
    }
}

}  // namespace
}  // namespace synopsis
