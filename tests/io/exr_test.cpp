#include "io/exr.h"

#include <cmath>
#include <gtest/gtest.h>
#include <limits>

#include "test_paths.h"
#include "util/error.h"

namespace synopsis {
namespace {

std::string meta(const FloatImage& image, const std::string& key) {
  for (const auto& [k, v] : image.metadata)
    if (k == key) return v;
  return "<missing>";
}

FloatImage sample(int w, int h) {
  FloatImage image{w, h, {}, {{"synopsis:clip", "walk.bvh"}, {"synopsis:frames", "[12, 40]"}}};
  const size_t n = static_cast<size_t>(w) * static_cast<size_t>(h);
  for (const char* name : {"R", "G", "B", "A"}) image.channels.push_back({name, std::vector<float>(n), true});
  image.channels.push_back({"Z", std::vector<float>(n), false});
  image.channels.push_back({"id", std::vector<float>(n), false});
  for (size_t p = 0; p < n; ++p) {
    image.channels[0].values[p] = 0.25f * static_cast<float>(p);
    image.channels[1].values[p] = 0.5f;
    image.channels[2].values[p] = 1.0f / 3.0f;
    image.channels[3].values[p] = p % 2 ? 1.0f : 0.0f;
    image.channels[4].values[p] = p % 3 ? 123.456789f : std::numeric_limits<float>::infinity();
    image.channels[5].values[p] = static_cast<float>(p) - 1.0f;
  }
  return image;
}

TEST(Exr, ChannelsPixelsAndMetadataRoundTrip) {
  const auto path = testing::scratch_dir("exr_round_trip") / "frame.exr";
  const FloatImage written = sample(5, 3);
  write_exr(path, written);
  const FloatImage read = read_exr(path);
  ASSERT_EQ(read.width, 5);
  ASSERT_EQ(read.height, 3);
  ASSERT_EQ(read.channels.size(), written.channels.size());
  for (size_t c = 0; c < written.channels.size(); ++c) {
    const ImageChannel& a = written.channels[c];
    const ImageChannel* b = read.find(a.name);
    ASSERT_NE(b, nullptr) << a.name;
    EXPECT_EQ(b->half, a.half) << a.name;
    for (size_t p = 0; p < a.values.size(); ++p) {
      if (a.half) EXPECT_NEAR(b->values[p], a.values[p], 1e-3 * std::max(1.0f, a.values[p])) << a.name << p;
      else EXPECT_EQ(b->values[p], a.values[p]) << a.name << p;  // float channels are exact, inf included
    }
  }
  EXPECT_EQ(meta(read, "Software"), "synopsis " SYNOPSIS_VERSION);
  EXPECT_EQ(meta(read, "synopsis:clip"), "walk.bvh");
  EXPECT_EQ(meta(read, "synopsis:frames"), "[12, 40]");
}

TEST(Exr, TheSameImageGivesTheSameBytes) {
  const auto dir = testing::scratch_dir("exr_bytes");
  write_exr(dir / "a.exr", sample(7, 4));
  write_exr(dir / "b.exr", sample(7, 4));
  EXPECT_EQ(testing::slurp(dir / "a.exr"), testing::slurp(dir / "b.exr"));
  EXPECT_FALSE(testing::slurp(dir / "a.exr").empty());
}

TEST(Exr, AnUnwritablePathIsAnInputErrorAndLeavesNoFile) {
  const auto dir = testing::scratch_dir("exr_unwritable");
  std::ofstream(dir / "file") << "x";
  EXPECT_THROW(write_exr(dir / "file" / "frame.exr", sample(2, 2)), InputError);
  EXPECT_FALSE(std::filesystem::exists(dir / "file" / "frame.exr"));
}

TEST(Exr, AMissingFileIsAnInputErrorNamingIt) {
  try {
    read_exr("/nonexistent/frame.exr");
    FAIL();
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("/nonexistent/frame.exr"), std::string::npos);
  }
}

TEST(Exr, BadImagesFailTheirChecks) {
  FloatImage image = sample(2, 2);
  image.channels[1].values.pop_back();
  EXPECT_THROW(write_exr(testing::scratch_dir("exr_bad") / "x.exr", image), InternalError);
  image = sample(2, 2);
  image.channels[1].name = "R";
  EXPECT_THROW(write_exr(testing::scratch_dir("exr_bad2") / "x.exr", image), InternalError);
}

}  // namespace
}  // namespace synopsis
