// test_paths.h — where tests find the repository's data (every file a test reads is inside the
// repository), and the small file helpers they share.
#pragma once

#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <unistd.h>

namespace synopsis::testing {

inline std::string source_path(const std::string& relative) {
  return std::string(SYNOPSIS_SOURCE_DIR) + "/" + relative;
}

// The bundled CMU test clips, tests/data/mocap (SOURCES.md there says where each came from).
inline std::string test_mocap(const std::string& name) { return source_path("tests/data/mocap/" + name); }

// A fresh, empty folder for a test's output files; unique per process, so tests can run in parallel.
inline std::filesystem::path scratch_dir(const std::string& name) {
  const std::filesystem::path dir =
      std::filesystem::temp_directory_path() / ("synopsis_test_" + name + "_" + std::to_string(getpid()));
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir);
  return dir;
}

// The whole content of a file, as bytes (empty if it cannot be read).
inline std::string slurp(const std::filesystem::path& path) {
  std::ifstream in(path, std::ios::binary);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

}  // namespace synopsis::testing
