// smooth_curve.h — C-bar of Eq. 6 and its residual C - C-bar (internal to the selection stage).
//
// Eq. 6 sums the frames with |p - i| <= 3 delta; the weights past that are below 1.2e-4 of the
// centre's. Near the ends the window runs past the clip, and the curve is continued there by
// point reflection through the end frame: C(-k) = 2 C(0) - C(k), and likewise past the last
// frame, so every window is whole and every weight is the same.
//
// Why not just divide by the weights that exist: a one-sided mean lags a curve that moves, so a
// clip cut mid-motion gets an end residual of about 0.56 delta x its speed per frame, larger than
// its real extremes, and its first or last frame is picked first. The reflection carries the
// curve on at its end velocity instead. On 30 random 3-D multi-sine clips cut out of longer ones
// (delta 12, 6 picks, gamma max(N/2K, delta)), the first pick agreed (+-3 frames) with the pick
// on the uncut curve 3 times in 30 with the one-sided mean, 27 with a local linear fit at the
// ends and 26 with the reflection; of all 180 picks 127, 147 and 153 agreed, and 51, 9 and 0 were
// end frames. The price: the end frames themselves always have r = 0 (the reflected window
// averages to C(0) exactly), so a clip that starts at an extreme pose does not get that pose
// picked; give it as a prior.
#pragma once

#include <Eigen/Core>

namespace synopsis::selection_detail {

class SmoothCurve {
 public:
  SmoothCurve(const Eigen::MatrixXd& curve, double delta);

  // C-bar(p) - C(p), from the weighted differences C(i) - C(p) rather than C(i) itself, so a
  // stretch where the curve does not move gives exactly 0, not rounding noise that would decide
  // the picks there.
  Eigen::RowVectorXd offset(int p) const;

  // C - C-bar, one row a frame (rows computed in parallel, each the same way whatever the split).
  Eigen::MatrixXd residual() const;

  // The arc length of C-bar through every step-th frame and the last.
  double arc_length(int step) const;

 private:
  const Eigen::MatrixXd& curve_;
  int reach_ = 0;             // frames either side: floor(3 delta), at most N - 1 (one reflection)
  Eigen::ArrayXd kernel_;     // exp(-(k / delta)^2) for k = -reach..reach
  double total_ = 0.0;        // its sum
  Eigen::MatrixXd extended_;  // the curve with reach reflected frames before and after
};

double arc_length(const Eigen::MatrixXd& curve);

}  // namespace synopsis::selection_detail
