// colormap.h — the colour scale of the heatmaps.
//
// Turbo (Anton Mikhailov, Google, 2019): dark blue at 0 through cyan, green, yellow and orange to
// dark red at 1, with perceptually even steps and no dark band in the middle, so "hot =
// dissimilar" reads at a glance. turbo(0) = (48, 18, 59), turbo(1) = (122, 4, 3).
// Values outside [0, 1] clamp; NaN maps to 0.
#pragma once

#include <cstdint>

namespace synopsis {

struct Rgb8 {
  uint8_t r = 0, g = 0, b = 0;
  friend bool operator==(const Rgb8&, const Rgb8&) = default;
};

// 8-bit sRGB colour of x.
Rgb8 turbo(double x);

}  // namespace synopsis
