#include "util/progress.h"

#include <algorithm>
#include <cmath>
#include <sys/ioctl.h>
#include <unistd.h>

namespace synopsis {

namespace {

constexpr auto kMinRedraw = std::chrono::milliseconds(100);  // at most ~10 redraws a second
constexpr auto kTick = std::chrono::milliseconds(500);       // the clock moves during a long item
constexpr int kDefaultWidth = 80;

bool is_terminal(std::FILE* out) { return out && isatty(fileno(out)) == 1; }

int terminal_width(std::FILE* out) {
  winsize w{};
  if (is_terminal(out) && ioctl(fileno(out), TIOCGWINSZ, &w) == 0 && w.ws_col > 0) return w.ws_col;
  return kDefaultWidth;
}

bool continuation(char c) { return (static_cast<unsigned char>(c) & 0xc0) == 0x80; }

int columns(std::string_view s) {
  return static_cast<int>(std::count_if(s.begin(), s.end(), [](char c) { return !continuation(c); }));
}

// The last `keep` code points of s.
std::string_view tail(std::string_view s, int keep) {
  size_t at = s.size();
  for (int n = 0; at > 0 && n < keep;) {
    --at;
    if (!continuation(s[at])) ++n;
  }
  return s.substr(at);
}

}  // namespace

std::string clock_text(double seconds) {
  if (!std::isfinite(seconds) || seconds < 0) return "--:--";
  const long long s = std::llround(std::floor(seconds));
  char buffer[32];
  if (s >= 3600) std::snprintf(buffer, sizeof buffer, "%lld:%02lld:%02lld", s / 3600, s / 60 % 60, s % 60);
  else std::snprintf(buffer, sizeof buffer, "%02lld:%02lld", s / 60, s % 60);
  return buffer;
}

std::string progress_line(int done, int total, double elapsed, std::string_view label, int width) {
  total = std::max(total, 0);
  done = std::clamp(done, 0, total);
  const double share = total > 0 ? static_cast<double>(done) / total : 1.0;
  const double left = done > 0 ? elapsed / done * (total - done) : -1.0;
  const std::string count = std::to_string(total);
  std::string counts = std::to_string(done);
  counts.insert(0, count.size() - counts.size(), ' ');  // fixed width: the bar does not jump
  char percent[8];
  std::snprintf(percent, sizeof percent, "%3d%%", static_cast<int>(std::floor(share * 100.0)));
  const std::string times = clock_text(elapsed) + " elapsed, " + clock_text(left) + " left";

  // The bar gets what the numbers leave, keeping ~20 columns for the label, within 10..30.
  const int fixed = static_cast<int>(counts.size() + 1 + count.size()) + 2 + 2 + 4 + 2 + static_cast<int>(times.size());
  const int bar = std::clamp(width - fixed - 20, 10, 30);
  const int filled = static_cast<int>(std::floor(share * bar));
  std::string line = counts + "/" + count + " [" + std::string(static_cast<size_t>(filled), '#') +
                     std::string(static_cast<size_t>(bar - filled), '-') + "] " + percent + "  " + times;

  const int room = width - columns(line) - 2;
  if (!label.empty() && room >= 4) {
    line += "  ";
    if (columns(label) <= room) line += label;
    else line.append("\u2026").append(tail(label, room - 1));  // keep the end: the file name
  }
  if (columns(line) > width) line.resize(static_cast<size_t>(std::max(width, 0)));  // ASCII up to here
  return line;
}

Progress::Progress(int total, std::FILE* out, Draw draw)
    : total_(total),
      out_(out),
      drawing_(out && (draw == Draw::kAlways || (draw == Draw::kIfTerminal && is_terminal(out)))),
      start_(std::chrono::steady_clock::now()) {
  if (!drawing_) return;
  {
    std::lock_guard lock(mutex_);
    redraw_locked(true);
  }
  ticker_ = std::thread([this] { tick(); });
}

Progress::~Progress() { finish(); }

void Progress::set_label(std::string_view label) {
  if (!drawing_) return;
  std::lock_guard lock(mutex_);
  label_ = label;
  redraw_locked(false);
}

void Progress::advance(std::string_view label) {
  if (!drawing_) return;
  std::lock_guard lock(mutex_);
  ++done_;
  if (!label.empty()) label_ = label;
  redraw_locked(done_ >= total_);
}

void Progress::set_done(int done) {
  if (!drawing_) return;
  std::lock_guard lock(mutex_);
  done_ = std::clamp(done, done_, total_);
  redraw_locked(done_ >= total_);
}

void Progress::finish() {
  if (!drawing_) return;
  {
    std::lock_guard lock(mutex_);
    if (finished_) return;
    finished_ = true;
    label_.clear();
    redraw_locked(true);
    std::fputc('\n', out_);
    std::fflush(out_);
  }
  wake_.notify_all();
  if (ticker_.joinable()) ticker_.join();
}

void Progress::redraw_locked(bool force) {
  if (finished_ && drawn_ && !force) return;
  const auto now = std::chrono::steady_clock::now();
  if (!force && drawn_ && now - last_draw_ < kMinRedraw) return;
  const double elapsed = std::chrono::duration<double>(now - start_).count();
  const std::string line = progress_line(done_, total_, elapsed, label_, terminal_width(out_) - 1);
  // Back to the line's start, the line, then erase what a longer previous line left.
  std::fprintf(out_, "\r%s\x1b[K", line.c_str());
  std::fflush(out_);
  last_draw_ = now;
  drawn_ = true;
}

void Progress::tick() {
  std::unique_lock lock(mutex_);
  while (!finished_) {
    wake_.wait_for(lock, kTick);
    if (!finished_) redraw_locked(false);
  }
}

}  // namespace synopsis
