// stacked_features.h — the unreduced motion curve ("raw") and its principal components ("pca").
//
// raw: the four aspects' standardized, weighted features (AspectDistance::features) side by side,
// in AspectKind order. Each aspect's columns are divided by rms_k, the root mean square of its
// feature distances over all frame pairs a != b, known exactly from the column variances:
//   rms_k^2 = 2N / (N - 1) x (sum of the aspect's column variances, 1/N each).
// That is the unit-RMS normalisation embed() gives each affinity matrix, so for Euclidean aspects
//   |raw_a - raw_b|^2 = sum over k of (D_k(a, b) / rms_k)^2      exactly,
// and every aspect ends with the same total variance, (N - 1) / 2N: none outweighs another for
// having more joints or larger units. Quaternion blocks sit on their mean's hemisphere (see
// AspectDistance::features), so plain Euclidean distance between rows is meaningful. An aspect in
// which nothing moves has no columns. The time window (Eq. 2) is a property of pairs, not of
// frames, and has no place here.
//
// pca: the first d principal components of a centred matrix: scores X V, V the top-d
// eigenvectors of X^T X / N. Sign convention: each loading vector's entry of largest magnitude
// (the first such, on a tie) is positive, so the result does not depend on the eigensolver's
// arbitrary signs, nor on the order of the columns.
#pragma once

#include <Eigen/Core>
#include <array>

#include "aspects/aspects.h"

namespace synopsis {

struct StackedFeatures {
  Eigen::MatrixXd features;                 // frames x columns, centred
  std::array<int, kAspectCount> columns{};  // columns of each aspect, in AspectKind order
  std::array<double, kAspectCount> rms{};   // rms_k before scaling; 0 for an aspect that never moves
};

// Throws InputError as AspectDistance does (an aspect with no frames or columns, a value that is
// not finite).
StackedFeatures stacked_features(const Aspects& aspects);

struct PrincipalComponents {
  Eigen::MatrixXd scores;     // frames x d: the curve
  Eigen::MatrixXd loadings;   // columns x d, orthonormal
  Eigen::VectorXd variances;  // every component's variance (1/N), descending; as many as columns
};

// `x` centred (as stacked_features gives it), 1 <= dims <= x.cols(): a failed SYNOPSIS_CHECK
// otherwise (embed() validates the request).
PrincipalComponents principal_components(const Eigen::MatrixXd& x, int dims);

}  // namespace synopsis
