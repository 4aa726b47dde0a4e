#include "io/srgb8.h"

#include <algorithm>
#include <cmath>

#include "util/error.h"

namespace synopsis {

namespace {
std::uint8_t byte(double unit) { return static_cast<std::uint8_t>(std::lround(std::clamp(unit, 0.0, 1.0) * 255.0)); }
}  // namespace

std::vector<std::uint8_t> srgb8_from_linear(std::span<const float> rgba, bool keep_alpha) {
  SYNOPSIS_CHECK_EQ(rgba.size() % 4, 0u);
  const size_t pixels = rgba.size() / 4, channels = keep_alpha ? 4 : 3;
  std::vector<std::uint8_t> out(pixels * channels);
  for (size_t p = 0; p < pixels; ++p) {
    const float* in = &rgba[4 * p];
    const double a = std::clamp(static_cast<double>(in[3]), 0.0, 1.0);
    std::uint8_t* o = &out[p * channels];
    if (keep_alpha && a <= 0.0) {
      std::fill(o, o + 4, std::uint8_t{0});
      continue;
    }
    for (int c = 0; c < 3; ++c) o[c] = byte(srgb_encode(keep_alpha ? in[c] / a : in[c]));
    if (keep_alpha) o[3] = byte(a);
  }
  return out;
}

}  // namespace synopsis
