#include "io/frame_file.h"

#include <algorithm>
#include <cctype>
#include <string>

#include "io/exr.h"
#include "io/png.h"
#include "io/srgb8.h"
#include "util/error.h"

namespace synopsis {

namespace {

std::string extension(const std::filesystem::path& path) {
  std::string e = path.extension().string();
  std::transform(e.begin(), e.end(), e.begin(), [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  return e;
}

void write_frame_exr(const std::filesystem::path& path, const Frame& frame, const ImageMetadata& metadata) {
  const size_t n = static_cast<size_t>(frame.width) * static_cast<size_t>(frame.height);
  FloatImage image{frame.width, frame.height, {}, metadata};
  const char* colour[4] = {"R", "G", "B", "A"};
  for (int c = 0; c < 4; ++c) {
    ImageChannel ch{colour[c], std::vector<float>(n), true};
    for (size_t p = 0; p < n; ++p) ch.values[p] = frame.rgba[4 * p + static_cast<size_t>(c)];
    image.channels.push_back(std::move(ch));
  }
  image.channels.push_back({"Z", frame.depth, false});
  image.channels.push_back({"id", std::vector<float>(frame.id.begin(), frame.id.end()), false});
  image.channels.push_back({"rank", std::vector<float>(frame.rank.begin(), frame.rank.end()), false});
  const char* axis[3] = {"normal.X", "normal.Y", "normal.Z"};
  for (int c = 0; c < 3; ++c) {
    ImageChannel ch{axis[c], std::vector<float>(n), true};
    for (size_t p = 0; p < n; ++p) ch.values[p] = frame.normal[p][c];
    image.channels.push_back(std::move(ch));
  }
  write_exr(path, image);
}

void write_frame_png(const std::filesystem::path& path, const Frame& frame, const FrameFileOptions& options) {
  write_png(path, PngImage{frame.width, frame.height, options.alpha ? 4 : 3, png_pixels(frame, options)}, {},
            options.metadata);
}

}  // namespace

std::vector<std::uint8_t> png_pixels(const Frame& frame, const FrameFileOptions& options) {
  std::vector<float> rgba = frame.rgba;
  if (!options.alpha) {
    const std::vector<float> flat = flatten(frame, options.background);
    for (size_t p = 0; p < flat.size() / 3; ++p) {
      for (int c = 0; c < 3; ++c) rgba[4 * p + static_cast<size_t>(c)] = flat[3 * p + static_cast<size_t>(c)];
      rgba[4 * p + 3] = 1.0f;
    }
  }
  return srgb8_from_linear(rgba, options.alpha);
}

bool is_frame_file(const std::filesystem::path& path) {
  const std::string e = extension(path);
  return e == ".png" || e == ".exr";
}

void write_frame(const std::filesystem::path& path, const Frame& frame, const FrameFileOptions& options) {
  SYNOPSIS_CHECK(frame.width > 0 && frame.height > 0);
  const size_t n = static_cast<size_t>(frame.width) * static_cast<size_t>(frame.height);
  SYNOPSIS_CHECK(frame.rgba.size() == 4 * n && frame.depth.size() == n && frame.id.size() == n &&
                 frame.rank.size() == n && frame.normal.size() == n);
  const std::string e = extension(path);
  if (e == ".exr") return write_frame_exr(path, frame, options.metadata);
  if (e == ".png") return write_frame_png(path, frame, options);
  throw InputError(path.string() + ": expected an output file ending in .png or .exr");
}

}  // namespace synopsis
