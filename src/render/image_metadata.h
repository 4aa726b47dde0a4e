// image_metadata.h — string attributes that PNG and EXR files from synopsis carry beside Software,
// e.g. {"synopsis:clip", "walk.bvh"}: a file says what it shows without a side file.
#pragma once

#include <string>
#include <utility>
#include <vector>

namespace synopsis {

using ImageMetadata = std::vector<std::pair<std::string, std::string>>;

}  // namespace synopsis
