// exr.h — OpenEXR files of rendered frames: linear light, any number of named channels.
//
// What an EXR from synopsis is:
//   channels   named as the caller gives them, in that order (e.g. R G B A Z id N.x N.y N.z):
//              OpenEXR's conventions, so compositors find colour, alpha and depth by name. Each
//              channel is stored as half or float; colour can be half (plenty for display-referred
//              figures), depth, ids and normals want float (a half holds integers exactly only up
//              to 2048 and depth loses its precision far from the camera).
//   pixels     linear (no transfer curve), rows top to bottom, as given. Alpha is premultiplied,
//              as OpenEXR defines it.
//   metadata   Software = "synopsis <version>" always, plus the caller's string attributes (e.g.
//              "synopsis:clip", "synopsis:frames"), which every EXR reader lists.
//   writing    ZIP compression (lossless), encoded in memory and written through
//              write_file_atomically: the file appears whole or not at all; the bytes depend only
//              on the pixels and the metadata.
//
// read_exr reads any EXR back into the same form (every channel as float), for tests and tools.
//
// Errors: an image with no channels, channels of the wrong size or duplicate names fails
// SYNOPSIS_CHECK (the pixels come from synopsis); output failures and unreadable files throw
// InputError naming the path.
#pragma once

#include <filesystem>
#include <string>
#include <vector>

#include "render/image_metadata.h"

namespace synopsis {

struct ImageChannel {
  std::string name;
  std::vector<float> values;  // width x height, row-major
  bool half = false;          // stored as half (16-bit float) rather than float
};

struct FloatImage {
  int width = 0;
  int height = 0;
  std::vector<ImageChannel> channels;
  ImageMetadata metadata;

  const ImageChannel* find(const std::string& name) const;
};

void write_exr(const std::filesystem::path& path, const FloatImage& image);

FloatImage read_exr(const std::filesystem::path& path);

}  // namespace synopsis
