// segments: a long clip with a winding path as several views (Figure 8), related by numbered
// markers and a map of the whole path.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>

#include "illustrate/cues.h"
#include "illustrate/page_text.h"
#include "illustrate/styles.h"
#include "pipeline/key_poses.h"
#include "scene/layout_file.h"
#include "util/error.h"

namespace synopsis {

namespace {

std::string seconds(double t) {
  char s[32];
  std::snprintf(s, sizeof s, "%.1f", t);
  return s;
}

// The panels: one per segment and, for two or more, the map, in a grid of landscape panels (two
// columns up to four panels, then three). A clip that does not wind is one view alone: a map of
// one part relates nothing.
PageTemplate segments_layout(int segments) {
  const int panels = segments > 1 ? segments + 1 : 1;
  const int columns = panels <= 2 ? panels : panels <= 4 ? 2 : 3;
  const int rows = (panels + columns - 1) / columns;
  PageTemplate layout = grid_template(rows, columns);
  layout.panels.resize(static_cast<size_t>(panels));
  layout.page.margin = kPageMargin;
  return layout;
}

// Frame ids and report frames of a view rendered from its part of the clip, back in the file's
// frames.
void to_file_frames(int first, double frame_time, PanelResult* panel, Frame* frame) {
  for (KeyPose& p : panel->scene.poses) p.frame += first, p.time = p.frame * frame_time;
  for (PoseReport& p : panel->report.poses) p.frame += first, p.time = p.frame * frame_time;
  for (int& id : frame->id)
    if (id >= 0) id += first;
}

}  // namespace

StyleResult render_segments(const StyleInputs& in, const Clip& clip, const StyleRequest& request,
                            const StylePlan& plan) {
  StyleResult out;
  // Each view takes the priors in its part; one in no part would be dropped, so it is refused.
  check_prior_frames(clip, request.selection.prior_frames);
  SegmentationOptions options;
  options.max_segments = plan.max_segments;
  out.segments = segment_clip(clip, options);
  const int count = static_cast<int>(out.segments.size());
  PageTemplate layout = scaled_template(segments_layout(count), plan.page_scale);
  const double dt = clip.motion.frame_time;
  for (int s = 0; s < count; ++s) {
    const ClipSegment& seg = out.segments[static_cast<size_t>(s)];
    layout.panels[static_cast<size_t>(s)].caption = (count > 1 ? std::to_string(s + 1) + ": " : std::string()) +
                                                    seconds(seg.first * dt) + "\u2013" + seconds((seg.last + 1) * dt) +
                                                    " s";
  }
  if (count > 1) layout.panels.back().caption = "the path from above";
  const PagePlacement placement = place_page(layout, plan.width, plan.height);
  out.page.width = plan.width;
  out.page.height = plan.height;
  out.page.background = plan.background;
  out.page.alpha = request.look.alpha;

  std::int64_t pixels = 0;
  for (int s = 0; s < count; ++s)
    pixels += static_cast<std::int64_t>(placement.panels[static_cast<size_t>(s)].image.width) *
              placement.panels[static_cast<size_t>(s)].image.height;
  in.tally.expect(pixels);
  std::vector<Eigen::Vector3f> whole;
  std::vector<size_t> starts;
  for (int s = 0; s < count; ++s) {
    const ClipSegment& seg = out.segments[static_cast<size_t>(s)];
    const PanelPlace& place = placement.panels[static_cast<size_t>(s)];
    const PageRect rect{place.image.x, place.image.y, place.image.width, place.image.height};
    const Clip part = sub_clip(clip, seg.first, seg.last);
    StyleRequest view = request;
    view.trajectory = true;  // frames the path drawn below
    view.selection.prior_frames.clear();
    for (int f : request.selection.prior_frames)
      if (f >= seg.first && f <= seg.last) view.selection.prior_frames.push_back(f - seg.first);
    StylePlan view_plan = plan;  // each view as auto draws it: a strobe, or laid out where the part stays put
    view_plan.style = Style::kAuto;
    view_plan.poses = std::min(plan.poses, part.motion.frame_count);
    if (view.selection.prior_frames.size() > static_cast<size_t>(view_plan.poses)) {
      throw InputError("segments: part " + std::to_string(s + 1) + " (frames " + std::to_string(seg.first) + ".." +
                       std::to_string(seg.last) + ") has " +
                       counted(static_cast<long>(view.selection.prior_frames.size()), "prior frame") +
                       " (--prior) but shows " + counted(view_plan.poses, "pose") + ": give at most " +
                       counted(view_plan.poses, "prior frame") + " a part, or more poses (--poses)");
    }
    view_plan.width = rect.width;
    view_plan.height = rect.height;
    OnePicture one = render_one_picture(in, part, view, view_plan);
    out.stats += one.stats;
    one.panel.rect = rect;

    // The part's path in front of its figures: its number at the start, the next one's at the
    // end, an arrowhead the way it goes.
    const StrobeScene& shown = one.panel.scene;
    const float floor = shown.world.floor.height;
    const std::vector<Eigen::Vector3f> full = floor_path(part, 0, part.motion.frame_count - 1, floor);
    starts.push_back(whole.size());
    whole.insert(whole.end(), full.begin(), full.end());
    // The view frames its poses, not the whole part: its path runs from the first shown pose to
    // the last (the map has the rest).
    int first = part.motion.frame_count, last = 0;
    for (const KeyPose& p : shown.poses) first = std::min(first, p.frame), last = std::max(last, p.frame);
    std::vector<Eigen::Vector3f> path(full.begin() + first, full.begin() + last + 1);
    PathStyle style;
    style.colour = segment_colour(s);
    if (count > 1) style.start_label = std::to_string(s + 1);
    if (s + 1 < count) {
      style.end_label = std::to_string(s + 2);
      style.end_colour = segment_colour(s + 1);
    }
    for (const size_t i : time_order(shown.poses))
      style.dots.push_back(full[static_cast<size_t>(shown.poses[i].frame)] +
                           (shown.shifts.empty() ? Eigen::Vector3f::Zero() : shown.shifts[i]));
    if (!shown.shifts.empty()) path = style.dots;  // laid out: the path runs through where they stand
    const std::vector<PageMark> cues = path_marks(
        path, track_lead(shown.camera, std::span<const TriangleMesh>(shown.meshes.data(), shown.poses.size())),
        shown.camera, rect, style);
    out.page.marks.insert(out.page.marks.end(), cues.begin(), cues.end());

    to_file_frames(seg.first, dt, &one.panel, &one.frame);
    out.page.panels.push_back({rect, std::move(one.frame), layout.border.width, layout.border.colour});
    add_caption(place, {}, layout.caption, &out.page);
    out.panels.push_back(std::move(one.panel));
  }
  if (count < 2) return out;

  const PanelPlace& map = placement.panels.back();
  const PageRect rect{map.image.x, map.image.y, map.image.width, map.image.height};
  // At least two body heights across: a path that barely moves is not blown up into a scribble.
  float low = std::numeric_limits<float>::infinity(), high = -low;
  for (const Eigen::Vector3f& v : out.panels.front().scene.meshes.front().positions)
    low = std::min(low, v.y()), high = std::max(high, v.y());
  const std::vector<PageMark> marks = overview_marks(whole, starts, rect, 2.0f * (high - low));
  out.page.marks.insert(out.page.marks.end(), marks.begin(), marks.end());
  PageMark frame;
  frame.kind = PageMark::Kind::kLine;
  frame.points = {{rect.x, rect.y},
                  {rect.x + rect.width, rect.y},
                  {rect.x + rect.width, rect.y + rect.height},
                  {rect.x, rect.y + rect.height},
                  {rect.x, rect.y}};
  frame.width = layout.border.width;
  frame.colour = layout.border.colour;
  out.page.marks.push_back(frame);
  add_caption(map, {}, layout.caption, &out.page);
  return out;
}

}  // namespace synopsis
