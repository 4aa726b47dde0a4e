// manifest.h — what a batch did, clip by clip: manifest.json and manifest.csv in OUTDIR.
//
// One entry per clip of the run (the shard's clips when sharded), in the library's order:
//
//   {"clip": "walks/cmu_02_01_walk.bvh",   the clip under the library folder
//    "frames": 344, "fps": 120,            the clip's frames (all of the file's) and frame rate
//                                          (to 0.001)
//    "ranks": [77, 210, 143],              file frames of the shown key poses, in rank order
//    "output": "walks/cmu_02_01_walk.png", the picture, under OUTDIR
//    "seconds": 1.93,                      wall time spent on the clip (a check when up to date)
//    "status": "rendered",                 "rendered" | "up to date" | "error"
//    "error": null}                        the one-line message when status is "error"
//
// An error entry has frames, fps, ranks and output null. The CSV has the same columns in that
// order, a header line, RFC 4180 quoting (fields with a comma, quote or line break in double
// quotes, quotes doubled), CRLF line ends; null is an empty field and ranks is its JSON text.
// Both files are written atomically (atomic_file.h). `seconds` is a measurement: the manifest is
// the one output whose bytes differ from run to run.
#pragma once

#include <filesystem>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace synopsis {

enum class EntryStatus { kRendered, kUpToDate, kError };
const char* status_name(EntryStatus status);  // "rendered" | "up to date" | "error"

struct BatchEntry {
  std::string clip;
  EntryStatus status = EntryStatus::kError;
  std::optional<int> frames;
  std::optional<double> fps;
  std::optional<std::vector<int>> ranks;
  std::optional<std::string> output;
  double seconds = 0.0;
  std::string error;  // status kError only
};

std::string manifest_json(const std::vector<BatchEntry>& entries);
std::string manifest_csv(const std::vector<BatchEntry>& entries);
std::string csv_field(std::string_view text);

// OUTDIR/manifest<suffix>.json and .csv (suffix: Shard::suffix()).
void write_manifest(const std::filesystem::path& outdir, const std::string& suffix,
                    const std::vector<BatchEntry>& entries);

}  // namespace synopsis
