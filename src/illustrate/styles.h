// styles.h — the style renderers run_render_job dispatches to (render_job.h describes what each
// style shows). Internal to the illustrate stage.
//
//   render_picture_page auto, plain, strobe, expanded, thumbnail: one picture of one clip
//                       (render_one_picture; also each view of the segments style, on its
//                       part of the clip)                                         one_picture.cpp
//   render_pose_panels  strip, rows, panels: one pose a panel                  panel_styles.cpp
//   render_segments     segments: one strobe a part of the clip, and a map    segments_style.cpp
#pragma once

#include <algorithm>
#include <atomic>
#include <cstdint>
#include <functional>
#include <optional>
#include <vector>

#include "illustrate/best_view.h"
#include "illustrate/layout_choice.h"
#include "illustrate/render_job.h"
#include "illustrate/style_plan.h"
#include "scene/material_file.h"

namespace synopsis {

// The final renders' pixels done, for a JobProgress: a style says how many it will render
// (expect) before it starts; probes are not counted.
class PixelTally {
 public:
  explicit PixelTally(const JobProgress& report) : report_(report) {}
  void expect(std::int64_t pixels) { total_ = std::max<std::int64_t>(1, pixels); }
  // A renderer's on_tile; empty when nobody listens.
  std::function<void(int)> on_tile() {
    if (!report_) return {};
    return [this](int pixels) {
      report_(std::min(1.0, static_cast<double>(done_ += pixels) / static_cast<double>(total_)));
    };
  }

 private:
  const JobProgress& report_;
  std::atomic<std::int64_t> done_{0};
  std::atomic<std::int64_t> total_{1};
};

// What every style needs besides the clip and its request.
struct StyleInputs {
  const Rig& rig;
  const MaterialLibrary& materials;
  const std::vector<TriangleMesh>& props;
  PixelTally& tally;
};

// What a style takes from the scene, translated once by run_render_job (style_request()): no
// style sees the SceneSpec itself.
struct StyleRequest {
  StrobeLook look;           // camera rule, lights, floor, background, props' colours, seed
  KeyPoseOptions selection;  // the scene's method and settings; each style sets its pose count
  bool trajectory = false;   // the direction cues asked for (cues.h)
  bool arrow = false;
  bool outline = true;  // the ink pass
  bool cues() const { return trajectory || arrow; }
};
StyleRequest style_request(const SceneSpec& scene, const AspectOptions& aspects);

// What a style gives back: run_render_job moves it into the RenderJobResult.
struct StyleResult {
  KeyPoseResult key_poses;                     // every candidate; segments: none
  std::vector<PoseDecision> decisions;         // strobe and thumbnail only
  std::optional<ExpandedLayoutReport> layout;  // expanded (or auto or thumbnail laid out) only
  std::optional<LayoutChoice> choice;          // auto and thumbnail only
  std::optional<BestViewReport> views;         // where the plan searched the view
  std::vector<ClipSegment> segments;           // segments only
  std::vector<PanelResult> panels;
  Page page;
  RenderStats stats;
};

struct OnePicture {
  KeyPoseResult key_poses;
  std::vector<PoseDecision> decisions;
  std::optional<ExpandedLayoutReport> layout;
  std::optional<LayoutChoice> choice;
  std::optional<BestViewReport> views;
  PanelResult panel;  // rect = the whole picture
  Frame frame;
  RenderStats stats;  // the picture's and its probe's
};

// One picture of `plan`'s size; its style one of auto, plain, strobe, expanded, thumbnail.
OnePicture render_one_picture(const StyleInputs& in, const Clip& clip, const StyleRequest& request,
                              const StylePlan& plan);
// render_one_picture as a page of one panel, with the cues asked for.
StyleResult render_picture_page(const StyleInputs& in, const Clip& clip, const StyleRequest& request,
                                const StylePlan& plan);

// The direction cues asked for (trajectory, arrow), over one picture's poses.
std::vector<PageMark> pose_cues(const Clip& clip, const PanelResult& panel, const StyleRequest& request);

StyleResult render_pose_panels(const StyleInputs& in, const Clip& clip, const StyleRequest& request,
                               const StylePlan& plan);
StyleResult render_segments(const StyleInputs& in, const Clip& clip, const StyleRequest& request,
                            const StylePlan& plan);

}  // namespace synopsis
