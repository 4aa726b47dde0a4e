// strip, rows and panels: one pose a panel, every panel the same view and scale (panel_camera.h).
#include <algorithm>
#include <map>
#include <set>
#include <tuple>

#include "illustrate/cues.h"
#include "illustrate/feature_panel.h"
#include "illustrate/page_text.h"
#include "illustrate/panel_camera.h"
#include "illustrate/styles.h"
#include "scene/layout_file.h"
#include "util/error.h"

namespace synopsis {

namespace {

// For each panel of the template, the pose it shows: an index into `by_time`, or -1 for a panel
// left empty. Rows: row r shows the poses ranked within rows[r], each in its column.
std::vector<int> pose_of_panel(const StylePlan& plan, const std::vector<KeyPose>& by_time) {
  std::vector<int> panels;
  const int n = static_cast<int>(by_time.size());
  if (plan.style != Style::kRows) {
    for (int t = 0; t < n; ++t) panels.push_back(t);
    return panels;
  }
  for (const int count : plan.rows)
    for (int t = 0; t < n; ++t) panels.push_back(by_time[static_cast<size_t>(t)].rank <= count ? t : -1);
  return panels;
}

PageRect page_rect(const PixelRect& r) { return {r.x, r.y, r.width, r.height}; }

}  // namespace

StyleResult render_pose_panels(const StyleInputs& in, const Clip& clip, const StyleRequest& request,
                               const StylePlan& plan) {
  StyleResult out;
  SYNOPSIS_CHECK(plan.layout.has_value());
  const PageTemplate& layout = *plan.layout;
  PagePlacement placement = place_page(layout, plan.width, plan.height);
  if (plan.style != Style::kPanels) {  // rounding each edge can leave a panel a pixel narrower: one size for all
    int w = placement.panels.front().image.width, h = placement.panels.front().image.height;
    for (const PanelPlace& place : placement.panels)
      w = std::min(w, place.image.width), h = std::min(h, place.image.height);
    for (PanelPlace& place : placement.panels) place.image.width = w, place.image.height = h;
  }

  KeyPoseOptions selection = request.selection;
  selection.selection.poses = plan.poses;
  // A page with a feature panel takes its poses from a longer ranking, so that rank 1 lands there
  // (not with priors: they are shown whatever side of rank 1 they fall on).
  const std::optional<int> feature =
      plan.style == Style::kPanels && selection.prior_frames.empty() ? feature_panel(placement) : std::nullopt;
  if (feature) {
    const int frames = static_cast<int>(analysis_file_frames(clip.skeleton, clip.motion, selection.aspects).size());
    selection.selection.poses = std::max(plan.poses, std::min(frames, 3 * plan.poses));
  }
  out.key_poses = find_key_poses(clip, selection);
  if (feature) out.key_poses.poses = poses_around(out.key_poses.poses, plan.poses, *feature);
  std::vector<KeyPose> by_time = out.key_poses.poses;
  std::stable_sort(by_time.begin(), by_time.end(),
                   [](const KeyPose& a, const KeyPose& b) { return a.frame < b.frame; });
  const std::vector<int> shows = pose_of_panel(plan, by_time);
  std::vector<int> frames;
  for (const KeyPose& k : by_time) frames.push_back(k.frame);
  const std::vector<TriangleMesh> meshes = pose_frames(in.rig, clip.skeleton, clip.motion, frames);
  const float floor = strobe_floor_height(clip, by_time, meshes);
  const std::vector<Eigen::Vector3f> path = floor_path(clip, frames.front(), frames.back(), floor);
  std::vector<Eigen::Vector3f> dots;  // under each pose, for a cue
  if (request.cues())
    for (const int f : frames) dots.push_back(path[static_cast<size_t>(f - frames.front())]);

  out.page.width = plan.width;
  out.page.height = plan.height;
  out.page.background = layout.page.background;
  out.page.alpha = request.look.alpha;
  add_title(layout, placement, clip.path, style_name(plan.style), &out.page);
  std::set<std::tuple<int, int, int>> renders;  // (pose, width, height): what will be rendered
  std::int64_t pixels = 0;
  for (size_t k = 0; k < placement.panels.size(); ++k)
    if (const int t = shows[k];
        t >= 0 && renders.emplace(t, placement.panels[k].image.width, placement.panels[k].image.height).second)
      pixels += static_cast<std::int64_t>(placement.panels[k].image.width) * placement.panels[k].image.height;
  in.tally.expect(pixels);
  std::map<std::pair<int, int>, std::vector<Camera>> cameras;  // by panel size
  std::map<std::tuple<int, int, int>, size_t> rendered;        // (pose, width, height) -> panel
  for (size_t k = 0; k < placement.panels.size(); ++k) {
    const int t = shows[k];
    if (t < 0) continue;
    const PanelPlace& place = placement.panels[k];
    const PageRect rect = page_rect(place.image);
    std::vector<Camera>& shot = cameras[{rect.width, rect.height}];
    if (shot.empty())
      shot = panel_cameras(clip, by_time, meshes, request.look.camera,
                           static_cast<float>(rect.width) / static_cast<float>(rect.height), dots);
    PanelResult panel;
    panel.rect = rect;
    Frame frame;
    const auto key = std::make_tuple(t, rect.width, rect.height);
    if (auto done = rendered.find(key); done != rendered.end()) {  // rows show a pose once a row
      const PanelResult& same = out.panels[done->second];
      panel.report = same.report;
      panel.scene.poses = same.scene.poses;
      panel.scene.camera = same.scene.camera;
      frame = out.page.panels[done->second].frame;
    } else {
      const PictureSettings one{rect.width, rect.height, plan.spp, request.outline};
      StrobeSetup setup;
      setup.props = in.props;
      setup.camera = shot[static_cast<size_t>(t)];
      setup.floor_height = floor;
      setup.solid = true;
      RenderedStrobe picture = render_strobe(clip, {by_time[static_cast<size_t>(t)]}, in.rig, request.look, one,
                                             in.materials, std::move(setup), in.tally.on_tile());
      out.stats += picture.frame.stats;
      rendered[key] = out.panels.size();
      panel.scene = std::move(picture.scene);
      panel.report = std::move(picture.report);
      frame = std::move(picture.frame);
    }
    PagePanel page_panel{rect, std::move(frame), layout.border.width, layout.border.colour};
    out.page.panels.push_back(std::move(page_panel));
    if (request.cues()) {
      PathStyle style;
      style.line = true;
      style.arrow = request.arrow;
      style.dots = {path[static_cast<size_t>(frames[static_cast<size_t>(t)] - frames.front())]};
      const std::vector<PageMark> cues =
          path_marks(path, track_lead(shot[static_cast<size_t>(t)], meshes), shot[static_cast<size_t>(t)], rect, style);
      out.page.marks.insert(out.page.marks.end(), cues.begin(), cues.end());
    }
    const KeyPose& pose = by_time[static_cast<size_t>(t)];
    add_caption(place,
                {clip.path, pose.frame, pose.time, pose.rank, static_cast<int>(k) + 1,
                 static_cast<int>(placement.panels.size()), style_name(plan.style)},
                layout.caption, &out.page);
    out.panels.push_back(std::move(panel));
  }
  return out;
}

}  // namespace synopsis
