// The styles made of panels (strip, rows, panels, segments), the thumbnail and the direction
// cues, through run_render_job: what each puts where.
#include <algorithm>
#include <gtest/gtest.h>
#include <set>

#include "illustrate/render_job.h"
#include "test_paths.h"
#include "util/error.h"

namespace synopsis {
namespace {

SceneSpec hop_scene(const std::string& style, int width, int height) {
  SceneSpec s;
  s.clip = testing::source_path("scenes/clips/cmu_131_04_start_hop_stop.bvh");
  s.style = *find_style(style);
  s.image.width = width;
  s.image.height = height;
  s.image.spp = 1;
  s.outline = false;
  return s;
}

bool inside(const PageRect& outer, const std::array<int, 4>& box) {
  return box[0] >= outer.x && box[1] >= outer.y && box[2] <= outer.x + outer.width && box[3] <= outer.y + outer.height;
}

TEST(Styles, AStripShowsTheRankedPosesOneAPanelInTimeOrderWithOneView) {
  SceneSpec scene = hop_scene("strip", 700, 160);
  scene.selection.poses = 5;
  const RenderJobResult r = run_render_job(scene, {});
  ASSERT_EQ(r.panels.size(), 5u);
  ASSERT_EQ(r.page.panels.size(), 5u);
  EXPECT_EQ(r.page.width, 700);
  EXPECT_EQ(r.page.height, 160);
  std::set<int> ranks;
  for (size_t k = 0; k < r.panels.size(); ++k) {
    const PanelResult& p = r.panels[k];
    ASSERT_EQ(p.scene.poses.size(), 1u);
    ranks.insert(p.scene.poses[0].rank);
    EXPECT_EQ(p.rect.width, r.panels[0].rect.width) << "equal panels";
    EXPECT_EQ(p.rect.height, r.panels[0].rect.height);
    EXPECT_EQ(p.scene.world.instances[0].opacity, 1.0f);
    if (k > 0) {
      EXPECT_GT(p.rect.x, r.panels[k - 1].rect.x);
      EXPECT_GT(p.scene.poses[0].frame, r.panels[k - 1].scene.poses[0].frame) << "time order, left to right";
      EXPECT_TRUE(p.scene.camera.forward.isApprox(r.panels[0].scene.camera.forward, 1e-6f)) << "one view direction";
      EXPECT_EQ(p.scene.camera.vertical_fov, r.panels[0].scene.camera.vertical_fov);
      EXPECT_FLOAT_EQ(p.scene.world.floor.height, r.panels[0].scene.world.floor.height) << "one floor";
      // The cameras differ by a slide along the view's right only: the same distance, the same scale.
      const Eigen::Vector3f slide = p.scene.camera.eye - r.panels[0].scene.camera.eye;
      EXPECT_LT((slide - slide.dot(p.scene.camera.right()) * p.scene.camera.right()).norm(),
                1e-3f * (1.0f + slide.norm()));
    }
    // Every vertex of the pose is in its panel.
    for (const Eigen::Vector3f& v : p.scene.meshes[0].positions) {
      const ImagePoint q = project(p.scene.camera, v, p.rect.width, p.rect.height);
      ASSERT_GE(q.pixel.x(), -0.5f);
      ASSERT_LE(q.pixel.x(), static_cast<float>(p.rect.width) + 0.5f);
      ASSERT_GE(q.pixel.y(), -0.5f);
      ASSERT_LE(q.pixel.y(), static_cast<float>(p.rect.height) + 0.5f);
    }
  }
  EXPECT_EQ(ranks, (std::set<int>{1, 2, 3, 4, 5})) << "the first five of the ranking";
  ASSERT_EQ(r.report.poses.size(), 5u);
  for (const PoseReport& p : r.report.poses) {
    ASSERT_TRUE(p.bbox.has_value());
    EXPECT_TRUE(inside(r.panels[static_cast<size_t>(p.panel)].rect, *p.bbox)) << "page pixels, inside its panel";
    ASSERT_TRUE(p.ellipse.has_value());
    EXPECT_GT(p.ellipse->centre.x(), (*p.bbox)[0]);
    EXPECT_LT(p.ellipse->centre.x(), (*p.bbox)[2]);
  }
  EXPECT_EQ(r.report.total_overlap, 0.0) << "one pose a panel overlaps nothing";
  EXPECT_EQ(r.page.texts.size(), 5u) << "a caption a panel";
}

TEST(Styles, RowsShowTheHierarchyEachPoseInItsColumn) {
  SceneSpec scene = hop_scene("rows", 500, 240);
  scene.rows = {2, 4};
  const RenderJobResult r = run_render_job(scene, {});
  ASSERT_EQ(r.panels.size(), 6u);  // 2 + 4
  std::map<int, int> column_of_frame;
  for (const PoseReport& p : r.report.poses) {
    const PageRect& rect = r.panels[static_cast<size_t>(p.panel)].rect;
    const bool top = rect.y == r.panels[0].rect.y;
    EXPECT_LE(p.rank, top ? 2 : 4);
    const auto [at, fresh] = column_of_frame.emplace(p.frame, rect.x);
    EXPECT_EQ(at->second, rect.x) << "frame " << p.frame << " keeps its column from row to row";
  }
  EXPECT_EQ(column_of_frame.size(), 4u);
  int previous = -1;
  for (const auto& [frame, x] : column_of_frame) {  // by frame: columns left to right
    EXPECT_GT(x, previous);
    previous = x;
  }
  // A pose shown twice is the same picture twice.
  for (size_t a = 0; a < r.panels.size(); ++a)
    for (size_t b = a + 1; b < r.panels.size(); ++b)
      if (r.report.poses[a].frame == r.report.poses[b].frame) {
        EXPECT_EQ(r.page.panels[a].frame.rgba, r.page.panels[b].frame.rgba);
      }
}

TEST(Styles, PanelsFollowTheirTemplate) {
  SceneSpec scene = hop_scene("panels", 400, 300);
  scene.layout = "grid-2x2";
  const RenderJobResult r = run_render_job(scene, {});
  ASSERT_EQ(r.panels.size(), 4u);
  for (size_t k = 1; k < 4; ++k) EXPECT_GT(r.report.poses[k].frame, r.report.poses[k - 1].frame);
  ASSERT_EQ(r.page.texts.size(), 5u);  // the title and four captions
  EXPECT_EQ(r.page.texts[0].text, "cmu_131_04_start_hop_stop");
  EXPECT_EQ(r.page.texts[1].text.rfind("frame " + std::to_string(r.report.poses[0].frame), 0), 0u);
  for (const PagePanel& p : r.page.panels) EXPECT_GT(p.border_width, 0.0);
  scene.layout = "no-such-layout";
  try {
    run_render_job(scene, {});
    FAIL() << "expected an InputError";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("grid-2x2"), std::string::npos) << e.what();
  }
}

TEST(Styles, AThumbnailIsSmallWithRankOneOpaqueAndGhostsBehind) {
  SceneSpec scene = hop_scene("thumbnail", 0, 0);
  scene.image.spp = 16;
  const RenderJobResult r = run_render_job(scene, {});
  EXPECT_EQ(r.page.width, 320);
  EXPECT_EQ(r.page.height, 180);
  EXPECT_EQ(r.plan.spp, 16) << "an spp asked for is honoured";
  ASSERT_FALSE(r.report.poses.empty());
  EXPECT_LE(r.report.poses.size(), 3u);
  for (const PoseReport& p : r.report.poses) {
    if (p.rank == 1) {
      EXPECT_EQ(p.opacity, 1.0f);
    } else {
      EXPECT_LT(p.opacity, 1.0f);
    }
  }
  scene.selection.poses = 1;
  const RenderJobResult one = run_render_job(scene, {});
  ASSERT_EQ(one.report.poses.size(), 1u);
  EXPECT_EQ(one.report.poses[0].rank, 1);
}

TEST(Styles, CuesRunInFrontOfThePosesInsideThePicture) {
  SceneSpec scene = hop_scene("plain", 320, 120);
  scene.selection.poses = 4;
  EXPECT_TRUE(run_render_job(scene, {}).page.marks.empty()) << "no cues unless asked";
  scene.trajectory = scene.arrow = true;
  const RenderJobResult r = run_render_job(scene, {});
  int arrows = 0, dots = 0;
  for (const PageMark& m : r.page.marks) {
    ASSERT_TRUE(m.clip.has_value());
    arrows += m.kind == PageMark::Kind::kArrow;
    dots += m.kind == PageMark::Kind::kMarker;
    if (m.kind != PageMark::Kind::kArrow) continue;
    // The path runs in front of the figures: below their feet in the picture, left to right.
    double feet = 0.0;
    for (const PoseReport& p : r.report.poses) feet = std::max(feet, static_cast<double>((*p.bbox)[3]));
    for (const Eigen::Vector2d& q : m.points) EXPECT_GT(q.y(), feet - 0.25 * 120);
    EXPECT_GT(m.points.back().x(), m.points.front().x());
  }
  EXPECT_EQ(arrows, 1);
  EXPECT_EQ(dots, 4) << "a dot under each pose";
  // Each dot under its own pose (within its box, in time order), and the arrowhead past the last.
  std::vector<std::pair<int, std::array<int, 4>>> by_time;
  for (const PoseReport& p : r.report.poses) by_time.emplace_back(p.frame, *p.bbox);
  std::sort(by_time.begin(), by_time.end());
  std::vector<double> dot_x;
  double tip = 0.0;
  for (const PageMark& m : r.page.marks) {
    if (m.kind == PageMark::Kind::kMarker) dot_x.push_back(m.points.front().x());
    if (m.kind == PageMark::Kind::kArrow) tip = m.points.back().x();
  }
  ASSERT_EQ(dot_x.size(), by_time.size());
  for (size_t i = 0; i < dot_x.size(); ++i) {
    EXPECT_GT(dot_x[i], by_time[i].second[0]) << i;
    EXPECT_LT(dot_x[i], by_time[i].second[2]) << i;
  }
  EXPECT_GT(tip, dot_x.back() + 2.0 * r.page.marks.front().width) << "the head does not cover the last dot";
}

TEST(Styles, SegmentsGiveAWindingWalkOneViewAPartAndAMap) {
  SceneSpec scene = hop_scene("segments", 480, 270);
  scene.clip = testing::source_path("scenes/clips/cmu_09_12_navigate_walk_forward_backward_sideways.bvh");
  scene.selection.poses = 2;
  scene.extra_poses = 0;
  const RenderJobResult r = run_render_job(scene, {});
  ASSERT_GE(r.segments.size(), 2u);
  ASSERT_EQ(r.panels.size(), r.segments.size());
  for (const PoseReport& p : r.report.poses) {
    const ClipSegment& seg = r.segments[static_cast<size_t>(p.panel)];
    EXPECT_GE(p.frame, seg.first) << "file frames, inside the pose's own part";
    EXPECT_LE(p.frame, seg.last);
  }
  for (size_t k = 0; k < r.panels.size(); ++k)
    for (int id : r.page.panels[k].frame.id) {
      if (id < 0) continue;
      ASSERT_TRUE(id >= r.segments[k].first && id <= r.segments[k].last) << "the id AOV holds file frames";
    }
  // Numbered markers: each view's own number and the next one's, and every number on the map.
  std::multiset<std::string> labels;
  for (const PageMark& m : r.page.marks)
    if (m.kind == PageMark::Kind::kMarker && !m.label.empty()) labels.insert(m.label);
  for (size_t s = 1; s <= r.segments.size(); ++s) EXPECT_GE(labels.count(std::to_string(s)), 2u) << s;
}

TEST(Styles, ASegmentThatStaysInPlaceLaysItsPosesOutAsAutoDoes) {
  SceneSpec scene = hop_scene("segments", 320, 180);
  scene.clip = testing::source_path("scenes/clips/cmu_49_03_jump_up_down_hop_one_foot.bvh");
  const RenderJobResult r = run_render_job(scene, {});
  ASSERT_FALSE(r.panels.empty());
  const PanelResult& view = r.panels.front();
  EXPECT_EQ(view.report.poses.size(), 4u) << "all four poses of the part, not the one a strobe keeps";
  EXPECT_FALSE(view.scene.shifts.empty()) << "moved apart";
  EXPECT_LT(view.report.total_overlap, 0.05);
}

TEST(Styles, AWalkThatDoesNotWindIsOneViewWithoutAMap) {
  SceneSpec scene = hop_scene("segments", 320, 180);
  scene.clip = testing::test_mocap("cmu_02_01_walk.bvh");
  const RenderJobResult r = run_render_job(scene, {});
  ASSERT_EQ(r.segments.size(), 1u);
  EXPECT_EQ(r.page.panels.size(), 1u) << "no map of one part";
  for (const PageText& t : r.page.texts) {
    EXPECT_EQ(t.text.find("from above"), std::string::npos);
    EXPECT_EQ(t.text.find("1: "), std::string::npos) << "no number for the only view: " << t.text;
  }
  for (const PageMark& m : r.page.marks) EXPECT_TRUE(m.label.empty()) << m.label;
}

}  // namespace
}  // namespace synopsis
