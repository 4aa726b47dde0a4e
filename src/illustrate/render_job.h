// render_job.h — one render from a scene description: clip → key poses → rig → strobe picture.
//
// run_render_job reads what the scene names (the clip, the materials file, the rig map and its
// mesh, prop OBJs), picks the key poses with the scene's selection settings, poses the rig, builds
// the strobe (strobe.h), renders it and measures it. Nothing is written: the caller decides where
// the picture, the report and the meshes go, so a failure leaves no half-written output.
//
// Styles (style_plan.h decides each one's pose count, size, samples and settings, and refuses
// what a style would not honour, before anything is read or rendered):
//   auto      the default: the strobe's composition is worked out, and the picture is that strobe
//             if it shows the poses, else the expanded layout of the K poses (layout_choice.h
//             has the rule; `choice` says which and why, with the figures).
//   plain     the K ranked poses as they are, each with its rank's material.
//   strobe    digital strobing (composition.h): the ranking is extended by extra_poses
//             candidates (the first K of it are the K-pose answer: rankings nest), all candidates
//             are rendered once at low resolution (320 pixels wide whatever the final size, so
//             the verdicts do not change with it; one sample, no ink) for their silhouettes, the
//             composition keeps, drops or ghosts each, and the kept poses are framed anew and
//             rendered: opaque ones at full opacity in their rank's colour, ghosts with their
//             rank's material.
//   expanded  the spatially expanded layout (expanded_layout.h): the K poses' silhouettes from
//             the same kind of pass give their ellipses; annealing (horizontal moves only, time
//             order left to right, gap 0) finds new places; each pose is moved in 3-D along the
//             camera's right by its offset times the pixel size at its depth (so it stays on the
//             floor and its shadow and lighting stay right), then framed anew and rendered.
//   thumbnail section 7.3 / Figure 13: rank 1 opaque and the next K - 1 ranks as low-contrast
//             ghosts; where the composition would leave ghosts out (they would bury rank 1),
//             the same rule as auto lays the K poses out side by side instead, so a clip with
//             K distinct key poses shows them all; K = 1 is the first-selected pose alone.
//   strip     a storyboard: the K poses in time order, one panel each, side by side, with the
//             same view and scale in every panel (panel_camera.h) and a caption (rank, time).
//   rows      the hierarchy of Figure 5: one row per entry of `rows` (3, 5, 7), row r showing the
//             first rows[r] ranked poses; every pose keeps its column (its place in time among
//             the largest row's poses), so the rows read as the binary partition of the clip
//             the selection made.
//   panels    a comic page from a layout template (scene/layout_file.h): as many poses as the
//             template has panels, in time order, captions and title from the template.
//   segments  Figure 8: the clip cut at turns and stops of its path (segmentation.h), each
//             part's own K key poses as auto draws them (a strobe, or laid out) in its own panel
//             and view, the part's path drawn in front of the figures (through where they
//             stand when laid out) with its number at the start and the next one's at the
//             end, and a last panel with the whole path from above, numbered the same way (a
//             clip that is one part is its view alone: no map, no numbers).
// Direction cues (trajectory, arrow; cues.h) are drawn in every style that asks for them; the
// segments always draw theirs. Auto, strobe, plain and thumbnail first search the view
// (best_view.h) when the camera is automatic.
//
// Errors: InputError from any reader or stage (bad files, impossible requests).
#pragma once

#include <functional>
#include <memory>
#include <optional>

#include "aspects/aspects.h"
#include "illustrate/best_view.h"
#include "illustrate/composition.h"
#include "illustrate/layout_choice.h"
#include "illustrate/strobe.h"
#include "illustrate/style_plan.h"
#include "motion/clip.h"
#include "motion/segmentation.h"
#include "pipeline/key_poses.h"
#include "render/frame.h"
#include "render/page.h"
#include "rig/skinning.h"
#include "scene/scene_file.h"

namespace synopsis {

struct ExpandedLayoutReport {
  double energy_before = 0.0, energy_after = 0.0;    // the annealer's energy
  double overlap_before = 0.0, overlap_after = 0.0;  // overlap.total of the pictures, before and after
};

// One rendered panel of the page.
struct PanelResult {
  PageRect rect;        // its place on the page (the whole page for one-picture styles)
  StrobeScene scene;    // what it shows, by rank
  StrobeReport report;  // measured in its own pixels
};

struct RenderJobResult {
  Clip clip;
  SceneSpec scene;                             // as asked
  StylePlan plan;                              // as rendered: the style's decisions (style_plan.h)
  KeyPoseResult key_poses;                     // every candidate (strobe: K + extra_poses); segments: none
  std::vector<PoseDecision> decisions;         // strobe, and auto and thumbnail as strobes: one per
                                               // candidate; otherwise empty
  std::optional<ExpandedLayoutReport> layout;  // expanded, or auto and thumbnail when laid out
  std::optional<LayoutChoice> choice;          // auto and thumbnail: strobe or laid out, and why
  std::optional<BestViewReport> views;         // the views tried and the one kept (best_view.h)
  std::vector<ClipSegment> segments;           // segments only, one per segment panel
  std::unique_ptr<Rig> rig;
  std::vector<PanelResult> panels;
  Page page;            // what is written: the panels' frames, borders, captions, cues
  StrobeReport report;  // the page: every shown pose with its panel, and bbox and ellipse in page
                        // pixels; total_overlap and pairs summed over the panels
  RenderStats stats;    // summed over every render, probes included
};

// The key-pose options a scene asks for, for `poses` poses (the aspects come from the caller:
// they are analysis settings, not scene settings).
KeyPoseOptions key_pose_options(const SceneSpec& scene, const AspectOptions& aspects, int poses);

// Told, from the render threads, the share (0..1) of the final picture's pixels rendered so far.
using JobProgress = std::function<void(double)>;

RenderJobResult run_render_job(const SceneSpec& scene, const AspectOptions& aspects, const JobProgress& progress = {});

// The same job on a clip already in memory (read by the caller, or motion it computed): the
// scene's clip, asf, scale and up are not read; the clip's own path names it in titles, reports
// and messages. The result is the one the loading overload gives for a clip loaded the same way.
RenderJobResult run_render_job(const SceneSpec& scene, Clip clip, const AspectOptions& aspects,
                               const JobProgress& progress = {});

}  // namespace synopsis
