// dimension.h — how well a configuration fits the matrices, and the automatic choice of d.
//
// Fit measure: Kruskal stress-1 per matrix, sqrt(sum (dhat - e)^2 / sum e^2) over the pairs i < j,
// e the configuration's distances and dhat the disparities closest to e (least squares) in the
// allowed class:
//   metric      dhat = b delta, the best multiple of the dissimilarities (so the measure ignores
//               the configuration's scale: it is sin of the angle between delta and e)
//   non-metric  dhat = the isotonic regression of e on the order of delta (ties in delta keep
//               the order of the pairs)
// Overall: the same ratio pooled over the matrices, sqrt(sum_k sum (dhat_k - e)^2 / (K sum e^2)).
// A matrix that is all zero (an aspect that never moves) has nothing to fit: it is left out of
// the overall figure and reports 0. A configuration with all distances zero reports 1.
//
// Automatic d (paper 4.3: "analyzing the stress as a function of the dimension ... typically 5-9
// dimensions"). The curve is the metric fit of the classical (Torgerson) solution for
// d = 1..kSweepDimensions (landmark MDS for the scalable scheme): classical MDS is nested, its
// first d columns being its d-dimensional solution, so one eigendecomposition and one pass over
// the pairs price every d, a small fraction of one SMACOF run. Non-metric stress at every d would
// need a SMACOF run each. The rule is choose_dimension's, below.
#pragma once

#include <Eigen/Core>
#include <array>
#include <span>
#include <vector>

#include "aspects/joint_weights.h"
#include "embedding/isotonic.h"

namespace synopsis {

struct Fit {
  double overall = 0.0;
  std::array<double, kAspectCount> per_matrix{};
};

inline constexpr int kSweepDimensions = 10;
inline constexpr int kMinAutoDimensions = 5;
inline constexpr int kMaxAutoDimensions = 9;

// The metric fit of the first d columns of `nested` (N x D) against 1 to kAspectCount matrices
// (N x N, symmetric; only the upper triangle is read), for d = 1..D; per_matrix in the order of
// the matrices given. In parallel, deterministic.
std::vector<Fit> metric_fit_by_dimension(std::span<const Eigen::MatrixXf> matrices, const Eigen::MatrixXd& nested);

// The fit of `points` against 1 to kAspectCount full matrices, metric or not. For measuring the
// scalable scheme against exact SMACOF on clips where both fit.
Fit full_fit(std::span<const Eigen::MatrixXf> matrices, const Eigen::MatrixXd& points, bool metric);

// The rule: the smallest d in [kMinAutoDimensions, kMaxAutoDimensions] whose stress is at most
// (1 + kPlateauFraction) times the last one swept (d = 10 unless the clip is shorter), plus
// kNegligibleStress: the plateau, where more dimensions buy little. Else kMaxAutoDimensions.
// Never more than `max_dims` (a clip of N frames has at most N - 1). `by_dimension[d - 1]` is d's
// overall stress. On the nine development clips at 30 fps the classical curves flatten slowly
// (stress-1 0.2-0.33 at d = 10: no one configuration fits four aspects exactly) and the rule
// picks 5 to 9, mostly 7 or 8; an elbow rule (stop where the step to d + 1 gains under 10%)
// picked 5 for every clip, as the steps shrink gradually, with no knee.
inline constexpr double kPlateauFraction = 0.05;
inline constexpr double kNegligibleStress = 1e-3;
int choose_dimension(std::span<const double> by_dimension, int max_dims);

// The parts every fit is assembled from, shared with the sparse measures of scalable_mds.cpp.
// A Fit from each matrix's residual sum (dhat - e)^2 (negative: a matrix left out) and sum e^2.
Fit fit_from_residuals(const std::array<double, kAspectCount>& residuals, double sum_e2);
// The metric fits for d = 1..dims from sums over the pairs laid out as [d][k] sum delta e, then
// [d] sum e^2, then [k] sum delta^2, for `matrices` matrices.
std::vector<Fit> metric_fits(std::span<const double> sums, int dims, int matrices);
// The non-metric residual of distances given in the order of delta; `e` becomes the disparities.
// `pools` as isotonic_regression's (scratch of size >= e.size(), or empty).
double nonmetric_residual(std::span<double> e, std::span<IsotonicPool> pools = {});

}  // namespace synopsis
