// fuzz_input.h — what every fuzz target shares.
//
// A target feeds its bytes to one reader (and to the code that consumes what the reader returns)
// through accept(). An InputError is the expected answer to bad input; it must be one short line.
// Anything else escaping (another exception, a failed SYNOPSIS_CHECK, a sanitizer report, a
// hang) is a bug the fuzzer reports.
#pragma once

#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <sstream>
#include <string>

#include "util/error.h"

namespace synopsis::fuzz {

inline std::string text_of(const std::uint8_t* data, std::size_t size) {
  return std::string(reinterpret_cast<const char*>(data), size);
}

template <class Body>
void accept(Body&& body) {
  try {
    body();
  } catch (const InputError& e) {
    const std::string message = e.what();
    if (message.empty() || message.find('\n') != std::string::npos || message.size() > InputError::kMaxMessage)
      std::abort();
  }
}

// A repository file the target needs beside its input (a skeleton, a joint map), read once.
inline std::string repository_file(const char* relative) {
  std::ifstream in(std::string(SYNOPSIS_SOURCE_DIR) + "/" + relative, std::ios::binary);
  if (!in) std::abort();
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

inline std::string repository_path(const char* relative) { return std::string(SYNOPSIS_SOURCE_DIR) + "/" + relative; }

}  // namespace synopsis::fuzz
