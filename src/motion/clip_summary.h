// clip_summary.h — the facts `synopsis info` reports about a clip.
#pragma once

#include <Eigen/Core>
#include <optional>
#include <string>

#include "motion/clip.h"

namespace synopsis {

// What a clip's length unit probably is, judged from the standing height of its rest pose.
struct UnitsGuess {
  std::string name;              // "metres", "centimetres", "CMU ASF units", ... or "unknown"
  double metres_per_unit = 0.0;  // 0 when unknown
};

struct ClipSummary {
  int frames = 0;  // every frame in the file
  double frame_time = 0.0;
  double duration = 0.0;                               // seconds from the first to the last frame
  std::optional<int> reference_frame;                  // a detected leading reference pose
  Eigen::Vector3d bbox_min = Eigen::Vector3d::Zero();  // world joint positions over the frames of
  Eigen::Vector3d bbox_max = Eigen::Vector3d::Zero();  // motion (the reference frame left out)
  double rest_height = 0.0;                            // vertical (Y) extent of the rest pose, incl. end sites
  UnitsGuess units;
};

ClipSummary summarize(const Clip& clip);

// Units from a standing height: metres (1.2–2.3), CMU ASF units (x0.05644 m; 21–41), inches
// (47–91), centimetres (120–230), millimetres (1200–2300), decimetres (12–23).
UnitsGuess guess_units(double standing_height);

}  // namespace synopsis
