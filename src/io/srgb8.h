// srgb8.h — from the renderer's linear light to the 8-bit sRGB of a PNG.
//
// Input: width x height pixels of linear RGBA, alpha premultiplied (the renderer's and OpenEXR's
// convention). Output: 8-bit sRGB with straight alpha (PNG's convention), or RGB composited over
// nothing (alpha dropped; the colour is what the renderer put there, e.g. its background).
// The colour is un-premultiplied first, then clamped to [0, 1], encoded with the exact sRGB curve
// (util/srgb.h), and rounded to nearest.
// Alpha is linear: round(255 a). Pixels with alpha 0 become (0, 0, 0, 0).
// Deterministic: plain double arithmetic, the same bytes everywhere.
#pragma once

#include <cstdint>
#include <span>
#include <vector>

#include "util/srgb.h"

namespace synopsis {

// `rgba` holds 4 floats a pixel; the result holds 4 (keep_alpha) or 3 bytes a pixel.
std::vector<std::uint8_t> srgb8_from_linear(std::span<const float> rgba, bool keep_alpha);

}  // namespace synopsis
