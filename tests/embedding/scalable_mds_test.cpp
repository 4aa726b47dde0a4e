// The scalable scheme: its pairs and start, recovery of known configurations, determinism, and
// its stress against exact SMACOF's on a real clip.
#include "embedding/scalable_mds.h"

#include <algorithm>
#include <cmath>
#include <gtest/gtest.h>
#include <set>

#include "embedding/embedding.h"
#include "embedding/shape_error.h"
#include "motion/clip.h"
#include "test_paths.h"
#include "util/parallel.h"

namespace synopsis {
namespace {

constexpr double kPi = 3.14159265358979323846;

// A knotted 3-D curve with unit-variance columns; every aspect sees it (see embedding_test.cpp).
Eigen::MatrixXd knot(int n) {
  Eigen::MatrixXd x(n, 3);
  for (int i = 0; i < n; ++i) {
    const double t = 2.0 * kPi * i / n;
    x.row(i) << std::sin(t) + 2.0 * std::sin(2.0 * t), std::cos(t) - 2.0 * std::cos(2.0 * t), -std::sin(3.0 * t);
  }
  x.rowwise() -= x.colwise().mean();
  for (int c = 0; c < 3; ++c) x.col(c) /= std::sqrt(x.col(c).squaredNorm() / n);
  return x;
}

Aspects same_features(const Eigen::MatrixXd& features) {
  Aspects a;
  a.frames.resize(static_cast<size_t>(features.rows()));
  for (AspectKind kind : kAllAspects) {
    Aspect& aspect = a.aspects[static_cast<size_t>(kind)];
    aspect.kind = kind;
    aspect.features = features;
    aspect.blocks.push_back({0, 0, static_cast<int>(features.cols()), false, 1.0});
  }
  return a;
}

std::vector<AspectDistance> distances_of(const Aspects& aspects) {
  std::vector<AspectDistance> out;
  for (AspectKind kind : kAllAspects) out.emplace_back(aspects[kind]);
  return out;
}

using testing::shape_error;

TEST(SparseProblem, PairsAreRandomPartnersAndTemporalNeighbours) {
  const int n = 300;
  const std::vector<AspectDistance> d = distances_of(same_features(knot(n)));
  const ScalableOptions options{.partners = 20, .neighbours = 4, .landmarks = 30};
  const SparseProblem p = sparse_problem(d, 3, options, 7, true);
  const int temporal = 4 * n - (1 + 2 + 3 + 4);
  ASSERT_EQ(p.pair_count(), n * 20 + temporal);
  std::set<std::pair<int, int>> neighbours;
  for (int q = 0; q < p.pair_count(); ++q) {
    ASSERT_NE(p.first[q], p.second[q]);
    if (p.second[q] - p.first[q] >= 1 && p.second[q] - p.first[q] <= 4) neighbours.insert({p.first[q], p.second[q]});
  }
  EXPECT_EQ(static_cast<int>(neighbours.size()), temporal);
  // The four aspects agree here.
  for (int q = 0; q < p.pair_count(); ++q) EXPECT_EQ(p.distances[1][q], p.distances[0][q]);
  // Each aspect's order sorts its distances.
  for (int k = 0; k < kAspectCount; ++k)
    for (int q = 1; q < p.pair_count(); ++q)
      ASSERT_LE(p.distances[k][p.order[k][q - 1]], p.distances[k][p.order[k][q]]);
}

TEST(SparseProblem, DistancesAreOverTheirRmsOnTheRandomPairs) {
  const std::vector<AspectDistance> d = distances_of(same_features(knot(300)));
  const SparseProblem p = sparse_problem(d, 3, {.partners = 20, .neighbours = 0, .landmarks = 30}, 7, false);
  for (int k = 0; k < kAspectCount; ++k) {
    double squares = 0.0;
    for (float v : p.distances[k]) squares += static_cast<double>(v) * v;
    EXPECT_NEAR(squares / p.pair_count(), 1.0, 1e-5);
    EXPECT_TRUE(p.order[k].empty());  // not built ordinal
  }
}

TEST(SparseProblem, LandmarksAreFarthestPointsFromFrameZero) {
  const int n = 200;
  const Eigen::MatrixXd x = knot(n);
  const SparseProblem p = sparse_problem(distances_of(same_features(x)), 3, {.landmarks = 10}, 1, false);
  ASSERT_EQ(p.landmarks.size(), 10u);
  EXPECT_EQ(p.landmarks[0], 0);
  EXPECT_EQ(std::set<int>(p.landmarks.begin(), p.landmarks.end()).size(), 10u);
  int farthest = 0;
  for (int i = 0; i < n; ++i)
    if ((x.row(i) - x.row(0)).norm() > (x.row(farthest) - x.row(0)).norm()) farthest = i;
  EXPECT_EQ(p.landmarks[1], farthest);
}

TEST(SparseProblem, LandmarkMdsRecoversAEuclideanConfiguration) {
  const Eigen::MatrixXd x = knot(1200);
  const SparseProblem p = sparse_problem(distances_of(same_features(x)), 3, {}, 1, false);
  EXPECT_LT(shape_error(p.start, x), 1e-5);
  const std::vector<Fit> sweep = sparse_metric_fit_by_dimension(p, p.start);
  ASSERT_EQ(sweep.size(), 3u);
  EXPECT_GT(sweep[1].overall, 0.05);
  EXPECT_LT(sweep[2].overall, 1e-5);
}

TEST(ScalableMds, SgdFromARandomStartFindsTheConfiguration) {
  const Eigen::MatrixXd x = knot(1000);
  const SparseProblem p = sparse_problem(distances_of(same_features(x)), 3, {}, 1, true);
  const Eigen::MatrixXd start = Eigen::MatrixXd::Random(1000, 3);
  for (bool metric : {true, false}) {
    SCOPED_TRACE(metric ? "metric" : "non-metric");
    const SparseEmbedding e = refine_sparse(p, start, metric, 30);
    EXPECT_LT(shape_error(e.points, x), 0.02);
    EXPECT_LT(e.fit.overall, 0.02);
  }
}

TEST(ScalableMds, EmbedSwitchesAboveTheExactLimitAndRecoversTheConfiguration) {
  const Eigen::MatrixXd x = knot(1200);
  const Aspects aspects = same_features(x);
  for (EmbeddingMethod method : {EmbeddingMethod::kClassical, EmbeddingMethod::kMds, EmbeddingMethod::kRmds}) {
    SCOPED_TRACE(embedding_method_name(method));
    const Embedding e = embed(aspects, {.method = method, .dims = 3, .exact_limit = 1000});
    EXPECT_TRUE(e.stress.scalable);
    EXPECT_LT(shape_error(e.points, x), 1e-3);
    EXPECT_LT(*e.stress.overall, 1e-3);
  }
}

TEST(ScalableMds, DeterministicForASeedWhateverTheThreadCount) {
  const Aspects aspects = same_features(knot(800) + 0.3 * Eigen::MatrixXd::Random(800, 3));
  const EmbeddingOptions options{.exact_limit = 100};
  set_thread_count(1);
  const Embedding one = embed(aspects, options);
  set_thread_count(2);
  const Embedding two = embed(aspects, options);
  const Embedding again = embed(aspects, options);
  const Embedding other = embed(aspects, {.exact_limit = 100, .seed = 2});
  set_thread_count(0);
  EXPECT_EQ(one.points, two.points);
  EXPECT_EQ(two.points, again.points);
  EXPECT_EQ(one.stress.overall, two.stress.overall);
  EXPECT_EQ(one.stress.by_dimension, two.stress.by_dimension);
  EXPECT_NE(one.points, other.points);
  // Another seed, another sample of pairs, as good a fit (both near 0 here: compare absolutely).
  EXPECT_NEAR(*other.stress.overall, *one.stress.overall, 0.1 * *one.stress.overall + 1e-6);
}

// The documented factor: on a real clip, the scalable scheme's stress over all pairs is within
// 15% of exact SMACOF's (measured about 5%; tests/bench/embedding_bench.cpp at 2,000 frames).
TEST(ScalableMds, FullStressIsWithinFifteenPercentOfExactSmacof) {
  const Clip clip = load_clip(testing::test_mocap("cmu_01_03_playground_climb_hang_swing.bvh"));
  AspectOptions rate;
  rate.analysis_rate = clip.motion.frame_rate() * 600 / (clip.motion.frame_count - 1);
  const Aspects aspects = compute_aspects(clip.skeleton, clip.motion, rate);
  std::array<Eigen::MatrixXf, kAspectCount> matrices = affinity_matrices(aspects);
  for (Eigen::MatrixXf& m : matrices) {
    const double n = static_cast<double>(m.rows());
    m /= static_cast<float>(std::sqrt(m.cast<double>().squaredNorm() / (n * (n - 1.0))));
  }
  for (EmbeddingMethod method : {EmbeddingMethod::kMds, EmbeddingMethod::kRmds}) {
    SCOPED_TRACE(embedding_method_name(method));
    const bool metric = method == EmbeddingMethod::kMds;
    const Embedding exact = embed(aspects, {.method = method, .dims = 7, .exact_limit = 1000});
    const Embedding scalable = embed(aspects, {.method = method, .dims = 7, .exact_limit = 100});
    ASSERT_FALSE(exact.stress.scalable);
    ASSERT_TRUE(scalable.stress.scalable);
    const double exact_stress = full_fit(matrices, exact.points, metric).overall;
    const double scalable_stress = full_fit(matrices, scalable.points, metric).overall;
    EXPECT_NEAR(exact_stress, *exact.stress.overall, 1e-6);
    EXPECT_LT(scalable_stress, 1.15 * exact_stress);
    // The sparse pairs' estimate of the scalable stress is close to the full figure.
    EXPECT_NEAR(*scalable.stress.overall, scalable_stress, 0.15 * scalable_stress);
  }
}

}  // namespace
}  // namespace synopsis
