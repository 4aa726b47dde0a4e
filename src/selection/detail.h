// detail.h — what the selection stage's files share: input checks and the Gaussian window.
#pragma once

#include <Eigen/Core>
#include <algorithm>
#include <cmath>
#include <string>

#include "util/error.h"

namespace synopsis::selection_detail {

// A curve comes from the user's clip through the earlier stages, so a bad one is an InputError.
inline void check_curve(const Eigen::MatrixXd& curve) {
  if (curve.rows() == 0) throw InputError("pose selection: the motion curve has no frames");
  if (curve.cols() == 0) throw InputError("pose selection: the motion curve has no dimensions");
  for (Eigen::Index f = 0; f < curve.rows(); ++f)
    if (!curve.row(f).allFinite())
      throw InputError("pose selection: frame " + std::to_string(f) + " of the motion curve is not finite");
}

inline void check_pose_count(int k, int frames) {
  if (k < 1 || k > frames)
    throw InputError("pose selection: asked for " + std::to_string(k) + " poses of a " + std::to_string(frames) +
                     "-frame curve (need 1 to " + std::to_string(frames) + ")");
}

inline void check_frame_time(double frame_time) {
  if (!std::isfinite(frame_time) || frame_time <= 0.0)
    throw InputError("pose selection: frame_time must be a finite number of seconds > 0");
}

// Eq. 6's and Eq. 8's weight; offset / width first, so a tiny width gives 0 or 1, never 0 / 0.
inline double gaussian(double offset, double width) {
  const double x = offset / width;
  return std::exp(-x * x);
}

// Frames either side within factor x width, at most the whole curve.
inline int reach(double width, double factor, int frames) {
  return static_cast<int>(std::min(std::floor(factor * width), static_cast<double>(frames - 1)));
}

}  // namespace synopsis::selection_detail
