// png.h — the one PNG encoder behind every figure synopsis draws.
//
// What a PNG from synopsis is:
//   pixels     8-bit sRGB, rows top to bottom; RGB, or RGBA with straight (not premultiplied)
//              alpha when the source has an alpha channel.
//   metadata   Software = "synopsis <version>" always; Description (OpenImageIO's
//              "ImageDescription") when one is given, e.g. the figure's title, so a file says what
//              it shows without opening it; and any further string attributes (text chunks).
//   writing    encoded in memory, then written through write_file_atomically (atomic_file.h):
//              the file appears whole or not at all. The bytes depend only on the pixels and the
//              metadata, so re-rendering a figure gives the same file.
//
// Sources: an 8-bit buffer (PngImage), or a cairo image surface: CAIRO_FORMAT_RGB24 gives RGB,
// CAIRO_FORMAT_ARGB32 gives RGBA (cairo premultiplies; the PNG gets straight alpha).
//
// Errors: an empty image, a buffer of the wrong size, a channel count other than 3 or 4, a surface
// of another format or in an error state (cairo could not create it, e.g. too large) fails
// SYNOPSIS_CHECK (the pixels come from synopsis itself); output failures throw InputError (the
// path comes from the user).
#pragma once

#include <cstdint>
#include <filesystem>
#include <span>
#include <string_view>

#include "render/image_metadata.h"

// cairo's own declaration, repeated so that including png.h does not need cairo's headers.
typedef struct _cairo_surface cairo_surface_t;

namespace synopsis {

// width x height pixels of `channels` interleaved bytes each, row-major, no padding.
struct PngImage {
  int width = 0;
  int height = 0;
  int channels = 3;  // 3 = RGB, 4 = RGBA (straight alpha)
  std::span<const std::uint8_t> pixels;
};

void write_png(const std::filesystem::path& path, const PngImage& image, std::string_view description = {},
               const ImageMetadata& metadata = {});

// Flushes the surface and writes its pixels.
void write_png(const std::filesystem::path& path, cairo_surface_t* surface, std::string_view description = {});

}  // namespace synopsis
