// synopsis batch DIR -o OUTDIR [--style S] [--jobs N] [--shard I/N] [--force] [--width W --height H
// --spp S] [--threads N]: one picture a clip of a whole library, a contact sheet of them all and a
// manifest (the paper's section 7.3 and Figure 14: a directory of animations shown by their
// synopses).
//
// Clips, output names and shards: batch_library.h. A clip's picture, its metadata and when it is
// up to date: batch_picture.h. Manifest: batch_manifest.h. Sheet: figures/contact_sheet.h.
//
// Resuming. A clip whose picture is up to date (batch_picture.h: newer than the clip, same
// settings fingerprint) is not rendered again; its manifest entry is read back from the picture's
// metadata, so a resumed run's manifest and sheet are complete. --force renders all.
//
// The manifest is rewritten after each finished clip, at most every 2 s, listing the clips done so
// far, and once more at the end. The pictures themselves are the real record (an interrupted run
// resumes from them and loses nothing but the clip in flight); the checkpoint is for a person or
// a scheduler watching a long run, and the 2 s limit keeps rewriting a large library's manifest
// from costing more than the clips.
//
// Jobs and threads. --jobs N renders N clips at once, each on max(1, threads / N) of the cores
// --threads allows (parallel_for's count is process-wide; nested parallel_for calls from several
// jobs are independent sets of std::threads, so that is safe). Results are stored by clip index,
// and neither the job count nor the thread count is part of what is rendered or recorded, so the
// pictures and the sheet are the same bytes for any --jobs and --threads.
//
// Failures. A clip that cannot be read or rendered is an "error" entry with its one-line message
// (naming the file) and an error cell on the sheet; the rest go on. At the end each failure is one
// line on stderr and the exit code is 1. Bad arguments, a missing DIR or one without clips are
// InputErrors (exit 2) before anything is written.
//
// Stopping. SIGINT or SIGTERM stops the run cleanly: no new clip is started, the clips in
// progress finish, and the manifest and sheet are written for the clips done, so a later run
// resumes from there; the exit code is then 128 + the signal (130, 143). A second signal stops at
// once, as the default action would; every file is written atomically, so that too leaves no
// partial file, only the clips in flight undone.
#include <unistd.h>

#include <algorithm>
#include <atomic>
#include <chrono>
#include <csignal>
#include <cstdio>
#include <exception>
#include <filesystem>
#include <memory>
#include <mutex>
#include <optional>
#include <thread>

#include "cli/batch_library.h"
#include "cli/batch_manifest.h"
#include "cli/batch_picture.h"
#include "cli/clip_options.h"
#include "cli/commands.h"
#include "illustrate/style_plan.h"
#include "figures/contact_sheet.h"
#include "util/error.h"
#include "util/parallel.h"
#include "util/progress.h"

namespace synopsis::cli {

namespace {

namespace fs = std::filesystem;
using Clock = std::chrono::steady_clock;

constexpr auto kCheckpoint = std::chrono::seconds(2);
constexpr int kCellWidth = 240;  // the contact sheet's image boxes

struct BatchCommand {
  std::string dir, outdir, style = "thumbnail", shard;
  AnalysisOptions analysis;
  std::optional<int> width, height, spp, poses, seed;
  int jobs = 1, threads = 0;
  bool force = false, native_kernels = false;
};

double seconds_since(Clock::time_point start) { return std::chrono::duration<double>(Clock::now() - start).count(); }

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
  struct sigaction saved_int_ {}, saved_term_ {};
};

// The scene every clip of the run shares (its clip is set per clip).
SceneSpec base_scene(const BatchCommand& cmd) {
  SceneSpec s;
  s.style = *find_style(cmd.style);
  if (cmd.width.has_value() != cmd.height.has_value()) throw InputError("batch: --width and --height go together");
  if (cmd.width) {
    s.image.width = *cmd.width;
    s.image.height = *cmd.height;
  }
  if (cmd.spp) s.image.spp = *cmd.spp;
  if (cmd.seed) s.image.seed = *cmd.seed;
  if (cmd.poses) s.selection.poses = *cmd.poses;
  s.image.native_kernels = cmd.native_kernels;
  return s;
}

// One line that names the clip's file.
std::string one_line_error(std::string message, const LibraryClip& clip) {
  std::replace(message.begin(), message.end(), '\n', ' ');
  if (message.find(clip.file.string()) == std::string::npos) message = clip.file.string() + ": " + message;
  return message;
}

struct BatchRun {
  const BatchCommand& cmd;
  std::vector<LibraryClip> clips;
  fs::path outdir;
  std::string suffix;
  SceneSpec scene;
  AspectOptions aspects;
  std::string settings;

