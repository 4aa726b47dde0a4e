#include "embedding/isotonic.h"

#include <algorithm>
#include <functional>
#include <vector>

#include "util/error.h"

namespace synopsis {

namespace {

// The stack of pools of a left-to-right sweep. A pushed pool swallows the pools before it while
// their mean is strictly greater, so the stack stays non-decreasing.
//
// Merging tests mean_before * weight > sum rather than dividing: a division in that dependent
// chain costs more than the rest of the sweep. The product can round the other way from the
// quotient, so once the mean is divided out it is checked against the pool before it again, and
// the stored means are non-decreasing exactly.
class Sweep {
 public:
  explicit Sweep(IsotonicPool* pools) : pools_(pools) {}

  // A pool of total weight `weight` and weighted sum `sum`; `mean` is sum / weight, given so
  // that a single element keeps its own value bit for bit.
  void push(double mean, double sum, double weight, std::size_t end) {
    if (top_ == 0 || pools_[top_ - 1].mean <= mean) {
      pools_[top_++] = {mean, weight, end};
      return;
    }
    do {
      do {
        const IsotonicPool& q = pools_[--top_];
        sum += q.mean * q.weight;
        weight += q.weight;
      } while (top_ > 0 && pools_[top_ - 1].mean * weight > sum);
      mean = sum / weight;
    } while (top_ > 0 && pools_[top_ - 1].mean > mean);
    pools_[top_++] = {mean, weight, end};
  }

  std::size_t size() const { return top_; }

 private:
  IsotonicPool* pools_;
  std::size_t top_ = 0;
};

template <class Weight>
std::size_t cold(std::span<const double> y, Weight weight, IsotonicPool* pools) {
  Sweep sweep(pools);
  for (std::size_t i = 0; i < y.size(); ++i) sweep.push(y[i], y[i] * weight(i), weight(i), i + 1);
  return sweep.size();
}

// A previous pool [begin, end) goes in whole when its elements still pool into one: every prefix
// has a mean >= the pool's, i.e. a running sum of w (y - mean) that never falls below 0. Pooling
// it first is pooling adjacent violators, which in any order reaches the same fit.
template <class Weight>
std::size_t warm(std::span<const double> y, Weight weight, std::span<const std::uint32_t> previous,
                 IsotonicPool* pools) {
  Sweep sweep(pools);
  std::size_t begin = 0;
  for (const std::uint32_t end : previous) {
    double sum = 0.0, total = 0.0;
    for (std::size_t i = begin; i < end; ++i) sum += weight(i) * y[i], total += weight(i);
    const double mean = end - begin == 1 ? y[begin] : sum / total;
    double running = 0.0;
    bool whole = true;
    for (std::size_t i = begin; i + 1 < end && whole; ++i) {
      running += weight(i) * (y[i] - mean);
      whole = running >= 0.0;
    }
    if (whole) {
      sweep.push(mean, sum, total, end);
    } else {
      for (std::size_t i = begin; i < end; ++i) sweep.push(y[i], y[i] * weight(i), weight(i), i + 1);
    }
    begin = end;
  }
  return sweep.size();
}

}  // namespace

std::size_t isotonic_regression(std::span<const double> y, std::span<const double> weights, std::span<double> out,
                                std::span<IsotonicPool> pools, std::span<const std::uint32_t> previous) {
  const std::size_t n = y.size();
  SYNOPSIS_CHECK(out.empty() || out.size() == n);
  SYNOPSIS_CHECK(weights.empty() || weights.size() == n);
  // O(n) each, and this runs once per SMACOF iteration: debug builds only.
  SYNOPSIS_DCHECK(std::all_of(weights.begin(), weights.end(), [](double w) { return w > 0.0; }));
  // `previous`: ends of non-empty pools, increasing, the last at n.
  SYNOPSIS_CHECK(previous.empty() || (previous.front() > 0 && previous.back() == n));
  SYNOPSIS_DCHECK(std::adjacent_find(previous.begin(), previous.end(), std::greater_equal<>()) == previous.end());
  std::vector<IsotonicPool> own;
  if (pools.size() < n) {
    SYNOPSIS_CHECK(pools.empty());
    own.resize(n);
    pools = own;
  }
  // The sweep reads all of y before anything is written, so `out` may alias it.
  const auto unit = [](std::size_t) { return 1.0; };
  const auto given = [&](std::size_t i) { return weights[i]; };
  std::size_t count;
  if (previous.empty()) count = weights.empty() ? cold(y, unit, pools.data()) : cold(y, given, pools.data());
  else count = weights.empty() ? warm(y, unit, previous, pools.data()) : warm(y, given, previous, pools.data());
  std::size_t begin = 0;
  for (std::size_t k = 0; k < count && !out.empty(); ++k) {
    std::fill(out.begin() + static_cast<std::ptrdiff_t>(begin), out.begin() + static_cast<std::ptrdiff_t>(pools[k].end),
              pools[k].mean);
    begin = pools[k].end;
  }
  return count;
}

}  // namespace synopsis
