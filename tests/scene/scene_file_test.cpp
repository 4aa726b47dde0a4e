#include "scene/scene_file.h"

#include <gtest/gtest.h>

#include "test_paths.h"
#include "util/error.h"

namespace synopsis {
namespace {

std::string error_of(const std::string& text) {
  try {
    parse_scene("scenes/s.json", text);
  } catch (const InputError& e) {
    return e.what();
  }
  return "<no error>";
}

TEST(SceneFile, AClipAloneTakesEveryDefault) {
  const SceneSpec s = parse_scene("scenes/s.json", R"({"clip": "clips/walk.bvh"})");
  const SceneSpec d;
  EXPECT_EQ(s.clip, "scenes/clips/walk.bvh");   // relative to the scene's folder
  EXPECT_FALSE(s.selection.poses.has_value());  // the style's own
  EXPECT_EQ(s.selection.method, "pose");
  EXPECT_EQ(s.rig.kind, RigSpec::Kind::kMannequin);
  EXPECT_FALSE(s.camera.orthographic);
  EXPECT_EQ(s.camera.fov, d.camera.fov);
  EXPECT_FALSE(s.camera.eye.has_value());
  EXPECT_EQ(s.lights.key.intensity, d.lights.key.intensity);
  EXPECT_TRUE(s.floor.enabled);
  EXPECT_FALSE(s.floor.colour.has_value());
  EXPECT_FALSE(s.background.has_value());
  EXPECT_EQ(s.image.width, 0);  // the style's own size
  EXPECT_FALSE(s.image.spp.has_value());
  EXPECT_TRUE(s.materials.empty());
  EXPECT_EQ(s.style, Style::kAuto);
  EXPECT_FALSE(s.opaque_overlap || s.hide_limit || s.extra_poses || s.rows || s.layout || s.max_segments);
  EXPECT_TRUE(s.output.empty());
}

TEST(SceneFile, EveryFieldIsRead) {
  const SceneSpec s = parse_scene("/data/scenes/s.json", R"({
    "clip": "/abs/jump.amc", "asf": "jump.asf", "scale": 0.05644,
    "selection": {"poses": 5, "method": "uniform", "dims": 6, "priors": [10, 20], "delta": 0.2, "gamma": 0.3},
    "rig": {"kind": "obj", "mesh": "../meshes/body.obj", "map": "../rigs/mh.json"},
    "camera": {"projection": "perspective", "fov": 40, "elevation": 5, "margin": 0.1, "up": [0, 2, 0]},
    "lights": {"key": {"azimuth": 10, "elevation": 60, "intensity": 3, "size": 4}, "sky": 0.5},
    "floor": {"enabled": true, "colour": [0.5, 0.5, 0.5]},
    "background": "#000080",
    "props": [{"obj": "box.obj", "translate": [1, 2, 3], "scale": 2, "rotate": 90, "colour": "#ff0000"}],
    "style": {"name": "strobe", "opaque_overlap": 0.2, "hide_limit": 0.4, "extra_poses": 2,
              "materials": "../materials/m.txt", "outline": false},
    "image": {"width": 320, "height": 200, "spp": 4, "seed": 9, "alpha": false},
    "output": "../out/x.png", "report": "../out/x.json"})");
  EXPECT_EQ(s.clip, "/abs/jump.amc");
  EXPECT_EQ(s.asf, "/data/scenes/jump.asf");
  EXPECT_DOUBLE_EQ(s.scale, 0.05644);
  EXPECT_EQ(s.selection.poses, 5);
  EXPECT_EQ(s.selection.method, "uniform");
  EXPECT_EQ(s.selection.priors, (std::vector<int>{10, 20}));
  EXPECT_DOUBLE_EQ(s.selection.gamma, 0.3);
  EXPECT_EQ(s.rig.kind, RigSpec::Kind::kObj);
  EXPECT_EQ(s.rig.mesh, "/data/meshes/body.obj");
  EXPECT_EQ(s.rig.map, "/data/rigs/mh.json");
  EXPECT_FALSE(s.camera.orthographic);
  EXPECT_DOUBLE_EQ(s.camera.fov, 40.0);
  EXPECT_DOUBLE_EQ(s.camera.margin, 0.1);
  EXPECT_EQ(s.camera.up, Eigen::Vector3d::UnitY());
  EXPECT_DOUBLE_EQ(s.lights.key.size, 4.0);
  EXPECT_DOUBLE_EQ(s.lights.fill.intensity, LightsSpec{}.fill.intensity);  // left out: default
  EXPECT_TRUE(s.floor.enabled);
  EXPECT_FLOAT_EQ(s.floor.colour->x(), 0.5f);
  EXPECT_FLOAT_EQ(s.background->z(), 128.0f / 255.0f);
  ASSERT_EQ(s.props.size(), 1u);
  EXPECT_EQ(s.props[0].obj, "/data/scenes/box.obj");
  EXPECT_DOUBLE_EQ(s.props[0].rotate, 90.0);
  EXPECT_EQ(s.materials, "/data/materials/m.txt");
  EXPECT_FALSE(s.outline);
  EXPECT_EQ(s.style, Style::kStrobe);
  EXPECT_DOUBLE_EQ(*s.opaque_overlap, 0.2);
  EXPECT_DOUBLE_EQ(*s.hide_limit, 0.4);
  EXPECT_EQ(s.extra_poses, 2);
  EXPECT_EQ(s.image.height, 200);
  EXPECT_EQ(s.image.spp, 4);
  EXPECT_FALSE(s.image.alpha);
  EXPECT_EQ(s.report, "/data/out/x.json");

