// What each style does with a request (style_plan.h): the table of defaults, and every request a
// style would not honour refused.
#include "illustrate/style_plan.h"

#include <gtest/gtest.h>

#include "util/error.h"

namespace synopsis {
namespace {

SceneSpec of(Style style) {
  SceneSpec s;
  s.style = style;
  return s;
}

std::string refusal(const SceneSpec& s) {
  try {
    plan_style(s);
  } catch (const InputError& e) {
    return e.what();
  }
  return "<planned>";
}

TEST(StylePlan, EachStylesOwnSettings) {
  struct Row {
    Style style;
    int poses, extra, width, height, spp;
    bool probe;
  };
  const Row table[] = {
      {Style::kAuto, 7, 4, 1280, 720, 16, true},
      {Style::kStrobe, 7, 4, 1280, 720, 16, true},
      {Style::kPlain, 7, 0, 1280, 720, 16, false},
      {Style::kExpanded, 7, 0, 1280, 720, 16, true},
      {Style::kThumbnail, 3, 0, 320, 180, 8, true},
      {Style::kStrip, 7, 0, 240 * 7 + 32, 420, 16, false},
      {Style::kRows, 7, 0, 200 * 7 + 32, 3 * 300 + 32, 16, false},
      {Style::kPanels, 4, 0, 1600, 1200, 16, false},
      {Style::kSegments, 4, 4, 1600, 900, 16, true},
  };
  for (const Row& row : table) {
    const StylePlan p = plan_style(of(row.style));
    SCOPED_TRACE(style_name(row.style));
    EXPECT_EQ(p.poses, row.poses);
    EXPECT_EQ(p.composition.extra_poses, row.extra);
    EXPECT_EQ(p.width, row.width);
    EXPECT_EQ(p.height, row.height);
    EXPECT_EQ(p.spp, row.spp);
    EXPECT_EQ(p.probe, row.probe);
    EXPECT_EQ(p.layout.has_value(),
              row.style == Style::kStrip || row.style == Style::kRows || row.style == Style::kPanels);
  }
}

TEST(StylePlan, WhatIsAskedForIsHonoured) {
  SceneSpec thumb = of(Style::kThumbnail);
  thumb.selection.poses = 6;
  thumb.image.spp = 64;
  const StylePlan t = plan_style(thumb);
  EXPECT_EQ(t.poses, 6);
  EXPECT_EQ(t.spp, 64);
  EXPECT_EQ(t.width, 320) << "the size is still the thumbnail's";

  SceneSpec one_side = of(Style::kThumbnail);
  one_side.image.width = 640;
  EXPECT_EQ(plan_style(one_side).height, 360) << "one side keeps the style's proportions";
  one_side.image.width = 0;
  one_side.image.height = 90;
  EXPECT_EQ(plan_style(one_side).width, 160);

  SceneSpec strip = of(Style::kStrip);
  strip.selection.poses = 5;
  EXPECT_EQ(plan_style(strip).width, 240 * 5 + 32);
  EXPECT_EQ(plan_style(strip).layout->panels.size(), 5u);

  SceneSpec rows = of(Style::kRows);
  rows.rows = std::vector<int>{2, 4};
  EXPECT_EQ(plan_style(rows).poses, 4);
  rows.selection.poses = 4;  // the largest row: the same request
  EXPECT_EQ(plan_style(rows).layout->panels.size(), 8u);

  SceneSpec strobe = of(Style::kStrobe);
  strobe.extra_poses = 0;
  strobe.opaque_overlap = 0.3;
  strobe.background = Eigen::Vector3f(0, 0, 0);
  const StylePlan s = plan_style(strobe);
  EXPECT_EQ(s.composition.extra_poses, 0);
  EXPECT_DOUBLE_EQ(s.composition.opaque_overlap, 0.3);
  EXPECT_EQ(s.background, Eigen::Vector3f(0, 0, 0));

  SceneSpec panels = of(Style::kPanels);
  panels.background = Eigen::Vector3f(0.5f, 0.5f, 0.5f);
  EXPECT_EQ(plan_style(panels).layout->page.background, Eigen::Vector3f(0.5f, 0.5f, 0.5f))
      << "over the layout's page colour";
  panels.layout = "strip-6";
  EXPECT_EQ(plan_style(panels).poses, 6);

  SceneSpec big = of(Style::kPanels);
  big.image.width = 3200;
  big.image.height = 2400;
  EXPECT_DOUBLE_EQ(plan_style(big).page_scale, 2.0) << "a page twice its size scales its margins and fonts";
}

TEST(StylePlan, WhatAStyleWouldNotHonourIsRefused) {
  SceneSpec s = of(Style::kPlain);
  s.opaque_overlap = 0.2;
  EXPECT_EQ(refusal(s), "the plain style does not use opaque_overlap; it is for auto, strobe, thumbnail or segments");
  s = of(Style::kThumbnail);
  s.extra_poses = 2;
  EXPECT_EQ(refusal(s), "the thumbnail style does not use extra_poses; it is for auto, strobe or segments");
  s = of(Style::kStrobe);
  s.layout = "grid-2x2";
  EXPECT_EQ(refusal(s), "the strobe style does not use layout (--layout); it is for panels");
  s = of(Style::kStrip);
  s.rows = std::vector<int>{1, 2};
  EXPECT_EQ(refusal(s), "the strip style does not use rows (--rows); it is for rows");
  s = of(Style::kStrip);
  s.camera.best_view = false;
  EXPECT_EQ(refusal(s),
            "the strip style does not use the camera's best_view (--fixed-view); it is for auto, strobe, plain or "
            "thumbnail");
  s = of(Style::kExpanded);
  s.max_segments = 2;
  EXPECT_EQ(refusal(s), "the expanded style does not use max_segments (--segments); it is for segments");

  s = of(Style::kPanels);
  s.selection.poses = 2;
  EXPECT_EQ(refusal(s),
            "the layout grid-2x2 has 4 panels: poses (--poses) must be 4 or left out, not 2 (or choose a layout with "
            "that many panels)");
  s = of(Style::kRows);
  s.selection.poses = 9;
  EXPECT_EQ(refusal(s),
            "rows shows the first 7 ranked poses at most: poses (--poses) must be 7 or left out, not 9 (--rows sets "
            "the poses of each row)");
  s = of(Style::kRows);
  s.rows = std::vector<int>{30, 40};
  EXPECT_EQ(refusal(s),
            "rows: 2 rows of 40 columns are too many panels: the limit is 64 (SYNOPSIS_MAX_PANELS raises it)");

  s = of(Style::kStrobe);
  s.image.alpha = true;
  s.background = Eigen::Vector3f::Ones();
  EXPECT_EQ(refusal(s), "a transparent picture (alpha) has no background colour: leave out \"background\" or alpha");
  s.background.reset();
  s.floor.colour = Eigen::Vector3f::Ones();
  EXPECT_EQ(refusal(s),
            "a transparent picture (alpha) draws the floor as its shadows only: leave out the floor colour or alpha");

  s = of(Style::kStrobe);
  s.image.width = 16384;
  s.image.height = 16384;
  EXPECT_EQ(
      refusal(s),
      "a picture of 16384 x 16384 pixels is too large: the limit is 33554432 (SYNOPSIS_MAX_IMAGE_PIXELS raises it)");
  s.image.width = 3840;
  s.image.height = 2160;
  s.image.spp = 4096;
  EXPECT_EQ(refusal(s),
            "3840 x 2160 pixels at 4096 samples are too many samples: the limit is 8589934592 (SYNOPSIS_MAX_SAMPLES "
            "raises it)");
}

// Priors are the first poses picked: no more of them than the style shows poses, and the message
// says what would work for that style. The segments style checks each part once the clip is cut.
TEST(StylePlan, MorePriorsThanPosesAreRefused) {
  SceneSpec s = of(Style::kThumbnail);
  s.selection.priors = {10, 20, 30};
  EXPECT_EQ(refusal(s), "<planned>");
  s.selection.poses = 1;
  EXPECT_EQ(refusal(s),
            "3 prior frames (--prior) but the thumbnail style shows 1 pose: give at most 1 prior frame, or more poses "
            "(--poses)");
  s = of(Style::kRows);
  s.rows = std::vector<int>{1, 2};
  s.selection.priors = {10, 20, 30};
  EXPECT_EQ(refusal(s),
            "3 prior frames (--prior) but the rows style shows 2 poses: give at most 2 prior frames, or a larger last "
            "row (--rows)");
  s = of(Style::kPanels);
  s.selection.priors = {10, 20, 30, 40, 50};
  EXPECT_EQ(refusal(s),
            "5 prior frames (--prior) but the panels style shows 4 poses: give at most 4 prior frames, or a layout "
            "with more panels (--layout)");
  s = of(Style::kSegments);
  s.selection.poses = 1;
  s.selection.priors = {10, 1000};  // perhaps in two parts
  EXPECT_EQ(refusal(s), "<planned>");
}

TEST(StylePlan, AnotherStyleTakesItsOwnSettings) {
  SceneSpec s = of(Style::kStrobe);
  s.selection.poses = 7;
  s.image.width = 1600;
  s.image.height = 600;
  s.image.spp = 16;
  s.extra_poses = 2;
  const SceneSpec panels = with_style(s, Style::kPanels);
  const StylePlan p = plan_style(panels);
  EXPECT_EQ(p.poses, 4);
  EXPECT_EQ(p.width, 1600);
  EXPECT_EQ(p.height, 1200);
  EXPECT_EQ(plan_style(with_style(s, Style::kThumbnail)).spp, 8);
  EXPECT_EQ(plan_style(with_style(s, Style::kStrobe)).composition.extra_poses, 2) << "the same style keeps them";
}

}  // namespace
}  // namespace synopsis
