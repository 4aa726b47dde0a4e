// loess.h — Loess smoothing of uniformly sampled signals (Cleveland & Devlin 1988).
//
// Each sample is replaced by the value at that point of a polynomial (degree 1 or 2) fitted by
// weighted least squares to its 2h+1 nearest samples, with tricube weights
// (1 - (d / (D + 1))^3)^3, d the distance in samples and D the largest d in the window. Near the
// ends the window shifts inwards instead of shrinking, as loess's nearest-neighbour span does.
// On a uniform grid the fit is a fixed linear filter (the "equivalent kernel"), so the kernels are
// solved once — one for the interior and one per boundary position — and applied as convolutions.
// A degree-2 fit reproduces peaks that a moving average flattens: the extreme poses are the ones
// synopsis looks for. No robustness iterations: mocap has jitter, not outliers.
#pragma once

#include <vector>

namespace synopsis {

class LoessFilter {
 public:
  // half_window h >= 1, degree 1 or 2. Signals of fewer than 2h+1 samples use all their samples.
  LoessFilter(int half_window, int degree);

  // Smooths n samples read at in[i * stride] into out[i * stride]; in and out must not overlap.
  void apply(const double* in, double* out, int n, int stride = 1) const;

  int half_window() const { return h_; }
  int degree() const { return degree_; }

 private:
  // Weights of the samples [start, start + count) for the fit evaluated at `at`.
  static std::vector<double> kernel(int start, int count, int at, int degree);
  int h_;
  int degree_;
};

}  // namespace synopsis
