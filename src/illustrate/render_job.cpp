#include "illustrate/render_job.h"

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>

#include "illustrate/expanded_layout.h"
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

// The silhouettes of every candidate from one cheap pass, and the composition's verdicts. The
// pass has a fixed width, so the verdicts do not depend on the size of the final picture.
constexpr int kProbeWidth = 320;

struct Probe {
  StrobeScene scene;
  Frame frame;
  std::vector<std::uint64_t> masks;  // the poses' bits only
};

Probe probe_pass(const RenderJobResult& r, const SceneSpec& scene, const MaterialLibrary& materials,
                 const std::vector<TriangleMesh>& props) {
  SceneSpec probe = scene;
  probe.image.width = kProbeWidth;
  probe.image.height = std::max(8, static_cast<int>(std::lround(static_cast<double>(scene.image.height) * probe.image.width /
                                                                scene.image.width)));
  probe.image.spp = 1;
  probe.outline = false;
  Probe p;
  p.scene = build_strobe(r.clip, r.key_poses.poses, *r.rig, probe, materials, props);
  p.frame = render(p.scene.world, p.scene.camera, p.scene.options);
  p.masks = pose_masks(p.frame, static_cast<int>(r.key_poses.poses.size()));
  return p;
}

std::vector<PoseDecision> compose(const RenderJobResult& r, const SceneSpec& scene, const MaterialLibrary& materials,
                                  const std::vector<TriangleMesh>& props, int requested) {
  const Probe p = probe_pass(r, scene, materials, props);
  const int k = static_cast<int>(r.key_poses.poses.size());
  CompositionOptions c;
  c.opaque_overlap = scene.opaque_overlap;
  c.hide_limit = scene.hide_limit;
  c.extra_poses = scene.extra_poses;
  return compose_strobe(p.masks, p.frame.width, p.frame.height, k, requested, c);
}

// Where the expanded layout moves each pose, in the world, and the annealer's energies.
std::vector<Eigen::Vector3f> expand(const RenderJobResult& r, const SceneSpec& scene, const MaterialLibrary& materials,
                                    const std::vector<TriangleMesh>& props, ExpandedLayoutReport* report) {
  const Probe p = probe_pass(r, scene, materials, props);
  const std::vector<KeyPose>& poses = r.key_poses.poses;
  std::vector<size_t> by_time(poses.size());
  for (size_t i = 0; i < by_time.size(); ++i) by_time[i] = i;
  std::stable_sort(by_time.begin(), by_time.end(), [&](size_t a, size_t b) { return poses[a].frame < poses[b].frame; });
  std::vector<PoseEllipse> ellipses;
  std::vector<size_t> placed;  // rank index of each ellipse, in time order
  for (size_t i : by_time)
    if (auto e = ellipse_of(p.masks, p.frame.width, p.frame.height, static_cast<int>(i))) {
      ellipses.push_back(*e);
      placed.push_back(i);
    }
  std::vector<Eigen::Vector3f> shifts(poses.size(), Eigen::Vector3f::Zero());
  report->overlap_before = measure_overlap(p.masks, p.frame.width, p.frame.height, static_cast<int>(poses.size())).total;
  if (ellipses.size() < 2) return shifts;
  LayoutOptions options;
  options.horizontal_only = true;
  const LayoutResult layout = expand_layout(ellipses, options);
  report->energy_before = layout.energy_before;
  report->energy_after = layout.energy_after;
  const Camera& camera = p.scene.camera;
  const Eigen::Vector3f right = camera.right().normalized();
  for (size_t k = 0; k < placed.size(); ++k) {
    const TriangleMesh& mesh = p.scene.meshes[placed[k]];
    Eigen::Vector3f centre = Eigen::Vector3f::Zero();
    for (const Eigen::Vector3f& v : mesh.positions) centre += v;
    centre /= static_cast<float>(mesh.positions.size());
    const float depth = project(camera, centre, p.frame.width, p.frame.height).depth;
    const float pixel = camera.projection == Camera::Projection::kOrthographic
                            ? camera.view_height / static_cast<float>(p.frame.height)
                            : 2.0f * depth * std::tan(camera.vertical_fov * 0.5f * static_cast<float>(kPi / 180.0)) /
                                  static_cast<float>(p.frame.height);
    shifts[placed[k]] = right * static_cast<float>(layout.offsets[k].x()) * pixel;
  }
  return shifts;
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
  KeyPoseOptions options = key_pose_options(scene, aspects);
  const int requested = options.selection.poses;
  const bool strobe = scene.style == "strobe";
  if (strobe) {  // the extra candidates, as many as the clip and the picture allow
    const int frames = static_cast<int>(analysis_file_frames(r.clip.skeleton, r.clip.motion, aspects).size());
    const int room = std::min(frames, kMaxInstances - static_cast<int>(props.size())) - requested;
    options.selection.poses += std::clamp(room, 0, scene.extra_poses);
  }
  r.key_poses = find_key_poses(r.clip, options);
  std::vector<KeyPose> shown = r.key_poses.poses;
  std::vector<bool> opaque(shown.size(), false);
  if (strobe) {
    r.decisions = compose(r, scene, materials, props, requested);
    shown.clear();
    opaque.clear();
    for (const PoseDecision& d : r.decisions)
      if (d.state != PoseState::kLeftOut) {
        shown.push_back(r.key_poses.poses[static_cast<size_t>(d.candidate)]);
        opaque.push_back(d.state == PoseState::kOpaque);
      }
  }
  std::vector<Eigen::Vector3f> shifts;
  if (scene.style == "expanded") {
    ExpandedLayoutReport layout;
    shifts = expand(r, scene, materials, props, &layout);
    r.layout = layout;
  }
  r.strobe = build_strobe(r.clip, shown, *r.rig, scene, materials, std::move(props), shifts);
  for (size_t i = 0; i < opaque.size(); ++i)
    if (opaque[i]) r.strobe.world.instances[i].opacity = 1.0f;
  r.frame = render(r.strobe.world, r.strobe.camera, r.strobe.options);
  r.report = measure_strobe(r.strobe, r.frame);
  if (r.layout) r.layout->overlap_after = r.report.total_overlap;
  return r;
}

}  // namespace synopsis
