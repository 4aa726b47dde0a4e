// figure_png.h — a figure's PNG read back through OpenImageIO, for the figures tests.
#pragma once

#include <OpenImageIO/imageio.h>
#include <cmath>
#include <filesystem>
#include <gtest/gtest.h>
#include <stdexcept>
#include <string>
#include <vector>

#include "figures/colormap.h"

namespace synopsis::testing {

struct FigurePng {
  int width = 0, height = 0, channels = 0;
  std::string software, description;
  std::vector<unsigned char> pixels;
  // The pixel holding (x, y): fractional coordinates name the pixel they fall in.
  Rgb8 at(double x, double y) const {
    const size_t i = (static_cast<size_t>(std::floor(y)) * width + static_cast<size_t>(std::floor(x))) * channels;
    return {pixels[i], pixels[i + 1], pixels[i + 2]};
  }
};

// The 8-bit PNG at `path`; fails the test if it is not 8-bit.
inline FigurePng read_figure_png(const std::filesystem::path& path) {
  auto in = OIIO::ImageInput::open(path.string());
  if (!in) throw std::runtime_error("cannot read " + path.string());
  const OIIO::ImageSpec& spec = in->spec();
  FigurePng png{spec.width,
                spec.height,
                spec.nchannels,
                spec.get_string_attribute("Software"),
                spec.get_string_attribute("ImageDescription"),
                {}};
  EXPECT_EQ(spec.format, OIIO::TypeDesc::UINT8);
  png.pixels.resize(static_cast<size_t>(png.width) * png.height * png.channels);
  EXPECT_TRUE(in->read_image(0, 0, 0, png.channels, OIIO::TypeDesc::UINT8, png.pixels.data()));
  return png;
}

}  // namespace synopsis::testing
