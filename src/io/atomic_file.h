// atomic_file.h — every file synopsis writes appears whole or not at all.
//
// What it promises:
//   The content goes to a temporary file in the target's folder (the same file system, so the
//   final rename is atomic), is flushed to disk, and is then renamed over the target. Missing
//   parent folders are created. A reader sees either the old file or the complete new one, never
//   a half-written one, even if the process dies mid-write.
//
// On failure:
//   The temporary file is removed and an existing target is left untouched. Failing to create a
//   folder, write or rename throws InputError naming the path (output paths come from the user);
//   an exception thrown by `write` itself is rethrown unchanged after the cleanup.
#pragma once

#include <filesystem>
#include <functional>
#include <ostream>
#include <string_view>

namespace synopsis {

// Streams the content through `write` (binary mode).
void write_file_atomically(const std::filesystem::path& path, const std::function<void(std::ostream& out)>& write);

// Writes `bytes` as the whole content.
void write_file_atomically(const std::filesystem::path& path, std::string_view bytes);

}  // namespace synopsis