  std::vector<BatchEntry> entries;  // by clip index
  std::vector<char> finished;
  std::mutex mutex;  // finished, the checkpoint
  Clock::time_point last_checkpoint = Clock::now();

  BatchEntry process(const LibraryClip& clip) const {
    const auto start = Clock::now();
    BatchEntry e;
    e.clip = clip.relative;
    const fs::path out = outdir / clip.output;
    try {
      std::optional<PictureFacts> facts = cmd.force ? std::nullopt : up_to_date(clip, out, settings);
      e.status = facts ? EntryStatus::kUpToDate : EntryStatus::kRendered;
      if (!facts) {
        SceneSpec s = scene;
        s.clip = clip.file.string();
        facts = render_one(s, aspects, out, clip.relative, settings);
      }
      e.frames = facts->frames;
      e.fps = facts->fps;
      e.ranks = facts->ranks;
      e.output = clip.output;
    } catch (const InputError& x) {
      e.status = EntryStatus::kError;
      e.error = one_line_error(x.what(), clip);
    } catch (const std::bad_alloc&) {
      e.status = EntryStatus::kError;
      e.error = one_line_error("out of memory", clip);
    } catch (const std::exception& x) {
      e.status = EntryStatus::kError;
      e.error = one_line_error(std::string("internal error: ") + x.what(), clip);
    }
    e.seconds = seconds_since(start);
    return e;
  }

  // The entries of the clips finished so far, in the library's order.
  std::vector<BatchEntry> done() const {
    std::vector<BatchEntry> out;
    for (size_t k = 0; k < entries.size(); ++k)
      if (finished[k]) out.push_back(entries[k]);
    return out;
  }

  // Records clip i as finished and rewrites the manifest of the finished clips if it is time.
  void finish(size_t i) {
    std::lock_guard lock(mutex);
    finished[i] = 1;
    if (Clock::now() - last_checkpoint < kCheckpoint) return;
    write_manifest(outdir, suffix, done());
    last_checkpoint = Clock::now();
  }

  void run(int jobs, Progress& progress) {
    entries.resize(clips.size());
    finished.assign(clips.size(), 0);
    std::atomic<size_t> next{0};
    std::vector<std::exception_ptr> failures(static_cast<size_t>(jobs));
    const auto worker = [&](size_t job) {
      try {
        for (size_t i = next++; i < clips.size() && stop_signal.load() == 0; i = next++) {
          progress.set_label(clips[i].relative);
          entries[i] = process(clips[i]);
          progress.advance();
          finish(i);
        }
      } catch (...) {  // the checkpoint could not be written: stop taking clips, report after the join
        failures[job] = std::current_exception();
        next = clips.size();
      }
    };
    std::vector<std::thread> pool;
    for (int j = 1; j < jobs; ++j) pool.emplace_back(worker, static_cast<size_t>(j));
    worker(0);
    for (std::thread& t : pool) t.join();
    for (const std::exception_ptr& f : failures)
      if (f) std::rethrow_exception(f);
  }
};

std::string library_name(const fs::path& dir) {
  fs::path name = dir.filename();
  if (name.empty() || name == "." || name == "..") {
    std::error_code ec;
    name = fs::weakly_canonical(dir, ec).filename();
  }
  return name.empty() ? dir.string() : name.string();
}

void run_batch(const BatchCommand& cmd) {
  const auto start = Clock::now();
  const Shard shard = cmd.shard.empty() ? Shard{} : parse_shard(cmd.shard);
  const SceneSpec scene = base_scene(cmd);
  const AspectOptions aspects = cmd.analysis.resolve();
  const std::vector<LibraryClip> library = find_clips(cmd.dir);

  BatchRun run{cmd, {}, cmd.outdir, shard.suffix(), scene, aspects, settings_fingerprint(scene, aspects), {}, {}, {}};
  for (const LibraryClip& c : library)
    if (in_shard(c, shard)) run.clips.push_back(c);
  std::error_code ec;
  if (fs::exists(run.outdir, ec) && !fs::is_directory(run.outdir, ec))
    throw InputError(cmd.outdir + ": expected an output folder, not a file");
  fs::create_directories(run.outdir, ec);
  if (ec) throw InputError(cmd.outdir + ": cannot create the output folder: " + ec.message());

  const int n = static_cast<int>(run.clips.size());
  const int jobs = std::clamp(cmd.jobs, 1, std::max(n, 1));
  const int cores = cmd.threads > 0 ? cmd.threads : static_cast<int>(std::max(1u, std::thread::hardware_concurrency()));
  set_thread_count(std::max(1, cores / jobs));
  stop_signal.store(0);
  {
    const StopOnSignals stop;
    Progress progress(n);
    run.run(jobs, progress);
  }  // the bar's line is finished before anything else is printed
  const int stopped_by = stop_signal.load();
  const std::vector<BatchEntry> entries = run.done();
  write_manifest(run.outdir, run.suffix, entries);

  std::vector<ContactSheetEntry> cells;
  int rendered = 0, current = 0, failed = 0;
  for (const BatchEntry& e : entries) {
    const bool error = e.status == EntryStatus::kError;
    cells.push_back({error ? fs::path() : run.outdir / *e.output, e.clip, error});
    rendered += e.status == EntryStatus::kRendered;
    current += e.status == EntryStatus::kUpToDate;
    failed += error;
  }
  ContactSheetOptions sheet;
  const std::string count = std::to_string(n) + (n == 1 ? " clip" : " clips");
  sheet.title = library_name(cmd.dir) + " \u2014 " +
                (shard.whole() ? count
                               : "shard " + std::to_string(shard.index) + " of " + std::to_string(shard.count) + ", " +
                                     std::to_string(n) + " of " + std::to_string(library.size()) + " clips");
  if (static_cast<int>(entries.size()) < n) sheet.title += ", stopped after " + std::to_string(entries.size());
  sheet.cell_width = kCellWidth;
  const StylePlan plan = plan_style(scene);
  sheet.cell_height = std::clamp(static_cast<int>(std::lround(static_cast<double>(kCellWidth) * plan.height / plan.width)), 60, 480);
  write_contact_sheet(run.outdir / ("contact-sheet" + run.suffix + ".png"), cells, sheet);

  for (const BatchEntry& e : entries)
    if (e.status == EntryStatus::kError) std::fprintf(stderr, "batch: %s\n", e.error.c_str());
  const double seconds = seconds_since(start);
  const int finished = static_cast<int>(entries.size());
  std::printf("%d clips: %d rendered, %d up to date, %d failed%s, %.1f s (%.2f clips/s)\n", n, rendered, current, failed,
              finished < n ? (", " + std::to_string(n - finished) + " not started: stopped").c_str() : "", seconds,
              seconds > 0 ? finished / seconds : 0.0);
  std::fflush(stdout);
  if (stopped_by != 0) throw ExitStatus{128 + stopped_by};
  if (failed > 0) throw ExitStatus{1};
}

}  // namespace

