#include "util/limits.h"

#include <algorithm>
#include <array>
#include <charconv>
#include <climits>
#include <cstdlib>
#include <string_view>

#include "util/error.h"

namespace synopsis {

namespace {

struct LimitInfo {
  const char* variable;
  std::int64_t fallback;
};

constexpr std::array<LimitInfo, 13> kLimits = {{
    {"SYNOPSIS_MAX_FILE_BYTES", std::int64_t{1} << 30},
    {"SYNOPSIS_MAX_SETTINGS_BYTES", std::int64_t{16} << 20},
    {"SYNOPSIS_MAX_JOINTS", 1024},
    {"SYNOPSIS_MAX_DEPTH", 256},
    {"SYNOPSIS_MAX_JOINT_POSES", std::int64_t{1} << 25},
    {"SYNOPSIS_MAX_TRIANGLES", std::int64_t{1} << 24},
    {"SYNOPSIS_MAX_IMAGE_SIDE", 16384},
    {"SYNOPSIS_MAX_IMAGE_PIXELS", std::int64_t{1} << 25},
    {"SYNOPSIS_MAX_SPP", 4096},
    {"SYNOPSIS_MAX_SAMPLES", std::int64_t{1} << 33},
    {"SYNOPSIS_MAX_PANELS", 64},
    {"SYNOPSIS_MAX_SALIENT_FRAMES", 4000},
    {"SYNOPSIS_MAX_WARP_CELLS", std::int64_t{1} << 25},
}};

const LimitInfo& info(Limit which) { return kLimits[static_cast<size_t>(which)]; }

std::int64_t read_limit(const LimitInfo& l) {
  const char* text = std::getenv(l.variable);
  if (text == nullptr || *text == '\0') return l.fallback;
  const std::string_view s(text);
  std::int64_t value = 0;
  const auto [end, ec] = std::from_chars(s.data(), s.data() + s.size(), value);
  if (ec != std::errc() || end != s.data() + s.size() || value < 1)
    throw InputError(std::string(l.variable) + ": expected a whole number >= 1, found '" +
                     std::string(s.substr(0, 40)) + "'");
  return value;
}

// Read once: a limit must not change while a file is being read against it.
struct Table {
  std::array<std::int64_t, kLimits.size()> values{};
  Table() {
    for (size_t i = 0; i < kLimits.size(); ++i) values[i] = read_limit(kLimits[i]);
  }
};

}  // namespace

std::int64_t limit(Limit which) {
  static const Table table;
  return table.values[static_cast<size_t>(which)];
}

int int_limit(Limit which) { return static_cast<int>(std::min<std::int64_t>(limit(which), INT32_MAX)); }

const char* limit_variable(Limit which) { return info(which).variable; }

std::string over_limit(Limit which) {
  return "the limit is " + std::to_string(limit(which)) + " (" + limit_variable(which) + " raises it)";
}

}  // namespace synopsis
