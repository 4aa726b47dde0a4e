#include "io/srgb8.h"

#include <cmath>
#include <gtest/gtest.h>
#include <vector>

namespace synopsis {
namespace {

TEST(Srgb8, AlphaIsUnpremultipliedAndKept) {
  // 50% coverage of linear 0.18 grey, premultiplied: 0.09.
  const std::vector<float> rgba = {0.09f, 0.09f, 0.09f, 0.5f, 1.0f, 0.0f, 0.0f, 1.0f, 0.3f, 0.2f, 0.1f, 0.0f};
  const std::vector<std::uint8_t> out = srgb8_from_linear(rgba, true);
  ASSERT_EQ(out.size(), 12u);
  EXPECT_EQ(out[0], 118);  // round(255 x 0.4614)
  EXPECT_EQ(out[3], 128);
  EXPECT_EQ((std::vector<std::uint8_t>(out.begin() + 4, out.begin() + 8)), (std::vector<std::uint8_t>{255, 0, 0, 255}));
  EXPECT_EQ((std::vector<std::uint8_t>(out.begin() + 8, out.end())), (std::vector<std::uint8_t>{0, 0, 0, 0}));
}

TEST(Srgb8, WithoutAlphaTheColourIsTakenAsIs) {
  const std::vector<float> rgba = {0.18f, 0.5f, 1.0f, 0.25f};
  EXPECT_EQ(srgb8_from_linear(rgba, false), (std::vector<std::uint8_t>{118, 188, 255}));
}

}  // namespace
}  // namespace synopsis
