#include "util/srgb.h"

#include <cmath>
#include <gtest/gtest.h>

namespace synopsis {
namespace {

TEST(Srgb, TheCurveHasItsKnownValues) {
  EXPECT_DOUBLE_EQ(srgb_encode(0.0), 0.0);
  EXPECT_DOUBLE_EQ(srgb_encode(1.0), 1.0);
  EXPECT_NEAR(srgb_encode(0.0031308), 0.0404500, 1e-6);  // the two pieces meet
  EXPECT_NEAR(srgb_encode(0.18), 0.4613561, 1e-6);       // mid grey
  EXPECT_NEAR(srgb_encode(0.5), 0.7353570, 1e-6);
  EXPECT_DOUBLE_EQ(srgb_encode(-1.0), 0.0);
  EXPECT_DOUBLE_EQ(srgb_encode(7.0), 1.0);
  EXPECT_DOUBLE_EQ(srgb_encode(std::nan("")), 0.0);
}

TEST(Srgb, DecodeUndoesEncode) {
  EXPECT_DOUBLE_EQ(srgb_decode(0.04045), 0.04045 / 12.92);  // the two pieces meet
  EXPECT_DOUBLE_EQ(srgb_decode(0.0), 0.0);
  EXPECT_DOUBLE_EQ(srgb_decode(1.0), 1.0);
  EXPECT_DOUBLE_EQ(srgb_decode(2.0), 1.0);
  for (double x = 0.0; x <= 1.0; x += 0.01) EXPECT_NEAR(srgb_decode(srgb_encode(x)), x, 1e-12) << x;
  const Eigen::Vector3f c = linear_from_srgb(Eigen::Vector3f(1.0f, 0.5f, 0.0f));
  EXPECT_FLOAT_EQ(c.x(), 1.0f);
  EXPECT_NEAR(c.y(), 0.2140411, 1e-6);
  EXPECT_FLOAT_EQ(c.z(), 0.0f);
}

}  // namespace
}  // namespace synopsis
