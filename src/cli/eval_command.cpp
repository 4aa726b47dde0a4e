// synopsis eval ANNOTATIONS.json: every method on every annotated clip, scored like the paper's
// Table 1 — annotated key moments caught one to one by a pick within the tolerance, with k = moments + 2
// picks and with k = moments — per clip, then per split and kind of motion.
#include <chrono>
#include <cmath>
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

struct Tally {
  int moments = 0;
  std::map<KeyPoseMethod, int> hits, hits_at_moments;
  double random = 0, random_at_moments = 0;
  void add(const ClipScore& score) {
    moments += score.moments;
    for (const MethodScore& m : score.methods) {
      hits[m.method] += m.hits;
      hits_at_moments[m.method] += m.hits_at_moments;
    }
    random += score.random;
    random_at_moments += score.random_at_moments;
  }
};

std::string pair_text(int a, int b) { return std::to_string(a) + "/" + std::to_string(b); }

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
  std::printf("tolerance %.3f s; each cell: moments caught one to one with k = M + 2 picks / with k = M\n", tolerance);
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
  // The table's head, over the clips and again over the shares.
  const auto print_head = [&](const char* first) {
    std::printf("%-40s %-5s %-10s %4s", first, "split", "kind", "M");
    for (KeyPoseMethod m : methods) std::printf(" %9s", key_pose_method_name(m));
    std::printf(" %9s\n", "random");
  };
  print_head("clip");
  // Totals per split and kind of motion, and per split, for both k.
  std::map<std::string, std::map<std::string, Tally>> by_kind;
  std::map<std::string, Tally> by_split;
  KeyPoseOptions options = cmd.key_poses;
  options.aspects = cmd.analysis.resolve();
  for (const AnnotatedClip& a : notes.clips) {
    if (cmd.split != "all" && a.split != cmd.split) continue;
    const ClipScore score = score_clip(a, methods, options, tolerance);
    nlohmann::json row = {{"clip", a.clip},
                          {"split", a.split},
                          {"kind", a.kind},
                          {"moments", a.moments.size()},
                          {"k", score.k},
                          {"random", score.random},
                          {"random_at_moments", score.random_at_moments}};
    for (const MethodScore& m : score.methods)
      row["methods"][key_pose_method_name(m.method)] = {
          {"hits", m.hits},
          {"hits_at_moments", m.hits_at_moments},
          {"stress", m.stress ? nlohmann::json(*m.stress) : nlohmann::json(nullptr)},
          {"seconds", m.seconds}};
    report.push_back(row);
    by_kind[a.split][a.kind].add(score);
    by_split[a.split].add(score);

    const std::string name = std::filesystem::path(a.clip).stem().string().substr(0, 40);
    std::printf("%-40s %-5.5s %-10.10s %4zu", name.c_str(), a.split.c_str(), a.kind.c_str(), a.moments.size());
    for (const MethodScore& m : score.methods) std::printf(" %9s", pair_text(m.hits, m.hits_at_moments).c_str());
    std::printf(" %4.1f/%4.1f\n", score.random, score.random_at_moments);
  }
  std::printf("\nshare caught, k = M + 2 / k = M\n");
  print_head("");
  const auto print_share = [&](const std::string& split, const std::string& kind, const Tally& t) {
    std::printf("%-40s %-5.5s %-10.10s %4d", "", split.c_str(), kind.c_str(), t.moments);
    const auto share = [&](int hits) { return static_cast<int>(std::lround(100.0 * hits / t.moments)); };
    for (KeyPoseMethod m : methods)
      std::printf(" %9s", pair_text(share(t.hits.at(m)), share(t.hits_at_moments.at(m))).c_str());
    std::printf(" %4.0f/%4.0f\n", 100.0 * t.random / t.moments, 100.0 * t.random_at_moments / t.moments);
  };
  for (const auto& [split, kinds] : by_kind) {
    for (const auto& [kind, t] : kinds) print_share(split, kind, t);
    print_share(split, "all", by_split.at(split));
  }
  if (cmd.json) std::cout << report.dump(2) << "\n";
}

}  // namespace

void add_eval_command(CLI::App& app) {
  CLI::App* cmd = app.add_subcommand("eval", "Score every method against annotated key moments (paper Table 1)");
  auto state = std::make_shared<EvalCommand>();
  cmd->add_option("ANNOTATIONS", state->annotations,
                  "Annotations JSON (e.g. tests/annotations/key_moments.json): {\"tolerance\": 0.1, \"clips\": "
                  "[{\"clip\": \"path relative to the file\", \"split\": \"development\"|\"test\", \"rule\": "
                  "\"...\", \"kind\": \"jumps\", \"moments\": [{\"frame\": 715, \"label\": \"apex\"}, ...]}, ...]}; "
                  "a moment counts as caught by a pick within tolerance seconds, one pick a moment")
      ->required();
  state->analysis.add_to(cmd);
  cmd->add_option("--methods", state->methods, "Methods to score (default: all)")->delimiter(',');
  cmd->add_option("--split", state->split, "all|development|test")->capture_default_str();
  cmd->add_option("--tolerance", state->tolerance, "Seconds (default: the file's, else 0.1)")
      ->check(CLI::PositiveNumber);
  cmd->add_option("--dims", state->key_poses.embedding.dims, "Embedding dimensions (default: automatic)")
      ->check(CLI::PositiveNumber);
  cmd->add_option("--delta", state->key_poses.delta_seconds,
                  "Eq. 6 window in seconds (default: pose 0.5, the others automatic)")
      ->check(CLI::PositiveNumber);
  cmd->add_option("--gamma", state->key_poses.gamma_seconds,
                  "Eq. 8 window in seconds (default: pose 0.1, the others automatic)")
      ->check(CLI::PositiveNumber);
  cmd->add_option("--threads", state->threads, "Worker threads (0 = all cores)")->check(CLI::NonNegativeNumber);
  cmd->add_flag("--json", state->json, "Also print the table as JSON");
  cmd->callback([state] { run_eval(*state); });
}

}  // namespace synopsis::cli
