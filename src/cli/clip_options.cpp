#include "cli/clip_options.h"

#include <iostream>

#include "util/parallel.h"

namespace synopsis::cli {

CLI::Validator up_to_limit(int low, Limit which) {
  return CLI::Validator(
      [low, which](std::string& text) -> std::string {
        long long value = 0;
        if (!CLI::detail::lexical_cast(text, value)) return "expected a whole number, found '" + text + "'";
        if (value < low) return text + " is less than " + std::to_string(low);
        if (value > limit(which))
          return text + " is more than " + std::to_string(limit(which)) + " (" + limit_variable(which) + " raises it)";
        return {};
      },
      "[" + std::to_string(low) + "..limit]");
}

const CLI::Range kScaleRange(1e-6, 1e6);

const char* const kUpHelp = "The file's up axis: auto (read from the motion), y or z";

const CLI::IsMember& up_choices() {
  static const CLI::IsMember choices({"auto", "y", "z"});
  return choices;
}

void ClipOptions::add_to(CLI::App* command) {
  command->add_option("CLIP", path, "Motion clip: a .bvh file, or an .amc file with its .asf beside it")->required();
  command->add_option("--asf", load.asf_path, "Skeleton (.asf) for an .amc clip, if not found beside it");
  command->add_option("--scale", load.scale, "Multiply every length by this factor")
      ->check(kScaleRange)
      ->capture_default_str();
  command->add_option("--up", up, kUpHelp)->check(up_choices())->capture_default_str();
  command->add_option("--threads", threads, "Worker threads (0 = all cores); results do not depend on it")
      ->check(CLI::NonNegativeNumber)
      ->capture_default_str();
}

Clip ClipOptions::load_clip() const {
  set_thread_count(threads);
  LoadOptions with_up = load;
  with_up.up = up_axis_named(up);
  Clip clip = synopsis::load_clip(path, with_up);
  for (const std::string& w : clip.warnings) std::cerr << "warning: " << w << "\n";
  return clip;
}

void AnalysisOptions::add_to(CLI::App* command) {
  command->add_option("--rate", aspects.analysis_rate, "Analysis frame rate in frames per second (0 = file rate)")
      ->check(CLI::NonNegativeNumber)
      ->capture_default_str();
  command->add_flag("--keep-reference-frame", aspects.keep_reference_frame,
                    "Analyse a detected leading reference pose (cgspeed T-pose) as motion");
  command->add_flag("--no-smooth", no_smooth, "Skip Loess smoothing of the motion");
  command->add_option("--loess-bandwidth", aspects.loess_bandwidth, "Loess half-window in seconds")
      ->check(CLI::PositiveNumber)
      ->capture_default_str();
  command->add_option("--loess-degree", aspects.loess_degree, "Loess local polynomial degree")
      ->check(CLI::Range(1, 2))
      ->capture_default_str();
  command->add_option("--weights", weights_file,
                      "JSON joint weights: {\"Head\": 2, \"angles\": {\"LeftHand\": 0}} replaces the default rule");
}

AspectOptions AnalysisOptions::resolve() const {
  AspectOptions out = aspects;
  out.smooth = !no_smooth;
  if (!weights_file.empty()) out.weight_overrides = read_joint_weight_overrides(weights_file);
  return out;
}

}  // namespace synopsis::cli
