// scalable_mds.h — MDS of a long clip without its N x N matrices.
//
// Exact SMACOF needs every pair: N^2 floats a matrix (1.6 GB each at 20,000 frames) and N^2 work
// an iteration. Above EmbeddingOptions::exact_limit frames embed() runs this scheme instead, with
// every distance from AspectDistance, in O(N (partners + neighbours + landmarks)):
//
// 1. Sparse pairs. Every frame with `partners` frames drawn uniformly at random (seeded), and
//    with its next `neighbours` frames. The random pairs are a uniform sample of all pairs, so
//    stress over them estimates the full stress without bias; landmark-to-frame pairs, the usual
//    sparse choice, are not, and in measurement they let the sparse stress fall far below the
//    full one (farthest-point landmarks over-represent the extreme poses). The temporal pairs
//    keep the local shape of the curve, which random pairs alone sample thinly. The pairs are
//    stored in one seeded random order, the SGD's.
// 2. Scale. Each aspect's distances are divided by their RMS over the random pairs: an estimate
//    of the unit-RMS normalisation the exact path gives each matrix.
// 3. Start: landmark MDS (de Silva & Tenenbaum 2004). L = min(landmarks, N) frames by
//    farthest-point sampling on the mean of the four normalised distances, from frame 0 (each new
//    landmark the frame farthest from those so far; ties: the earliest), so the start spans the
//    extreme poses; classical MDS of the L x L mean matrix; every frame then placed by
//    distance-based triangulation from its squared mean distances to the landmarks.
// 4. Refine: stochastic gradient descent on the raw stress over the pairs (Zheng, Pawar &
//    Goodman 2018, with unit weights as SMACOF's): `epochs` sweeps over the pairs in their stored
//    order, each pair moving its two points along their difference towards its target distance,
//    with a step factor decaying exponentially from kStepMax to kStepMin. Replicated: against K
//    matrices sum_k (dhat_k - e)^2 = K (mean_k dhat_k - e)^2 + a constant, so a pair's target is
//    the mean of its disparities. Metric: the disparities are the normalised distances.
//    Non-metric (McGee's RMDS, as smacof.h): every kRefitEpochs epochs each aspect's disparities
//    are refitted as the isotonic regression of the current distances on the order of its
//    dissimilarities (ties keep the stored order), then rescaled to the dissimilarities' sum of
//    squares, which fixes the scale so the configuration cannot shrink away.
// The SGD is sequential: a race-free parallel SGD needs a conflict-free pair schedule, and
// sequential sweeps are fast enough (tests/bench/embedding_bench.cpp). The distances, sorts and
// isotonic fits run in parallel by index. The same bytes on any thread count.
//
// Stress is reported over the sparse pairs, with dimension.h's measures.
//
// The defaults, measured against exact SMACOF's full-matrix stress on two clips at 2,000 frames,
// d = 5 and 9: 100 partners come within 4-5% of it (300 gain 2% for three times the pairs); more
// epochs keep lowering the sparse stress but, non-metric, raise the full one beyond 15 (the
// isotonic fits and the configuration start to fit the sample rather than the clip); landmarks
// only shape the start.
#pragma once

#include <Eigen/Core>
#include <array>
#include <cstdint>
#include <span>
#include <vector>

#include "affinity/affinity.h"
#include "embedding/dimension.h"

namespace synopsis {

struct ScalableOptions {
  int partners = 100;   // random pairs per frame
  int neighbours = 8;   // temporal pairs per frame: (i, i + 1..neighbours)
  int landmarks = 200;  // for the start
  int epochs = 15;
};

inline constexpr double kStepMax = 1.0;
inline constexpr double kStepMin = 0.01;
inline constexpr int kRefitEpochs = 5;

// Steps 1-3.
struct SparseProblem {
  int frames = 0;
  std::vector<int> landmarks;                                  // frames, in the order picked
  std::vector<std::int32_t> first, second;                     // pair p joins first[p], second[p]
  std::array<std::vector<float>, kAspectCount> distances;      // [aspect][p], normalised; empty
                                                               // for an aspect that never moves
  std::array<std::vector<std::uint32_t>, kAspectCount> order;  // [aspect]: pairs by distance
                                                               // (only when built `ordinal`)
  Eigen::MatrixXd start;                                       // frames x dims: landmark MDS

  int pair_count() const { return static_cast<int>(first.size()); }
};

// `aspects`: one AspectDistance per aspect, in AspectKind order; 1 <= dims < frames. L is raised
// to dims + 1 if need be (classical MDS of L points has at most L - 1 dimensions). `ordinal`
// also sorts each aspect's pairs, which non-metric fits need.
SparseProblem sparse_problem(std::span<const AspectDistance> aspects, int dims, const ScalableOptions& options,
                             std::uint64_t seed, bool ordinal);

// The metric fit of the first d columns of `nested` over the pairs, for d = 1..its columns (the
// automatic-d curve, as metric_fit_by_dimension for dense matrices).
std::vector<Fit> sparse_metric_fit_by_dimension(const SparseProblem& problem, const Eigen::MatrixXd& nested);

// The fit of `points` over the pairs; non-metric needs an `ordinal` problem.
Fit sparse_fit(const SparseProblem& problem, const Eigen::MatrixXd& points, bool metric);

struct SparseEmbedding {
  Eigen::MatrixXd points;  // frames x d
  Fit fit;                 // sparse_fit of the points
};

// Step 4 from `start` (frames x d); non-metric needs an `ordinal` problem.
SparseEmbedding refine_sparse(const SparseProblem& problem, const Eigen::MatrixXd& start, bool metric, int epochs);

}  // namespace synopsis
