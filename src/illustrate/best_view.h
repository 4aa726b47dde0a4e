// best_view.h — the view that shows the poses best, a feature the paper lacks (it always looks
// perpendicular to the motion's principal axis, section 6).
//
// A side view can stack the poses of a turn, a kick towards the camera or a jump on the spot on
// top of each other, where a view a little from ahead or above separates them. The candidates,
// around the automatic camera (the scene's azimuth a, elevation e and projection):
//   azimuth a, a - 20, a + 20, a - 40, a + 40 (degrees, |azimuth| <= 80), each at elevation e and
//   at e + 20 (at most 80), in the scene's projection; then a and a at e + 20 in the other one.
// The first is the automatic view itself. Each is probed (the same 320-pixel silhouette pass as
// the strobe's, of the K requested poses) and measured:
//   overlap   overlap.total of the K poses' silhouettes (overlap.h)
//   in order  time reads left to right: the least-squares slope of the silhouettes' centres
//             (x) against their frames is not negative (always true of the automatic view)
// The view kept is the in-order candidate of least overlap if it is below kBestViewGain of the
// automatic view's overlap (a clear gain, so a picture does not change view for a few pixels);
// otherwise the automatic view. Ties go to the earlier candidate. Deterministic.
// The one-picture styles (auto, strobe, plain, thumbnail) search when the camera is automatic and
// best_view is on (scene "camera": {"best_view": false} or --fixed-view keep the automatic view).
#pragma once

#include <optional>
#include <vector>

#include "scene/scene_file.h"

namespace synopsis {

inline constexpr double kBestViewGain = 0.85;

struct ViewTrial {
  double azimuth = 0.0, elevation = 0.0;  // degrees
  bool orthographic = false;
  double overlap = 0.0;
  bool in_order = true;
};

struct BestViewReport {
  std::vector<ViewTrial> trials;  // in candidate order, the automatic view first
  int chosen = 0;
};

// The candidates' cameras, the automatic one first.
std::vector<CameraSpec> view_candidates(const CameraSpec& automatic);

// The view to keep, given every candidate's measured trial (trials[0] the automatic view).
int choose_view(const std::vector<ViewTrial>& trials);

}  // namespace synopsis