void add_batch_command(CLI::App& app) {
  CLI::App* cmd = app.add_subcommand(
      "batch", "Illustrate every clip of a library folder: one picture a clip, a contact sheet and a manifest");
  auto state = std::make_shared<BatchCommand>();
  cmd->add_option("DIR", state->dir, "The library: a folder of .bvh and .amc clips (with their .asf), searched at any depth")
      ->required();
  cmd->add_option("-o,--output", state->outdir, "Output folder: the pictures (folders mirrored), contact sheet and manifest")
      ->required();
  cmd->add_option("--style", state->style,
                  "thumbnail (the default: 320 x 180, 8 spp), strobe, plain, expanded, strip, rows, panels or segments "
                  "(see synopsis render)")
      ->check(CLI::IsMember(style_names()))
      ->capture_default_str();
  cmd->add_option("--jobs", state->jobs, "Clips rendered at once; the output does not depend on it")
      ->check(CLI::Range(1, 256))
      ->capture_default_str();
  cmd->add_option("--shard", state->shard,
                  "Take only shard I of N (e.g. 2/8): the clips whose path hashes to it, for spreading a library over machines");
  cmd->add_flag("--force", state->force, "Render every clip, even those whose picture is up to date");
  cmd->add_flag("--native-kernels", state->native_kernels,
                "Embree's widest kernels for this CPU: faster, but the bytes may differ a little from another CPU's");
  cmd->add_option("--width", state->width, "Picture width in pixels (with --height)")->check(up_to_limit(8, Limit::kImageSide));
  cmd->add_option("--height", state->height, "Picture height in pixels (with --width)")->check(up_to_limit(8, Limit::kImageSide));
  cmd->add_option("--spp", state->spp, "Samples per pixel")->check(up_to_limit(1, Limit::kSpp));
  cmd->add_option("--poses", state->poses, "Number of key poses (the style's own by default: thumbnail 3, see synopsis render)")
      ->check(CLI::Range(1, 64));
  cmd->add_option("--seed", state->seed, "Sampling seed")->check(CLI::NonNegativeNumber);
  cmd->add_option("--threads", state->threads, "Worker threads in all (0 = all cores), shared by the jobs; the output does not depend on it")
      ->check(CLI::NonNegativeNumber)
      ->capture_default_str();
  state->analysis.add_to(cmd);
  cmd->callback([state] { run_batch(*state); });
}

}  // namespace synopsis::cli
