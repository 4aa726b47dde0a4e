// isotonic.h — isotonic (monotone) regression by pool-adjacent-violators.
//
// Given values y_1..y_n in a fixed order and positive weights w, finds the non-decreasing
// sequence z minimising sum w_i (y_i - z_i)^2, in O(n). The answer is unique; z_i is the weighted
// mean of the pool (maximal run of equal z) holding i.
//
// Exactness: adjacent pools merge only on a strict violation (mean before > mean after), so a
// sequence that is already non-decreasing comes back bit for bit, and fitting a fit changes
// nothing. Every z is a pool mean computed as sum w y / sum w, so z is non-decreasing in floating
// point too, not just up to rounding.
//
// Refits. Non-metric SMACOF fits millions of values per iteration, and on noisy data the sweep's
// branches are unpredictable: about 15 ns an element. Its distances change little from one
// iteration to the next, so it passes `previous`, the ends of the pools of its last fit: each old
// pool whose elements still pool into one (every prefix mean >= the pool's mean) enters the sweep
// whole, the others element by element. Pooling adjacent violators in any order reaches the same
// fit, so the answer is a fresh fit's, up to the rounding of the sums.
//
// Memory: `pools` (size >= n) lets the caller own and reuse the sweep's memory; without it the
// pools are allocated per call. On return pools[0, count) are the fit's pools, ends increasing.
#pragma once

#include <cstddef>
#include <cstdint>
#include <span>

namespace synopsis {

// One pool of the fit: the mean and total weight of y over [previous pool's end, end).
struct IsotonicPool {
  double mean;
  double weight;
  std::size_t end;
};

// `weights` empty = all 1; otherwise each > 0. `y` finite. `out` (size n) may alias `y`; empty,
// only the pools are returned (a caller that scatters the fit elsewhere reads them directly).
// `previous`: empty, or pool ends increasing from > 0 to n (e.g. an earlier fit's pools[k].end).
// Returns the number of pools.
std::size_t isotonic_regression(std::span<const double> y, std::span<const double> weights, std::span<double> out,
                                std::span<IsotonicPool> pools = {}, std::span<const std::uint32_t> previous = {});

}  // namespace synopsis
