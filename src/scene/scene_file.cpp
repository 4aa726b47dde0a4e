#include "scene/scene_file.h"

#include <algorithm>
#include <cmath>
#include <filesystem>

#include "util/error.h"
#include "util/json_reader.h"
#include "util/limits.h"
#include "util/text_scanner.h"

namespace synopsis {

namespace {

constexpr double kHuge = 1e9;

std::string relative_to(const std::string& file, const std::string& path) {
  if (path.empty()) return path;
  const std::filesystem::path p(path);
  return p.is_absolute() ? path : (std::filesystem::path(file).parent_path() / p).lexically_normal().string();
}

LightSpec light(const JsonObject& o, LightSpec d) {
  d.azimuth = o.number("azimuth", d.azimuth, -180.0, 180.0);
  d.elevation = o.number("elevation", d.elevation, -90.0, 90.0);
  d.intensity = o.number("intensity", d.intensity, 0.0, 100.0);
  d.size = o.number("size", d.size, 0.0, 90.0);
  o.reject_unknown_keys();
  return d;
}

}  // namespace

SceneSpec parse_scene(const std::string& file, const std::string& text) {
  const JsonReader reader(file, text);
  const JsonObject root = reader.root();
  SceneSpec s;
  s.file = file;
  if (!root.has("clip")) root.fail("clip", "the motion clip to render (a path)");
  s.clip = relative_to(file, root.string("clip", ""));
  s.asf = relative_to(file, root.string("asf", ""));
  s.scale = root.number("scale", 1.0, 1e-6, 1e6);
  s.up = root.choice("up", s.up, {"auto", "y", "z"});

  const JsonObject sel = root.object("selection");
  if (sel.has("poses")) s.selection.poses = sel.integer("poses", 0, 1, 64);
  s.selection.method =
      sel.choice("method", s.selection.method,
                 {"pose", "rmds", "mds", "classical", "pca", "raw", "uniform", "simplify", "kmedoids", "salient"});
  s.selection.dims = sel.integer("dims", 0, 0, 50);
  s.selection.priors = sel.integers("priors", 0, 1 << 30);
  s.selection.delta = sel.number("delta", 0.0, 0.0, 60.0);
  s.selection.gamma = sel.number("gamma", 0.0, 0.0, 60.0);
  sel.reject_unknown_keys();

  const JsonObject rig = root.object("rig");
  const std::string kind = rig.choice("kind", "mannequin", {"mannequin", "obj"});
  s.rig.kind = kind == "obj" ? RigSpec::Kind::kObj : RigSpec::Kind::kMannequin;
  for (const char* key : {"mesh", "map"})
    if (s.rig.kind == RigSpec::Kind::kMannequin && rig.has(key))
      rig.fail(key, "no \"" + std::string(key) + "\" for the mannequin; it is for \"kind\": \"obj\"");
  if (s.rig.kind == RigSpec::Kind::kObj) {
    if (!rig.has("mesh")) rig.fail("mesh", "the character's OBJ file (a path) for \"kind\": \"obj\"");
    if (!rig.has("map")) rig.fail("map", "the joint map file (a path) for \"kind\": \"obj\"");
    s.rig.mesh = relative_to(file, rig.string("mesh", ""));
    s.rig.map = relative_to(file, rig.string("map", ""));
  }
  rig.reject_unknown_keys();

  const JsonObject cam = root.object("camera");
  s.camera.orthographic = cam.choice("projection", "perspective", {"perspective", "orthographic"}) == "orthographic";
  s.camera.fov = cam.number("fov", s.camera.fov, 1.0, 170.0);
  s.camera.elevation = cam.number("elevation", s.camera.elevation, -89.0, 89.0);
  s.camera.azimuth = cam.number("azimuth", s.camera.azimuth, -80.0, 80.0);
  if (cam.has("best_view")) s.camera.best_view = cam.boolean("best_view", true);
  s.camera.margin = cam.number("margin", s.camera.margin, 0.0, 0.45);
  s.camera.eye = cam.vector3("eye");
  s.camera.target = cam.vector3("target");
  if (s.camera.eye.has_value() != s.camera.target.has_value())
    cam.fail(s.camera.eye ? "target" : "eye", "both \"eye\" and \"target\" for a fixed camera, or neither");
  if (s.camera.eye && (*s.camera.eye - *s.camera.target).norm() == 0.0)
    cam.fail("target", "a point other than \"eye\"");
  if (auto up = cam.vector3("up")) {
    if (up->norm() == 0.0) cam.fail("up", "a non-zero direction");
    s.camera.up = up->normalized();
  }
  if (cam.has("view_height")) s.camera.view_height = cam.number("view_height", 1.0, 1e-6, kHuge);
  if (s.camera.orthographic && s.camera.eye && !s.camera.view_height)
    cam.fail("view_height", "the height (world units) the image spans, for a fixed orthographic camera");
  // Settings the camera the scene asks for would not use.
  if (s.camera.orthographic && cam.has("fov")) cam.fail("fov", "no field of view for an orthographic camera");
  for (const char* key : {"elevation", "margin", "azimuth", "best_view"})
    if (s.camera.eye && cam.has(key))
      cam.fail(key, "no \"" + std::string(key) +
                        "\" with a fixed camera (\"eye\" and \"target\"); it is for the automatic one");
  if (s.camera.view_height && !(s.camera.orthographic && s.camera.eye))
    cam.fail(
        "view_height",
        "no \"view_height\" here: only a fixed orthographic camera uses it (the automatic camera frames the poses)");
  cam.reject_unknown_keys();

  const JsonObject lights = root.object("lights");
  s.lights.key = light(lights.object("key"), s.lights.key);
  s.lights.fill = light(lights.object("fill"), s.lights.fill);
  s.lights.sky = lights.number("sky", s.lights.sky, 0.0, 100.0);
  lights.reject_unknown_keys();

  const JsonObject floor = root.object("floor");
  s.floor.enabled = floor.boolean("enabled", true);
  s.floor.colour = floor.colour("colour");
  if (s.floor.colour && !s.floor.enabled)
    floor.fail("colour", "no colour for a floor that is not drawn (\"enabled\": false)");
  floor.reject_unknown_keys();
  s.background = root.colour("background");

  for (const JsonObject& p : root.objects("props")) {
    PropSpec prop;
    if (!p.has("obj")) p.fail("obj", "the prop's OBJ file (a path)");
    prop.obj = relative_to(file, p.string("obj", ""));
    if (auto t = p.vector3("translate")) prop.translate = *t;
    prop.scale = p.number("scale", 1.0, 1e-6, 1e6);
    prop.rotate = p.number("rotate", 0.0, -360.0, 360.0);
    if (auto c = p.colour("colour")) prop.colour = *c;
    p.reject_unknown_keys();
    s.props.push_back(prop);
  }

  const JsonObject style = root.object("style");
  const std::string name = style.choice("name", style_name(s.style), style_names());
  s.style = *find_style(name);
  for (const char* old : {"thumbnail_poses", "segment_poses"})
    if (style.has(old)) style.fail(old, "nothing here: the number of poses is /selection/poses for every style now");
  const auto setting = [&](const char* key, StyleSetting which) {
    if (style.has(key) && !style_uses(s.style, which))
      style.fail(key, "no \"" + std::string(key) + "\" for the " + name + " style; it is for " + styles_using(which));
    return style.has(key);
  };
  if (setting("opaque_overlap", StyleSetting::kOpaqueOverlap))
    s.opaque_overlap = style.number("opaque_overlap", 0, 0.0, 1.0);
  if (setting("hide_limit", StyleSetting::kHideLimit)) s.hide_limit = style.number("hide_limit", 0, 0.0, 1.0);
  if (setting("extra_poses", StyleSetting::kExtraPoses)) s.extra_poses = style.integer("extra_poses", 0, 0, 32);
  s.materials = relative_to(file, style.string("materials", ""));
  s.outline = style.boolean("outline", true);
  s.trajectory = style.boolean("trajectory", false);
  s.arrow = style.boolean("arrow", false);
  if (setting("rows", StyleSetting::kRows)) {
    s.rows = style.integers("rows", 1, 64);
    if (s.rows->empty() || !std::is_sorted(s.rows->begin(), s.rows->end()) ||
        std::adjacent_find(s.rows->begin(), s.rows->end()) != s.rows->end())
      style.fail("rows", "poses per row, growing from row to row (e.g. [3, 5, 7])");
  }
  if (setting("layout", StyleSetting::kLayout)) {
    const std::string layout = style.string("layout", "");
    s.layout = layout.find('/') == std::string::npos && !layout.ends_with(".json") ? layout : relative_to(file, layout);
  }
  if (setting("max_segments", StyleSetting::kMaxSegments)) s.max_segments = style.integer("max_segments", 0, 1, 16);
  style.reject_unknown_keys();

  const JsonObject image = root.object("image");
  if (image.has("width")) s.image.width = image.integer("width", 0, 8, int_limit(Limit::kImageSide));
  if (image.has("height")) s.image.height = image.integer("height", 0, 8, int_limit(Limit::kImageSide));
  if (image.has("spp")) s.image.spp = image.integer("spp", 0, 1, int_limit(Limit::kSpp));
  s.image.seed = image.integer("seed", s.image.seed, 0, 1 << 30);
  s.image.alpha = image.boolean("alpha", false);
  s.image.native_kernels = image.choice("kernels", "portable", {"portable", "native"}) == "native";
  image.reject_unknown_keys();

  s.output = relative_to(file, root.string("output", ""));
  s.report = relative_to(file, root.string("report", ""));
  root.reject_unknown_keys();
  return s;
}

SceneSpec with_style(SceneSpec s, Style style) {
  if (style == s.style) return s;
  s.style = style;
  s.image.width = s.image.height = 0;
  s.image.spp.reset();
  s.selection.poses.reset();
  s.opaque_overlap.reset();
  s.hide_limit.reset();
  s.extra_poses.reset();
  s.rows.reset();
  s.layout.reset();
  s.max_segments.reset();
  return s;
}

std::pair<int, int> keep_proportions(int width, int height, std::pair<int, int> proportion) {
  const int side = int_limit(Limit::kImageSide);
  const auto other = [&](int given, int from, int to) {
    return std::clamp(static_cast<int>(std::lround(static_cast<double>(given) * to / from)), 8, side);
  };
  if (width > 0 && height <= 0) return {width, other(width, proportion.first, proportion.second)};
  if (height > 0 && width <= 0) return {other(height, proportion.second, proportion.first), height};
  return {width, height};
}

SceneSpec read_scene_file(const std::string& path) {
  return parse_scene(path, read_text_file(path, Limit::kSettingsBytes));
}

}  // namespace synopsis
