#include "render/sampling.h"

#include <cmath>
#include <gtest/gtest.h>
#include <numbers>
#include <vector>

namespace synopsis::render_detail {
namespace {

TEST(Sampling, PermuteIsAPermutationForEveryLength) {
  for (std::uint32_t l = 1; l <= 300; ++l)
    for (const std::uint32_t p : {0u, 1u, 0x9e3779b9u, 0xdeadbeefu}) {
      std::vector<int> seen(l, 0);
      for (std::uint32_t i = 0; i < l; ++i) ++seen[permute(i, l, p)];
      for (std::uint32_t i = 0; i < l; ++i) ASSERT_EQ(seen[i], 1) << "l " << l << " p " << p;
    }
}

TEST(Sampling, CorrelatedMultiJitterIsStratifiedInTwoAndOneDimensions) {
  for (const std::uint32_t n : {16u, 9u, 12u, 64u})
    for (const std::uint32_t p : {3u, 77u, 123456u}) {
      const auto m = static_cast<std::uint32_t>(std::sqrt(static_cast<float>(n)));
      const std::uint32_t rows = (n + m - 1) / m;
      std::vector<int> cells(m * rows, 0), xs(n, 0), ys(n, 0);
      for (std::uint32_t s = 0; s < n; ++s) {
        const Eigen::Vector2f u = cmj(s, n, p);
        ASSERT_GE(u.minCoeff(), 0.0f);
        ASSERT_LT(u.maxCoeff(), 1.0f);
        ++cells[static_cast<int>(u.y() * static_cast<float>(rows)) * m +
                static_cast<int>(u.x() * static_cast<float>(m))];
        ++ys[static_cast<int>(u.y() * static_cast<float>(n))];
        ++xs[static_cast<int>(u.x() * static_cast<float>(n))];
      }
      for (const int c : ys) EXPECT_EQ(c, 1);  // N-rooks in y
      if (m * rows == n) {
        for (const int c : cells) EXPECT_EQ(c, 1);  // one per cell of the m x rows grid
        for (const int c : xs) EXPECT_EQ(c, 1);     // and N-rooks in x
      }
    }
}

TEST(Sampling, ShiftedPatternsStayInTheUnitSquareAndDependOnlyOnTheirInputs) {
  const PatternTable table(16, 42);
  const PatternTable same(16, 42);
  for (std::uint32_t pixel = 0; pixel < 100; ++pixel)
    for (std::uint32_t dim = 0; dim < 5; ++dim) {
      const PatternTable::Pick a = table.pick(pixel, dim), b = same.pick(pixel, dim);
      for (std::uint32_t s = 0; s < 16; ++s) {
        const Eigen::Vector2f u = a[s];
        ASSERT_GE(u.minCoeff(), 0.0f);
        ASSERT_LT(u.maxCoeff(), 1.0f);
        ASSERT_EQ(u, b[s]);
      }
    }
}

TEST(Sampling, TentFilterHasTheTentsMoments) {
  // Mean 0 and variance r^2 / 6, from the stratified inverse CDF.
  const float r = 1.5f;
  double mean = 0, var = 0;
  const int n = 100000;
  for (int i = 0; i < n; ++i) {
    const float x = tent((static_cast<float>(i) + 0.5f) / n, r);
    ASSERT_LE(std::abs(x), r);
    mean += x;
    var += static_cast<double>(x) * x;
  }
  EXPECT_NEAR(mean / n, 0.0, 1e-6);
  EXPECT_NEAR(var / n, r * r / 6.0, 1e-4);
}

TEST(Sampling, UnitCircleMatchesSineAndCosine) {
  for (int i = 0; i < 10000; ++i) {
    const float u = static_cast<float>(i) / 10000.0f;
    const Eigen::Vector2f c = unit_circle(u);
    const double a = 2.0 * std::numbers::pi * u;
    EXPECT_NEAR(c.x(), std::cos(a), 1e-6);
    EXPECT_NEAR(c.y(), std::sin(a), 1e-6);
  }
}

TEST(Sampling, ConeAndHemisphereDirectionsAreUnitAndInside) {
  const Eigen::Vector3f axis = Eigen::Vector3f(0.3f, 0.9f, -0.2f).normalized();
  const float cos_max = std::cos(0.1f);
  double mean_cos = 0;
  for (std::uint32_t s = 0; s < 256; ++s) {
    const Eigen::Vector2f u = cmj(s, 256, 9);
    const Eigen::Vector3f d = in_cone(axis, cos_max, u);
    EXPECT_NEAR(d.norm(), 1.0f, 1e-5f);
    EXPECT_GE(d.dot(axis), cos_max - 1e-6f);
    const Eigen::Vector3f h = cosine_hemisphere(axis, u);
    EXPECT_NEAR(h.norm(), 1.0f, 1e-5f);
    EXPECT_GT(h.dot(axis), 0.0f);
    mean_cos += h.dot(axis);
  }
  EXPECT_NEAR(mean_cos / 256, 2.0 / 3.0, 0.01);  // E[cos] under a cosine distribution
}

}  // namespace
}  // namespace synopsis::render_detail
