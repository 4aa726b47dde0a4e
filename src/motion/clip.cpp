#include "motion/clip.h"

#include <algorithm>
#include <cctype>
#include <filesystem>
#include <vector>

#include "motion/asf_amc.h"
#include "motion/bvh.h"
#include "util/error.h"
#include "util/text_scanner.h"

namespace synopsis {
namespace {

namespace fs = std::filesystem;

std::string lower_extension(const fs::path& path) {
  std::string ext = path.extension().string();
  for (char& c : ext) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  return ext;
}

}  // namespace

const char* format_name(ClipFormat format) { return format == ClipFormat::kBvh ? "bvh" : "amc"; }

std::string find_asf_for(const std::string& amc_path) {
  const fs::path amc(amc_path);
  const fs::path dir = amc.parent_path();
  const fs::path folder = dir.empty() ? fs::path(".") : dir;
  std::vector<fs::path> asfs;  // file names
  std::error_code ec;
  for (fs::directory_iterator it(folder, ec), end; !ec && it != end; it.increment(ec))
    if (lower_extension(it->path()) == ".asf" && it->is_regular_file(ec)) asfs.push_back(it->path().filename());
  std::sort(asfs.begin(), asfs.end());

  // CMU names trials `<subject>_<trial>.amc` beside `<subject>.asf`; other collections put more
  // underscores in both, so try every prefix that ends before an '_', longest first.
  const std::string stem = amc.stem().string();
  std::string tried;
  for (size_t end = stem.size(); end != std::string::npos && end > 0; end = stem.rfind('_', end - 1)) {
    const std::string prefix = stem.substr(0, end);
    tried += prefix + ".asf, ";
    for (const fs::path& asf : asfs)
      if (asf.stem().string() == prefix) return (dir / asf).string();
  }
  if (asfs.size() == 1) return (dir / asfs[0]).string();
  throw InputError(amc_path + ": no skeleton .asf found beside it (looked for " + tried + "then for the only .asf in " +
                   folder.string() + ", found " + std::to_string(asfs.size()) + "); give one with --asf FILE");
}

Clip load_clip(const std::string& path, const LoadOptions& options) {
  Clip clip;
  clip.path = path;
  const std::string ext = lower_extension(path);
  if (ext == ".bvh") {
    if (!options.asf_path.empty())
      throw InputError(path, 0, 0, "a BVH file carries its own skeleton; --asf is only for .amc clips");
    BvhData data = read_bvh(path, options.scale);
    clip.format = ClipFormat::kBvh;
    clip.skeleton_path = path;
    clip.skeleton = std::move(data.skeleton);
    clip.motion = std::move(data.motion);
    clip.warnings = std::move(data.warnings);
  } else if (ext == ".amc") {
    // The motion is read first so that a missing .amc is reported as missing, not as skeletonless.
    const std::string amc = read_text_file(path);
    clip.format = ClipFormat::kAmc;
    clip.skeleton_path = options.asf_path.empty() ? find_asf_for(path) : options.asf_path;
    const std::string asf = read_text_file(clip.skeleton_path);
    AsfAmcData data = parse_asf_amc(asf, clip.skeleton_path, amc, path, options.scale);
    clip.skeleton = std::move(data.skeleton);
    clip.motion = std::move(data.motion);
  } else {
    throw InputError(path, 0, 0, "expected a .bvh or .amc file");
  }
  clip.convention = settle_convention(options.up, &clip.skeleton, &clip.motion);
  return clip;
}

}  // namespace synopsis
