// frame_file.h — a rendered Frame as a file: PNG for viewing, EXR for compositing.
//
// The extension decides (.png or .exr, any case); anything else is an InputError.
//   PNG  8-bit sRGB (srgb.h). With alpha: RGBA, the figure on a transparent background; without:
//        RGB, flattened over the background colour.
//   EXR  linear, ZIP: R G B A (half, premultiplied) and the AOVs Z (float, camera depth, +inf
//        where nothing is hit), id and rank (float: the front-most instance's labels, -1 where
//        none; exact as integers up to 2^24), normal.X normal.Y normal.Z (half, world space).
//        EXR always keeps alpha; flattening is for compositors to decide.
// Both carry Software and the caller's metadata (e.g. synopsis:clip, synopsis:frames,
// synopsis:ranks) and are written atomically (temporary file, then rename).
#pragma once

#include <Eigen/Core>
#include <cstdint>
#include <filesystem>
#include <vector>

#include "render/frame.h"
#include "render/image_metadata.h"

namespace synopsis {

struct FrameFileOptions {
  Eigen::Vector3f background = Eigen::Vector3f::Ones();  // linear, for a PNG without alpha
  bool alpha = false;                                    // PNG: keep alpha instead of flattening
  ImageMetadata metadata;
};

// Whether `path` names a file write_frame can write (by its extension).
bool is_frame_file(const std::filesystem::path& path);

void write_frame(const std::filesystem::path& path, const Frame& frame, const FrameFileOptions& options);

// The pixels a PNG of `frame` holds, as write_frame encodes them: 8-bit sRGB, 4 bytes a pixel
// (straight alpha) with options.alpha, else 3 (flattened over options.background).
std::vector<std::uint8_t> png_pixels(const Frame& frame, const FrameFileOptions& options);

}  // namespace synopsis
