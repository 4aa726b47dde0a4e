// synopsis diff A B [-o out/diff.png] [--report diff.json] [--poses K] [--tolerance M]
// [--time-tolerance S] [--json]: whether two takes of a motion differ at A's key poses
// (pipeline/motion_diff.h), drawn side by side and overlaid (illustrate/diff_page.h). Exit code as
// diff(1): 0 when every key pose agrees, 1 when some differ, 2 on bad input.
#include <cstdio>
#include <iostream>
#include <memory>
#include <nlohmann/json.hpp>

#include "cli/clip_options.h"
#include "cli/commands.h"
#include "illustrate/diff_page.h"
#include "io/atomic_file.h"
#include "io/page_file.h"
#include "pipeline/motion_diff.h"
#include "scene/scene_file.h"
#include "util/error.h"
#include "util/parallel.h"

namespace synopsis::cli {

namespace {

struct DiffCommand {
  std::string a, b, output, report, method = "pose";
  AnalysisOptions analysis;
  int poses = 7, threads = 0, width = 1400, spp = 16;
  double tolerance = 0.02, time_tolerance = 0.0;
  bool json = false, no_outline = false;
};

Clip load(const std::string& path) {
  Clip clip = load_clip(path);
  for (const std::string& w : clip.warnings) std::cerr << "warning: " << w << "\n";
  return clip;
}

const std::string& joint_name(const Clip& clip, int joint) { return clip.skeleton.names[static_cast<size_t>(joint)]; }

nlohmann::json to_json(const Clip& a, const Clip& b, const MotionDiff& d, const DiffPage& page,
                       const DiffCommand& cmd) {
  const double m = d.metres_per_unit;
  nlohmann::json j;
  j["a"] = a.path;
  j["b"] = b.path;
  j["units"] = {{"name", a.convention.units.name}, {"metres_per_unit", m}};
  j["tolerance_metres"] = cmd.tolerance;
  j["time_tolerance_seconds"] = cmd.time_tolerance > 0 ? nlohmann::json(cmd.time_tolerance) : nlohmann::json(nullptr);
  j["differs"] = d.differs();
  j["warp"] = {{"mean_distance_metres", d.warp.cost},
               {"b_first_frame", d.b_frames[static_cast<size_t>(d.warp.path.front().second)]},
               {"b_last_frame", d.b_frames[static_cast<size_t>(d.warp.path.back().second)]}};
  j["key_poses"] = nlohmann::json::array();
  for (size_t i = 0; i < d.poses.size(); ++i) {
    const PoseDifference& p = d.poses[i];
    const JointDifference& worst = p.joints[static_cast<size_t>(p.worst)];
    const JointDifference& turned = p.joints[static_cast<size_t>(p.most_rotated)];
    nlohmann::json joints = nlohmann::json::array();
    for (const JointDifference& jd : p.joints)
      joints.push_back({{"joint", joint_name(a, jd.joint_a)},
                        {"distance", jd.distance},
                        {"distance_metres", jd.distance * m},
                        {"rotation_degrees", jd.rotation}});
    j["key_poses"].push_back(
        {{"rank", p.a.rank},
         {"a_frame", p.a.frame},
         {"a_time", p.a.time},
         {"b_frame", p.b_frame},
         {"b_time", p.b_time},
         {"offset", p.offset},
         {"at_b_end", p.at_b_end},
         {"differs", p.differs},
         {"max_distance",
          {{"units", p.max_distance}, {"metres", p.max_distance * m}, {"joint", joint_name(a, worst.joint_a)}}},
         {"rms_distance", {{"units", p.rms_distance}, {"metres", p.rms_distance * m}}},
         {"most_rotated", {{"joint", joint_name(a, turned.joint_a)}, {"degrees", turned.rotation}}},
         {"image", {{"pixels_differ", page.images[i].pixels_differ}, {"ssim", page.images[i].ssim}}},
         {"joints", joints}});
  }
  return j;
}

void print_table(const Clip& a, const Clip& b, const MotionDiff& d, const DiffPage& page, const DiffCommand& cmd) {
  std::printf("%s -> %s: %zu key poses of A, tolerance %.3f m", a.path.c_str(), b.path.c_str(), d.poses.size(),
              cmd.tolerance);
  if (cmd.time_tolerance > 0) std::printf(" and %.3f s", cmd.time_tolerance);
  std::printf("\n%5s %8s %8s %8s %8s %8s %10s %-16s %-16s %7s %6s  %s\n", "rank", "A frame", "A time", "B frame",
              "B time", "offset", "max (m)", "moved most", "turned most", "pixels", "SSIM", "verdict");
  for (size_t i = 0; i < d.poses.size(); ++i) {
    const PoseDifference& p = d.poses[i];
    const JointDifference& turned = p.joints[static_cast<size_t>(p.most_rotated)];
    const std::string rotated = joint_name(a, turned.joint_a) + " " + std::to_string(std::lround(turned.rotation));
    std::printf("%5d %8d %8.3f %8d %8.3f %+8.3f %10.4f %-16s %-16s %7.3f %6.3f  %s%s\n", p.a.rank, p.a.frame, p.a.time,
                p.b_frame, p.b_time, p.offset, p.max_distance * d.metres_per_unit,
                joint_name(a, p.joints[static_cast<size_t>(p.worst)].joint_a).c_str(), rotated.c_str(),
                page.images[i].pixels_differ, page.images[i].ssim, p.differs ? "differs" : "agrees",
                p.at_b_end ? " (at B's end)" : "");
  }
  const long differ = std::count_if(d.poses.begin(), d.poses.end(), [](const PoseDifference& p) { return p.differs; });
  std::printf("%s\n",
              differ == 0
                  ? "every key pose agrees"
                  : (std::to_string(differ) + " of " + std::to_string(d.poses.size()) + " key poses differ").c_str());
}

void run_diff(const DiffCommand& cmd) {
  if (!cmd.output.empty() && !is_page_file(cmd.output))
    throw InputError(cmd.output + ": expected an output file ending in .png, .exr, .pdf or .svg");
  set_thread_count(cmd.threads);
  MotionDiffOptions options;
  options.key_poses.method = parse_key_pose_method(cmd.method);
  options.key_poses.aspects = cmd.analysis.resolve();
  options.key_poses.selection.poses = cmd.poses;
  options.tolerance = cmd.tolerance;
  options.time_tolerance = cmd.time_tolerance;
  const Clip a = load(cmd.a), b = load(cmd.b);
  const MotionDiff diff = diff_motions(a, b, options);
  DiffPageOptions picture;
  picture.width = cmd.width;
  picture.spp = cmd.spp;
  picture.outline = !cmd.no_outline;
  picture.tolerance = cmd.tolerance;
  const DiffPage page = render_diff_page(a, b, diff, strobe_look(SceneSpec{}), picture);
  const nlohmann::json report = to_json(a, b, diff, page, cmd);

  if (!cmd.output.empty())
    write_page(cmd.output, page.page,
               {{"synopsis:a", a.path}, {"synopsis:b", b.path}, {"synopsis:differs", diff.differs() ? "yes" : "no"}});
  if (!cmd.report.empty()) write_file_atomically(cmd.report, report.dump(2) + "\n");
  if (cmd.json) std::cout << report.dump(2) << "\n";
  else print_table(a, b, diff, page, cmd);
  if (diff.differs()) throw ExitStatus{1};
}

}  // namespace

void add_diff_command(CLI::App& app) {
  CLI::App* cmd = app.add_subcommand(
      "diff", "Whether two takes of a motion differ at A's key poses (exit 0 same, 1 different, 2 bad input)");
  auto state = std::make_shared<DiffCommand>();
  cmd->add_option("A", state->a, "The reference clip (.bvh, or .amc with its .asf beside it)")->required();
  cmd->add_option("B", state->b, "The clip to compare: the same skeleton, perhaps retimed, trimmed or longer")
      ->required();
  cmd->add_option("-o,--output", state->output,
                  "Picture: A's key poses, B's at the same moments and both overlaid (.png, .exr, .pdf, .svg)");
  cmd->add_option("--report", state->report, "Write the comparison as JSON, per key pose and joint");
  cmd->add_flag("--json", state->json, "Print the JSON report instead of a table");
  cmd->add_option("--poses", state->poses, "Key poses of A to compare")
      ->check(CLI::Range(1, 64))
      ->capture_default_str();
  cmd->add_option("--method", state->method, key_pose_method_list())->capture_default_str();
  cmd->add_option("--tolerance", state->tolerance,
                  "Metres: a key pose differs when a joint is farther from A's than this")
      ->check(CLI::NonNegativeNumber)
      ->capture_default_str();
  cmd->add_option("--time-tolerance", state->time_tolerance,
                  "Seconds: a moment B has farther from A's time than this differs too (default: time is not compared)")
      ->check(CLI::PositiveNumber);
  cmd->add_option("--width", state->width, "Picture width in pixels at most (columns up to 300 pixels)")
      ->check(up_to_limit(200, Limit::kImageSide))
      ->capture_default_str();
  cmd->add_option("--spp", state->spp, "Samples per pixel")->check(up_to_limit(1, Limit::kSpp))->capture_default_str();
  cmd->add_flag("--no-outline", state->no_outline, "No ink lines");
  cmd->add_option("--threads", state->threads, "Worker threads (0 = all cores); the output does not depend on it")
      ->check(CLI::NonNegativeNumber)
      ->capture_default_str();
  state->analysis.add_to(cmd);
  cmd->callback([state] { run_diff(*state); });
}

}  // namespace synopsis::cli
