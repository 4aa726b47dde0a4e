#include "io/atomic_file.h"

#include <fcntl.h>
#include <unistd.h>

#include <atomic>
#include <cerrno>
#include <cstring>
#include <fstream>
#include <string>
#include <system_error>

#include "util/error.h"

namespace synopsis {

namespace {

namespace fs = std::filesystem;

// Unique among concurrent writers: other processes differ in pid, other threads in the counter.
fs::path temporary_path(const fs::path& target) {
  static std::atomic<unsigned long> counter{0};
  std::string name(1, '.');
  name.append(target.filename().string()).append(".tmp-").append(std::to_string(getpid()));
  name.append(1, '-').append(std::to_string(counter.fetch_add(1)));
  return target.parent_path() / name;
}

// The data must be on disk before the rename makes it visible, or a crash could leave an empty
// file under the target's name.
bool sync_to_disk(const fs::path& file) {
  const int fd = ::open(file.c_str(), O_RDONLY | O_CLOEXEC);
  if (fd < 0) return false;
  const bool ok = ::fsync(fd) == 0;
  return ::close(fd) == 0 && ok;
}

[[noreturn]] void fail(const fs::path& path, const std::string& what, int error) {
  throw InputError(path.string(), 0, 0, error != 0 ? what + ": " + std::strerror(error) : what);
}

}  // namespace

void write_file_atomically(const fs::path& path, const std::function<void(std::ostream& out)>& write) {
  SYNOPSIS_CHECK(!path.empty());
  const fs::path target = path.has_parent_path() ? path : fs::path(".") / path;
  std::error_code ec;
  fs::create_directories(target.parent_path(), ec);
  if (ec) throw InputError(path.string(), 0, 0, "cannot create folder " + target.parent_path().string() + ": " + ec.message());

  const fs::path temporary = temporary_path(target);
  try {
    std::ofstream out(temporary, std::ios::binary | std::ios::trunc);
    if (!out) fail(path, "cannot create a temporary file in its folder", errno);
    write(out);
    out.flush();
    if (!out) fail(path, "write failed", errno);
    out.close();
    if (!out) fail(path, "write failed", errno);
    if (!sync_to_disk(temporary)) fail(path, "cannot flush to disk", errno);
    if (::rename(temporary.c_str(), target.c_str()) != 0) fail(path, "cannot replace the file", errno);
  } catch (...) {
    fs::remove(temporary, ec);
    throw;
  }
}

void write_file_atomically(const fs::path& path, std::string_view bytes) {
  write_file_atomically(path, [bytes](std::ostream& out) { out.write(bytes.data(), static_cast<std::streamsize>(bytes.size())); });
}

}  // namespace synopsis
