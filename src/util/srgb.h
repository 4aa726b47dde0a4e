// srgb.h — the sRGB transfer curve (IEC 61966-2-1), both ways. Colours are written in sRGB (what
// a colour picker shows: scene files, materials, layouts, pages) and shaded in linear light; the
// PNG writer encodes the renderer's linear light back (io/srgb8.h).
// Deterministic: plain double arithmetic, the same bits everywhere.
#pragma once

#include <Eigen/Core>

namespace synopsis {

// Linear [0, 1] -> sRGB [0, 1]: 12.92 x below 0.0031308, 1.055 x^(1/2.4) - 0.055 above. Clamped;
// NaN gives 0.
double srgb_encode(double linear);
// The inverse: x / 12.92 up to 0.04045, ((x + 0.055) / 1.055)^2.4 above. Clamped.
double srgb_decode(double encoded);
// A colour decoded channel by channel.
Eigen::Vector3f linear_from_srgb(const Eigen::Vector3f& srgb);

}  // namespace synopsis
