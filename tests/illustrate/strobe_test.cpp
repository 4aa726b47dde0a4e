#include "illustrate/strobe.h"

#include <OpenImageIO/imagebuf.h>
#include <OpenImageIO/imagebufalgo.h>
#include <algorithm>
#include <fstream>
#include <gtest/gtest.h>
#include <limits>

#include "illustrate/render_job.h"
#include "io/frame_file.h"
#include "rig/mannequin.h"
#include "test_paths.h"
#include "util/error.h"
#include "util/parallel.h"
#include "util/srgb.h"

namespace synopsis {
namespace {

const Clip& hop() {
  static const Clip clip = load_clip(testing::source_path("scenes/clips/cmu_131_04_start_hop_stop.bvh"));
  return clip;
}

std::vector<KeyPose> some_poses() {
  // Ranks 1..4 at a stride, the hop (689) and two strides.
  return {{1, 689, 689 * hop().motion.frame_time, 0.3, 0},
          {2, 209, 209 * hop().motion.frame_time, 0.2, 0},
          {3, 869, 869 * hop().motion.frame_time, 0.2, 0},
          {4, 325, 325 * hop().motion.frame_time, 0.1, 0}};
}

const PictureSettings kSmall{200, 80, 4, true};

SceneSpec small_scene() {
  SceneSpec s;
  s.style = Style::kStrobe;
  s.clip = testing::source_path("scenes/clips/cmu_131_04_start_hop_stop.bvh");
  s.image.width = 200;
  s.image.height = 80;
  s.image.spp = 4;
  return s;
}

TEST(Strobe, TheLookIsTheSceneTranslatedOnceWithLinearColours) {
  SceneSpec scene = small_scene();
  scene.background = Eigen::Vector3f(1.0f, 0.5f, 0.0f);
  scene.floor.enabled = false;
  scene.props.push_back(PropSpec{});
  scene.image.seed = 9;
  scene.image.native_kernels = true;
  const StrobeLook look = strobe_look(scene);
  EXPECT_FLOAT_EQ(look.background.x(), 1.0f);
  EXPECT_NEAR(look.background.y(), 0.2140f, 1e-4);  // sRGB 0.5 decoded
  EXPECT_FLOAT_EQ(look.background.z(), 0.0f);
  EXPECT_FALSE(look.floor);
  EXPECT_NEAR(look.floor_colour.x(), linear_from_srgb(kFloorColour).x(), 1e-7);
  ASSERT_EQ(look.prop_colours.size(), 1u);
  EXPECT_NEAR(look.prop_colours[0].x(), linear_from_srgb(PropSpec{}.colour).x(), 1e-7);
  EXPECT_EQ(look.seed, 9u);
  EXPECT_EQ(look.kernels, Kernels::kNative);
  EXPECT_EQ(strobe_look(small_scene()).kernels, Kernels::kPortable);
}

TEST(Strobe, InstancesFollowTheRankingAndFade) {
  const Rig rig = make_mannequin(hop().skeleton);
  const StrobeScene s = build_strobe(hop(), some_poses(), rig, strobe_look(small_scene()), kSmall, default_materials());
  ASSERT_EQ(s.world.instances.size(), 4u);
  float previous = 2.0f;
  for (size_t i = 0; i < 4; ++i) {
    const Instance& inst = s.world.instances[i];
    EXPECT_EQ(inst.rank, static_cast<int>(i) + 1);
    EXPECT_EQ(inst.id, some_poses()[i].frame);
    EXPECT_EQ(inst.mesh, &s.meshes[i]);
    EXPECT_LE(inst.opacity, previous);
    previous = inst.opacity;
  }
  EXPECT_EQ(s.world.instances[0].opacity, 1.0f);
  EXPECT_LT(s.world.instances[3].opacity, 1.0f);
}

TEST(Strobe, TheFloorIsUnderEveryPoseAndTouchesTheLowest) {
  const Rig rig = make_mannequin(hop().skeleton);
  const StrobeScene s = build_strobe(hop(), some_poses(), rig, strobe_look(small_scene()), kSmall, default_materials());
  float lowest = std::numeric_limits<float>::infinity();
  for (const TriangleMesh& m : s.meshes)
    for (const Eigen::Vector3f& p : m.positions) lowest = std::min(lowest, p.y());
  EXPECT_LE(s.world.floor.height, lowest + 1e-4f);
  EXPECT_GT(s.world.floor.height, lowest - 0.5f);  // within half a unit (~3 cm) of the feet
}

TEST(Strobe, TheAutomaticCameraSeesEveryVertex) {
  const Rig rig = make_mannequin(hop().skeleton);
  const SceneSpec scene = small_scene();
  const StrobeScene s = build_strobe(hop(), some_poses(), rig, strobe_look(scene), kSmall, default_materials());
  for (const TriangleMesh& m : s.meshes)
    for (const Eigen::Vector3f& p : m.positions) {
      const ImagePoint q = project(s.camera, p, scene.image.width, scene.image.height);
      ASSERT_GT(q.depth, 0.0f);
      ASSERT_GE(q.pixel.x(), -0.01f);
      ASSERT_LE(q.pixel.x(), static_cast<float>(scene.image.width) + 0.01f);
      ASSERT_GE(q.pixel.y(), -0.01f);
      ASSERT_LE(q.pixel.y(), static_cast<float>(scene.image.height) + 0.01f);
    }
}

TEST(Strobe, ASceneCameraOverridesThePlacement) {
  const Rig rig = make_mannequin(hop().skeleton);
  SceneSpec scene = small_scene();
  scene.camera.eye = Eigen::Vector3d(10, 20, 300);
  scene.camera.target = Eigen::Vector3d(10, 15, 0);
  scene.camera.fov = 35;
  const StrobeScene s = build_strobe(hop(), some_poses(), rig, strobe_look(scene), kSmall, default_materials());
  EXPECT_TRUE(s.camera.eye.isApprox(Eigen::Vector3f(10, 20, 300)));
  EXPECT_TRUE(s.camera.forward.isApprox(Eigen::Vector3f(0, -5, -300).normalized(), 1e-5f));
  EXPECT_EQ(s.camera.vertical_fov, 35.0f);
  scene.camera.orthographic = true;
  scene.camera.view_height = 40.0;
  const StrobeScene o = build_strobe(hop(), some_poses(), rig, strobe_look(scene), kSmall, default_materials());
  EXPECT_EQ(o.camera.projection, Camera::Projection::kOrthographic);
  EXPECT_EQ(o.camera.view_height, 40.0f);
}

TEST(Strobe, BadRequestsAreInputErrors) {
  const Rig rig = make_mannequin(hop().skeleton);
  EXPECT_THROW(build_strobe(hop(), {}, rig, strobe_look(small_scene()), kSmall, default_materials()), InputError);
  std::vector<KeyPose> outside = some_poses();
  outside[1].frame = hop().motion.frame_count;
  EXPECT_THROW(build_strobe(hop(), outside, rig, strobe_look(small_scene()), kSmall, default_materials()), InputError);
}

TEST(Strobe, TheReportMeasuresWhatWasRendered) {
  SceneSpec scene = small_scene();
  scene.style = Style::kPlain;
  const RenderJobResult r = run_render_job(scene, {});
  EXPECT_TRUE(r.decisions.empty());
  const StrobeReport& rep = r.report;
  EXPECT_EQ(rep.width, 200);
  ASSERT_EQ(rep.poses.size(), 7u);
  EXPECT_EQ(rep.pairs.size(), 21u);
  for (const PoseReport& p : rep.poses) {
    ASSERT_TRUE(p.bbox.has_value()) << p.rank;
    EXPECT_GE((*p.bbox)[0], 0);
    EXPECT_LE((*p.bbox)[2], 200);
    EXPECT_GT(p.coverage, 0.0);
  }
  EXPECT_GE(rep.total_overlap, 0.0);
  EXPECT_LE(rep.total_overlap, 1.0);
}

TEST(Strobe, CompositionLowersTheOverlapAndExplainsEveryCandidate) {
  SceneSpec plain = small_scene(), strobe = small_scene();
  plain.style = Style::kPlain;
  const RenderJobResult p = run_render_job(plain, {}), s = run_render_job(strobe, {});
  ASSERT_EQ(s.decisions.size(), 7u + 4u);  // K + extra_poses candidates
  for (size_t i = 0; i < 7; ++i) EXPECT_EQ(s.key_poses.poses[i].frame, p.key_poses.poses[i].frame) << "rankings nest";
  EXPECT_EQ(s.decisions[0].state, PoseState::kOpaque);
  size_t shown = 0;
  for (const PoseDecision& d : s.decisions) {
    if (d.state == PoseState::kLeftOut) continue;
    const PoseReport& r = s.report.poses[shown++];
    EXPECT_EQ(r.rank, d.candidate + 1);
    EXPECT_EQ(r.opacity == 1.0f, d.state == PoseState::kOpaque || d.candidate == 0) << r.rank;
  }
  EXPECT_EQ(shown, s.report.poses.size());
  EXPECT_LT(s.report.total_overlap, p.report.total_overlap);
}

TEST(Strobe, TheExpandedLayoutSeparatesJumpsInPlaceInTimeOrder) {
  SceneSpec scene = small_scene();
  scene.clip = testing::source_path("scenes/clips/cmu_49_03_jump_up_down_hop_one_foot.bvh");
  scene.selection.poses = 5;
  scene.style = Style::kExpanded;
  const RenderJobResult r = run_render_job(scene, {});
  ASSERT_TRUE(r.layout.has_value());
  EXPECT_LT(r.layout->energy_after, r.layout->energy_before);
  EXPECT_GT(r.layout->overlap_before, 0.3);  // jumping in place: the poses pile up
  EXPECT_LT(r.layout->overlap_after, 0.3 * r.layout->overlap_before);
  EXPECT_DOUBLE_EQ(r.layout->overlap_after, r.report.total_overlap);
  // Left to right in time order, every pose on the same floor as before.
  std::vector<std::pair<int, double>> by_time;
  for (const PoseReport& p : r.report.poses) {
    ASSERT_TRUE(p.bbox.has_value());
    by_time.emplace_back(p.frame, ((*p.bbox)[0] + (*p.bbox)[2]) / 2.0);
  }
  std::sort(by_time.begin(), by_time.end());
  for (size_t i = 1; i < by_time.size(); ++i) EXPECT_GT(by_time[i].second, by_time[i - 1].second) << i;
  SceneSpec plain = scene;
  plain.style = Style::kPlain;
  EXPECT_FLOAT_EQ(run_render_job(plain, {}).panels[0].scene.world.floor.height, r.panels[0].scene.world.floor.height);
}

TEST(Strobe, OneThreadAndTwoGiveTheSamePicture) {
  set_thread_count(1);
  const RenderJobResult one = run_render_job(small_scene(), {});
  set_thread_count(2);
  const RenderJobResult two = run_render_job(small_scene(), {});
  set_thread_count(0);
  EXPECT_EQ(one.page.panels[0].frame.rgba, two.page.panels[0].frame.rgba);
  EXPECT_EQ(one.page.panels[0].frame.mask, two.page.panels[0].frame.mask);
  EXPECT_EQ(one.page.panels[0].frame.depth, two.page.panels[0].frame.depth);
}

TEST(Strobe, PropsAreDrawnButLeftOutOfTheReport) {
  const auto dir = testing::scratch_dir("strobe_prop");
  std::ofstream(dir / "box.obj") << "v -1 0 -1\nv 1 0 -1\nv 1 0 1\nv -1 0 1\nv -1 2 -1\nv 1 2 -1\nv 1 2 1\nv -1 2 1\n"
                                    "f 1 2 3 4\nf 8 7 6 5\nf 1 5 6 2\nf 2 6 7 3\nf 3 7 8 4\nf 4 8 5 1\n";
  SceneSpec scene = small_scene();
  scene.style = Style::kPlain;
  scene.selection.poses = 3;
  PropSpec box;
  box.obj = (dir / "box.obj").string();
  box.scale = 3.0;
  box.translate =
      Eigen::Vector3d(hop().motion.translation(700, 0).x(), 0.0, hop().motion.translation(700, 0).z() - 20.0);
  scene.props.push_back(box);
  const RenderJobResult r = run_render_job(scene, {});
  ASSERT_EQ(r.panels[0].scene.world.instances.size(), 4u);
  const Instance& prop = r.panels[0].scene.world.instances.back();
  EXPECT_EQ(prop.id, -1);
  EXPECT_EQ(prop.rank, 0);
  EXPECT_EQ(prop.mesh->triangle_count(), 12);
  EXPECT_FLOAT_EQ(prop.mesh->positions[6].y(), 6.0f);  // scaled by 3
  EXPECT_EQ(r.report.poses.size(), 3u);
  EXPECT_EQ(r.report.pairs.size(), 3u);
  bool seen = false;  // the prop is framed and in the picture
  for (std::uint64_t m : r.page.panels[0].frame.mask) seen |= (m >> 3) & 1;
  EXPECT_TRUE(seen);
}

TEST(Strobe, AnAlphaImageHasAShadowCatcherFloor) {
  SceneSpec scene = small_scene();
  scene.image.alpha = true;
  const Rig rig = make_mannequin(hop().skeleton);
  EXPECT_TRUE(build_strobe(hop(), some_poses(), rig, strobe_look(scene), kSmall, default_materials())
                  .world.floor.shadow_catcher);
  EXPECT_FALSE(build_strobe(hop(), some_poses(), rig, strobe_look(small_scene()), kSmall, default_materials())
                   .world.floor.shadow_catcher);
}

}  // namespace
}  // namespace synopsis
