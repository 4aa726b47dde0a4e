#include "util/parallel.h"

#include <algorithm>
#include <atomic>
#include <gtest/gtest.h>
#include <mutex>
#include <stdexcept>
#include <utility>
#include <vector>

namespace synopsis {
namespace {

// The ranges a call hands out, sorted.
std::vector<std::pair<int, int>> ranges(int n, int threads) {
  set_thread_count(threads);
  std::mutex m;
  std::vector<std::pair<int, int>> out;
  parallel_for(n, [&](int begin, int end) {
    std::lock_guard lock(m);
    out.emplace_back(begin, end);
  });
  set_thread_count(0);
  std::sort(out.begin(), out.end());
  return out;
}

TEST(Parallel, RangesCoverEveryIndexOnceAndDependOnlyOnNAndTheThreadCount) {
  for (const int n : {1, 2, 7, 100, 1001})
    for (const int threads : {1, 2, 3, 8}) {
      const auto r = ranges(n, threads);
      ASSERT_FALSE(r.empty());
      EXPECT_EQ(r.front().first, 0);
      EXPECT_EQ(r.back().second, n);
      for (size_t i = 1; i < r.size(); ++i) EXPECT_EQ(r[i].first, r[i - 1].second) << "contiguous, disjoint";
      EXPECT_EQ(static_cast<int>(r.size()), std::min(n, threads));
      EXPECT_EQ(r, ranges(n, threads)) << "the same split every time";
    }
  EXPECT_TRUE(ranges(0, 2).empty());
}

TEST(Parallel, WritesByIndexGiveTheSameResultOnAnyThreadCount) {
  const auto sum_squares = [](int threads) {
    set_thread_count(threads);
    std::vector<long long> out(10000);
    parallel_for(static_cast<int>(out.size()), [&](int begin, int end) {
      for (int i = begin; i < end; ++i) out[static_cast<size_t>(i)] = static_cast<long long>(i) * i;
    });
    set_thread_count(0);
    return out;
  };
  EXPECT_EQ(sum_squares(1), sum_squares(2));
  EXPECT_EQ(sum_squares(1), sum_squares(5));
}

TEST(Parallel, AnExceptionReachesTheCallerAfterEveryThreadHasJoined) {
  set_thread_count(4);
  std::atomic<int> finished{0};
  EXPECT_THROW(parallel_for(4,
                            [&](int begin, int) {
                              if (begin == 0) throw std::runtime_error("first range fails");
                              ++finished;
                            }),
               std::runtime_error);
  EXPECT_EQ(finished.load(), 3);
  set_thread_count(0);
}

TEST(Parallel, NestedCallsAreIndependent) {
  set_thread_count(2);
  std::vector<int> out(6 * 6, 0);
  parallel_for(6, [&](int b0, int e0) {
    for (int i = b0; i < e0; ++i)
      parallel_for(6, [&](int b1, int e1) {
        for (int j = b1; j < e1; ++j) out[static_cast<size_t>(6 * i + j)] = 6 * i + j;
      });
  });
  set_thread_count(0);
  for (int k = 0; k < 36; ++k) EXPECT_EQ(out[static_cast<size_t>(k)], k);
}

}  // namespace
}  // namespace synopsis
