#include "io/atomic_file.h"

#include <atomic>
#include <cerrno>
#include <cstring>
#include <fcntl.h>
#include <streambuf>
#include <string>
#include <system_error>
#include <unistd.h>

#include "util/error.h"

namespace synopsis {

namespace {

namespace fs = std::filesystem;

[[noreturn]] void fail(const fs::path& path, const std::string& what, int error) {
  throw InputError(path.string(), 0, 0, error != 0 ? what + ": " + std::strerror(error) : what);
}

// Unique among concurrent writers: other processes differ in pid, other threads in the counter.
fs::path temporary_path(const fs::path& target) {
  static std::atomic<unsigned long> counter{0};
  std::string name(1, '.');
  name.append(target.filename().string()).append(".tmp-").append(std::to_string(getpid()));
  name.append(1, '-').append(std::to_string(counter.fetch_add(1)));
  return target.parent_path() / name;
}

// An ostream's buffer over a file descriptor: every byte goes to write(2), errors are kept.
class DescriptorBuffer : public std::streambuf {
 public:
  explicit DescriptorBuffer(int fd) : fd_(fd) { setp(buffer_, buffer_ + sizeof buffer_); }
  int error() const { return error_; }

 protected:
  int_type overflow(int_type c) override {
    if (!flush_buffer()) return traits_type::eof();
    if (!traits_type::eq_int_type(c, traits_type::eof())) {
      *pptr() = traits_type::to_char_type(c);
      pbump(1);
    }
    return traits_type::not_eof(c);
  }
  int sync() override { return flush_buffer() ? 0 : -1; }

 private:
  bool flush_buffer() {
    for (const char* p = pbase(); p < pptr();) {
      const ssize_t n = ::write(fd_, p, static_cast<size_t>(pptr() - p));
      if (n < 0 && errno == EINTR) continue;
      if (n <= 0) {
        error_ = n < 0 ? errno : EIO;
        return false;
      }
      p += n;
    }
    setp(buffer_, buffer_ + sizeof buffer_);
    return error_ == 0;
  }

  int fd_;
  int error_ = 0;
  char buffer_[1 << 16];
};

// Where the bytes are while they are written: an unnamed file (O_TMPFILE), which a killed
// process leaves nowhere, or where the file system has none, a hidden temporary beside the target.
class PendingFile {
 public:
  explicit PendingFile(const fs::path& target) : target_(target) {
    // The mode less the umask, as for any new file.
    fd_ = ::open(target.parent_path().c_str(), O_TMPFILE | O_WRONLY | O_CLOEXEC, 0666);
    if (fd_ < 0) {
      named_ = temporary_path(target);
      fd_ = ::open(named_.c_str(), O_CREAT | O_EXCL | O_WRONLY | O_CLOEXEC, 0666);
      if (fd_ < 0) fail(target, "cannot create a temporary file in its folder", errno);
    }
  }
  PendingFile(const PendingFile&) = delete;
  PendingFile& operator=(const PendingFile&) = delete;
  ~PendingFile() {
    if (fd_ >= 0) ::close(fd_);
    if (!named_.empty() && !done_) {
      std::error_code ec;
      fs::remove(named_, ec);
    }
  }

  int fd() const { return fd_; }

  // The data must be on disk before it gets the target's name, or a crash could leave an empty
  // file there. An unnamed file gets a temporary name only for the instant of the rename when
  // the target exists (link(2) cannot replace a file), and none at all when it does not.
  void publish() {
    if (::fsync(fd_) != 0) fail(target_, "cannot flush to disk", errno);
    if (named_.empty()) {
      const std::string proc = "/proc/self/fd/" + std::to_string(fd_);
      if (::linkat(AT_FDCWD, proc.c_str(), AT_FDCWD, target_.c_str(), AT_SYMLINK_FOLLOW) == 0) {
        done_ = true;
        return;
      }
      if (errno != EEXIST) fail(target_, "cannot create the file", errno);
      named_ = temporary_path(target_);
      if (::linkat(AT_FDCWD, proc.c_str(), AT_FDCWD, named_.c_str(), AT_SYMLINK_FOLLOW) != 0) {
        const int error = errno;
        named_.clear();
        fail(target_, "cannot create a temporary file in its folder", error);
      }
    }
    if (::rename(named_.c_str(), target_.c_str()) != 0) fail(target_, "cannot replace the file", errno);
    done_ = true;
  }

 private:
  fs::path target_;
  fs::path named_;  // empty while the file has no name
  int fd_ = -1;
  bool done_ = false;
};

}  // namespace

void write_file_atomically(const fs::path& path, const std::function<void(std::ostream& out)>& write) {
  SYNOPSIS_CHECK(!path.empty());
  const fs::path target = path.has_parent_path() ? path : fs::path(".") / path;
  std::error_code ec;
  fs::create_directories(target.parent_path(), ec);
  if (ec)
    throw InputError(path.string(), 0, 0,
                     "cannot create folder " + target.parent_path().string() + ": " + ec.message());
  if (fs::is_directory(target, ec)) fail(path, "cannot replace the file: it is a folder", 0);

  PendingFile file(target);
  DescriptorBuffer buffer(file.fd());
  std::ostream out(&buffer);
  write(out);
  out.flush();
  if (!out || buffer.error() != 0) fail(path, "write failed", buffer.error());
  file.publish();
}

void write_file_atomically(const fs::path& path, std::string_view bytes) {
  write_file_atomically(
      path, [bytes](std::ostream& out) { out.write(bytes.data(), static_cast<std::streamsize>(bytes.size())); });
}

}  // namespace synopsis
