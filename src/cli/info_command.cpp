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

// "+z", "-y": the file's up axis as the flag --up names it.
std::string axis_name(const Eigen::Vector3d& up) {
  int axis = 0;
  up.cwiseAbs().maxCoeff(&axis);
  return std::string(up[axis] < 0 ? "-" : "+") + "xyz"[axis];
}

void print_height(const char* label, double height, const Convention& c) {
  std::cout << label << height << " units = " << height * c.metres_per_unit << " m\n";
}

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
    const Convention& c = clip.convention;
    out["up"] = {{"file_axis", axis_name(c.file_up)}, {"detected", c.up_detected}};
    out["standing_height"] = c.standing_height;
    out["units"] = {{"guess", c.units.name}, {"metres_per_unit", c.metres_per_unit}};
    out["rest_frame"] = c.rest_frame >= 0 ? nlohmann::json(c.rest_frame) : nlohmann::json(nullptr);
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
            << "up:              " << axis_name(clip.convention.file_up) << " in the file ("
            << (clip.convention.up_detected ? "detected; --up sets it" : "as --up says") << "), turned to +y\n"
            << "rest pose:       "
            << (clip.convention.rest_frame >= 0
                    ? "the file's is not a body; rebased on frame " + std::to_string(clip.convention.rest_frame)
                    : std::string("the file's"))
            << "\n";
  print_height("rest height:     ", s.rest_height, clip.convention);
  print_height("standing height: ", clip.convention.standing_height, clip.convention);
  std::cout << "units (guess):   " << clip.convention.units.name
            << (clip.convention.units.metres_per_unit > 0 ? "" : " (taken as a person 1.75 m tall)") << "\n"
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
