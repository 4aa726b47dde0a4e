#include "illustrate/picture_metadata.h"

#include <filesystem>

namespace synopsis {

std::string list_text(const std::vector<int>& values) {
  std::string s = "[";
  for (size_t i = 0; i < values.size(); ++i) s.append(i ? ", " : "").append(std::to_string(values[i]));
  return s + "]";
}

std::vector<int> pose_values(const StrobeReport& report, int PoseReport::*field) {
  std::vector<int> values;
  for (const PoseReport& p : report.poses) values.push_back(p.*field);
  return values;
}

ImageMetadata picture_metadata(const RenderJobResult& r, const std::string& clip, const ImageMetadata& extra) {
  const std::vector<int> frames = pose_values(r.report, &PoseReport::frame),
                         ranks = pose_values(r.report, &PoseReport::rank);
  ImageMetadata m = {{"synopsis:clip", clip},
                     {"synopsis:style", style_name(r.plan.style)},
                     {"synopsis:frames", list_text(frames)},
                     {"synopsis:ranks", list_text(ranks)}};
  m.insert(m.end(), extra.begin(), extra.end());
  m.emplace_back("ImageDescription", std::filesystem::path(clip).filename().string() + ": " +
                                         std::to_string(frames.size()) + " key poses, frames " + list_text(frames));
  return m;
}

}  // namespace synopsis
