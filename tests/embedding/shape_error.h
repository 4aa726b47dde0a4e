// shape_error.h — how far an embedding is from a known shape, for the embedding tests.
#pragma once

#include <Eigen/Core>
#include <algorithm>
#include <cmath>

namespace synopsis::testing {

// sqrt(sum (s e - d)^2 / sum d^2) over all pairs at the best scale s: 0 when `points` is
// `truth` up to a rigid motion and a scale (embed() normalises the matrices).
inline double shape_error(const Eigen::MatrixXd& points, const Eigen::MatrixXd& truth) {
  double ee = 0.0, ed = 0.0, dd = 0.0;
  for (Eigen::Index i = 0; i < truth.rows(); ++i)
    for (Eigen::Index j = 0; j < i; ++j) {
      const double e = (points.row(i) - points.row(j)).norm(), d = (truth.row(i) - truth.row(j)).norm();
      ee += e * e, ed += e * d, dd += d * d;
    }
  return std::sqrt(std::max(0.0, 1.0 - ed * ed / (ee * dd)));
}

}  // namespace synopsis::testing