  const SceneSpec fixed = parse_scene("s.json", R"({"clip": "a.bvh",
    "camera": {"projection": "orthographic", "eye": [0, 10, 50], "target": [0, 10, 0], "view_height": 30},
    "floor": {"enabled": false}, "style": {"name": "panels", "layout": "page-3rows"}, "image": {"alpha": true}})");
  EXPECT_TRUE(fixed.camera.orthographic);
  EXPECT_EQ(*fixed.camera.eye, Eigen::Vector3d(0, 10, 50));
  EXPECT_DOUBLE_EQ(*fixed.camera.view_height, 30.0);
  EXPECT_EQ(fixed.style, Style::kPanels);
  EXPECT_EQ(fixed.layout, "page-3rows");
  EXPECT_TRUE(fixed.image.alpha);
}

// Every key the scene's style or camera would not use is refused, never dropped quietly.
TEST(SceneFile, KeysTheSceneWouldNotUseAreRefused) {
  EXPECT_EQ(error_of(R"({"clip": "a.bvh", "style": {"name": "plain", "opaque_overlap": 0.2}})"),
            "scenes/s.json: /style/opaque_overlap: expected no \"opaque_overlap\" for the plain style; it is for "
            "auto, strobe, thumbnail or segments");
  EXPECT_EQ(error_of(R"({"clip": "a.bvh", "style": {"name": "thumbnail", "extra_poses": 2}})"),
            "scenes/s.json: /style/extra_poses: expected no \"extra_poses\" for the thumbnail style; it is for auto, "
            "strobe or segments");
  EXPECT_EQ(error_of(R"({"clip": "a.bvh", "style": {"layout": "grid-3x2"}})"),
            "scenes/s.json: /style/layout: expected no \"layout\" for the auto style; it is for panels");
  EXPECT_EQ(error_of(R"({"clip": "a.bvh", "style": {"name": "strip", "rows": [1, 2]}})"),
            "scenes/s.json: /style/rows: expected no \"rows\" for the strip style; it is for rows");
  EXPECT_EQ(error_of(R"({"clip": "a.bvh", "style": {"max_segments": 2}})"),
            "scenes/s.json: /style/max_segments: expected no \"max_segments\" for the auto style; it is for segments");
  EXPECT_EQ(error_of(R"({"clip": "a.bvh", "style": {"name": "thumbnail", "thumbnail_poses": 2}})"),
            "scenes/s.json: /style/thumbnail_poses: expected nothing here: the number of poses is /selection/poses for "
            "every style now");
  EXPECT_EQ(error_of(R"({"clip": "a.bvh", "camera": {"projection": "orthographic", "fov": 30}})"),
            "scenes/s.json: /camera/fov: expected no field of view for an orthographic camera");
  EXPECT_EQ(error_of(R"({"clip": "a.bvh", "camera": {"eye": [0, 1, 9], "target": [0, 1, 0], "elevation": 20}})"),
            "scenes/s.json: /camera/elevation: expected no \"elevation\" with a fixed camera (\"eye\" and \"target\"); "
            "it is for the automatic one");
  EXPECT_EQ(error_of(R"({"clip": "a.bvh", "camera": {"view_height": 20}})"),
            "scenes/s.json: /camera/view_height: expected no \"view_height\" here: only a fixed orthographic camera "
            "uses it (the automatic camera frames the poses)");
  EXPECT_EQ(error_of(R"({"clip": "a.bvh", "floor": {"enabled": false, "colour": "#ffffff"}})"),
            "scenes/s.json: /floor/colour: expected no colour for a floor that is not drawn (\"enabled\": false)");
  EXPECT_EQ(error_of(R"({"clip": "a.bvh", "rig": {"mesh": "body.obj"}})"),
            "scenes/s.json: /rig/mesh: expected no \"mesh\" for the mannequin; it is for \"kind\": \"obj\"");
}

TEST(SceneFile, BadScenesNameTheFieldAndWhatWasExpected) {
  EXPECT_EQ(error_of("{\n  \"clip\": \"a.bvh\",\n  \"scale\": ,\n}"),
            "scenes/s.json:3:12: not valid JSON: syntax error while parsing value - unexpected ','; expected '[', '{', "
            "or a literal");
  EXPECT_EQ(error_of("[1]"), "scenes/s.json: expected a JSON object { ... } at the top");
  EXPECT_EQ(error_of("{}"), "scenes/s.json: /clip: expected the motion clip to render (a path)");
  EXPECT_EQ(error_of(R"({"clip": "a.bvh", "camra": {}})"), "scenes/s.json: /camra: unknown key");
  EXPECT_EQ(error_of(R"({"clip": "a.bvh", "camera": {"fov": 0}})"),
            "scenes/s.json: /camera/fov: expected a number in [1, 170]");
  EXPECT_EQ(error_of(R"({"clip": "a.bvh", "camera": {"eye": [0, 1, 2]}})"),
            "scenes/s.json: /camera/target: expected both \"eye\" and \"target\" for a fixed camera, or neither");
  EXPECT_EQ(error_of(R"({"clip": "a.bvh", "camera": {"eye": [0, 1], "target": [0, 0, 0]}})"),
            "scenes/s.json: /camera/eye: expected an array of 3 numbers");
  EXPECT_EQ(
      error_of(R"({"clip": "a.bvh", "camera": {"projection": "orthographic", "eye": [0, 1, 9], "target": [0, 1, 0]}})"),
      "scenes/s.json: /camera/view_height: expected the height (world units) the image spans, for a fixed orthographic "
      "camera");
  EXPECT_EQ(error_of(R"({"clip": "a.bvh", "selection": {"poses": 0}})"),
            "scenes/s.json: /selection/poses: expected a whole number in [1, 64]");
  EXPECT_EQ(error_of(R"({"clip": "a.bvh", "selection": {"method": "best"}})"),
            "scenes/s.json: /selection/method: expected one of "
            "pose|rmds|mds|classical|pca|raw|uniform|simplify|kmedoids|salient, found \"best\"");
  EXPECT_EQ(
      error_of(R"({"clip": "a.bvh", "style": {"name": "comic"}})"),
      "scenes/s.json: /style/name: expected one of auto|strobe|plain|expanded|thumbnail|strip|rows|panels|segments, "
      "found \"comic\"");
  EXPECT_EQ(error_of(R"({"clip": "a.bvh", "rig": {"kind": "obj"}})"),
            "scenes/s.json: /rig/mesh: expected the character's OBJ file (a path) for \"kind\": \"obj\"");
  EXPECT_EQ(error_of(R"({"clip": "a.bvh", "rig": {"kind": "obj", "mesh": "b.obj"}})"),
            "scenes/s.json: /rig/map: expected the joint map file (a path) for \"kind\": \"obj\"");
  EXPECT_EQ(error_of(R"({"clip": "a.bvh", "floor": {"colour": "#12"}})"),
            "scenes/s.json: /floor/colour: expected a colour \"#RRGGBB\" or [r, g, b] in [0, 1]");
  EXPECT_EQ(error_of(R"({"clip": "a.bvh", "props": [{"scale": 2}]})"),
            "scenes/s.json: /props/0/obj: expected the prop's OBJ file (a path)");
  EXPECT_EQ(error_of(R"({"clip": "a.bvh", "props": [3]})"), "scenes/s.json: /props/0: expected an object { ... }");
  EXPECT_EQ(error_of(R"({"clip": "a.bvh", "image": {"spp": 2.5}})"),
            "scenes/s.json: /image/spp: expected a whole number in [1, 4096]");
  EXPECT_EQ(error_of(R"({"clip": "a.bvh", "style": {"outline": "yes"}})"),
            "scenes/s.json: /style/outline: expected true or false");
  EXPECT_EQ(error_of(R"({"clip": "a.bvh", "lights": {"key": {"colour": 1}}})"),
            "scenes/s.json: /lights/key/colour: unknown key");
}

TEST(SceneFile, TheBundledScenesParse) {
  for (const auto& entry : std::filesystem::directory_iterator(testing::source_path("scenes"))) {
    if (entry.path().extension() != ".json") continue;
    const SceneSpec s = read_scene_file(entry.path().string());
    EXPECT_TRUE(std::filesystem::exists(s.clip)) << entry.path() << ": " << s.clip;
  }
}

TEST(SceneFile, AMissingFileIsAnInputError) { EXPECT_THROW(read_scene_file("/nonexistent/scene.json"), InputError); }

}  // namespace
}  // namespace synopsis

namespace synopsis {
namespace {

TEST(KeepProportions, TheMissingSideFollowsTheProportionRoundedAndClamped) {
  EXPECT_EQ(keep_proportions(640, 0, {1280, 720}), std::make_pair(640, 360));
  EXPECT_EQ(keep_proportions(0, 100, {1280, 720}), std::make_pair(178, 100));    // 177.8 rounds up
  EXPECT_EQ(keep_proportions(10, 0, {1280, 72}), std::make_pair(10, 8));         // never below 8
  EXPECT_EQ(keep_proportions(16384, 0, {1, 4}).second, 16384);                   // nor over the limit
  EXPECT_EQ(keep_proportions(300, 200, {1280, 720}), std::make_pair(300, 200));  // both given
  EXPECT_EQ(keep_proportions(0, 0, {1280, 720}), std::make_pair(0, 0));
}

}  // namespace
}  // namespace synopsis
