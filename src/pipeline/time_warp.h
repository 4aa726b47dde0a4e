// time_warp.h — dynamic time warping of one curve into another (what `synopsis diff` uses to find
// A's moments in B).
//
// warp_into(a, b) pairs every row of `a` with columns of `b` along a monotone path of steps
// (1, 1), (1, 0) and (0, 1) that minimises the summed Euclidean distance d(i, j) = |a_i - b_j| of
// its cells. The path covers all of `a` but may start and end anywhere in `b` (subsequence
// warping): b may be a retimed copy of a, a longer take with more before and after, or one
// trimmed at an end, where a's frames past b's end all pair with b's end frame.
//   D(0, j) = d(0, j)                       (a free start in b)
//   D(i, 0) = d(i, 0) + D(i - 1, 0)
//   D(i, j) = d(i, j) + min(D(i-1, j-1), D(i-1, j), D(i, j-1))
//   end     = argmin_j D(N - 1, j)          (a free end in b; the earliest on ties)
// The path is traced back from the end, the diagonal step first on ties.
//
// Why subsequence warping rather than both ends free in both curves: a path that may also skip
// a's ends can be as short as one cell, and short paths then win on cost; a's frames are the
// ones whose matches are wanted, so every one of them is paired, and one past b's end shows
// as a pair with b's end frame (motion_diff.h reports it so).
//
// Cost: N x M distances (rows in parallel, the same bytes on any number of threads) and one
// float a cell. More than limit(kWarpCells) cells is an InputError, before anything is allocated.
#pragma once

#include <Eigen/Core>
#include <utility>
#include <vector>

namespace synopsis {

struct TimeWarp {
  std::vector<std::pair<int, int>> path;  // (row of a, column of b), in order
  std::vector<int> match;                 // per row of a: its column of b on the path (the
                                          // nearest, when the path pairs it with several)
  double cost = 0.0;                      // the mean d along the path
};

// InputError for a curve with no rows, curves of different widths, a value that is not finite,
// or more cells than the limit.
TimeWarp warp_into(const Eigen::MatrixXd& a, const Eigen::MatrixXd& b);

}  // namespace synopsis
