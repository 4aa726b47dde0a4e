// scene_file.h — a render job as a user writes it: scenes/*.json.
//
// Every key is optional except "clip"; what is left out takes the default below (the defaults are
// what `synopsis render CLIP` uses with no scene). Relative paths are relative to the scene
// file's folder. Unknown keys are errors. The format, with the defaults:
//
//   {
//     "clip": "clips/walk.bvh",              BVH, or AMC with its ASF beside it or given as "asf"
//     "asf": null, "scale": 1,
//     "up": "auto",                          the file's up axis: auto (from the motion), y or z
//     "selection": {"poses": null,           the style's own: 7, thumbnail 3, segments 4 a view,
//                                            rows the largest row, panels the layout's panels
//                   "method": "pose", "dims": 0, "priors": [],               file frames
//                   "delta": 0, "gamma": 0},                                 seconds, 0 = automatic
//     "rig": {"kind": "mannequin"}           or {"kind": "obj", "mesh": "meshes/body.obj",
//                                                "map": "rigs/makehuman_cmu.json"}  (rig/obj_rig.h)
//     "camera": {"projection": "perspective", "fov": 28,    degrees (perspective only)
//                "elevation": 12,                          degrees above the horizon (automatic
//                "margin": 0.06,                           camera only); fraction of the image
//                                                          on every side (automatic camera only)
//                "azimuth": 0,                             degrees the automatic view turns about
//                                                          up (+: round ahead of the motion)
//                "best_view": true,                        try views around the automatic one and
//                                                          keep the least overlap (best_view.h;
//                                                          automatic camera only)
//                "eye": null, "target": null, "up": [0, 1, 0],   eye and target: a fixed camera
//                "view_height": null},                     world units the image spans (a fixed
//                                                          orthographic camera needs it; nothing
//                                                          else uses it)
//     "lights": {"key": {"azimuth": -37, "elevation": 52, "intensity": 1, "size": 8},
//                "fill": {"azimuth": 42, "elevation": 15, "intensity": 0.25, "size": 20},
//                "sky": 1},               azimuth/elevation in degrees from the camera's view:
//                                         azimuth 0 = light from behind the camera, < 0 from its
//                                         left; size = the light's angular diameter (soft
//                                         shadows, highlight size); the key casts shadows, the
//                                         fill does not; sky scales the sky and ground ambient
//     "floor": {"enabled": true, "colour": "#eeeae4"},   no colour without a floor, nor on a
//                                                        transparent picture (shadows only)
//     "background": null,                 "#ffffff"; panels: the layout's page colour; not with
//                                         a transparent picture
//     "props": [{"obj": "props/box.obj", "translate": [0, 0, 0], "scale": 1, "rotate": 0,
//                "colour": "#b0aaa0"}],   extra OBJ meshes in clip units; rotate: degrees about up
//     "style": {"name": "auto",            one of scene/style.h: auto (strobe or expanded,
//                                          by the overlap), strobe, plain, expanded,
//                                          thumbnail, strip, rows, panels, segments
//               "materials": null, "outline": true,    materials: a materials file (default built in)
//               "trajectory": false, "arrow": false,   direction cues (illustrate/cues.h)
//               "opaque_overlap": 0.1, "hide_limit": 0.5,   auto, strobe, thumbnail, segments: the
//                                                           silhouette rules (composition.h)
//               "extra_poses": 4,                      auto, strobe, segments: candidates past K
//               "rows": [3, 5, 7],                     rows: the hierarchy, poses per row
//               "layout": "grid-2x2",                  panels: a layout/ name or a layout file
//               "max_segments": 4},                    segments: at most this many views
//     "image": {"width": null, "height": null,   the whole picture; left out, the style's own
//               "spp": null, "seed": 1,          (illustrate/style_plan.h); spp: 16, thumbnail 8
//               "alpha": false,
//               "kernels": "portable"},          or "native": render/renderer.h Kernels
//     "output": null, "report": null      where `synopsis render SCENE` writes without -o/--report
//   }
// Colours are sRGB, "#RRGGBB" or [r, g, b] in [0, 1].
//
// No setting is dropped quietly: a key for a setting the scene's style does not use
// (scene/style.h style_uses) is an error, and so are the combinations above marked "only" or
// "not". The keys "thumbnail_poses" and "segment_poses" of earlier versions are "poses" now.
//
// Errors: InputError naming the file and the JSON Pointer of the field (util/json_reader.h).
#pragma once

