// synopsis batch DIR -o OUTDIR [--style S] [--jobs N] [--shard I/N] [--force] [--prior CLIP:F,..]
// [--width W --height H --spp S] [--threads N]: the batch stage (batch/batch.h) with its options
// parsed, a progress bar, and its signals caught.
//
// Output. Each failed clip is one line on stderr and the exit code is 1; the last stdout line
// counts the clips rendered, up to date and failed, and the time. Bad arguments, a missing DIR or
// one without clips are InputErrors (exit 2) before anything is written.
//
// Stopping. SIGINT or SIGTERM asks the run to stop (batch.h: the clips in progress finish, the
// manifest and sheet are written for the clips done, so a later run resumes from there); the exit
// code is then 128 + the signal (130, 143). A second signal stops at once, as the default action
// would; every file is written atomically, so that too leaves no partial file, only the clips in
// flight undone.
#include <atomic>
#include <chrono>
#include <csignal>
#include <cstdio>
#include <memory>
#include <optional>
#include <unistd.h>

#include "batch/batch.h"
#include "cli/clip_options.h"
#include "cli/commands.h"
#include "util/error.h"
#include "util/progress.h"

namespace synopsis::cli {

namespace {

using Clock = std::chrono::steady_clock;

struct BatchCommand {
  std::string dir, outdir, style = "thumbnail", shard;
  std::vector<std::string> priors;  // CLIP:F,.. each
  AnalysisOptions analysis;
  std::optional<int> width, height, spp, poses, seed;
  int jobs = 1, threads = 0;
  bool force = false, native_kernels = false;
};

// The signal that asked the run to stop, 0 while none has. Set from the handler: a lock-free
// atomic store is all a handler may do besides write(2).
std::atomic<int> stop_signal{0};
static_assert(std::atomic<int>::is_always_lock_free);

extern "C" void request_stop(int signal) {
  stop_signal.store(signal);
  constexpr char kMessage[] = "\nbatch: stopping after the clips in progress (interrupt again to stop at once)\n";
  [[maybe_unused]] const ssize_t n = ::write(STDERR_FILENO, kMessage, sizeof kMessage - 1);
}

// SIGINT and SIGTERM ask the run to stop while it lives; the handler is reset to the default by
// the first signal (SA_RESETHAND), so a second one ends the process.
class StopOnSignals {
 public:
  StopOnSignals() {
    struct sigaction action {};
    action.sa_handler = request_stop;
    action.sa_flags = SA_RESETHAND;
    sigemptyset(&action.sa_mask);
    sigaction(SIGINT, &action, &saved_int_);
    sigaction(SIGTERM, &action, &saved_term_);
  }
  ~StopOnSignals() {
    sigaction(SIGINT, &saved_int_, nullptr);
    sigaction(SIGTERM, &saved_term_, nullptr);
  }
  StopOnSignals(const StopOnSignals&) = delete;
  StopOnSignals& operator=(const StopOnSignals&) = delete;

