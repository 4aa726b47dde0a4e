// clip_options.h — the options every subcommand that reads a clip shares.
#pragma once

#include <CLI/CLI.hpp>
#include <string>

#include "aspects/aspects.h"
#include "motion/clip.h"
#include "util/limits.h"

namespace synopsis::cli {

// A whole number from `low` up to the limit in force (util/limits.h), refused with the limit's
// name: "--spp: 1000000000 is more than 4096 (SYNOPSIS_MAX_SPP raises it)".
CLI::Validator up_to_limit(int low, Limit which);

// A length scale as scene files allow it: [1e-6, 1e6].
extern const CLI::Range kScaleRange;

// --up's help and choices, shared by every command that loads a clip.
extern const char* const kUpHelp;
const CLI::IsMember& up_choices();

struct ClipOptions {
  std::string path;
  LoadOptions load;
  std::string up = "auto";
  int threads = 0;

  // CLIP, --asf, --scale, --up, --threads.
  void add_to(CLI::App* command);
  // Applies --threads and loads the clip (InputError on bad files).
  Clip load_clip() const;
};

struct AnalysisOptions {
  AspectOptions aspects;
  std::string weights_file;
  bool no_smooth = false;

  // --rate, --keep-reference-frame, --no-smooth, --loess-bandwidth, --loess-degree, --weights.
  void add_to(CLI::App* command);
  // The aspect options with the weights file read in.
  AspectOptions resolve() const;
};

}  // namespace synopsis::cli
