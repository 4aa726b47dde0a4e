// synopsis aspects CLIP -o DIR [--raw]: the four affinity matrices as heatmaps (and raw matrices).
#include <filesystem>
#include <iostream>
#include <memory>
#include <nlohmann/json.hpp>

#include "affinity/affinity.h"
#include "cli/clip_options.h"
#include "cli/commands.h"
#include "figures/heatmap.h"
#include "io/atomic_file.h"
#include "io/npy.h"

namespace synopsis::cli {

namespace {

struct AspectsCommand {
  ClipOptions clip;
  AnalysisOptions analysis;
  AffinityOptions affinity;
  std::string out_dir = "out/aspects";
  bool raw = false;
};

// aspects.json: how to read the matrices — which file frame each row is, and what went in.
nlohmann::json describe(const Clip& clip, const Aspects& aspects, const AffinityOptions& affinity) {
  nlohmann::json j;
  j["clip"] = clip.path;
  j["frames"] = aspects.frames;
  j["frame_time"] = aspects.frame_time;
  j["file_frame_time"] = clip.motion.frame_time;
  j["reference_frame"] =
      aspects.skipped_reference_frame ? nlohmann::json(*aspects.skipped_reference_frame) : nlohmann::json(nullptr);
  j["time_window"] = affinity.time_window;
  for (AspectKind kind : kAllAspects) {
    nlohmann::json blocks = nlohmann::json::array();
    for (const FeatureBlock& b : aspects[kind].blocks)
      blocks.push_back({{"joint", clip.skeleton.names[b.joint]}, {"columns", b.width}, {"weight", b.weight}});
    j["aspects"][aspect_name(kind)] = {{"matrix", std::string(aspect_name(kind)) + ".npy"}, {"blocks", blocks}};
  }
  return j;
}

void run_aspects(const AspectsCommand& cmd) {
  const Clip clip = cmd.clip.load_clip();
  const Aspects aspects = compute_aspects(clip.skeleton, clip.motion, cmd.analysis.resolve());
  const auto matrices = affinity_matrices(aspects, cmd.affinity);

  const std::filesystem::path dir(cmd.out_dir);
  const int step = aspects.frame_count() > 1 ? aspects.frames[1] - aspects.frames[0] : 1;
  const HeatmapTime time{aspects.frame_time, aspects.frames.front(), step};
  std::vector<HeatmapPanel> panels;
  for (AspectKind kind : kAllAspects) panels.push_back({matrices[static_cast<int>(kind)], aspect_name(kind)});

  for (const HeatmapPanel& p : panels) write_heatmap_png(dir / (p.title + ".png"), p, time);
  const std::string title =
      std::filesystem::path(clip.path).filename().string() + " — " + std::to_string(aspects.frame_count()) + " poses";
  write_heatmap_grid_png(dir / "affinity.png", panels, time, title);
  if (cmd.raw) {
    for (const HeatmapPanel& p : panels) write_npy(dir / (p.title + ".npy"), p.matrix);
    write_file_atomically(dir / "aspects.json", describe(clip, aspects, cmd.affinity).dump(2) + "\n");
  }
  std::cout << "wrote " << (dir / "affinity.png").string() << " and the four aspect heatmaps"
            << (cmd.raw ? " with .npy matrices and aspects.json" : "") << " (" << aspects.frame_count()
            << " analysis frames, file frames " << aspects.frames.front() << ".." << aspects.frames.back() << ")\n";
}

}  // namespace

void add_aspects_command(CLI::App& app) {
  CLI::App* cmd =
      app.add_subcommand("aspects", "Write the four aspect affinity matrices as heatmap PNGs (paper Fig. 4)");
  auto state = std::make_shared<AspectsCommand>();
  state->clip.add_to(cmd);
  state->analysis.add_to(cmd);
  cmd->add_option("-o,--output", state->out_dir, "Folder for the heatmaps")->capture_default_str();
  cmd->add_flag("--raw", state->raw, "Also write each matrix as a NumPy .npy float32 file, and aspects.json");
  cmd->add_flag("--time-window", state->affinity.time_window, "Damp distances of far-apart frames (paper Eq. 2)");
  cmd->callback([state] { run_aspects(*state); });
}

}  // namespace synopsis::cli
