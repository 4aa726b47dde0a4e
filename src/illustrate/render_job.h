// render_job.h — one render from a scene description: clip → key poses → rig → strobe picture.
//
// run_render_job reads what the scene names (the clip, the materials file, the rig map and its
// mesh, prop OBJs), picks the key poses with the scene's selection settings, poses the rig, builds
// the strobe (strobe.h), renders it and measures it. Nothing is written: the caller decides where
// the picture, the report and the meshes go, so a failure leaves no half-written output.
//
// Styles:
//   plain   the K ranked poses as they are, each with its rank's material.
//   strobe  digital strobing (composition.h): the ranking is extended by extra_poses candidates
//           (the first K of it are the K-pose answer: rankings nest), all candidates are
//           rendered once at low resolution (320 pixels wide whatever the final size, so the
//           verdicts do not change with it; one sample, no ink) for their silhouettes, the composition keeps, drops or ghosts each,
//           and the kept poses are framed anew and rendered: opaque ones at full opacity in
//           their rank's colour, ghosts with their rank's material.
//   expanded the spatially expanded layout (expanded_layout.h): the K poses' silhouettes from
//           the same kind of pass give their ellipses; annealing (horizontal moves only, time
//           order left to right, gap 0) finds new places; each pose is moved in 3-D along the
//           camera's right by its offset times the pixel size at its depth (so it stays on the
//           floor and its shadow and lighting stay right), then framed anew and rendered.
//
// Errors: InputError from any reader or stage (bad files, impossible requests).
#pragma once

#include <memory>
#include <optional>

#include "aspects/aspects.h"
#include "illustrate/composition.h"
#include "illustrate/strobe.h"
#include "motion/clip.h"
#include "pipeline/key_poses.h"
#include "render/frame.h"
#include "rig/skinning.h"
#include "scene/scene_file.h"

namespace synopsis {

struct ExpandedLayoutReport {
  double energy_before = 0.0, energy_after = 0.0;    // the annealer's energy
  double overlap_before = 0.0, overlap_after = 0.0;  // overlap.total of the pictures, before and after
};

struct RenderJobResult {
  Clip clip;
  KeyPoseResult key_poses;              // every candidate (strobe: K + extra_poses)
  std::vector<PoseDecision> decisions;  // strobe: one per candidate; otherwise empty
  std::optional<ExpandedLayoutReport> layout;  // expanded only
  std::unique_ptr<Rig> rig;
  StrobeScene strobe;
  Frame frame;
  StrobeReport report;
};

// The key-pose options a scene asks for (the aspects come from the caller: they are analysis
// settings, not scene settings).
KeyPoseOptions key_pose_options(const SceneSpec& scene, const AspectOptions& aspects);

RenderJobResult run_render_job(const SceneSpec& scene, const AspectOptions& aspects);

}  // namespace synopsis
