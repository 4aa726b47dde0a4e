// render_job.h — one render from a scene description: clip → key poses → rig → strobe picture.
//
// run_render_job reads what the scene names (the clip, the materials file, the rig map and its
// mesh, prop OBJs), picks the key poses with the scene's selection settings, poses the rig, builds
// the strobe (strobe.h), renders it and measures it. Nothing is written: the caller decides where
// the picture, the report and the meshes go, so a failure leaves no half-written output.
//
// Errors: InputError from any reader or stage (bad files, impossible requests).
#pragma once

#include <memory>

#include "aspects/aspects.h"
#include "illustrate/strobe.h"
#include "motion/clip.h"
#include "pipeline/key_poses.h"
#include "render/frame.h"
#include "rig/skinning.h"
#include "scene/scene_file.h"

namespace synopsis {

struct RenderJobResult {
  Clip clip;
  KeyPoseResult key_poses;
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
