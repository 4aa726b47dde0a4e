// Pool-adjacent-violators against answers worked by hand and a brute-force reference.
#include "embedding/isotonic.h"

#include <algorithm>
#include <cstdint>
#include <gtest/gtest.h>
#include <random>
#include <vector>

#include "util/error.h"

namespace synopsis {
namespace {

std::vector<double> fit(const std::vector<double>& y, const std::vector<double>& w = {}) {
  std::vector<double> z(y.size());
  isotonic_regression(y, w, z);
  return z;
}

// The min-max formula: z_i = max_{a <= i} min_{b >= i} (weighted mean of y over [a, b]).
std::vector<double> brute_force(const std::vector<double>& y, const std::vector<double>& w) {
  const size_t n = y.size();
  std::vector<double> z(n);
  for (size_t i = 0; i < n; ++i) {
    double best = -1e300;
    for (size_t a = 0; a <= i; ++a) {
      double lowest = 1e300;
      for (size_t b = i; b < n; ++b) {
        double sy = 0.0, sw = 0.0;
        for (size_t k = a; k <= b; ++k) sy += w[k] * y[k], sw += w[k];
        lowest = std::min(lowest, sy / sw);
      }
      best = std::max(best, lowest);
    }
    z[i] = best;
  }
  return z;
}

TEST(Isotonic, HandWorkedAnswers) {
  EXPECT_EQ(fit({3, 1, 2}), (std::vector<double>{2, 2, 2}));
  EXPECT_EQ(fit({1, 3, 2, 4}), (std::vector<double>{1, 2.5, 2.5, 4}));
  EXPECT_EQ(fit({4, 3, 2, 1}), (std::vector<double>{2.5, 2.5, 2.5, 2.5}));
  // The pool {3, 2} with weights {1, 2}: (3 + 4) / 3.
  const std::vector<double> z = fit({1, 3, 2}, {1, 1, 2});
  EXPECT_EQ(z[0], 1.0);
  EXPECT_DOUBLE_EQ(z[1], 7.0 / 3.0);
  EXPECT_DOUBLE_EQ(z[2], 7.0 / 3.0);
  EXPECT_TRUE(fit({}).empty());
  EXPECT_EQ(fit({5}), (std::vector<double>{5}));
}

TEST(Isotonic, EqualsBruteForceOnRandomInputs) {
  std::mt19937 rng(7);
  std::uniform_int_distribution<int> length(1, 9), level(0, 4);
  std::normal_distribution<double> value(0.0, 1.0);
  std::uniform_real_distribution<double> weight(0.1, 3.0);
  for (int trial = 0; trial < 3000; ++trial) {
    const int n = length(rng);
    std::vector<double> y(n), w(n), ones(n, 1.0);
    // Every third input is drawn from a few levels, so it has ties and equal pools.
    for (int i = 0; i < n; ++i) y[i] = trial % 3 == 0 ? level(rng) : value(rng), w[i] = weight(rng);
    const std::vector<double> weighted = fit(y, w), expect = brute_force(y, w);
    const std::vector<double> unweighted = fit(y), expect_unit = brute_force(y, ones);
    for (int i = 0; i < n; ++i) {
      ASSERT_NEAR(weighted[i], expect[i], 1e-12) << "trial " << trial << " i " << i;
      ASSERT_NEAR(unweighted[i], expect_unit[i], 1e-12) << "trial " << trial << " i " << i;
    }
  }
}

TEST(Isotonic, MonotoneIdempotentAndOrthogonal) {
  std::mt19937 rng(11);
  std::normal_distribution<double> noise(0.0, 1.0);
  std::uniform_real_distribution<double> weight(0.5, 2.0);
  const int n = 100000;
  std::vector<double> y(n), w(n);
  for (int i = 0; i < n; ++i) y[i] = 1e-4 * i + noise(rng), w[i] = weight(rng);
  for (const bool weighted : {false, true}) {
    const std::vector<double> ws = weighted ? w : std::vector<double>{};
    const std::vector<double> z = fit(y, ws);
    ASSERT_TRUE(std::is_sorted(z.begin(), z.end()));  // exactly, in floating point
    EXPECT_EQ(fit(z, ws), z);                         // bit for bit
    // A projection onto a cone: the residual is orthogonal to the fit, and sums to 0 per pool.
    double cross = 0.0, scale = 0.0;
    for (int i = 0; i < n; ++i) {
      const double wi = weighted ? w[i] : 1.0;
      cross += wi * z[i] * (y[i] - z[i]);
      scale += wi * y[i] * y[i];
    }
    EXPECT_NEAR(cross / scale, 0.0, 1e-12);
  }
  std::vector<double> sorted = y;
  std::sort(sorted.begin(), sorted.end());
  EXPECT_EQ(fit(sorted), sorted);
}

TEST(Isotonic, InPlaceAndCallerPoolsGiveTheSameBits) {
  std::mt19937 rng(3);
  std::normal_distribution<double> noise(0.0, 1.0);
  std::vector<double> y(5000);
  for (double& v : y) v = noise(rng);
  const std::vector<double> expect = fit(y);
  std::vector<IsotonicPool> pools(y.size());
  std::vector<double> in_place = y;
  isotonic_regression(in_place, {}, in_place, pools);
  EXPECT_EQ(in_place, expect);
}

TEST(Isotonic, RefitsFromEarlierPoolsMatchAFreshFit) {
  std::mt19937 rng(5);
  std::normal_distribution<double> noise(0.0, 1.0);
  std::uniform_real_distribution<double> weight(0.5, 2.0);
  const size_t n = 50000;
  std::vector<double> y(n), w(n);
  for (size_t i = 0; i < n; ++i) y[i] = 1e-4 * static_cast<double>(i) + noise(rng), w[i] = weight(rng);
  for (const bool weighted : {false, true}) {
    const std::vector<double> ws = weighted ? w : std::vector<double>{};
    std::vector<IsotonicPool> pools(n);
    std::vector<double> z(n);
    const size_t count = isotonic_regression(y, ws, z, pools);
    std::vector<std::uint32_t> ends;
    for (size_t k = 0; k < count; ++k) ends.push_back(static_cast<std::uint32_t>(pools[k].end));
    // Nudged by up to 0.1 (some old pools still pool into one, others must split or merge), and
    // unchanged (every old pool is whole).
    for (const double nudge : {0.1, 0.0}) {
      std::vector<double> moved = y;
      for (double& v : moved) v += nudge * noise(rng);
      std::vector<double> fresh(n), refit(n), scratch(n);
      isotonic_regression(moved, ws, fresh);
      std::vector<IsotonicPool> again(n);
      isotonic_regression(moved, ws, refit, again, ends);
      for (size_t i = 0; i < n; ++i) ASSERT_NEAR(refit[i], fresh[i], 1e-12) << weighted << " " << nudge << " " << i;
      // Without `out`, only the pools: they expand to the same fit.
      const size_t pooled = isotonic_regression(moved, ws, {}, again, ends);
      size_t begin = 0;
      for (size_t k = 0; k < pooled; ++k)
        for (; begin < again[k].end; ++begin) ASSERT_EQ(again[k].mean, refit[begin]);
      ASSERT_EQ(begin, n);
    }
  }
}

TEST(Isotonic, RejectsBadArguments) {
  std::vector<double> y{1, 2, 3}, out(3), short_out(2);
  EXPECT_THROW(isotonic_regression(y, {}, short_out), InternalError);
  EXPECT_THROW(isotonic_regression(y, std::vector<double>{1, 1}, out), InternalError);
  std::vector<IsotonicPool> too_few(2);
  EXPECT_THROW(isotonic_regression(y, {}, out, too_few), InternalError);
  // Earlier pools must end increasing, at n.
  EXPECT_THROW(isotonic_regression(y, {}, out, {}, std::vector<std::uint32_t>{1, 2}), InternalError);
  EXPECT_THROW(isotonic_regression(y, {}, out, {}, std::vector<std::uint32_t>{0, 3}), InternalError);
  // The O(n) checks are debug-only (the sanitizer build runs them).
#ifndef NDEBUG
  EXPECT_THROW(isotonic_regression(y, std::vector<double>{1, 0, 1}, out), InternalError);
  EXPECT_THROW(isotonic_regression(y, {}, out, {}, std::vector<std::uint32_t>{2, 2, 3}), InternalError);
#endif
}

}  // namespace
}  // namespace synopsis