#include <Eigen/Core>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "scene/style.h"

namespace synopsis {

// Fields left unset (std::nullopt) take the style's own value (illustrate/style_plan.h).
struct SelectionSpec {
  std::optional<int> poses;
  std::string method = "pose";
  int dims = 0;
  std::vector<int> priors;  // file frames
  double delta = 0.0;       // seconds, 0 = automatic
  double gamma = 0.0;
};

struct RigSpec {
  enum class Kind { kMannequin, kObj };
  Kind kind = Kind::kMannequin;
  std::string mesh;  // kObj: the OBJ file
  std::string map;   // kObj: the joint map file
};

struct CameraSpec {
  bool orthographic = false;
  double fov = 28.0;              // degrees
  double elevation = 12.0;        // degrees
  double azimuth = 0.0;           // degrees about up from the automatic view (framing.h)
  std::optional<bool> best_view;  // unset: on; the styles that search views around it (best_view.h)
  double margin = 0.06;
  std::optional<Eigen::Vector3d> eye, target;  // both or neither
  Eigen::Vector3d up = Eigen::Vector3d::UnitY();
  std::optional<double> view_height;
};

struct LightSpec {
  double azimuth = 0.0, elevation = 0.0;  // degrees, relative to the camera
  double intensity = 1.0;
  double size = 8.0;  // angular diameter, degrees
};

struct LightsSpec {
  LightSpec key{-37.0, 52.0, 1.0, 8.0};
  LightSpec fill{42.0, 15.0, 0.25, 20.0};
  double sky = 1.0;
};

inline const Eigen::Vector3f kFloorColour{0xee / 255.0f, 0xea / 255.0f, 0xe4 / 255.0f};  // sRGB

struct FloorSpec {
  bool enabled = true;
  std::optional<Eigen::Vector3f> colour;  // sRGB; unset: kFloorColour
};

struct PropSpec {
  std::string obj;
  Eigen::Vector3d translate = Eigen::Vector3d::Zero();
  double scale = 1.0;
  double rotate = 0.0;                                                  // degrees about up
  Eigen::Vector3f colour{0xb0 / 255.0f, 0xaa / 255.0f, 0xa0 / 255.0f};  // sRGB
};

struct ImageSpecification {
  int width = 0, height = 0;  // pixels; 0 = the style's own
  std::optional<int> spp;
  int seed = 1;
  bool alpha = false;
  bool native_kernels = false;  // Embree's widest kernels instead of the portable ones
};

// A picture's size when one side is given (0 = not given) and the other keeps the proportions of
// a `proportion` = (width, height) picture: rounded, and at least 8 and at most the image side
// limit (util/limits.h). Both sides given, or neither, are returned as they are.
std::pair<int, int> keep_proportions(int width, int height, std::pair<int, int> proportion);

struct SceneSpec {
  std::string file;  // the scene file itself; empty for the defaults
  std::string clip, asf;
  double scale = 1.0;
  std::string up = "auto";  // the clip's up axis: auto, y or z (motion/convention.h)
  SelectionSpec selection;
  RigSpec rig;
  CameraSpec camera;
  LightsSpec lights;
  FloorSpec floor;
  std::optional<Eigen::Vector3f> background;  // sRGB
  std::vector<PropSpec> props;
  Style style = Style::kAuto;
  std::string materials;  // empty = built in
  bool outline = true;
  bool trajectory = false, arrow = false;
  // Settings of some styles only (scene/style.h StyleSetting).
  std::optional<double> opaque_overlap, hide_limit;
  std::optional<int> extra_poses;
  std::optional<std::vector<int>> rows;
  std::optional<std::string> layout;  // a name in layout/, or a path
  std::optional<int> max_segments;
  ImageSpecification image;
  std::string output, report;
};

SceneSpec read_scene_file(const std::string& path);

// The scene drawn in another style: its style settings (size, samples, pose count and the keys
// of scene/style.h) were chosen for its own style, so they are left out and the new style takes
// its own (what `--style` does). The same style changes nothing.
SceneSpec with_style(SceneSpec scene, Style style);
SceneSpec parse_scene(const std::string& file, const std::string& text);  // paths relative to file's folder

}  // namespace synopsis
