#include "io/png.h"

#include <OpenImageIO/imageio.h>
#include <cairo/cairo.h>  // png.h takes cairo surfaces; libsynopsis_io brings the library
#include <cstdint>
#include <filesystem>
#include <fstream>
#include <gtest/gtest.h>
#include <sstream>
#include <string>
#include <vector>

#include "test_paths.h"
#include "util/error.h"

namespace synopsis {
namespace {

namespace fs = std::filesystem;

struct ReadBack {
  int width = 0, height = 0, channels = 0;
  std::string software, description;
  std::vector<uint8_t> pixels;
};

// The bytes as stored: without the hint, OpenImageIO would premultiply the alpha on reading.
ReadBack read_back(const fs::path& path) {
  OIIO::ImageSpec config;
  config.attribute("oiio:UnassociatedAlpha", 1);
  auto in = OIIO::ImageInput::open(path.string(), &config);
  if (!in) throw std::runtime_error("cannot read " + path.string());
  const OIIO::ImageSpec& spec = in->spec();
  ReadBack r{spec.width,
             spec.height,
             spec.nchannels,
             spec.get_string_attribute("Software"),
             spec.get_string_attribute("ImageDescription"),
             {}};
  r.pixels.resize(static_cast<size_t>(r.width) * r.height * r.channels);
  EXPECT_TRUE(in->read_image(0, 0, 0, r.channels, OIIO::TypeDesc::UINT8, r.pixels.data()));
  return r;
}

using testing::slurp;

// A 3 x 2 gradient whose every byte differs, so a swapped channel or row shows.
std::vector<uint8_t> gradient(int channels) {
  std::vector<uint8_t> v(static_cast<size_t>(3 * 2 * channels));
  for (size_t i = 0; i < v.size(); ++i) v[i] = static_cast<uint8_t>(10 + 11 * i);
  return v;
}

TEST(Png, RgbBufferRoundTripsWithSoftwareAndNoDescription) {
  const fs::path path = testing::scratch_dir("png_rgb") / "rgb.png";
  const std::vector<uint8_t> pixels = gradient(3);
  write_png(path, PngImage{3, 2, 3, pixels});
  const ReadBack r = read_back(path);
  EXPECT_EQ(r.width, 3);
  EXPECT_EQ(r.height, 2);
  EXPECT_EQ(r.channels, 3);
  EXPECT_EQ(r.pixels, pixels);
  EXPECT_EQ(r.software, "synopsis " SYNOPSIS_VERSION);
  EXPECT_EQ(r.description, "");
}

TEST(Png, MetadataBecomesTextChunks) {
  const fs::path path = testing::scratch_dir("png_meta") / "meta.png";
  const std::vector<uint8_t> pixels = gradient(3);
  write_png(path, PngImage{3, 2, 3, pixels}, "", {{"synopsis:clip", "walk.bvh"}, {"synopsis:ranks", "[1, 2]"}});
  auto in = OIIO::ImageInput::open(path.string());
  ASSERT_TRUE(in);
  EXPECT_EQ(in->spec().get_string_attribute("synopsis:clip"), "walk.bvh");
  EXPECT_EQ(in->spec().get_string_attribute("synopsis:ranks"), "[1, 2]");
}

TEST(Png, RgbaBufferKeepsAlphaAndDescription) {
  const fs::path path = testing::scratch_dir("png_rgba") / "rgba.png";
  const std::vector<uint8_t> pixels = gradient(4);
  write_png(path, PngImage{3, 2, 4, pixels}, "walk \u00b7 key poses");
  const ReadBack r = read_back(path);
  EXPECT_EQ(r.channels, 4);
  EXPECT_EQ(r.pixels, pixels);
  EXPECT_EQ(r.description, "walk \u00b7 key poses");
}

TEST(Png, CairoSurfacesGiveRgbOrStraightAlphaRgba) {
  const fs::path dir = testing::scratch_dir("png_cairo");
  cairo_surface_t* rgb = cairo_image_surface_create(CAIRO_FORMAT_RGB24, 2, 1);
  cairo_surface_t* argb = cairo_image_surface_create(CAIRO_FORMAT_ARGB32, 2, 1);
  for (cairo_surface_t* s : {rgb, argb}) {
    cairo_surface_flush(s);
    auto* row = reinterpret_cast<uint32_t*>(cairo_image_surface_get_data(s));
    row[0] = 0xff204060u;  // opaque (32, 64, 96)
    row[1] = 0x80402010u;  // half-covered premultiplied (64, 32, 16): straight (128, 64, 32)
    cairo_surface_mark_dirty(s);
  }
  write_png(dir / "rgb.png", rgb);
  write_png(dir / "argb.png", argb);
  cairo_surface_destroy(rgb);
  cairo_surface_destroy(argb);

  const ReadBack r = read_back(dir / "rgb.png");
  EXPECT_EQ(r.channels, 3);
  EXPECT_EQ(r.pixels, (std::vector<uint8_t>{32, 64, 96, 64, 32, 16}));  // RGB24 ignores the top byte
  const ReadBack a = read_back(dir / "argb.png");
  EXPECT_EQ(a.channels, 4);
  EXPECT_EQ(a.pixels, (std::vector<uint8_t>{32, 64, 96, 255, 128, 64, 32, 128}));
}

TEST(Png, SamePixelsGiveTheSameBytes) {
  const fs::path dir = testing::scratch_dir("png_determinism");
  const std::vector<uint8_t> pixels = gradient(3);
  write_png(dir / "1.png", PngImage{3, 2, 3, pixels}, "same");
  write_png(dir / "2.png", PngImage{3, 2, 3, pixels}, "same");
  EXPECT_EQ(slurp(dir / "1.png"), slurp(dir / "2.png"));
}

TEST(Png, BadBuffersAreInternalErrors) {
  const fs::path path = testing::scratch_dir("png_bad") / "bad.png";
  const std::vector<uint8_t> pixels = gradient(3);
  EXPECT_THROW(write_png(path, PngImage{3, 3, 3, pixels}), InternalError);  // too few bytes
  EXPECT_THROW(write_png(path, PngImage{9, 1, 2, pixels}), InternalError);  // two channels
  EXPECT_THROW(write_png(path, PngImage{0, 0, 3, {}}), InternalError);
  EXPECT_FALSE(fs::exists(path));
}

TEST(Png, UnwritablePathIsAnInputErrorAndLeavesNothing) {
  const fs::path dir = testing::scratch_dir("png_unwritable");
  std::ofstream(dir / "file") << "not a folder";
  const std::vector<uint8_t> pixels = gradient(3);
  EXPECT_THROW(write_png(dir / "file" / "out.png", PngImage{3, 2, 3, pixels}), InputError);
  EXPECT_EQ(slurp(dir / "file"), "not a folder");
}

}  // namespace
}  // namespace synopsis
