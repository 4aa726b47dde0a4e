#include "embedding/stacked_features.h"

#include <Eigen/Eigenvalues>
#include <cmath>

#include "affinity/affinity.h"
#include "util/error.h"

namespace synopsis {

StackedFeatures stacked_features(const Aspects& aspects) {
  const int n = aspects.frame_count();
  std::array<Eigen::MatrixXd, kAspectCount> parts;
  StackedFeatures out;
  Eigen::Index total = 0;
  for (AspectKind kind : kAllAspects) {
    const auto k = static_cast<size_t>(kind);
    SYNOPSIS_CHECK_EQ(aspects[kind].features.rows(), n);
    parts[k] = AspectDistance(aspects[kind]).features();
    // Columns are centred, so the squared norm over N is the total variance.
    out.rms[k] = n > 1 ? std::sqrt(2.0 * parts[k].squaredNorm() / (n - 1.0)) : 0.0;
    if (out.rms[k] == 0.0) parts[k].resize(n, 0);
    out.columns[k] = static_cast<int>(parts[k].cols());
    total += parts[k].cols();
  }
  out.features.resize(n, total);
  Eigen::Index first = 0;
  for (size_t k = 0; k < parts.size(); ++k) {
    if (parts[k].cols() > 0) out.features.middleCols(first, parts[k].cols()) = parts[k] / out.rms[k];
    first += parts[k].cols();
  }
  return out;
}

PrincipalComponents principal_components(const Eigen::MatrixXd& x, int dims) {
  SYNOPSIS_CHECK(dims >= 1 && dims <= x.cols() && x.rows() > 0);
  const Eigen::MatrixXd covariance = x.transpose() * x / static_cast<double>(x.rows());
  const Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> solver(covariance);
  SYNOPSIS_CHECK_EQ(solver.info(), Eigen::Success);
  // The solver sorts ascending; components are wanted largest first.
  PrincipalComponents out;
  out.variances = solver.eigenvalues().reverse().cwiseMax(0.0);
  out.loadings = solver.eigenvectors().rowwise().reverse().leftCols(dims);
  for (int c = 0; c < dims; ++c) {
    Eigen::Index largest = 0;
    out.loadings.col(c).cwiseAbs().maxCoeff(&largest);
    if (out.loadings(largest, c) < 0.0) out.loadings.col(c) *= -1.0;
  }
  out.scores = x * out.loadings;
  return out;
}

}  // namespace synopsis
