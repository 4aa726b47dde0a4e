#include "illustrate/render_job.h"

#include <Eigen/Geometry>

#include "render/renderer.h"
#include "rig/mannequin.h"
#include "rig/obj_mesh.h"
#include "rig/obj_rig.h"
#include "scene/material_file.h"
#include "util/error.h"

namespace synopsis {

namespace {

constexpr double kPi = 3.14159265358979323846;

std::vector<TriangleMesh> load_props(const SceneSpec& scene) {
  std::vector<TriangleMesh> props;
  for (const PropSpec& p : scene.props) {
    TriangleMesh mesh = read_obj_mesh(p.obj);
    const Eigen::AngleAxisf turn(static_cast<float>(p.rotate * kPi / 180.0), scene.camera.up.cast<float>());
    for (Eigen::Vector3f& v : mesh.positions) v = turn * (static_cast<float>(p.scale) * v) + p.translate.cast<float>();
    for (Eigen::Vector3f& n : mesh.normals) n = turn * n;
    props.push_back(std::move(mesh));
  }
  return props;
}

}  // namespace

KeyPoseOptions key_pose_options(const SceneSpec& scene, const AspectOptions& aspects) {
  KeyPoseOptions o;
  o.method = parse_key_pose_method(scene.selection.method);
  o.aspects = aspects;
  o.embedding.dims = scene.selection.dims;
  o.selection.poses = scene.selection.poses;
  o.prior_frames = scene.selection.priors;
  o.delta_seconds = scene.selection.delta;
  o.gamma_seconds = scene.selection.gamma;
  return o;
}

RenderJobResult run_render_job(const SceneSpec& scene, const AspectOptions& aspects) {
  RenderJobResult r;
  LoadOptions load;
  load.scale = scene.scale;
  load.asf_path = scene.asf;
  r.clip = load_clip(scene.clip, load);
  const MaterialLibrary materials = scene.materials.empty() ? default_materials() : read_material_file(scene.materials);
  std::vector<TriangleMesh> props = load_props(scene);
  r.rig = std::make_unique<Rig>(scene.rig.kind == RigSpec::Kind::kObj ? bind_obj_mesh(scene.rig.mesh, r.clip.skeleton, {scene.rig.map})
                                                                      : make_mannequin(r.clip.skeleton));
  r.key_poses = find_key_poses(r.clip, key_pose_options(scene, aspects));
  r.strobe = build_strobe(r.clip, r.key_poses.poses, *r.rig, scene, materials, std::move(props));
  r.frame = render(r.strobe.world, r.strobe.camera, r.strobe.options);
  r.report = measure_strobe(r.strobe, r.frame);
  return r;
}

}  // namespace synopsis
