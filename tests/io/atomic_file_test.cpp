#include "io/atomic_file.h"

#include <csignal>
#include <filesystem>
#include <fstream>
#include <gtest/gtest.h>
#include <sstream>
#include <stdexcept>
#include <string>
#include <sys/stat.h>
#include <sys/wait.h>
#include <unistd.h>
#include <vector>

#include "test_paths.h"
#include "util/error.h"

namespace synopsis {
namespace {

namespace fs = std::filesystem;

using testing::slurp;

std::vector<std::string> names_in(const fs::path& dir) {
  std::vector<std::string> names;
  for (const auto& e : fs::directory_iterator(dir)) names.push_back(e.path().filename().string());
  return names;
}

TEST(AtomicFile, WritesTheBytesAndCreatesParentFolders) {
  const fs::path dir = testing::scratch_dir("atomic_write");
  const fs::path target = dir / "a" / "b" / "out.bin";
  const std::string bytes("one\0two\n", 8);
  write_file_atomically(target, bytes);
  EXPECT_EQ(slurp(target), bytes);
  EXPECT_EQ(names_in(target.parent_path()), std::vector<std::string>{"out.bin"});  // no temporary left
}

TEST(AtomicFile, ReplacesAnExistingFileWhole) {
  const fs::path dir = testing::scratch_dir("atomic_replace");
  const fs::path target = dir / "out.txt";
  write_file_atomically(target, std::string(1000, 'x'));
  write_file_atomically(target, [](std::ostream& out) { out << "short"; });
  EXPECT_EQ(slurp(target), "short");
  EXPECT_EQ(names_in(dir), std::vector<std::string>{"out.txt"});
}

TEST(AtomicFile, AFailingWriterLeavesTheOldFileAndNoTemporary) {
  const fs::path dir = testing::scratch_dir("atomic_fail");
  const fs::path target = dir / "out.txt";
  write_file_atomically(target, "old content");
  EXPECT_THROW(write_file_atomically(target,
                                     [](std::ostream& out) {
                                       out << "half of the new";
                                       throw std::runtime_error("disk on fire");
                                     }),
               std::runtime_error);
  EXPECT_EQ(slurp(target), "old content");
  EXPECT_EQ(names_in(dir), std::vector<std::string>{"out.txt"});
}

// A process killed in the middle of a write (SIGKILL: no handler, no cleanup) leaves the old file
// whole and nothing else, neither a partial file nor a temporary.
TEST(AtomicFile, AProcessKilledMidWriteLeavesTheOldFileAndNothingElse) {
  const fs::path dir = testing::scratch_dir("atomic_kill");
  const fs::path target = dir / "out.txt", fresh = dir / "new.txt";
  write_file_atomically(target, "old content");
  for (const fs::path& path : {target, fresh}) {
    const pid_t child = fork();
    ASSERT_GE(child, 0);
    if (child == 0) {
      write_file_atomically(path, [](std::ostream& out) {
        out << std::string(1 << 20, 'n');
        out.flush();
        raise(SIGKILL);
      });
      _exit(0);
    }
    int status = 0;
    ASSERT_EQ(waitpid(child, &status, 0), child);
    ASSERT_TRUE(WIFSIGNALED(status) && WTERMSIG(status) == SIGKILL);
  }
  EXPECT_EQ(slurp(target), "old content");
  EXPECT_EQ(names_in(dir), std::vector<std::string>{"out.txt"});
}

TEST(AtomicFile, NewFilesGetTheUsualPermissions) {
  const fs::path dir = testing::scratch_dir("atomic_mode");
  const mode_t mask = umask(022);
  write_file_atomically(dir / "a.txt", "x");
  umask(mask);
  EXPECT_EQ(fs::status(dir / "a.txt").permissions(), fs::perms(0644));
}

TEST(AtomicFile, AFailedRenameIsAnInputErrorAndCleansUp) {
  // A non-empty folder where the file should go: the rename fails, the folder survives.
  const fs::path dir = testing::scratch_dir("atomic_rename");
  const fs::path target = dir / "taken";
  fs::create_directories(target / "inside");
  EXPECT_THROW(write_file_atomically(target, "data"), InputError);
  EXPECT_TRUE(fs::is_directory(target / "inside"));
  EXPECT_EQ(names_in(dir), std::vector<std::string>{"taken"});
}

TEST(AtomicFile, AParentThatIsAFileIsAnInputErrorNamingThePath) {
  const fs::path dir = testing::scratch_dir("atomic_parent");
  write_file_atomically(dir / "file", "x");
  try {
    write_file_atomically(dir / "file" / "out.txt", "data");
    FAIL() << "expected InputError";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find((dir / "file" / "out.txt").string()), std::string::npos) << e.what();
  }
  EXPECT_EQ(slurp(dir / "file"), "x");
}

}  // namespace
}  // namespace synopsis
