// The best view (best_view.h): its candidates, its choice, and on a real clip whose side view
// stacks poses, a view that separates them.
#include "illustrate/best_view.h"

#include <gtest/gtest.h>

#include "illustrate/render_job.h"
#include "test_paths.h"

namespace synopsis {
namespace {

TEST(BestView, CandidatesAreTheAutomaticViewFirstThenTurnsRaisesAndTheOtherProjection) {
  CameraSpec automatic;
  automatic.elevation = 12.0;
  const std::vector<CameraSpec> c = view_candidates(automatic);
  ASSERT_EQ(c.size(), 12u);
  EXPECT_EQ(c[0].azimuth, 0.0);
  EXPECT_EQ(c[0].elevation, 12.0);
  EXPECT_FALSE(c[0].orthographic);
  for (size_t i = 0; i < 10; ++i) {
    EXPECT_LE(std::abs(c[i].azimuth), 40.0) << i;
    EXPECT_FALSE(c[i].orthographic) << i;
    EXPECT_EQ(c[i].elevation, i < 5 ? 12.0 : 32.0) << i;
  }
  EXPECT_TRUE(c[10].orthographic && c[11].orthographic);
  EXPECT_EQ(c[11].elevation, 32.0);
  automatic.azimuth = 60.0;
  automatic.elevation = 70.0;
  for (const CameraSpec& v : view_candidates(automatic)) {
    EXPECT_LE(std::abs(v.azimuth), 80.0) << "turns past 80 degrees are not tried";
    EXPECT_LE(v.elevation, 80.0);
  }
}

TEST(BestView, TheAutomaticViewStaysUnlessAnotherIsClearlyBetterAndInTimeOrder) {
  std::vector<ViewTrial> t(3);
  t[0].overlap = 0.30;
  t[1].overlap = 0.27;  // better, but not by 15 %
  t[2].overlap = 0.26;
  EXPECT_EQ(choose_view(t), 0);
  t[2].overlap = 0.20;
  EXPECT_EQ(choose_view(t), 2);
  t[2].in_order = false;  // time would read right to left
  EXPECT_EQ(choose_view(t), 0);
  t[1].overlap = 0.10;
  EXPECT_EQ(choose_view(t), 1);
}

SceneSpec figure8(Style style) {
  SceneSpec s;
  s.clip = testing::source_path("tests/data/mocap-other/pymo_figure8_walk_inches.bvh");
  s.style = style;
  s.image.width = 320;
  s.image.height = 180;
  s.image.spp = 1;
  s.outline = false;
  return s;
}

TEST(BestView, AFigureEightWalkIsSeenFromWhereItsPosesStandApart) {
  const RenderJobResult r = run_render_job(figure8(Style::kStrobe), {});
  ASSERT_TRUE(r.views.has_value());
  ASSERT_EQ(r.views->trials.size(), 12u);
  const ViewTrial& kept = r.views->trials[static_cast<size_t>(r.views->chosen)];
  EXPECT_NE(r.views->chosen, 0) << "the side view stacks the walk's turns";
  EXPECT_LT(kept.overlap, kBestViewGain * r.views->trials[0].overlap);
  EXPECT_TRUE(kept.in_order);
  SceneSpec fixed = figure8(Style::kStrobe);
  fixed.camera.best_view = false;
  const RenderJobResult side = run_render_job(fixed, {});
  EXPECT_FALSE(side.views.has_value()) << "a fixed view tries nothing";
  EXPECT_LT(r.report.total_overlap, side.report.total_overlap) << "and the picture overlaps less";
  EXPECT_FALSE(run_render_job(figure8(Style::kExpanded), {}).views.has_value()) << "the layout separates the poses";
}

}  // namespace
}  // namespace synopsis
