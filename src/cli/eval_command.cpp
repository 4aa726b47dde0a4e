// synopsis eval ANNOTATIONS.json: every method on every annotated clip, scored like the paper's
// Table 1 — annotated key moments caught one to one by a pick within the tolerance, k = moments + 2.
#include <chrono>
#include <cstdio>
#include <filesystem>
#include <iostream>
#include <map>
#include <memory>
#include <nlohmann/json.hpp>

#include "cli/clip_options.h"
#include "cli/commands.h"
#include "pipeline/evaluation.h"
#include "pipeline/key_poses.h"
#include "util/error.h"
#include "util/parallel.h"

namespace synopsis::cli {

namespace {

struct EvalCommand {
  std::string annotations;
  AnalysisOptions analysis;
  KeyPoseOptions key_poses;
  std::vector<std::string> methods;
  std::string split = "all";
  double tolerance = 0.0;
  int threads = 0;
  bool json = false;
};

struct Cell {
  int hits = 0;
  double stress = -1;  // < 0: none
  double seconds = 0;
};

void run_eval(const EvalCommand& cmd) {
  set_thread_count(cmd.threads);
  const Annotations notes = read_annotations(cmd.annotations);
  const double tolerance = cmd.tolerance > 0 ? cmd.tolerance : notes.tolerance;
  std::vector<KeyPoseMethod> methods;
  for (const std::string& m : cmd.methods) methods.push_back(parse_key_pose_method(m));
  if (methods.empty()) methods = all_key_pose_methods();
  if (cmd.split != "all" && cmd.split != "development" && cmd.split != "test")
    throw InputError("--split: expected all, development or test");

  nlohmann::json report = nlohmann::json::array();
  std::printf("tolerance %.3f s, k = moments + 2; hits = moments caught one to one\n", tolerance);
  // A setting is given to the methods that use it (pipeline/key_poses.h method_uses), and the
  // table says which those are.
  const auto applies = [&](MethodSetting setting) {
    std::string names;
    for (KeyPoseMethod m : methods)
      if (method_uses(m, setting)) names += (names.empty() ? "" : ", ") + std::string(key_pose_method_name(m));
    return names;
  };
  const bool dims = cmd.key_poses.embedding.dims > 0,
             windows = cmd.key_poses.delta_seconds > 0 || cmd.key_poses.gamma_seconds > 0;
  if ((dims && applies(MethodSetting::kDims).empty()) || (windows && applies(MethodSetting::kSelection).empty()))
    throw InputError(std::string("eval: no method scored uses ") +
                     (dims && applies(MethodSetting::kDims).empty() ? "--dims" : "--delta / --gamma") +
                     "; add a method that does (--methods)");
  if (dims) std::printf("dims %d: for %s\n", cmd.key_poses.embedding.dims, applies(MethodSetting::kDims).c_str());
  if (windows) std::printf("delta / gamma: for %s\n", applies(MethodSetting::kSelection).c_str());
  std::printf("\n");
  std::printf("%-44s %-5s %4s", "clip", "split", "M");
  for (KeyPoseMethod m : methods) std::printf(" %9s", key_pose_method_name(m));
  std::printf(" %9s\n", "random");
  std::map<KeyPoseMethod, int> total_hits;
  int total_moments = 0;
  double total_random = 0;
  KeyPoseOptions options = cmd.key_poses;
  options.aspects = cmd.analysis.resolve();
  for (const AnnotatedClip& a : notes.clips) {
    if (cmd.split != "all" && a.split != cmd.split) continue;
    const ClipScore score = score_clip(a, methods, options, tolerance);
    nlohmann::json row = {{"clip", a.clip}, {"split", a.split}, {"moments", a.moments.size()}, {"k", score.k}};
    std::map<KeyPoseMethod, Cell> cells;
    for (const MethodScore& m : score.methods) {
      cells[m.method] = {m.hits, m.stress.value_or(-1.0), m.seconds};
      total_hits[m.method] += m.hits;
      row["methods"][key_pose_method_name(m.method)] = {
          {"hits", m.hits},
          {"stress", m.stress ? nlohmann::json(*m.stress) : nlohmann::json(nullptr)},
          {"seconds", m.seconds}};
    }
    const double chance = score.random;
    row["random"] = chance;
    total_random += chance;
    total_moments += static_cast<int>(a.moments.size());
    report.push_back(row);

    const std::string name = std::filesystem::path(a.clip).stem().string().substr(0, 44);
    std::printf("%-44s %-5.5s %4zu", name.c_str(), a.split.c_str(), a.moments.size());
    for (KeyPoseMethod m : methods) std::printf(" %9d", cells[m].hits);
    std::printf(" %9.1f\n", chance);
    std::printf("%-44s %-5s %4s", "  stress-1 / seconds", "", "");
    for (KeyPoseMethod m : methods) {
      char text[32];
      if (cells[m].stress >= 0) std::snprintf(text, sizeof text, "%.3f/%.2f", cells[m].stress, cells[m].seconds);
      else std::snprintf(text, sizeof text, "-/%.2f", cells[m].seconds);
      std::printf(" %9s", text);
    }
    std::printf("\n");
  }
  std::printf("%-44s %-5s %4d", "total caught", "", total_moments);
  for (KeyPoseMethod m : methods) std::printf(" %9d", total_hits[m]);
  std::printf(" %9.1f\n%-44s %-5s %4s", total_random, "share caught", "", "");
  for (KeyPoseMethod m : methods) std::printf(" %8.0f%%", 100.0 * total_hits[m] / std::max(1, total_moments));
  std::printf(" %8.0f%%\n", 100.0 * total_random / std::max(1, total_moments));
  if (cmd.json) std::cout << report.dump(2) << "\n";
}

}  // namespace

void add_eval_command(CLI::App& app) {
  CLI::App* cmd = app.add_subcommand("eval", "Score every method against annotated key moments (paper Table 1)");
  auto state = std::make_shared<EvalCommand>();
  cmd->add_option("ANNOTATIONS", state->annotations, "Annotations JSON (e.g. tests/annotations/cmu_key_moments.json)")
      ->required();
  state->analysis.add_to(cmd);
  cmd->add_option("--methods", state->methods, "Methods to score (default: all)")->delimiter(',');
  cmd->add_option("--split", state->split, "all|development|test")->capture_default_str();
  cmd->add_option("--tolerance", state->tolerance, "Seconds (default: the file's, else 0.1)")
      ->check(CLI::PositiveNumber);
  cmd->add_option("--dims", state->key_poses.embedding.dims, "Embedding dimensions (default: automatic)")
      ->check(CLI::PositiveNumber);
  cmd->add_option("--delta", state->key_poses.delta_seconds, "Eq. 6 window in seconds (default: automatic)")
      ->check(CLI::PositiveNumber);
  cmd->add_option("--gamma", state->key_poses.gamma_seconds, "Eq. 8 window in seconds (default: automatic)")
      ->check(CLI::PositiveNumber);
  cmd->add_option("--threads", state->threads, "Worker threads (0 = all cores)")->check(CLI::NonNegativeNumber);
  cmd->add_flag("--json", state->json, "Also print the table as JSON");
  cmd->callback([state] { run_eval(*state); });
}

}  // namespace synopsis::cli
