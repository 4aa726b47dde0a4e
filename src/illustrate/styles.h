// styles.h — the style renderers run_render_job dispatches to (render_job.h describes what each
// style shows). Internal to the illustrate stage.
//
//   render_one_picture  plain, strobe, expanded, thumbnail: one picture of one clip (also each
//                       view of the segments style, on its part of the clip)   one_picture.cpp
//   render_pose_panels  strip, rows, panels: one pose a panel                  panel_styles.cpp
//   render_segments     segments: one strobe a part of the clip, and a map    segments_style.cpp
#pragma once

#include <algorithm>
#include <atomic>
#include <cstdint>
#include <functional>
#include <optional>
#include <vector>

#include "illustrate/render_job.h"
#include "illustrate/style_plan.h"
#include "scene/material_file.h"

namespace synopsis {

// What every style needs besides the clip and the scene.
// The final renders' pixels done, for a JobProgress: a style says how many it will render
// (expect) before it starts; probes are not counted.
class PixelTally {
 public:
  explicit PixelTally(const JobProgress& report) : report_(report) {}
  void expect(std::int64_t pixels) { total_ = std::max<std::int64_t>(1, pixels); }
  // A renderer's on_tile; empty when nobody listens.
  std::function<void(int)> on_tile() {
    if (!report_) return {};
    return [this](int pixels) { report_(std::min(1.0, static_cast<double>(done_ += pixels) / static_cast<double>(total_))); };
  }

 private:
  const JobProgress& report_;
  std::atomic<std::int64_t> done_{0};
  std::atomic<std::int64_t> total_{1};
};

struct StyleInputs {
  const Rig& rig;
  const MaterialLibrary& materials;
  const std::vector<TriangleMesh>& props;
  const AspectOptions& aspects;
  PixelTally& tally;
};

struct OnePicture {
  KeyPoseResult key_poses;
  std::vector<PoseDecision> decisions;
  std::optional<ExpandedLayoutReport> layout;
  PanelResult panel;  // rect = the whole picture
  Frame frame;
  RenderStats stats;  // the picture's and its probe's
};

// One picture of `plan`'s size; its style one of plain, strobe, expanded, thumbnail.
OnePicture render_one_picture(const StyleInputs& in, const Clip& clip, const SceneSpec& scene, const StylePlan& plan);

// The direction cues the scene asks for (trajectory, arrow), over one picture's poses.
std::vector<PageMark> pose_cues(const Clip& clip, const PanelResult& panel, const SceneSpec& scene);

// Fill r->page, r->panels, r->stats (and r->key_poses / r->segments); r->clip and r->scene are set.
void render_pose_panels(const StyleInputs& in, const StylePlan& plan, RenderJobResult* r);
void render_segments(const StyleInputs& in, const StylePlan& plan, RenderJobResult* r);

}  // namespace synopsis
