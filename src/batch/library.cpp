#include "batch/library.h"

#include <algorithm>
#include <charconv>
#include <map>
#include <system_error>

#include "util/error.h"

namespace synopsis {

namespace fs = std::filesystem;

namespace {

std::string lower(std::string s) {
  for (char& c : s)
    if (c >= 'A' && c <= 'Z') c = static_cast<char>(c - 'A' + 'a');
  return s;
}

bool is_clip_name(const fs::path& p) {
  const std::string ext = lower(p.extension().string());
  return ext == ".bvh" || ext == ".amc";
}

// The relative path without its extension.
std::string stem_path(const std::string& relative) {
  const size_t slash = relative.rfind('/');
  const size_t dot = relative.rfind('.');
  return dot != std::string::npos && (slash == std::string::npos || dot > slash) ? relative.substr(0, dot) : relative;
}

bool looks_like_the_sheet(const std::string& stem) {
  return stem.find('/') == std::string::npos && stem.starts_with("contact-sheet");
}

}  // namespace

std::vector<LibraryClip> find_clips(const fs::path& dir) {
  std::error_code ec;
  const fs::file_status status = fs::status(dir, ec);
  if (!fs::exists(status)) throw InputError(dir.string() + ": no such folder");
  if (!fs::is_directory(status)) throw InputError(dir.string() + ": expected a folder of clips, not a file");

  std::vector<LibraryClip> clips;
  const auto options = fs::directory_options::skip_permission_denied;
  for (fs::recursive_directory_iterator it(dir, options, ec), end; !ec && it != end; it.increment(ec)) {
    std::error_code file_ec;
    if (!is_clip_name(it->path()) || !it->is_regular_file(file_ec)) continue;
    LibraryClip c;
    c.relative = it->path().lexically_relative(dir).generic_string();
    c.file = it->path();
    clips.push_back(std::move(c));
  }
  if (ec) throw InputError(dir.string() + ": cannot read the folder: " + ec.message());
  if (clips.empty())
    throw InputError(dir.string() + ": no clips (.bvh, or .amc with its .asf) in this folder or below");
  std::sort(clips.begin(), clips.end(),
            [](const LibraryClip& a, const LibraryClip& b) { return a.relative < b.relative; });

  std::map<std::string, int> users;  // output stem -> clips that want it
  for (const LibraryClip& c : clips) ++users[stem_path(c.relative)];
  std::map<std::string, const LibraryClip*> taken;
  for (LibraryClip& c : clips) {
    const std::string stem = stem_path(c.relative);
    c.output = (users[stem] > 1 || looks_like_the_sheet(stem) ? c.relative : stem) + ".png";
    const auto [at, fresh] = taken.emplace(c.output, &c);
    if (!fresh)
      throw InputError(dir.string() + ": " + at->second->relative + " and " + c.relative + " would both write " +
                       c.output + "; rename one of them");
  }
  return clips;
}

std::string Shard::suffix() const {
  std::string s;
  if (!whole()) s.append("-").append(std::to_string(index)).append("-of-").append(std::to_string(count));
  return s;
}

Shard parse_shard(const std::string& text) {
  const auto bad = [&] {
    return InputError("batch: --shard " + text + ": expected I/N with whole numbers 1 <= I <= N, e.g. --shard 2/8");
  };
  const size_t slash = text.find('/');
  if (slash == std::string::npos) throw bad();
  Shard s;
  const auto number = [&](std::string_view part, int* out) {
    if (part.empty() || part.size() > 9 ||
        !std::all_of(part.begin(), part.end(), [](char c) { return c >= '0' && c <= '9'; }))
      throw bad();
    std::from_chars(part.data(), part.data() + part.size(), *out);
  };
  number(std::string_view(text).substr(0, slash), &s.index);
  number(std::string_view(text).substr(slash + 1), &s.count);
  if (s.count < 1 || s.index < 1 || s.index > s.count) throw bad();
  return s;
}

std::uint64_t fnv1a64(std::string_view bytes) {
  std::uint64_t h = 0xcbf29ce484222325ull;  // the FNV-1a 64-bit offset basis and prime
  for (const char c : bytes) {
    h ^= static_cast<unsigned char>(c);
    h *= 0x100000001b3ull;
  }
  return h;
}

bool in_shard(const LibraryClip& clip, const Shard& shard) {
  return fnv1a64(clip.relative) % static_cast<std::uint64_t>(shard.count) ==
         static_cast<std::uint64_t>(shard.index - 1);
}

}  // namespace synopsis
