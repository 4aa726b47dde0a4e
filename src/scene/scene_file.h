// scene_file.h — a render job as a user writes it: scenes/*.json.
//
// Every key is optional except "clip"; what is left out takes the default below (the defaults are
// what `synopsis render CLIP` uses with no scene). Relative paths are relative to the scene
// file's folder. Unknown keys are errors. The format, with the defaults:
//
//   {
//     "clip": "clips/walk.bvh",              BVH, or AMC with its ASF beside it or given as "asf"
//     "asf": null, "scale": 1,
//     "selection": {"poses": 7, "method": "rmds", "dims": 0, "priors": [],   file frames
//                   "delta": 0, "gamma": 0},                                 seconds, 0 = automatic
//     "rig": {"kind": "mannequin"}           or {"kind": "obj", "mesh": "meshes/body.obj",
//                                                "map": "rigs/makehuman_cmu.json"}  (rig/obj_rig.h)
//     "camera": {"projection": "perspective", "fov": 28,    degrees (perspective)
//                "elevation": 12,                          degrees above the horizon (automatic)
//                "margin": 0.06,                           fraction of the image on every side
//                "eye": null, "target": null, "up": [0, 1, 0],   eye and target: a fixed camera
//                "view_height": null},                     world units the image spans (needed by
//                                                          a fixed orthographic camera)
//     "lights": {"key": {"azimuth": -37, "elevation": 52, "intensity": 1, "size": 8},
//                "fill": {"azimuth": 42, "elevation": 15, "intensity": 0.25, "size": 20},
//                "sky": 1},               azimuth/elevation in degrees from the camera's view:
//                                         azimuth 0 = light from behind the camera, < 0 from its
//                                         left; size = the light's angular diameter (soft
//                                         shadows); the key casts shadows, the fill does not;
//                                         sky scales the sky and ground ambient light
//     "floor": {"enabled": true, "colour": "#eeeae4"},
//     "background": "#ffffff",
//     "props": [{"obj": "props/box.obj", "translate": [0, 0, 0], "scale": 1, "rotate": 0,
//                "colour": "#b0aaa0"}],   extra OBJ meshes in clip units; rotate: degrees about up
//     "style": {"name": "strobe",          strobe: poses placed by their silhouettes
//                                          (illustrate/composition.h); plain: all K as they come;
//                                          expanded: moved apart (illustrate/expanded_layout.h)
//               "opaque_overlap": 0.1, "hide_limit": 0.5, "extra_poses": 4,   strobe's rules
//               "materials": null, "outline": true,    materials: a materials file (default built in)
//               "trajectory": false, "arrow": false,   direction cues (illustrate/cues.h)
//               "thumbnail_poses": 3,                  thumbnail: rank 1 and this many - 1 ghosts
//               "rows": [3, 5, 7],                     rows: the hierarchy, poses per row
//               "layout": "grid-2x2",                  panels: a layout/ name or a layout file
//               "max_segments": 4, "segment_poses": 4},   segments: views and poses per view
//     "image": {"width": null, "height": null, "spp": 16, "seed": 1, "alpha": false},
//                                         width x height is the whole picture; left out, each
//                                         style picks its own (render_job.h style_size)
//     "output": null, "report": null      where `synopsis render SCENE` writes without -o/--report
//   }
// Colours are sRGB, "#RRGGBB" or [r, g, b] in [0, 1].
//
// Errors: InputError naming the file and the JSON Pointer of the field (json_reader.h).
#pragma once

#include <Eigen/Core>
#include <optional>
#include <string>
#include <vector>

namespace synopsis {

struct SelectionSpec {
  int poses = 7;
  std::string method = "rmds";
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
  double fov = 28.0;        // degrees
  double elevation = 12.0;  // degrees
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

struct FloorSpec {
  bool enabled = true;
  Eigen::Vector3f colour{0xee / 255.0f, 0xea / 255.0f, 0xe4 / 255.0f};  // sRGB
};

struct PropSpec {
  std::string obj;
  Eigen::Vector3d translate = Eigen::Vector3d::Zero();
  double scale = 1.0;
  double rotate = 0.0;  // degrees about up
  Eigen::Vector3f colour{0xb0 / 255.0f, 0xaa / 255.0f, 0xa0 / 255.0f};  // sRGB
};

struct ImageSpecification {
  int width = 0, height = 0;  // pixels; 0 = the style's own (render_job.h style_size)
  int spp = 16;
  int seed = 1;
  bool alpha = false;
};

struct SceneSpec {
  std::string file;  // the scene file itself; empty for the defaults
  std::string clip, asf;
  double scale = 1.0;
  SelectionSpec selection;
  RigSpec rig;
  CameraSpec camera;
  LightsSpec lights;
  FloorSpec floor;
  Eigen::Vector3f background = Eigen::Vector3f::Ones();  // sRGB
  std::vector<PropSpec> props;
  std::string style = "strobe";  // strobe | plain | expanded | strip | rows | panels | thumbnail | segments
  double opaque_overlap = 0.1;    // strobe: composition.h
  double hide_limit = 0.5;
  int extra_poses = 4;
  std::string materials;  // empty = built in
  bool outline = true;
  bool trajectory = false, arrow = false;
  int thumbnail_poses = 3;
  std::vector<int> rows{3, 5, 7};
  std::string layout = "grid-2x2";  // a name in layout/, or a path
  int max_segments = 4, segment_poses = 4;
  ImageSpecification image;
  std::string output, report;
};

SceneSpec read_scene_file(const std::string& path);
SceneSpec parse_scene(const std::string& file, const std::string& text);  // paths relative to file's folder

}  // namespace synopsis
