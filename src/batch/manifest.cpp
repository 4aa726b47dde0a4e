#include "batch/manifest.h"

#include <charconv>
#include <nlohmann/json.hpp>

#include "io/atomic_file.h"

namespace synopsis {

const char* status_name(EntryStatus status) {
  switch (status) {
    case EntryStatus::kRendered: return "rendered";
    case EntryStatus::kUpToDate: return "up to date";
    case EntryStatus::kError: return "error";
  }
  return "?";
}

namespace {

// Keys in the documented order (ordered_json; plain json would sort them).
nlohmann::ordered_json entry_json(const BatchEntry& e) {
  using J = nlohmann::ordered_json;
  const auto or_null = [](const auto& v) { return v ? J(*v) : J(nullptr); };
  J j;
  j["clip"] = e.clip;
  j["frames"] = or_null(e.frames);
  j["fps"] = or_null(e.fps);
  j["ranks"] = or_null(e.ranks);
  j["output"] = or_null(e.output);
  j["seconds"] = e.seconds;
  j["status"] = status_name(e.status);
  j["error"] = e.status == EntryStatus::kError ? J(e.error) : J(nullptr);
  return j;
}

// The shortest text that reads back as the same double (locale-independent).
std::string number_text(double v) {
  char buffer[32];
  const auto r = std::to_chars(buffer, buffer + sizeof buffer, v);
  return std::string(buffer, r.ptr);
}

std::string ranks_text(const std::vector<int>& ranks) {
  std::string s = "[";
  for (size_t i = 0; i < ranks.size(); ++i) s.append(i ? ", " : "").append(std::to_string(ranks[i]));
  return s + "]";
}

}  // namespace

std::string manifest_json(const std::vector<BatchEntry>& entries) {
  // One entry a line: readable, and a diff of two manifests shows the clips that changed.
  std::string s = "[";
  for (size_t i = 0; i < entries.size(); ++i) s.append(i ? ",\n " : "\n ").append(entry_json(entries[i]).dump());
  return s + (entries.empty() ? "]\n" : "\n]\n");
}

std::string csv_field(std::string_view text) {
  if (text.find_first_of(",\"\r\n") == std::string_view::npos) return std::string(text);
  std::string s = "\"";
  for (const char c : text) s.append(c == '"' ? 2 : 1, c);
  return s + "\"";
}

std::string manifest_csv(const std::vector<BatchEntry>& entries) {
  std::string s = "clip,frames,fps,ranks,output,seconds,status,error\r\n";
  for (const BatchEntry& e : entries) {
    const std::string fields[] = {e.clip,
                                  e.frames ? std::to_string(*e.frames) : "",
                                  e.fps ? number_text(*e.fps) : "",
                                  e.ranks ? ranks_text(*e.ranks) : "",
                                  e.output.value_or(""),
                                  number_text(e.seconds),
                                  status_name(e.status),
                                  e.status == EntryStatus::kError ? e.error : ""};
    for (size_t i = 0; i < std::size(fields); ++i) s.append(i ? "," : "").append(csv_field(fields[i]));
    s += "\r\n";
  }
  return s;
}

void write_manifest(const std::filesystem::path& outdir, const std::string& suffix,
                    const std::vector<BatchEntry>& entries) {
  write_file_atomically(outdir / ("manifest" + suffix + ".json"), manifest_json(entries));
  write_file_atomically(outdir / ("manifest" + suffix + ".csv"), manifest_csv(entries));
}

}  // namespace synopsis
