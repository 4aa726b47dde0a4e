#include <algorithm>
#include <cmath>

#include "illustrate/best_view.h"
#include "illustrate/cues.h"
#include "illustrate/expanded_layout.h"
#include "illustrate/layout_choice.h"
#include "illustrate/overlap.h"
#include "illustrate/styles.h"
#include "illustrate/tighten_layout.h"
#include "render/renderer.h"

namespace synopsis {

namespace {

// The silhouettes of every candidate from one cheap pass. The pass has a fixed width, so what is
// decided from it does not depend on the size of the final picture.
constexpr int kProbeWidth = 320;

// Laid-out poses keep this many probe pixels (1 % of its width) free between them: touching
// figures read as one crowd.
constexpr int kLayoutGap = 3;

// A picture fitted to its laid-out poses (StylePlan::fit_height) is this much wider, relative to
// its height, than their box, for the framing's margins to fall on the sides.
constexpr double kFitMargin = 0.92;

struct Probe {
  StrobeScene scene;
  Frame frame;
  std::vector<std::uint64_t> masks;  // the poses' bits only
};

PictureSettings probe_settings(const StylePlan& plan) {
  return {kProbeWidth,
          std::max(8, static_cast<int>(std::lround(static_cast<double>(plan.height) * kProbeWidth / plan.width))), 1,
          false};
}

Probe probe_pass(const StyleInputs& in, const Clip& clip, const std::vector<KeyPose>& poses, const StrobeLook& look,
                 const StylePlan& plan) {
  const PictureSettings probe = probe_settings(plan);
  Probe p;
  StrobeSetup setup;
  setup.props = in.props;
  p.scene = build_strobe(clip, poses, in.rig, look, probe, in.materials, std::move(setup));
  p.frame = render(p.scene.world, p.scene.camera, p.scene.options);
  p.masks = pose_masks(p.frame, static_cast<int>(poses.size()));
  return p;
}

std::vector<PoseDecision> compose(const Probe& p, int candidates, int requested, const CompositionOptions& c) {
  return compose_strobe(p.masks, p.frame.width, p.frame.height, candidates, requested, c);
}

// Whether time reads left to right: the least-squares slope of the first `poses` silhouettes'
// centres (x) against their frames is not negative.
bool in_time_order(const Probe& p, const std::vector<KeyPose>& poses) {
  std::vector<std::pair<double, double>> seen;  // (frame, silhouette centre x)
  for (size_t k = 0; k < poses.size(); ++k)
    if (const auto e = ellipse_of(p.masks, p.frame.width, p.frame.height, static_cast<int>(k)))
      seen.emplace_back(poses[k].frame, e->centre.x());
  if (seen.size() < 2) return true;
  double f_mean = 0.0, x_mean = 0.0;
  for (const auto& [f, x] : seen) f_mean += f, x_mean += x;
  f_mean /= static_cast<double>(seen.size()), x_mean /= static_cast<double>(seen.size());
  double slope = 0.0;
  for (const auto& [f, x] : seen) slope += (f - f_mean) * (x - x_mean);
  return slope >= 0.0;
}

// How much the first `poses` candidates would hide each other, all drawn where they stand.
double overlap_of(const Probe& p, int poses) {
  return measure_overlap(pose_masks(p.frame, poses), p.frame.width, p.frame.height, poses).total;
}

struct Expansion {
  std::vector<Eigen::Vector3f> shifts;  // one per pose, in the world
  double aspect = 16.0 / 9.0;           // width / height of the laid-out silhouettes' box
};

// Where the expanded layout moves each pose, and the annealer's energies: annealed on the
// ellipses, then tightened on the silhouettes (`limit`: their overlap allowed; `gap`: pixels
// kept free between them).
Expansion expand(const Probe& p, const std::vector<KeyPose>& poses, double limit, int gap,
                 ExpandedLayoutReport* report) {
  const std::vector<size_t> by_time = time_order(poses);
  std::vector<PoseEllipse> ellipses;
  std::vector<size_t> placed;  // rank index of each ellipse, in time order
  for (size_t i : by_time)
    if (auto e = ellipse_of(p.masks, p.frame.width, p.frame.height, static_cast<int>(i))) {
      ellipses.push_back(*e);
      placed.push_back(i);
    }
  Expansion out;
  out.shifts.assign(poses.size(), Eigen::Vector3f::Zero());
  const OverlapReport before = measure_overlap(p.masks, p.frame.width, p.frame.height, static_cast<int>(poses.size()));
  report->overlap_before = before.total;
  std::vector<double> x(placed.size(), 0.0);
  // The box of the silhouettes placed at offsets x, in probe pixels.
  const auto box_aspect = [&] {
    double x0 = 1e300, x1 = -1e300;
    int y0 = p.frame.height, y1 = 0;
    for (size_t k = 0; k < placed.size(); ++k) {
      const std::array<int, 4>& b = *before.silhouettes[placed[k]].bbox;
      x0 = std::min(x0, b[0] + x[k]), x1 = std::max(x1, b[2] + x[k]);
      y0 = std::min(y0, b[1]), y1 = std::max(y1, b[3]);
    }
    return placed.empty() ? out.aspect : (x1 - x0) / std::max(1, y1 - y0);
  };
  if (ellipses.size() < 2) {
    out.aspect = box_aspect();
    return out;
  }
  LayoutOptions options;
  options.horizontal_only = true;
  const LayoutResult layout = expand_layout(ellipses, options);
  report->energy_before = layout.energy_before;
  report->energy_after = layout.energy_after;
  std::vector<int> instances;
  for (size_t k = 0; k < placed.size(); ++k) {
    instances.push_back(static_cast<int>(placed[k]));
    x[k] = layout.offsets[k].x();
  }
  x = tighten_layout(p.masks, p.frame.width, p.frame.height, instances, x, limit, gap);
  out.aspect = box_aspect();
  const Camera& camera = p.scene.camera;
  const Eigen::Vector3f right = camera.right().normalized();
  for (size_t k = 0; k < placed.size(); ++k) {
    const TriangleMesh& mesh = p.scene.meshes[placed[k]];
    Eigen::Vector3f centre = Eigen::Vector3f::Zero();
    for (const Eigen::Vector3f& v : mesh.positions) centre += v;
    centre /= static_cast<float>(mesh.positions.size());
    const float depth = project(camera, centre, p.frame.width, p.frame.height).depth;
    out.shifts[placed[k]] = right * static_cast<float>(x[k]) * pixel_size(camera, depth, p.frame.height);
  }
  return out;
}

// Every candidate view of `poses`, measured on its silhouettes: posed and built once, each view
// only traced again (renderer.h keeps the tree between renders of one world).
BestViewReport try_views(const StyleInputs& in, const Clip& clip, const std::vector<KeyPose>& poses,
                         const StrobeLook& look, const StylePlan& plan, const std::vector<CameraSpec>& cameras,
                         RenderStats* stats) {
  // Half the probe's width: the views are compared with each other, not composed.
  PictureSettings settings = probe_settings(plan);
  settings.width = kProbeWidth / 2;
  settings.height = std::max(8, settings.height / 2);
  StrobeSetup setup;
  setup.props = in.props;
  Probe p;
  p.scene = build_strobe(clip, poses, in.rig, look, settings, in.materials, std::move(setup));
  const float aspect = static_cast<float>(settings.width) / static_cast<float>(settings.height);
  Renderer renderer;
  BestViewReport report;
  for (const CameraSpec& camera : cameras) {
    // Framed as build_strobe frames its automatic camera: every mesh, props included.
    const Camera view = frame_motion(strobe_framing(clip, poses, p.scene.meshes, camera, aspect)).camera;
    p.frame = renderer.render(p.scene.world, view, p.scene.options);
    *stats += p.frame.stats;
    p.masks = pose_masks(p.frame, static_cast<int>(poses.size()));
    report.trials.push_back({camera.azimuth, camera.elevation, camera.orthographic,
                             overlap_of(p, static_cast<int>(poses.size())), in_time_order(p, poses)});
  }
  report.chosen = choose_view(report.trials);
  return report;
}

}  // namespace

OnePicture render_one_picture(const StyleInputs& in, const Clip& clip, const StyleRequest& asked,
                              const StylePlan& plan) {
  OnePicture out;
  StyleRequest request = asked;  // its camera may become the best view
  KeyPoseOptions options = request.selection;
  options.selection.poses = plan.poses;
  const bool thumbnail = plan.style == Style::kThumbnail;
  const int requested = plan.poses;
  if (plan.composition.extra_poses > 0) {  // the extra candidates, as many as the clip and the picture allow
    const int frames = static_cast<int>(analysis_file_frames(clip.skeleton, clip.motion, options.aspects).size());
    const int room = std::min(frames, kMaxInstances - static_cast<int>(in.props.size())) - requested;
    options.selection.poses += std::clamp(room, 0, plan.composition.extra_poses);
  }
  out.key_poses = find_key_poses(clip, options);
  std::vector<KeyPose>& candidates = out.key_poses.poses;
  std::vector<KeyPose> shown = candidates;
  if (plan.best_view && requested >= 2) {
    const std::vector<KeyPose> shown_asked(candidates.begin(), candidates.begin() + requested);
    const std::vector<CameraSpec> cameras = view_candidates(request.look.camera);
    out.views = try_views(in, clip, shown_asked, request.look, plan, cameras, &out.stats);
    request.look.camera = cameras[static_cast<size_t>(out.views->chosen)];
  }
  StrobeSetup setup;
  setup.props = in.props;
  int height = plan.height;
  // The strobe's composition, which auto and the thumbnail also judge the layout by.
  const bool composes = plan.style == Style::kAuto || plan.style == Style::kStrobe || thumbnail;
  if (composes) {
    const Probe p = probe_pass(in, clip, candidates, request.look, plan);
    out.stats += p.frame.stats;
    out.decisions = compose(p, static_cast<int>(candidates.size()), requested, plan.composition);
    if (plan.style != Style::kStrobe) out.choice = choose_layout(out.decisions, requested, overlap_of(p, requested));
  }
  const bool laid_out = plan.style == Style::kExpanded || (out.choice && out.choice->laid_out);
  if (composes && !laid_out) {
    shown.clear();
    for (PoseDecision& d : out.decisions) {
      // A thumbnail keeps only rank 1 opaque: the rest are its low-contrast ghosts (Figure 13).
      if (thumbnail && d.candidate > 0 && d.state == PoseState::kOpaque) d.state = PoseState::kGhost;
      if (d.state == PoseState::kLeftOut) continue;
      shown.push_back(candidates[static_cast<size_t>(d.candidate)]);
      setup.opaque.push_back(d.state == PoseState::kOpaque);
    }
  }
  if (laid_out) {  // the K poses (rankings nest: the first K candidates), moved apart
    candidates.resize(static_cast<size_t>(requested));
    out.decisions.clear();
    shown = candidates;
    ExpandedLayoutReport layout;
    const Probe p = probe_pass(in, clip, candidates, request.look, plan);
    out.stats += p.frame.stats;
    // Apart, not overlapping: the layout exists so that every pose reads on its own.
    Expansion e = expand(p, candidates, 0.0, kLayoutGap, &layout);
    setup.shifts = std::move(e.shifts);
    if (plan.fit_height) {  // a wide row of poses gets a wide picture, not small figures
      height =
          std::clamp(static_cast<int>(std::lround(plan.width / (e.aspect * kFitMargin))), plan.width / 4, plan.height);
      in.tally.expect(static_cast<std::int64_t>(plan.width) * height);
    }
    out.layout = layout;
    if (thumbnail) {  // still rank 1 and its ghosts, now side by side
      setup.opaque.assign(shown.size(), false);
      setup.opaque[0] = true;
    }
  }
  if (request.cues()) {  // the cue's path is framed too: the clip's, or through the moved poses
    int first = shown.front().frame, last = first;
    for (const KeyPose& p : shown) first = std::min(first, p.frame), last = std::max(last, p.frame);
    const std::vector<Eigen::Vector3f> path = floor_path(clip, first, last, 0.0f);
    if (setup.shifts.empty()) setup.track = path;
    else
      for (size_t i = 0; i < shown.size(); ++i)
        setup.track.push_back(path[static_cast<size_t>(shown[i].frame - first)] + setup.shifts[i]);
  }
  const PictureSettings settings{plan.width, height, plan.spp, request.outline};
  RenderedStrobe picture =
      render_strobe(clip, shown, in.rig, request.look, settings, in.materials, std::move(setup), in.tally.on_tile());
  out.stats += picture.frame.stats;
  if (out.layout) out.layout->overlap_after = picture.report.total_overlap;
  out.panel.rect = {0, 0, picture.frame.width, picture.frame.height};
  out.panel.scene = std::move(picture.scene);
  out.panel.report = std::move(picture.report);
  out.frame = std::move(picture.frame);
  return out;
}

std::vector<PageMark> pose_cues(const Clip& clip, const PanelResult& panel, const StyleRequest& request) {
  const StrobeScene& s = panel.scene;
  const std::span<const TriangleMesh> meshes(s.meshes.data(), s.poses.size());
  const float floor = s.world.floor.height;
  const std::vector<size_t> by_time = time_order(s.poses);
  PathStyle style;
  style.line = request.trajectory;
  style.arrow = request.arrow;
  const int first = s.poses[by_time.front()].frame;
  const std::vector<Eigen::Vector3f> span = floor_path(clip, first, s.poses[by_time.back()].frame, floor);
  for (size_t i : by_time) {
    Eigen::Vector3f root = span[static_cast<size_t>(s.poses[i].frame - first)];
    if (!s.shifts.empty()) root += s.shifts[i];
    style.dots.push_back(root);
  }
  // Moved poses (the expanded layout) no longer stand on the clip's path: the cue then runs
  // through where they stand, in time order.
  const std::vector<Eigen::Vector3f> path = s.shifts.empty() ? span : style.dots;
  return path_marks(path, track_lead(s.camera, meshes), s.camera, panel.rect, style);
}

StyleResult render_picture_page(const StyleInputs& in, const Clip& clip, const StyleRequest& request,
                                const StylePlan& plan) {
  in.tally.expect(static_cast<std::int64_t>(plan.width) * plan.height);
  OnePicture one = render_one_picture(in, clip, request, plan);
  StyleResult out;
  out.key_poses = std::move(one.key_poses);
  out.decisions = std::move(one.decisions);
  out.layout = one.layout;
  out.choice = one.choice;
  out.views = std::move(one.views);
  out.stats = one.stats;
  out.page.width = one.frame.width;
  out.page.height = one.frame.height;
  out.page.background = plan.background;
  out.page.alpha = request.look.alpha;
  if (request.cues()) out.page.marks = pose_cues(clip, one.panel, request);
  out.page.panels.push_back({one.panel.rect, std::move(one.frame)});
  out.panels.push_back(std::move(one.panel));
  return out;
}

}  // namespace synopsis
