#include "motion/loess.h"

#include <Eigen/Dense>
#include <algorithm>
#include <cmath>
#include <cstdlib>

#include "util/error.h"

namespace synopsis {

LoessFilter::LoessFilter(int half_window, int degree) : h_(half_window), degree_(degree) {
  SYNOPSIS_CHECK(half_window >= 1);
  SYNOPSIS_CHECK(degree == 1 || degree == 2);
}

std::vector<double> LoessFilter::kernel(int start, int count, int at, int degree) {
  int reach = 0;
  for (int k = 0; k < count; ++k) reach = std::max(reach, std::abs(start + k - at));
  const int p = std::min(degree, count - 1) + 1;  // polynomial terms
  Eigen::MatrixXd x(count, p);
  Eigen::VectorXd w(count);
  for (int k = 0; k < count; ++k) {
    const double d = start + k - at;
    const double u = std::abs(d) / (reach + 1.0);
    w[k] = std::pow(1.0 - u * u * u, 3.0);
    for (int c = 0; c < p; ++c) x(k, c) = std::pow(d, c);
  }
  // The fitted value at `at` is e0^T (X^T W X)^-1 X^T W y: its coefficients on y are the kernel.
  const Eigen::MatrixXd xtw = x.transpose() * w.asDiagonal();
  const Eigen::MatrixXd normal = xtw * x;
  const Eigen::VectorXd e0 = Eigen::VectorXd::Unit(p, 0);
  const Eigen::VectorXd row = normal.ldlt().solve(e0);
  const Eigen::VectorXd k = xtw.transpose() * row;
  return {k.data(), k.data() + count};
}

void LoessFilter::apply(const double* in, double* out, int n, int stride) const {
  if (n <= 0) return;
  const int width = std::min(2 * h_ + 1, n);
  if (width <= 2) {
    for (int i = 0; i < n; ++i) out[i * stride] = in[i * stride];
    return;
  }
  const int half = width / 2;
  const std::vector<double> interior = kernel(0, width, half, degree_);
  for (int i = 0; i < n; ++i) {
    const int start = std::clamp(i - half, 0, n - width);
    const bool inside = (start == i - half);
    const std::vector<double> edge = inside ? std::vector<double>{} : kernel(start, width, i, degree_);
    const std::vector<double>& k = inside ? interior : edge;
    double sum = 0.0;
    for (int t = 0; t < width; ++t) sum += k[t] * in[(start + t) * stride];
    out[i * stride] = sum;
  }
}

}  // namespace synopsis
