// smacof.h — (replicated) multidimensional scaling by majorization: SMACOF and its non-metric form.
//
// The problem. Given K dissimilarity matrices Delta_k over the same N points (N x N, symmetric,
// zero diagonal) and weights w_ij >= 0 (w = 0 marks a missing pair), find one configuration X
// (N x d) minimising the raw stress
//   sigma(X, dhat) = sum_k sum_{i<j} w_ij (dhat^k_ij - e_ij)^2,     e_ij = |x_i - x_j|
// over X and the disparities dhat^k:
//   metric      dhat^k = c_k Delta_k, fixed
//   non-metric  dhat^k any non-decreasing function of Delta_k, one per matrix (McGee's replicated
//               MDS, paper section 4.3): fitted by isotonic regression (isotonic.h)
//
// Normalisation: each matrix's disparities are scaled to sum_{i<j} w (dhat^k)^2 = N(N-1)/2
// (metric: once, by c_k; non-metric: after every fit). This is the smacof R package's choice
// (smacofSym normalises to n(n-1)/2; Borg & Groenen 2005, ch. 9). A fixed norm rules out the
// trivial minimum X = dhat = 0, and each step below then minimises sigma over a fixed set, so
// sigma never increases; the same norm for every matrix gives each the same say in the shared X
// whatever its units (metres, metres per second, radians per second).
//
// One iteration: the Guttman transform G(X) = V^+ B(X) X of the majorizer summed over the
// matrices (de Leeuw 1977), b_ij = w_ij mean_k dhat^k_ij / e_ij (0 where e_ij = 0); then,
// non-metric, the K isotonic regressions of e along the orders of the Delta_k, each normalised.
// With every weight 1, G(X) = B(X) X / N. With general weights V^+ is the Moore-Penrose inverse
// (V + 11'/N)^-1 - 11'/N, computed once per call in O(N^3) — which needs the pairs of weight > 0
// to connect all the points.
//
// Acceleration: plain SMACOF converges linearly and slowly (on the real 2,000-frame RMDS it still
// gains 1e-5 a step after 400 steps). X moves instead to the Anderson extrapolation (Walker & Ni
// 2011, memory 5) of the last Guttman steps. An extrapolation that raises sigma is rejected: the
// memory is cleared and the plain step G(X) taken, which majorization guarantees does not raise
// it. Were even that step to raise it, float rounding outweighs progress and the run stops there,
// converged. On the real RMDS (4 x 2,000 frames, d = 6) it reaches in about 60 iterations the
// stress plain SMACOF has after 400; `tolerance` 1e-4 stops it after about 30 (within 0.5% of
// the limit), 1e-6 after about 160.
//
// Ties (non-metric): Kruskal's primary approach, as smacof's ties = "primary". Pairs with equal
// Delta_k carry no order constraint between them, so before each fit the pairs of every run of
// ties are ordered by their current distance e (equal e: by pair). Tied dissimilarities may then
// get different disparities, and a tie never costs stress.
//
// Stress.
//   history     after each iteration, sqrt(sigma / sum_k sum w (dhat^k)^2): the normalised stress
//               the iterations minimise (the smacof package's "stress-1"), never increasing
//   per_matrix  Kruskal's stress-1 of the final X against each matrix,
//               sqrt(sum w (dfit - e)^2 / sum w e^2), dfit the best fit to e the model allows
//               (non-metric: the isotonic regression; metric: the best multiple b Delta_k). It
//               does not depend on the scale of X, so it compares configurations however found
//   stress      the same pooled over matrices, sqrt(sum_k sum w (dfit_k - e)^2 / (K sum w e^2));
//               for one matrix it is the last history value, once converged
// A matrix that is 0 on every pair of weight > 0 (an aspect that never moves) has nothing to fit:
// it is left out and reports 0. Convergence: over the last min(5, iterations) iterations the
// history value fell by less than `tolerance` times itself per iteration (extrapolated steps
// gain unevenly, so one step alone says little).
//
// Start: `initial` (e.g. classical_mds of the mean matrix). G(aX) = G(X), so it is used as it is,
// its stress judged at its best scale (smacof's first step). A column of 0 stays 0.
//
// Cost per iteration, P = N(N-1)/2 pairs: the distances and B(X)X in O(P d) by rows, in
// parallel; non-metric, per matrix one isotonic regression of P values in its fixed order, the
// matrices in parallel (each Delta_k is radix-sorted once per call; ties are re-ordered by e in
// place). Each regression is started from the previous one's pools (isotonic.h): on the real
// clip about 60% of the values then skip the sweep's element-by-element merging. No allocation of N x N inside the
// loop.
//
// Determinism: work is cut into pieces that depend only on N and K, and every sum is taken piece
// by piece in a fixed order, so 1 thread or many give the same bytes.
//
// Errors: dims (initial.cols()) < 1 or >= N, a matrix that is not a dissimilarity (as
// classical_mds.h), every matrix 0, a tolerance < 0, max_iterations < 1, or weights whose pairs
// do not connect the points throw InputError; sizes that disagree, no matrices, an initial
// configuration that is not finite or has all points equal, or weights that are negative, not
// finite or not symmetric fail SYNOPSIS_CHECK.
#pragma once

#include <Eigen/Core>
#include <span>
#include <vector>

#include "embedding/classical_mds.h"

namespace synopsis {

struct SmacofOptions {
  bool metric = false;      // true: disparities are the dissimilarities, scaled
  double tolerance = 1e-6;  // stop when the history value falls by less than this fraction a step
  int max_iterations = 300;
};

struct SmacofResult {
  Eigen::MatrixXd points;          // N x d
  double stress = 0.0;             // Kruskal stress-1, pooled over the matrices
  std::vector<double> per_matrix;  // Kruskal stress-1 of each matrix
  std::vector<double> history;     // normalised stress-1 after each iteration
  int iterations = 0;
  bool converged = false;  // false: stopped at max_iterations
};

// `weights` (N x N) empty = all 1.
SmacofResult smacof(std::span<const Eigen::MatrixXf> dissimilarities, const Eigen::MatrixXd& initial,
                    const SmacofOptions& options, const Eigen::MatrixXf& weights = {});

}  // namespace synopsis
