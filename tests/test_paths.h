// test_paths.h — where tests find the repository's data and the shared development clips.
#pragma once

#include <filesystem>
#include <string>
#include <unistd.h>

namespace synopsis::testing {

inline std::string source_path(const std::string& relative) { return std::string(SYNOPSIS_SOURCE_DIR) + "/" + relative; }

// ../shared/data/mocap beside the repository (present on developer machines and in CI).
inline std::string shared_mocap(const std::string& name) {
  return std::string(SYNOPSIS_SOURCE_DIR) + "/../shared/data/mocap/" + name;
}

// A fresh, empty folder for a test's output files; unique per process, so tests can run in parallel.
inline std::filesystem::path scratch_dir(const std::string& name) {
  const std::filesystem::path dir = std::filesystem::temp_directory_path() / ("synopsis_test_" + name + "_" + std::to_string(getpid()));
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir);
  return dir;
}

}  // namespace synopsis::testing
