// clip_summary.h — the facts `synopsis info` reports about a clip.
#pragma once

#include <Eigen/Core>
#include <optional>
#include <string>

#include "motion/clip.h"

namespace synopsis {

struct ClipSummary {
  int frames = 0;  // every frame in the file
  double frame_time = 0.0;
  double duration = 0.0;                               // seconds from the first to the last frame
  std::optional<int> reference_frame;                  // a detected leading reference pose
  Eigen::Vector3d bbox_min = Eigen::Vector3d::Zero();  // world joint positions over the frames of
  Eigen::Vector3d bbox_max = Eigen::Vector3d::Zero();  // motion (the reference frame left out)
  double rest_height = 0.0;                            // vertical (Y) extent of the rest pose, incl. end sites
};

ClipSummary summarize(const Clip& clip);

}  // namespace synopsis
