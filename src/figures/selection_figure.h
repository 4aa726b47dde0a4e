// selection_figure.h — a selection as figures: how the poses were chosen (paper Figures 6 and 11;
// `synopsis select --plot`) and the chosen poses as stick figures (`--sheet`). The bridge from
// the pipeline's KeyPoseResult to the plain figure data of selection_plot.h and stick_figures.h.
#pragma once

#include <string>
#include <vector>

#include "pipeline/key_poses.h"

namespace synopsis {

struct MethodResult {
  KeyPoseMethod method;
  const KeyPoseResult* result;
};

// One row of r_p per method (methods without r_p, the baselines, show their picks on the first
// row's r), and the first method's embedded curve with its smoothed curve C-bar.
// `moment_frames` (file frames) are drawn as cyan bars of +-tolerance seconds.
void write_selection_figure(const std::string& path, const Clip& clip, const std::vector<MethodResult>& rows,
                            const std::vector<int>& moment_frames = {}, double tolerance = 0.1);

// The key poses in time order as stick figures labelled with rank, frame and time, plus a strobe
// of all of them, seen perpendicular to the motion axis as a render is (framing.h).
void write_pose_sheet(const std::string& path, const Clip& clip, const KeyPoseResult& result);

}  // namespace synopsis
