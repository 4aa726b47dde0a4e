// embed(): known configurations recovered, the automatic dimension, degenerate clips, validation.
#include "embedding/embedding.h"

#include <Eigen/Eigenvalues>
#include <cmath>
#include <gtest/gtest.h>

#include "embedding/dimension.h"
#include "embedding/shape_error.h"
#include "motion/clip.h"
#include "test_paths.h"
#include "util/error.h"
#include "util/parallel.h"

namespace synopsis {
namespace {

constexpr double kPi = 3.14159265358979323846;

// Every aspect the same Euclidean features, one block. Columns of equal variance, so the
// standardisation of Eq. 1 scales all distances alike and the aspect distances are the features'.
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

// A closed 3-D curve, its columns centred and scaled to unit variance.
Eigen::MatrixXd curve(int n) {
  Eigen::MatrixXd x(n, 3);
  for (int i = 0; i < n; ++i) {
    const double t = 2.0 * kPi * i / n;
    x.row(i) << std::sin(t), std::sin(2.0 * t + 1.0), std::cos(3.0 * t);
  }
  x.rowwise() -= x.colwise().mean();
  for (int c = 0; c < 3; ++c) x.col(c) /= std::sqrt(x.col(c).squaredNorm() / n);
  return x;
}

using testing::shape_error;

Embedding embed_with(const Aspects& aspects, EmbeddingMethod method, int dims = 0) {
  EmbeddingOptions options;
  options.method = method;
  options.dims = dims;
  return embed(aspects, options);
}

TEST(Embed, EveryMatrixMethodRecoversAThreeDimensionalCurve) {
  const Eigen::MatrixXd truth = curve(150);
  const Aspects aspects = same_features(truth);
  for (EmbeddingMethod method : {EmbeddingMethod::kClassical, EmbeddingMethod::kMds, EmbeddingMethod::kRmds}) {
    SCOPED_TRACE(embedding_method_name(method));
    const Embedding e = embed_with(aspects, method, 3);
    ASSERT_EQ(e.points.rows(), 150);
    ASSERT_EQ(e.dims(), 3);
    EXPECT_LT(shape_error(e.points, truth), 1e-4);
    ASSERT_TRUE(e.stress.overall.has_value());
    EXPECT_LT(*e.stress.overall, 1e-3);
    EXPECT_FALSE(e.stress.scalable);
    EXPECT_TRUE(e.stress.by_dimension.empty());
  }
}

TEST(Embed, PcaRecoversItTooAndRawKeepsEveryColumn) {
  const Eigen::MatrixXd truth = curve(150);
  const Aspects aspects = same_features(truth);
  const Embedding pca = embed_with(aspects, EmbeddingMethod::kPca, 3);
  EXPECT_LT(shape_error(pca.points, truth), 1e-9);
  EXPECT_FALSE(pca.stress.overall.has_value());
  const Embedding raw = embed_with(aspects, EmbeddingMethod::kRaw);
  EXPECT_EQ(raw.dims(), 12);  // four aspects of three columns
  EXPECT_LT(shape_error(raw.points, truth), 1e-9);
  EXPECT_FALSE(raw.stress.overall.has_value());
}

// Points on a line, and the same points on an arc of a circle (3 radians, less than half a
// turn): the arc's chord distances are a monotone function of the line's, so non-metric RMDS in
// one dimension must find the same configuration for both, up to scale and sign. The spacing is
// irregular: evenly spaced points tie many distances, and tied pairs leave the spacing free.
Eigen::VectorXd spacing(int n) {
  Eigen::VectorXd t(n);
  t[0] = 0.0;
  for (int i = 1; i < n; ++i) t[i] = t[i - 1] + 1.0 + 0.5 * std::sin(7.3 * i);  // steps in [0.5, 1.5]
  return t * (3.0 / t[n - 1]);
}

Eigen::MatrixXd on_line(int n) { return spacing(n); }

Eigen::MatrixXd on_arc(int n) {
  const Eigen::VectorXd t = spacing(n);
  Eigen::MatrixXd x(n, 2);
  x << t.array().cos().matrix(), t.array().sin().matrix();
  // Turned 45 degrees off its principal axes, the two columns have equal variance, so the
  // standardisation scales the chords uniformly.
  x.rowwise() -= x.colwise().mean();
  const Eigen::Matrix2d axes = Eigen::SelfAdjointEigenSolver<Eigen::Matrix2d>(x.transpose() * x).eigenvectors();
  const double c = std::sqrt(0.5);
  return x * axes * (Eigen::Matrix2d() << c, -c, c, c).finished();
}

// Centred, unit length, first point negative.
Eigen::VectorXd canonical(const Eigen::MatrixXd& points) {
  Eigen::VectorXd v = points.col(0).array() - points.col(0).mean();
  v.normalize();
  return v[0] > 0.0 ? Eigen::VectorXd(-v) : v;
}

TEST(Embed, RmdsIsInvariantToAMonotoneTransformationOfTheDistances) {
  const int n = 100;
  const Aspects arc = same_features(on_arc(n));
  const Eigen::MatrixXd& columns = arc[AspectKind::kPositions].features;
  ASSERT_NEAR(columns.col(0).squaredNorm(), columns.col(1).squaredNorm(), 1e-9);
  // Converged tightly: the default tolerance stops where the spacing is still settling.
  const EmbeddingOptions options{.dims = 1, .tolerance = 1e-9, .max_iterations = 3000};
  const Embedding line = embed(same_features(on_line(n)), options);
  const Embedding bent = embed(arc, options);
  EXPECT_LT(*line.stress.overall, 1e-4);
  EXPECT_LT(*bent.stress.overall, 1e-3);
  const double rmds_error = (canonical(bent.points) - canonical(line.points)).cwiseAbs().maxCoeff();
  // Metric MDS sees the chords as they are and bends the spacing.
  EmbeddingOptions metric_options = options;
  metric_options.method = EmbeddingMethod::kMds;
  const double metric_error =
      (canonical(embed(arc, metric_options).points) - canonical(line.points)).cwiseAbs().maxCoeff();
  EXPECT_LT(rmds_error, 1e-3);
  EXPECT_GT(metric_error, 5.0 * rmds_error);
}

const Aspects& real_clip() {
  static const Aspects aspects = [] {
    const Clip clip = load_clip(testing::test_mocap("cmu_49_08_cartwheels.bvh"));
    return compute_aspects(clip.skeleton, clip.motion);
  }();
  return aspects;
}

TEST(Embed, TheAutomaticDimensionFollowsTheRuleOnTheClassicalCurve) {
  const Aspects& aspects = real_clip();
  const Embedding e = embed_with(aspects, EmbeddingMethod::kRmds);
  ASSERT_EQ(e.stress.by_dimension.size(), static_cast<size_t>(kSweepDimensions));
  EXPECT_EQ(e.dims(), choose_dimension(e.stress.by_dimension, aspects.frame_count() - 1));
  EXPECT_GE(e.dims(), kMinAutoDimensions);
  EXPECT_LE(e.dims(), kMaxAutoDimensions);
  const std::vector<double>& sweep = e.stress.by_dimension;
  for (size_t d = 1; d < sweep.size(); ++d) EXPECT_LE(sweep[d], sweep[d - 1] + 1e-9);
  // RMDS improves on its classical start.
  EXPECT_LT(*e.stress.overall, e.stress.by_dimension[e.dims() - 1]);
  EXPECT_TRUE(e.stress.converged);
  for (double s : e.stress.per_matrix) EXPECT_GT(s, 0.0);

  const Embedding pca = embed_with(aspects, EmbeddingMethod::kPca);
  ASSERT_EQ(pca.stress.by_dimension.size(), static_cast<size_t>(kSweepDimensions));
  EXPECT_EQ(pca.dims(), choose_dimension(pca.stress.by_dimension, aspects.frame_count() - 1));
}

TEST(ChooseDimension, PicksTheStartOfThePlateau) {
  // Flat from 5 on: 5. Falling steadily: 9. Within 5% of the last at 7: 7.
  EXPECT_EQ(choose_dimension(std::vector<double>{0.6, 0.5, 0.4, 0.3, 0.2, 0.2, 0.2, 0.2, 0.2, 0.2}, 100), 5);
  EXPECT_EQ(choose_dimension(std::vector<double>{1.0, 0.9, 0.8, 0.7, 0.6, 0.5, 0.4, 0.3, 0.2, 0.1}, 100), 9);
  EXPECT_EQ(choose_dimension(std::vector<double>{0.6, 0.5, 0.4, 0.3, 0.25, 0.23, 0.209, 0.205, 0.202, 0.2}, 100), 7);
  // A perfect fit early: the smallest d allowed.
  EXPECT_EQ(choose_dimension(std::vector<double>{0.3, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0}, 100), 5);
  // A short clip caps d at frames - 1.
  EXPECT_EQ(choose_dimension(std::vector<double>{0.5, 0.4, 0.3}, 3), 3);
  EXPECT_EQ(choose_dimension(std::vector<double>{0.5}, 1), 1);
}

TEST(Embed, TheTimeWindowReachesTheMatricesOnBothPaths) {
  const Aspects& aspects = real_clip();
  for (int exact_limit : {500, 2}) {
    SCOPED_TRACE(exact_limit);
    const Embedding plain = embed(aspects, {.dims = 5, .exact_limit = exact_limit});
    const Embedding windowed =
        embed(aspects, {.dims = 5, .exact_limit = exact_limit, .affinity = {.time_window = true}});
    EXPECT_TRUE(windowed.points.allFinite());
    EXPECT_GT((windowed.points - plain.points).norm(), 1e-3 * plain.points.norm());
  }
}

TEST(Embed, OneAndTwoThreadsGiveTheSameBytes) {
  const Aspects& aspects = real_clip();
  for (EmbeddingMethod method : {EmbeddingMethod::kRmds, EmbeddingMethod::kMds, EmbeddingMethod::kPca}) {
    SCOPED_TRACE(embedding_method_name(method));
    set_thread_count(1);
    const Embedding one = embed_with(aspects, method);
    set_thread_count(2);
    const Embedding two = embed_with(aspects, method);
    set_thread_count(0);
    EXPECT_EQ(one.points, two.points);
    EXPECT_EQ(one.stress.overall, two.stress.overall);
    EXPECT_EQ(one.stress.by_dimension, two.stress.by_dimension);
  }
}

TEST(Embed, AClipThatNeverMovesEmbedsAtTheOrigin) {
  const Aspects still = same_features(Eigen::MatrixXd::Constant(12, 3, 0.5));
  for (EmbeddingMethod method : {EmbeddingMethod::kRmds, EmbeddingMethod::kMds, EmbeddingMethod::kClassical,
                                 EmbeddingMethod::kPca, EmbeddingMethod::kRaw}) {
    for (int exact_limit : {500, 2}) {
      SCOPED_TRACE(std::string(embedding_method_name(method)) + " exact_limit " + std::to_string(exact_limit));
      EmbeddingOptions options;
      options.method = method;
      options.exact_limit = exact_limit;
      const Embedding e = embed(still, options);
      ASSERT_EQ(e.points.rows(), 12);
      EXPECT_GE(e.dims(), 1);
      EXPECT_TRUE((e.points.array() == 0.0).all());
      if (e.stress.overall) {
        EXPECT_EQ(*e.stress.overall, 0.0);
      }
    }
  }
}

TEST(Embed, AnAspectThatNeverMovesSitsOutOfTheFit) {
  Aspects aspects = same_features(curve(80));
  aspects.aspects[static_cast<size_t>(AspectKind::kAngularSpeeds)].features.setZero();
  for (int exact_limit : {500, 2}) {
    EmbeddingOptions options;
    options.dims = 3;
    options.exact_limit = exact_limit;
    const Embedding e = embed(aspects, options);
    EXPECT_EQ(e.stress.per_matrix[static_cast<size_t>(AspectKind::kAngularSpeeds)], 0.0);
    EXPECT_LT(shape_error(e.points, curve(80)), exact_limit == 2 ? 2e-2 : 1e-4);
  }
}

TEST(Embed, TwoFramesGiveOneFiniteDimension) {
  Eigen::MatrixXd x(2, 3);
  x << 0, 1, 2, 1, 0, 2;
  const Aspects two = same_features(x);
  for (EmbeddingMethod method :
       {EmbeddingMethod::kRmds, EmbeddingMethod::kMds, EmbeddingMethod::kClassical, EmbeddingMethod::kPca}) {
    SCOPED_TRACE(embedding_method_name(method));
    const Embedding e = embed_with(two, method);
    ASSERT_EQ(e.dims(), 1);
    EXPECT_TRUE(e.points.allFinite());
    EXPECT_GT(std::abs(e.points(0, 0) - e.points(1, 0)), 0.0);
    if (e.stress.overall) {
      EXPECT_LT(*e.stress.overall, 1e-6);
    }
  }
  EXPECT_TRUE(embed_with(two, EmbeddingMethod::kRaw).points.allFinite());
}

TEST(Embed, RequestsThatCannotBeMetAreInputErrors) {
  const Aspects aspects = same_features(curve(20));
  const auto fails = [&](EmbeddingOptions options) { EXPECT_THROW(embed(aspects, options), InputError); };
  fails({.dims = -1});
  fails({.dims = 20});
  fails({.method = EmbeddingMethod::kRaw, .dims = 3});
  fails({.method = EmbeddingMethod::kPca, .dims = 13});  // 12 feature columns
  fails({.method = EmbeddingMethod::kPca, .affinity = {.time_window = true}});
  fails({.method = EmbeddingMethod::kRaw, .affinity = {.time_window = true}});
  fails({.tolerance = -1.0});
  fails({.max_iterations = 0});
  fails({.exact_limit = 1});
  fails({.scalable = {.partners = 0}});
  fails({.scalable = {.epochs = -1}});
  EXPECT_THROW(embed(same_features(Eigen::MatrixXd::Zero(1, 3))), InputError);
  EXPECT_NO_THROW(embed(aspects, {.dims = 19}));
}

TEST(Embed, MethodNames) {
  EXPECT_STREQ(embedding_method_name(EmbeddingMethod::kRmds), "rmds");
  EXPECT_STREQ(embedding_method_name(EmbeddingMethod::kMds), "mds");
  EXPECT_STREQ(embedding_method_name(EmbeddingMethod::kClassical), "classical");
  EXPECT_STREQ(embedding_method_name(EmbeddingMethod::kPca), "pca");
  EXPECT_STREQ(embedding_method_name(EmbeddingMethod::kRaw), "raw");
}

TEST(Fit, MetricAndNonMetricStressKnownAnswers) {
  // A configuration against its own distances fits perfectly at any scale; against their
  // squares, only non-metrically.
  const Eigen::MatrixXd x = curve(40);
  Eigen::MatrixXf d(40, 40);
  for (int i = 0; i < 40; ++i)
    for (int j = 0; j < 40; ++j) d(i, j) = static_cast<float>((x.row(i) - x.row(j)).norm());
  const Eigen::MatrixXf squared = d.array().square().matrix();
  const std::vector<Eigen::MatrixXf> own{d}, bent{squared};
  EXPECT_LT(full_fit(own, 3.0 * x, true).overall, 1e-6);
  EXPECT_LT(full_fit(own, x, false).overall, 1e-6);
  EXPECT_LT(full_fit(bent, x, false).overall, 1e-6);
  EXPECT_GT(full_fit(bent, x, true).overall, 0.05);
  // The sweep is nested: the first columns of a configuration, d = 1, 2, 3.
  const std::vector<Fit> sweep = metric_fit_by_dimension(own, x);
  ASSERT_EQ(sweep.size(), 3u);
  EXPECT_GT(sweep[0].overall, sweep[2].overall);
  EXPECT_LT(sweep[2].overall, 1e-6);
  EXPECT_NEAR(sweep[1].overall, full_fit(own, x.leftCols(2), true).overall, 1e-12);
}

}  // namespace
}  // namespace synopsis
