#include "io/frame_file.h"

#include <OpenImageIO/imageio.h>
#include <cmath>
#include <gtest/gtest.h>
#include <limits>

#include "io/exr.h"
#include "test_paths.h"
#include "util/error.h"

namespace synopsis {
namespace {

// 2 x 1: a half-covered mid-grey pixel over an empty one.
Frame tiny() {
  Frame f;
  f.width = 2;
  f.height = 1;
  f.rgba = {0.09f, 0.09f, 0.09f, 0.5f, 0.0f, 0.0f, 0.0f, 0.0f};
  f.depth = {4.5f, std::numeric_limits<float>::infinity()};
  f.id = {120, -1};
  f.rank = {3, -1};
  f.normal = {Eigen::Vector3f(0, 1, 0), Eigen::Vector3f::Zero()};
  f.mask = {1, 0};
  return f;
}

TEST(FrameFile, ExrHoldsColourAndEveryAov) {
  const auto path = testing::scratch_dir("frame_exr") / "f.EXR";
  FrameFileOptions options;
  options.metadata = {{"synopsis:clip", "walk.bvh"}};
  write_frame(path, tiny(), options);
  const FloatImage r = read_exr(path);
  for (const char* name : {"R", "G", "B", "A", "Z", "id", "rank", "normal.X", "normal.Y", "normal.Z"})
    ASSERT_NE(r.find(name), nullptr) << name;
  EXPECT_NEAR(r.find("R")->values[0], 0.09f, 1e-4);
  EXPECT_EQ(r.find("A")->values[0], 0.5f);
  EXPECT_EQ(r.find("Z")->values[0], 4.5f);
  EXPECT_TRUE(std::isinf(r.find("Z")->values[1]));
  EXPECT_EQ(r.find("id")->values[0], 120.0f);
  EXPECT_EQ(r.find("rank")->values[1], -1.0f);
  EXPECT_EQ(r.find("normal.Y")->values[0], 1.0f);
  EXPECT_FALSE(r.find("Z")->half);
  bool clip = false;
  for (const auto& [k, v] : r.metadata) clip |= k == "synopsis:clip" && v == "walk.bvh";
  EXPECT_TRUE(clip);
}

std::vector<unsigned char> png_pixels(const std::filesystem::path& path, int* channels) {
  OIIO::ImageSpec config;
  config.attribute("oiio:UnassociatedAlpha", 1);
  auto in = OIIO::ImageInput::open(path.string(), &config);
  EXPECT_TRUE(in);
  *channels = in->spec().nchannels;
  std::vector<unsigned char> px(static_cast<size_t>(in->spec().width * in->spec().height * *channels));
  EXPECT_TRUE(in->read_image(0, 0, 0, *channels, OIIO::TypeDesc::UINT8, px.data()));
  return px;
}

TEST(FrameFile, PngIsFlattenedOverTheBackgroundOrKeepsAlpha) {
  const auto dir = testing::scratch_dir("frame_png");
  int channels = 0;
  FrameFileOptions over_red;
  over_red.background = Eigen::Vector3f(1, 0, 0);
  write_frame(dir / "flat.png", tiny(), over_red);
  // 0.09 + 0.5 x background: red 0.59 -> sRGB 202, green and blue 0.09 -> 85; the empty pixel is red.
  EXPECT_EQ(png_pixels(dir / "flat.png", &channels), (std::vector<unsigned char>{202, 85, 85, 255, 0, 0}));
  EXPECT_EQ(channels, 3);
  FrameFileOptions with_alpha;
  with_alpha.alpha = true;
  write_frame(dir / "alpha.png", tiny(), with_alpha);
  EXPECT_EQ(png_pixels(dir / "alpha.png", &channels), (std::vector<unsigned char>{118, 118, 118, 128, 0, 0, 0, 0}));
  EXPECT_EQ(channels, 4);
}

TEST(FrameFile, OtherExtensionsAreInputErrorsAndWriteNothing) {
  const auto dir = testing::scratch_dir("frame_ext");
  EXPECT_FALSE(is_frame_file(dir / "f.jpg"));
  EXPECT_TRUE(is_frame_file(dir / "f.Png"));
  try {
    write_frame(dir / "f.jpg", tiny(), {});
    FAIL();
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("expected an output file ending in .png or .exr"), std::string::npos);
  }
  EXPECT_TRUE(std::filesystem::is_empty(dir));
}

}  // namespace
}  // namespace synopsis
