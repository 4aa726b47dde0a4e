// picture_metadata.h — what every picture `synopsis render` and `synopsis batch` write says about
// itself (PNG/EXR attributes, the PDF title): the clip, the style, the shown poses' file frames
// and ranks in the page's order, and a one-line description, e.g.
//   synopsis:frames   "[689, 209, 869]"
//   ImageDescription  "walk.bvh: 3 key poses, frames [689, 209, 869]"
#pragma once

#include <string>
#include <vector>

#include "illustrate/render_job.h"
#include "render/image_metadata.h"

namespace synopsis {

// "[a, b, c]".
std::string list_text(const std::vector<int>& values);

// One field of every shown pose, in the page's order (e.g. &PoseReport::frame).
std::vector<int> pose_values(const StrobeReport& report, int PoseReport::*field);

// `clip` is what synopsis:clip records (the path given, or batch's path under the library);
// `extra` goes in before the description.
ImageMetadata picture_metadata(const RenderJobResult& r, const std::string& clip, const ImageMetadata& extra = {});

}  // namespace synopsis
