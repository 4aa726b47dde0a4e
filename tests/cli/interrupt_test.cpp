// Interrupted runs lose nothing: a render or batch killed at any moment leaves no partial file and
// every earlier output whole; SIGINT/SIGTERM stop a batch cleanly with its manifest written.
#include <chrono>
#include <csignal>
#include <fcntl.h>
#include <filesystem>
#include <gtest/gtest.h>
#include <nlohmann/json.hpp>
#include <spawn.h>
#include <sys/wait.h>
#include <thread>
#include <unistd.h>
#include <vector>

#include "test_paths.h"

extern char** environ;

namespace synopsis {
namespace {

namespace fs = std::filesystem;
using namespace std::chrono_literals;

// `synopsis ARGS` started in the background, its output in `log`.
pid_t start(const std::vector<std::string>& args, const fs::path& log) {
  std::vector<std::string> all = {SYNOPSIS_BINARY};
  all.insert(all.end(), args.begin(), args.end());
  std::vector<char*> argv;
  for (std::string& a : all) argv.push_back(a.data());
  argv.push_back(nullptr);
  posix_spawn_file_actions_t files;
  posix_spawn_file_actions_init(&files);
  posix_spawn_file_actions_addopen(&files, STDOUT_FILENO, log.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
  posix_spawn_file_actions_adddup2(&files, STDOUT_FILENO, STDERR_FILENO);
  pid_t pid = -1;
  EXPECT_EQ(posix_spawn(&pid, argv[0], &files, nullptr, argv.data(), environ), 0);
  posix_spawn_file_actions_destroy(&files);
  return pid;
}

int wait_for(pid_t pid) {
  int status = 0;
  EXPECT_EQ(waitpid(pid, &status, 0), pid);
  return status;
}

// Waits (at most 60 s) until `path` exists.
bool appears(const fs::path& path) {
  for (int i = 0; i < 600 && !fs::exists(path); ++i) std::this_thread::sleep_for(100ms);
  return fs::exists(path);
}

std::vector<std::string> names_in(const fs::path& dir) {
  std::vector<std::string> names;
  for (const auto& e : fs::recursive_directory_iterator(dir)) names.push_back(fs::relative(e.path(), dir).string());
  std::sort(names.begin(), names.end());
  return names;
}

TEST(Interrupt, ARenderKilledMidwayLeavesNoFileAndTheEarlierOnesWhole) {
  const fs::path dir = testing::scratch_dir("interrupt_render");
  const std::string earlier = testing::slurp(testing::source_path("scenes/gallery/thumbnail.png"));
  fs::copy_file(testing::source_path("scenes/gallery/thumbnail.png"),
                dir / "big.png");  // an earlier picture at the same path
  const pid_t pid = start({"render", testing::source_path("scenes/default.json"), "--width", "1920", "--height", "1080",
                           "--spp", "256", "-o", (dir / "big.png").string(), "--report", (dir / "big.json").string()},
                          dir.parent_path() / (dir.filename().string() + ".log"));
  std::this_thread::sleep_for(1500ms);  // well into the render
  kill(pid, SIGKILL);
  const int status = wait_for(pid);
  ASSERT_TRUE(WIFSIGNALED(status)) << "the render finished before it was killed";
  EXPECT_EQ(names_in(dir), std::vector<std::string>{"big.png"}) << "no report, no temporary";
  EXPECT_EQ(testing::slurp(dir / "big.png"), earlier);
}

struct Library {
  fs::path dir, out, log;
  int clips = 0;
};

Library library(const std::string& name) {
  Library l;
  l.dir = testing::scratch_dir(name + "_lib");
  l.out = testing::scratch_dir(name + "_out");
  l.log = l.dir.parent_path() / (name + ".log");
  for (const char* clip : {"cmu_02_01_walk.bvh", "cmu_93_06_lindy_hop_dance.bvh", "cmu_49_08_cartwheels.bvh",
                           "cmu_131_04_start_hop_stop.bvh"}) {
    fs::copy_file(testing::test_mocap(clip), l.dir / clip);
    ++l.clips;
  }
  return l;
}

void expect_no_partial_files(const Library& l) {
  for (const std::string& name : names_in(l.out)) EXPECT_NE(name[0], '.') << "a temporary left: " << name;
}

TEST(Interrupt, SigtermStopsABatchCleanlyWithTheManifestOfTheClipsDone) {
  const Library l = library("interrupt_batch");
  // A strobe picture takes a second or so a clip: time to stop between two.
  const pid_t pid = start({"batch", l.dir.string(), "-o", l.out.string(), "--style", "strobe", "--width", "480",
                           "--height", "270", "--jobs", "1"},
                          l.log);
  ASSERT_TRUE(appears(l.out / "cmu_02_01_walk.png") || appears(l.out / "cmu_131_04_start_hop_stop.png"));
  kill(pid, SIGTERM);
  const int status = wait_for(pid);
  ASSERT_TRUE(WIFEXITED(status)) << "the first signal stops cleanly, it does not kill";
  EXPECT_EQ(WEXITSTATUS(status), 128 + SIGTERM);
  const nlohmann::json manifest = nlohmann::json::parse(testing::slurp(l.out / "manifest.json"));
  ASSERT_GE(manifest.size(), 1u);
  EXPECT_LT(manifest.size(), static_cast<size_t>(l.clips)) << "no new clip is started after the signal";
  for (const auto& entry : manifest) {
    EXPECT_EQ(entry["status"], "rendered");
    EXPECT_TRUE(fs::exists(l.out / entry["output"].get<std::string>()));
  }
  EXPECT_TRUE(fs::exists(l.out / "contact-sheet.png"));
  expect_no_partial_files(l);
  EXPECT_NE(testing::slurp(l.log).find("stopped"), std::string::npos);

  // Resuming renders only what is left.
  const pid_t again = start({"batch", l.dir.string(), "-o", l.out.string(), "--style", "strobe", "--width", "480",
                             "--height", "270", "--jobs", "1"},
                            l.log);
  const int resumed = wait_for(again);
  ASSERT_TRUE(WIFEXITED(resumed) && WEXITSTATUS(resumed) == 0) << testing::slurp(l.log);
  const nlohmann::json all = nlohmann::json::parse(testing::slurp(l.out / "manifest.json"));
  ASSERT_EQ(all.size(), static_cast<size_t>(l.clips));
  int up_to_date = 0;
  for (const auto& entry : all) up_to_date += entry["status"] == "up to date";
  EXPECT_EQ(up_to_date, static_cast<int>(manifest.size()));
}

TEST(Interrupt, ASecondSignalStopsABatchAtOnceAndStillLeavesNoPartialFile) {
  const Library l = library("interrupt_twice");
  const pid_t pid = start({"batch", l.dir.string(), "-o", l.out.string(), "--style", "strobe", "--width", "480",
                           "--height", "270", "--jobs", "2"},
                          l.log);
  ASSERT_TRUE(appears(l.out / "cmu_02_01_walk.png") || appears(l.out / "cmu_93_06_lindy_hop_dance.png"));
  kill(pid, SIGINT);
  std::this_thread::sleep_for(100ms);
  kill(pid, SIGINT);
  const int status = wait_for(pid);
  if (WIFEXITED(status)) GTEST_SKIP() << "the clips in flight finished before the second signal";
  ASSERT_TRUE(WIFSIGNALED(status));
  EXPECT_EQ(WTERMSIG(status), SIGINT);
  expect_no_partial_files(l);
}

}  // namespace
}  // namespace synopsis
