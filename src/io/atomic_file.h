// atomic_file.h — every file synopsis writes appears whole or not at all.
//
// What it promises:
//   The content goes to an unnamed file in the target's folder (O_TMPFILE; the same file system),
//   is flushed to disk, and then gets the target's name: linked there when there is no file yet,
//   else linked to a hidden temporary name and renamed over the target in one step. Missing
//   parent folders are created. A reader sees either the old file or the complete new one, never
//   a half-written one, and a process killed at any moment (SIGKILL included) leaves neither a
//   partial file nor a temporary one behind, but for the instant between that link and the
//   rename. A file system without O_TMPFILE gets the named temporary from the start.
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
