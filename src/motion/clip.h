// clip.h — one loaded motion clip, whatever its file format.
//
// load_clip() is the one entry point the rest of synopsis uses: it picks the parser by extension
// (.bvh; .amc with its .asf skeleton found beside it) and returns the same Skeleton + Motion,
// turned Y-up and with a rest pose that is a body (convention.h).
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "motion/convention.h"
#include "motion/motion.h"
#include "motion/skeleton.h"

namespace synopsis {

enum class ClipFormat { kBvh, kAmc };
const char* format_name(ClipFormat format);  // "bvh" | "amc"

struct LoadOptions {
  double scale = 1.0;         // multiplies every length (offsets, translations)
  std::string asf_path;       // for .amc: the skeleton file; empty = find it beside the .amc
  UpAxis up = UpAxis::kAuto;  // the file's up axis; kAuto reads it from the motion
};

struct Clip {
  std::string path;  // as given by the user
  ClipFormat format = ClipFormat::kBvh;
  std::string skeleton_path;  // the .asf for AMC clips; same as path for BVH
  Skeleton skeleton;
  Motion motion;
  Convention convention;              // what the loader found and did (convention.h)
  std::vector<std::string> warnings;  // what was read past or guessed, one line each: "file:line: ..."
};

// Throws InputError for anything wrong with the files.
Clip load_clip(const std::string& path, const LoadOptions& options = {});

// The .asf that goes with an .amc: the file given, else `<subject>.asf` beside it where the .amc
// is named `<subject>_<trial>...amc`, else the only .asf in its folder. Throws InputError if none.
std::string find_asf_for(const std::string& amc_path);

}  // namespace synopsis
