#include "util/limits.h"

#include <gtest/gtest.h>

namespace synopsis {
namespace {

TEST(Limits, DefaultsAreWhatTheHeaderPromises) {
  // The test runs without SYNOPSIS_MAX_* set (CTest's environment); the CLI tests set them.
  EXPECT_EQ(limit(Limit::kFileBytes), std::int64_t{1} << 30);
  EXPECT_EQ(limit(Limit::kSettingsBytes), std::int64_t{16} << 20);
  EXPECT_EQ(limit(Limit::kJoints), 1024);
  EXPECT_EQ(limit(Limit::kDepth), 256);
  EXPECT_EQ(limit(Limit::kJointPoses), std::int64_t{1} << 25);
  EXPECT_EQ(limit(Limit::kTriangles), std::int64_t{1} << 24);
  EXPECT_EQ(limit(Limit::kImageSide), 16384);
  EXPECT_EQ(limit(Limit::kImagePixels), std::int64_t{1} << 25);
  EXPECT_EQ(limit(Limit::kSpp), 4096);
  EXPECT_EQ(limit(Limit::kSamples), std::int64_t{1} << 33);
  EXPECT_EQ(limit(Limit::kPanels), 64);
  EXPECT_EQ(limit(Limit::kSalientFrames), 4000);
  EXPECT_EQ(limit(Limit::kWarpCells), std::int64_t{1} << 25);
}

TEST(Limits, MessagesNameTheVariable) {
  EXPECT_STREQ(limit_variable(Limit::kJoints), "SYNOPSIS_MAX_JOINTS");
  EXPECT_EQ(over_limit(Limit::kSpp), "the limit is 4096 (SYNOPSIS_MAX_SPP raises it)");
}

}  // namespace
}  // namespace synopsis
