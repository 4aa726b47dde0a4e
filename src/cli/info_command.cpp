// synopsis info CLIP [--json]: what a clip holds.
#include <iomanip>
#include <iostream>
#include <memory>
#include <nlohmann/json.hpp>

#include "cli/clip_options.h"
#include "cli/commands.h"
#include "motion/clip_summary.h"

namespace synopsis::cli {

namespace {

nlohmann::json vec(const Eigen::Vector3d& v) { return {v.x(), v.y(), v.z()}; }

void run_info(const ClipOptions& options, bool json) {
  const Clip clip = options.load_clip();
  const ClipSummary s = summarize(clip);
  if (json) {
    nlohmann::json out;
    out["clip"] = clip.path;
    out["format"] = format_name(clip.format);
    out["skeleton"] = clip.skeleton_path;
    out["frames"] = s.frames;
    out["frame_time"] = s.frame_time;
    out["frame_rate"] = 1.0 / s.frame_time;
    out["duration"] = s.duration;
    out["joints"] = clip.skeleton.names;
    out["parents"] = clip.skeleton.parents;
    out["end_sites"] = clip.skeleton.end_sites.size();
    out["reference_frame"] = s.reference_frame ? nlohmann::json(*s.reference_frame) : nlohmann::json(nullptr);
    out["bbox"] = {vec(s.bbox_min), vec(s.bbox_max)};
    out["rest_height"] = s.rest_height;
    out["units"] = {{"guess", s.units.name}, {"metres_per_unit", s.units.metres_per_unit}};
    std::cout << out.dump(2) << "\n";
    return;
  }
  std::cout << std::setprecision(6);
  std::cout << "clip:            " << clip.path << " (" << format_name(clip.format) << ")\n";
  if (clip.format == ClipFormat::kAmc) std::cout << "skeleton:        " << clip.skeleton_path << "\n";
  std::cout << "frames:          " << s.frames << " (0.." << s.frames - 1 << ")\n"
            << "frame time:      " << s.frame_time << " s (" << 1.0 / s.frame_time << " fps)\n"
            << "duration:        " << s.duration << " s\n"
            << "reference frame: "
            << (s.reference_frame
                    ? std::to_string(*s.reference_frame) + " (skipped by the analysis; --keep-reference-frame keeps it)"
                    : std::string("none"))
            << "\n"
            << "bounding box:    [" << s.bbox_min.transpose() << "] .. [" << s.bbox_max.transpose() << "]\n"
            << "rest height:     " << s.rest_height << " units";
  if (s.units.metres_per_unit > 0) std::cout << " = " << s.rest_height * s.units.metres_per_unit << " m";
  std::cout << "\nunits (guess):   " << s.units.name << "\n"
            << "joints:          " << clip.skeleton.joint_count() << " + " << clip.skeleton.end_sites.size()
            << " end sites\n";
  for (int j = 0; j < clip.skeleton.joint_count(); ++j) {
    const int p = clip.skeleton.parents[j];
    std::cout << "  " << std::setw(3) << j << " " << std::left << std::setw(18) << clip.skeleton.names[j] << std::right
              << (p < 0 ? std::string("(root)") : "<- " + clip.skeleton.names[p]) << "\n";
  }
}

}  // namespace

void add_info_command(CLI::App& app) {
  CLI::App* cmd =
      app.add_subcommand("info", "Joints, frames, frame time, duration, reference frame, bounding box, units");
  auto options = std::make_shared<ClipOptions>();
  auto json = std::make_shared<bool>(false);
  options->add_to(cmd);
  cmd->add_flag("--json", *json, "Print one JSON object instead of text");
  cmd->callback([options, json] { run_info(*options, *json); });
}

}  // namespace synopsis::cli
