// progress.h — a one-line progress bar for long runs (a batch over a clip library).
//
// What it shows, redrawn in place on one line:
//
//     7/11 [##############--------]  64%  00:42 elapsed, 00:24 left  walk/cmu_02_01_walk.bvh
//
// done/total, a bar, the share done, the time since the start, the estimated time left (elapsed /
// done x remaining; "--:--" before the first item is done) and a label, the item being worked on.
// The line is cut to the terminal's width, so it never wraps into a second line.
//
// When it draws:
//   Only when its stream is a terminal (isatty), so a log file or a pipe gets nothing: no
//   carriage returns and escape codes in logs, and a batch's stderr stays its list of errors.
//   Redraws are at most ~10 a second however often advance() is called (a library of small clips
//   finishes thousands a minute), and a ticker redraws once a second so the clock keeps moving
//   while one long item runs. finish() draws the final state and ends the line with a newline.
//
// Threads: set_label(), advance() and finish() may be called from any thread (jobs in flight
// report as they finish); drawing is serialised.
#pragma once

#include <chrono>
#include <condition_variable>
#include <cstdio>
#include <mutex>
#include <string>
#include <string_view>
#include <thread>

namespace synopsis {

// The line at `done` of `total` after `elapsed` seconds, at most `width` columns (UTF-8 code
// points; the label is shortened from the left, keeping its end, e.g. a file name).
std::string progress_line(int done, int total, double elapsed_seconds, std::string_view label, int width);

// "mm:ss", or "h:mm:ss" from an hour on; negative or non-finite gives "--:--".
std::string clock_text(double seconds);

class Progress {
 public:
  enum class Draw { kIfTerminal, kAlways, kNever };

  // A bar over `total` items on `out` (stderr by default). kAlways is for tests and for callers
  // that know better than isatty (the width is then 80 columns unless the stream is a terminal).
  explicit Progress(int total, std::FILE* out = stderr, Draw draw = Draw::kIfTerminal);
  ~Progress();  // finish()
  Progress(const Progress&) = delete;
  Progress& operator=(const Progress&) = delete;

  // The item now being worked on.
  void set_label(std::string_view label);
  // One more item done (and, if given, the label to show next).
  void advance(std::string_view label = {});
  // `done` items done in all (for work measured in parts, e.g. thousandths of a picture).
  void set_done(int done);
  // Draws the final line and a newline; later calls do nothing.
  void finish();

  bool drawing() const { return drawing_; }

 private:
  void redraw_locked(bool force);
  void tick();

  const int total_;
  std::FILE* const out_;
  const bool drawing_;
  const std::chrono::steady_clock::time_point start_;
  std::chrono::steady_clock::time_point last_draw_{};
  std::mutex mutex_;
  std::condition_variable wake_;
  int done_ = 0;
  bool drawn_ = false, finished_ = false;
  std::string label_;
  std::thread ticker_;
};

}  // namespace synopsis
