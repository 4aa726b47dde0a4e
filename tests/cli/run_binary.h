// run_binary.h — running the built `synopsis` binary from a test, as a user's shell would.
#pragma once

#include <algorithm>
#include <cstdlib>
#include <filesystem>
#include <string>
#include <sys/wait.h>

#include "test_paths.h"

namespace synopsis::testing {

struct RunResult {
  int exit_code = -1;
  std::string out, err;
};

// `synopsis ARGS`, its exit code and what it printed; `scratch` names the folder for the output.
inline RunResult run_synopsis(const std::string& args, const std::string& scratch) {
  const std::filesystem::path dir = scratch_dir(scratch);
  const std::filesystem::path out = dir / "stdout", err = dir / "stderr";
  const std::string cmd = std::string(SYNOPSIS_BINARY) + " " + args + " >" + out.string() + " 2>" + err.string();
  const int status = std::system(cmd.c_str());
  RunResult r;
  r.exit_code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  r.out = slurp(out);
  r.err = slurp(err);
  return r;
}

inline int line_count(const std::string& s) { return static_cast<int>(std::count(s.begin(), s.end(), '\n')); }

}  // namespace synopsis::testing
