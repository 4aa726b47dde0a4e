// The progress bar: what a line says at given counts and times, that it fits the terminal, and
// that it stays silent unless its stream is a terminal.
#include "util/progress.h"

#include <cstdio>
#include <gtest/gtest.h>
#include <string>
#include <thread>
#include <vector>

namespace synopsis {
namespace {

// Everything written to a temporary file (a stream that is not a terminal).
std::string contents(std::FILE* f) {
  std::fflush(f);
  std::rewind(f);
  std::string s;
  for (int c; (c = std::fgetc(f)) != EOF;) s.push_back(static_cast<char>(c));
  return s;
}

int columns(const std::string& s) {
  int n = 0;
  for (char c : s) n += (static_cast<unsigned char>(c) & 0xc0) != 0x80;
  return n;
}

TEST(Progress, ClockText) {
  EXPECT_EQ(clock_text(0), "00:00");
  EXPECT_EQ(clock_text(59.9), "00:59");
  EXPECT_EQ(clock_text(61), "01:01");
  EXPECT_EQ(clock_text(3725), "1:02:05");
  EXPECT_EQ(clock_text(-1), "--:--");
}

TEST(Progress, LineAtTheStartHasNoEstimate) {
  EXPECT_EQ(progress_line(0, 11, 0.0, "walk.bvh", 100),
            " 0/11 [------------------------------]   0%  00:00 elapsed, --:-- left  walk.bvh");
}

TEST(Progress, LineShowsCountsBarShareAndEstimate) {
  // 7 of 11 in 42 s: 6 s an item, 4 left, 24 s.
  const std::string line = progress_line(7, 11, 42.0, "lib/cmu_02_01_walk.bvh", 100);
  EXPECT_EQ(line, " 7/11 [###################-----------]  63%  00:42 elapsed, 00:24 left  lib/cmu_02_01_walk.bvh");
  EXPECT_EQ(progress_line(11, 11, 66.0, "", 100),
            "11/11 [##############################] 100%  01:06 elapsed, 00:00 left");
}

TEST(Progress, LineFitsTheWidthAndKeepsTheLabelsEnd) {
  const std::string label = "a/very/long/folder/name/that/goes/on/cmu_49_03_jump_up_down_hop_one_foot.bvh";
  for (int width : {40, 60, 79, 120}) {
    const std::string line = progress_line(3, 250, 12.5, label, width);
    EXPECT_LE(columns(line), width) << line;
    EXPECT_EQ(line.substr(0, 8), "  3/250 ") << line;
  }
  const std::string line = progress_line(3, 250, 12.5, label, 90);
  EXPECT_EQ(columns(line), 90);
  EXPECT_NE(line.find("\u2026"), std::string::npos);
  EXPECT_EQ(line.substr(line.size() - 9), "_foot.bvh");
}

TEST(Progress, WritesNothingWhenTheStreamIsNotATerminal) {
  std::FILE* f = std::tmpfile();
  ASSERT_TRUE(f);
  {
    Progress p(3, f);
    EXPECT_FALSE(p.drawing());
    p.set_label("a.bvh");
    for (int i = 0; i < 3; ++i) p.advance();
    p.finish();
  }
  EXPECT_EQ(contents(f), "");
  std::fclose(f);
}

TEST(Progress, AdvanceIsThreadSafeAndFinishEndsTheLine) {
  std::FILE* f = std::tmpfile();
  ASSERT_TRUE(f);
  {
    Progress p(800, f, Progress::Draw::kAlways);
    std::vector<std::thread> threads;
    for (int t = 0; t < 8; ++t)
      threads.emplace_back([&p, t] {
        for (int i = 0; i < 100; ++i) p.advance("clip" + std::to_string(t));
      });
    for (auto& th : threads) th.join();
    p.finish();
    p.finish();  // once only
  }
  const std::string s = contents(f);
  ASSERT_FALSE(s.empty());
  EXPECT_EQ(s.back(), '\n');
  EXPECT_EQ(std::count(s.begin(), s.end(), '\n'), 1);
  const std::string last = s.substr(s.rfind('\r') + 1);
  EXPECT_EQ(last.substr(0, 8), "800/800 ") << last;
  // 800 advances in well under a second: rate-limited to a few redraws, not 800.
  EXPECT_LT(std::count(s.begin(), s.end(), '\r'), 50);
}

}  // namespace
}  // namespace synopsis