 private:
  struct sigaction saved_int_ {
  }, saved_term_{};
};

// The scene every clip of the run shares (its clip is set per clip).
SceneSpec base_scene(const BatchCommand& cmd) {
  SceneSpec s;
  s.style = *find_style(cmd.style);
  // One side alone keeps the style's proportions, as in render.
  if (cmd.width) s.image.width = *cmd.width;
  if (cmd.height) s.image.height = *cmd.height;
  if (cmd.spp) s.image.spp = *cmd.spp;
  if (cmd.seed) s.image.seed = *cmd.seed;
  if (cmd.poses) s.selection.poses = *cmd.poses;
  s.image.native_kernels = cmd.native_kernels;
  return s;
}

void run_batch_command(const BatchCommand& cmd) {
  const auto start = Clock::now();
  BatchRequest request;
  request.library = cmd.dir;
  request.outdir = cmd.outdir;
  request.scene = base_scene(cmd);
  request.aspects = cmd.analysis.resolve();
  for (const std::string& p : cmd.priors) request.priors.push_back(parse_clip_priors(p));
  if (!cmd.shard.empty()) request.shard = parse_shard(cmd.shard);
  request.jobs = cmd.jobs;
  request.threads = cmd.threads;
  request.force = cmd.force;
  const BatchPlan plan = plan_batch(request);

  stop_signal.store(0);
  BatchResult result;
  {
    const StopOnSignals stop;
    Progress progress(static_cast<int>(plan.clips.size()));
    result = run_batch(plan, &progress, [] { return stop_signal.load() != 0; });
  }
  const int stopped_by = stop_signal.load();

  for (const BatchEntry& e : result.entries)
    if (e.status == EntryStatus::kError) std::fprintf(stderr, "batch: %s\n", e.error.c_str());
  const double seconds = std::chrono::duration<double>(Clock::now() - start).count();
  const int n = result.clips, finished = static_cast<int>(result.entries.size());
  std::printf("%d clips: %d rendered, %d up to date, %d failed%s, %.1f s (%.2f clips/s)\n", n, result.rendered,
              result.up_to_date, result.failed,
              finished < n ? (", " + std::to_string(n - finished) + " not started: stopped").c_str() : "", seconds,
              seconds > 0 ? finished / seconds : 0.0);
  std::fflush(stdout);
  if (stopped_by != 0) throw ExitStatus{128 + stopped_by};
  if (result.failed > 0) throw ExitStatus{1};
}

}  // namespace

void add_batch_command(CLI::App& app) {
  CLI::App* cmd = app.add_subcommand(
      "batch", "Illustrate every clip of a library folder: one picture a clip, a contact sheet and a manifest");
  auto state = std::make_shared<BatchCommand>();
  cmd->add_option("DIR", state->dir,
                  "The library: a folder of .bvh and .amc clips (with their .asf), searched at any depth")
      ->required();
  cmd->add_option("-o,--output", state->outdir,
                  "Output folder: the pictures (folders mirrored), contact sheet and manifest")
      ->required();
  cmd->add_option("--style", state->style,
                  "thumbnail (the default: 320 x 180, 8 spp), strobe, plain, expanded, strip, rows, panels or segments "
                  "(see synopsis render)")
      ->check(CLI::IsMember(style_names()))
      ->capture_default_str();
  cmd->add_option("--jobs", state->jobs, "Clips rendered at once; the output does not depend on it")
      ->check(CLI::Range(1, 256))
      ->capture_default_str();
  cmd->add_option(
      "--shard", state->shard,
      "Take only shard I of N (e.g. 2/8): the clips whose path hashes to it, for spreading a library over machines");
  cmd->add_flag("--force", state->force, "Render every clip, even those whose picture is up to date");
  cmd->add_flag("--native-kernels", state->native_kernels,
                "Embree's widest kernels for this CPU: faster, but the bytes may differ a little from another CPU's");
  cmd->add_option("--width", state->width, "Picture width in pixels (alone: the style's proportions)")
      ->check(up_to_limit(8, Limit::kImageSide));
  cmd->add_option("--height", state->height, "Picture height in pixels (alone: the style's proportions)")
      ->check(up_to_limit(8, Limit::kImageSide));
  cmd->add_option("--spp", state->spp, "Samples per pixel")->check(up_to_limit(1, Limit::kSpp));
  cmd->add_option("--poses", state->poses,
                  "Number of key poses (the style's own by default: thumbnail 3, see synopsis render)")
      ->check(CLI::Range(1, 64));
  cmd->add_option("--seed", state->seed, "Sampling seed")->check(CLI::NonNegativeNumber);
  cmd->add_option("--prior", state->priors,
                  "File frames to pick first in one clip, named by its path under DIR as the manifest names it: "
                  "--prior walks/walk.bvh:120,340 (repeat for other clips)")
      ->allow_extra_args(false);  // one CLIP:F,.. an occurrence, so DIR after it stays DIR
  cmd->add_option("--threads", state->threads,
                  "Worker threads in all (0 = all cores), shared by the jobs; the output does not depend on it")
      ->check(CLI::NonNegativeNumber)
      ->capture_default_str();
  state->analysis.add_to(cmd);
  cmd->callback([state] { run_batch_command(*state); });
}

}  // namespace synopsis::cli
