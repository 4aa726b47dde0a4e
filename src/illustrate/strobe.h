// strobe.h — the plain strobe (paper section 6, "digital strobing"): the ranked key poses of a
// clip superimposed at their true places in one ray-traced picture, rank 1 opaque, later ranks
// as the materials file says (by default fading, desaturated ghosts: Figure 13).
//
// Building the scene (build_strobe):
//   poses    the rig posed at each key pose's file frame (in parallel), one instance each, in
//            rank order: instance i is rank i + 1, Instance::id = the file frame. Props follow
//            the poses (id -1, rank 0) and are left out of the report.
//   floor    where the feet stand (motion/convention.h floor_height: the 10th percentile of the
//            frames' lowest joints), less how far the mesh reaches below its lowest joint in the
//            key poses. So a strobe of airborne poses still stands them above the right floor, and
//            one frame that dips (a kneel, a toe through the floor) does not lift all the others. With an alpha
//            image the floor is a shadow catcher: only its shadows are drawn.
//   camera   fixed when the scene gives eye and target; otherwise framing.h: perpendicular to
//            the principal axis of the root's path over the shown span (first to last key
//            frame), start on the left, every vertex of every pose and prop inside the margin.
//            A clip that barely travels is seen from the side of its mean facing direction.
//   lights   key and fill at azimuth / elevation relative to the camera (scene_file.h).
// Reporting (measure_strobe): per pose its bbox, coverage and ellipse, and the overlaps, from the
// Frame's instance mask (overlap.h), by rank; in the frame's own pixels (panel 0).
//
// The scene's part in it is a StrobeLook, translated from the scene once (strobe_look()): the
// drawing functions never see the whole SceneSpec.
//
// Errors: InputError for key poses outside the clip, or more than 64 poses and props together.
#pragma once

#include <array>
#include <optional>
#include <vector>

#include "illustrate/expanded_layout.h"
#include "illustrate/overlap.h"
#include "motion/clip.h"
#include "pipeline/key_poses.h"
#include "render/framing.h"
#include "render/renderer.h"
#include "rig/skinning.h"
#include "scene/material_file.h"
#include "scene/scene_file.h"

namespace synopsis {

// What a strobe takes from the scene: the camera rule, lights, floor, background, the props'
// colours and the sampling seed and kernels. Colours are linear.
struct StrobeLook {
  CameraSpec camera;  // a fixed camera (eye and target), or the automatic camera's settings
  LightsSpec lights;
  bool floor = true;
  bool alpha = false;  // a transparent picture: the floor is a shadow catcher
  Eigen::Vector3f floor_colour = Eigen::Vector3f::Ones();
  Eigen::Vector3f background = Eigen::Vector3f::Ones();
  std::vector<Eigen::Vector3f> prop_colours;  // one per prop of the scene
  std::uint64_t seed = 1;
  Kernels kernels = Kernels::kPortable;
};
StrobeLook strobe_look(const SceneSpec& scene);

// Move-only: the World's instances point into `meshes`, which a move keeps and a copy would not.
struct StrobeScene {
  StrobeScene() = default;
  StrobeScene(StrobeScene&&) = default;
  StrobeScene& operator=(StrobeScene&&) = default;
  StrobeScene(const StrobeScene&) = delete;
  StrobeScene& operator=(const StrobeScene&) = delete;

  std::vector<KeyPose> poses;           // by rank
  std::vector<TriangleMesh> meshes;     // poses, then props; World instances point into it
  std::vector<Eigen::Vector3f> shifts;  // StrobeSetup::shifts: empty, or how far each pose moved
  World world;
  Camera camera;
  RenderOptions options;
};

// One rendered picture's size and sampling: a whole picture, a panel of a page, or a probe.
struct PictureSettings {
  int width = 0, height = 0;  // pixels
  int spp = 16;
  bool outline = true;  // the ink pass
};

// What a picture adds to the scene's rules. The multi-panel styles give every panel the same
// floor and cameras that share one view (panel_camera.h); the expanded layout shifts the poses.
struct StrobeSetup {
  std::vector<TriangleMesh> props;      // meshes in clip units, already placed
  std::vector<Eigen::Vector3f> shifts;  // empty, or one per pose: moves each posed mesh in the
                                        // world before the floor and the camera are placed
  std::optional<Camera> camera;         // instead of the scene's camera rule
  std::optional<float> floor_height;    // instead of the floor rule
  std::vector<bool> opaque;             // empty, or one per pose: full opacity whatever the rank's
                                        // material says (the strobe's poses in free space), in the
                                        // colour the rank's ghost shows over the background
  bool solid = false;                   // every pose at full opacity in its rank's own colour
                                        // (a panel's lone pose)
  std::vector<Eigen::Vector3f> track;   // a direction cue's path (cues.h; heights ignored): the
                                        // automatic camera frames it too, on the floor in front
};

StrobeScene build_strobe(const Clip& clip, const std::vector<KeyPose>& poses, const Rig& rig, const StrobeLook& look,
                         const PictureSettings& picture, const MaterialLibrary& materials, StrobeSetup setup = {});

// The pieces of the rules above, for pictures made of several panels.
float strobe_floor_height(const Clip& clip, const std::vector<KeyPose>& poses, const std::vector<TriangleMesh>& meshes);
// The scene's fixed camera, if it gives eye and target.
std::optional<Camera> fixed_camera(const CameraSpec& camera);
// The automatic camera's request for `poses` posed as `meshes` (every vertex framed; the root's
// path over the shown span; the camera settings and the image's aspect, width / height).
FramingRequest strobe_framing(const Clip& clip, const std::vector<KeyPose>& poses,
                              const std::vector<TriangleMesh>& meshes, const CameraSpec& camera, float aspect);

struct PoseReport {
  int panel = 0;  // which panel of the page it is in (0 for one-picture styles)
  int rank = 0;
  int frame = 0;
  double time = 0.0;
  float opacity = 1.0f;
  std::optional<std::array<int, 4>> bbox;  // pixels [x0, y0, x1, y1); none if not in the picture
  double coverage = 0.0;
  std::optional<PoseEllipse> ellipse;  // its silhouette's area of interest (expanded_layout.h)
};

struct RankOverlap {
  int rank_a = 0, rank_b = 0;
  double fraction = 0.0;
};

struct StrobeReport {
  int width = 0, height = 0;
  std::vector<PoseReport> poses;  // by rank
  double total_overlap = 0.0;
  std::vector<RankOverlap> pairs;
};

StrobeReport measure_strobe(const StrobeScene& scene, const Frame& frame);

// build_strobe, render and measure_strobe in one go: one picture, or one panel of a page.
struct RenderedStrobe {
  StrobeScene scene;
  Frame frame;
  StrobeReport report;
};
RenderedStrobe render_strobe(const Clip& clip, const std::vector<KeyPose>& poses, const Rig& rig,
                             const StrobeLook& look, const PictureSettings& picture, const MaterialLibrary& materials,
                             StrobeSetup setup = {}, const std::function<void(int)>& on_tile = {});

// The frame's instance mask with only the poses' bits (instances 0..poses-1; props dropped).
std::vector<std::uint64_t> pose_masks(const Frame& frame, int poses);

// The indices of `poses` in time order (by frame; ties keep their order).
std::vector<size_t> time_order(const std::vector<KeyPose>& poses);

}  // namespace synopsis
