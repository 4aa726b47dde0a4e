#include "illustrate/render_job.h"

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>

#include "illustrate/styles.h"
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

// The page's report: every panel's poses, moved to page pixels, and their overlaps.
StrobeReport page_report(const Page& page, const std::vector<PanelResult>& panels) {
  StrobeReport r;
  r.width = page.width;
  r.height = page.height;
  for (size_t k = 0; k < panels.size(); ++k) {
    const PageRect& at = panels[k].rect;
    for (PoseReport p : panels[k].report.poses) {
      p.panel = static_cast<int>(k);
      if (p.bbox) *p.bbox = {(*p.bbox)[0] + at.x, (*p.bbox)[1] + at.y, (*p.bbox)[2] + at.x, (*p.bbox)[3] + at.y};
      if (p.ellipse) p.ellipse->centre += Eigen::Vector2d(at.x, at.y);
      r.poses.push_back(p);
    }
    r.total_overlap += panels[k].report.total_overlap;
    r.pairs.insert(r.pairs.end(), panels[k].report.pairs.begin(), panels[k].report.pairs.end());
  }
  return r;
}

// Everything after the clip: `r` holds the scene, its plan and the clip.
void render_loaded(RenderJobResult& r, const AspectOptions& aspects, const JobProgress& progress) {
  const SceneSpec& spec = r.scene;
  const MaterialLibrary materials = spec.materials.empty() ? default_materials() : read_material_file(spec.materials);
  const std::vector<TriangleMesh> props = load_props(spec);
  r.rig = std::make_unique<Rig>(spec.rig.kind == RigSpec::Kind::kObj
                                    ? bind_obj_mesh(spec.rig.mesh, r.clip.skeleton, {spec.rig.map})
                                    : make_mannequin(r.clip.skeleton));
  PixelTally tally(progress);
  const StyleInputs in{*r.rig, materials, props, tally};
  const StyleRequest request = style_request(spec, aspects);
  StyleResult out;
  switch (r.plan.style) {
    case Style::kStrip:
    case Style::kRows:
    case Style::kPanels: out = render_pose_panels(in, r.clip, request, r.plan); break;
    case Style::kSegments: out = render_segments(in, r.clip, request, r.plan); break;
    case Style::kAuto:
    case Style::kStrobe:
    case Style::kPlain:
    case Style::kExpanded:
    case Style::kThumbnail: out = render_picture_page(in, r.clip, request, r.plan); break;
  }
  r.key_poses = std::move(out.key_poses);
  r.decisions = std::move(out.decisions);
  r.layout = out.layout;
  r.choice = out.choice;
  r.views = std::move(out.views);
  r.segments = std::move(out.segments);
  r.panels = std::move(out.panels);
  r.page = std::move(out.page);
  r.stats = out.stats;
  r.report = page_report(r.page, r.panels);
}

}  // namespace

KeyPoseOptions key_pose_options(const SceneSpec& scene, const AspectOptions& aspects, int poses) {
  KeyPoseOptions o;
  o.method = parse_key_pose_method(scene.selection.method);
  o.aspects = aspects;
  o.embedding.dims = scene.selection.dims;
  o.selection.poses = poses;
  o.prior_frames = scene.selection.priors;
  o.delta_seconds = scene.selection.delta;
  o.gamma_seconds = scene.selection.gamma;
  return o;
}

StyleRequest style_request(const SceneSpec& scene, const AspectOptions& aspects) {
  StyleRequest r;
  r.look = strobe_look(scene);
  r.selection = key_pose_options(scene, aspects, 0);
  r.trajectory = scene.trajectory;
  r.arrow = scene.arrow;
  r.outline = scene.outline;
  return r;
}

RenderJobResult run_render_job(const SceneSpec& spec, const AspectOptions& aspects, const JobProgress& progress) {
  RenderJobResult r;
  r.scene = spec;
  r.plan = plan_style(spec);  // before anything is read: a refused request costs nothing
  LoadOptions load;
  load.scale = spec.scale;
  load.asf_path = spec.asf;
  load.up = up_axis_named(spec.up);
  r.clip = load_clip(spec.clip, load);
  render_loaded(r, aspects, progress);
  return r;
}

RenderJobResult run_render_job(const SceneSpec& spec, Clip clip, const AspectOptions& aspects,
                               const JobProgress& progress) {
  RenderJobResult r;
  r.scene = spec;
  r.plan = plan_style(spec);
  r.clip = std::move(clip);
  render_loaded(r, aspects, progress);
  return r;
}

}  // namespace synopsis
