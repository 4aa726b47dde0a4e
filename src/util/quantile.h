// quantile.h — the q-quantile of a sample, for the rules that take a robust low or high value.
#pragma once

#include <algorithm>
#include <cstddef>
#include <vector>

namespace synopsis {

// The value of rank floor(q (n - 1)) in ascending order (nearest rank below), q in [0, 1];
// `values` must not be empty.
inline double quantile(std::vector<double> values, double q) {
  const auto at = values.begin() + static_cast<std::ptrdiff_t>(q * static_cast<double>(values.size() - 1));
  std::nth_element(values.begin(), at, values.end());
  return *at;
}

}  // namespace synopsis
