// A page's largest panel shows rank 1, the page still in time order (feature_panel.h).
#include "illustrate/feature_panel.h"

#include <algorithm>
#include <gtest/gtest.h>

#include "illustrate/render_job.h"
#include "test_paths.h"

namespace synopsis {
namespace {

std::vector<KeyPose> ranked(const std::vector<int>& frames_by_rank) {
  std::vector<KeyPose> out;
  for (const int f : frames_by_rank) out.push_back({static_cast<int>(out.size()) + 1, f, f / 30.0, 0.0, f});
  return out;
}

std::vector<int> frames_of(const std::vector<KeyPose>& poses) {
  std::vector<int> out;
  for (const KeyPose& p : poses) out.push_back(p.frame);
  return out;
}

TEST(FeaturePanel, OnlyAPanelLargerThanEveryOtherIsFeatured) {
  PagePlacement grid;
  for (int i = 0; i < 4; ++i) grid.panels.push_back({{0, 0, 100 + (i == 2), 100}, {}, ""});
  EXPECT_FALSE(feature_panel(grid).has_value()) << "a pixel of rounding is not a feature";
  PagePlacement page = grid;
  page.panels[2].image.width = 300;
  EXPECT_EQ(feature_panel(page), 2);
}

TEST(FeaturePanel, PosesAroundRankOneFillEachSide) {
  // Rank 1 at frame 50; the feature first: every other pose must come after it.
  const std::vector<KeyPose> r = ranked({50, 10, 90, 20, 70, 60, 30, 80});
  EXPECT_EQ(frames_of(poses_around(r, 4, 0)), (std::vector<int>{50, 90, 70, 60}));
  EXPECT_EQ(frames_of(poses_around(r, 4, 1)), (std::vector<int>{50, 10, 90, 70}));
  EXPECT_EQ(frames_of(poses_around(r, 4, 3)), (std::vector<int>{50, 10, 20, 30}));
  // Too few after rank 1: the rest come in rank order from the other side.
  EXPECT_EQ(frames_of(poses_around(ranked({90, 10, 20, 30}), 3, 0)), (std::vector<int>{90, 10, 20}));
}

TEST(FeaturePanel, ThePageThreeRowsOpensOnRankOne) {
  SceneSpec s;
  s.clip = testing::source_path("scenes/clips/cmu_131_04_start_hop_stop.bvh");
  s.style = Style::kPanels;
  s.layout = "page-3rows";
  s.image.width = 300;
  s.image.spp = 1;
  s.outline = false;
  const RenderJobResult r = run_render_job(s, {});
  ASSERT_EQ(r.report.poses.size(), 6u);
  std::vector<int> frames;
  for (const PoseReport& p : r.report.poses) {
    frames.push_back(p.frame);
    if (p.panel == 0) {
      EXPECT_EQ(p.rank, 1);
    }
  }
  EXPECT_TRUE(std::is_sorted(frames.begin(), frames.end())) << "the panels still read in time order";
  s.layout = "grid-3x2";
  const RenderJobResult grid = run_render_job(s, {});
  for (const PoseReport& p : grid.report.poses) EXPECT_LE(p.rank, 6) << "a grid shows the first six ranks";
}

}  // namespace
}  // namespace synopsis
