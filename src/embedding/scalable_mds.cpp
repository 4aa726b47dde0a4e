#include "embedding/scalable_mds.h"

#include <algorithm>
#include <bit>
#include <cmath>
#include <limits>
#include <random>
#include <tuple>

#include "embedding/classical_mds.h"
#include "embedding/isotonic.h"
#include "util/error.h"
#include "util/parallel.h"

namespace synopsis {

namespace {

constexpr int K = kAspectCount;
constexpr int kChunk = 1 << 16;  // pairs per task of a sum: fixed, so sums never depend on threads
constexpr int kTileFrames = 256;

using Rows = Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>;

// Uniform in [0, n), the same on every standard library (std::uniform_int_distribution is not).
std::uint32_t uniform(std::mt19937_64& rng, std::uint64_t n) {
  return static_cast<std::uint32_t>((rng() >> 32) * n >> 32);
}

// `width` sums over p in [0, count) of body(p, sums), in fixed chunks added in chunk order.
template <typename Body>
std::vector<double> chunked_sums(int count, int width, Body&& body) {
  const int chunks = (count + kChunk - 1) / kChunk;
  std::vector<double> partial(static_cast<size_t>(chunks) * width, 0.0);
  parallel_for(chunks, [&](int begin, int end) {
    for (int c = begin; c < end; ++c)
      for (int p = c * kChunk; p < std::min(count, (c + 1) * kChunk); ++p)
        body(p, &partial[static_cast<size_t>(c) * width]);
  });
  std::vector<double> total(static_cast<size_t>(width), 0.0);
  for (int c = 0; c < chunks; ++c)
    for (int w = 0; w < width; ++w) total[w] += partial[static_cast<size_t>(c) * width + w];
  return total;
}

int active_count(const SparseProblem& problem) {
  const auto moves = [](const std::vector<float>& d) { return !d.empty(); };
  return static_cast<int>(std::count_if(problem.distances.begin(), problem.distances.end(), moves));
}

// Steps 1 and 2. Pairs are drawn in natural order (the random ones first), each stored at a
// seeded random position (the SGD's order), and measured tile by tile, all pairs whose frames
// fall in the same two blocks of kTileFrames together, so that both frames' feature rows stay in
// cache (in the stored order nearly every distance missed it twice). Returns each aspect's scale;
// 0: it never moves, and its distances are dropped.
std::array<double, K> draw_and_measure(std::span<const AspectDistance> aspects, const ScalableOptions& options,
                                       std::mt19937_64& rng, SparseProblem& problem) {
  const int n = problem.frames;
  std::vector<std::pair<std::int32_t, std::int32_t>> pairs;
  pairs.reserve(static_cast<size_t>(n) * (options.partners + options.neighbours));
  for (int i = 0; i < n; ++i)
    for (int r = 0; r < options.partners; ++r) {
      const auto j = static_cast<std::int32_t>(uniform(rng, static_cast<std::uint64_t>(n - 1)));
      pairs.push_back({i, j >= i ? j + 1 : j});
    }
  const size_t drawn = pairs.size();
  for (int i = 0; i < n; ++i)
    for (int j = i + 1; j <= std::min(n - 1, i + options.neighbours); ++j) pairs.push_back({i, j});
  SYNOPSIS_CHECK(pairs.size() <= static_cast<size_t>(std::numeric_limits<int>::max()));
  const int count = static_cast<int>(pairs.size());

  std::vector<std::uint32_t> slot(pairs.size());  // slot[p]: where natural pair p is stored
  for (int p = 0; p < count; ++p) slot[p] = static_cast<std::uint32_t>(p);
  for (size_t p = slot.size(); p > 1; --p) std::swap(slot[p - 1], slot[uniform(rng, p)]);
  problem.first.resize(pairs.size());
  problem.second.resize(pairs.size());
  for (int p = 0; p < count; ++p) std::tie(problem.first[slot[p]], problem.second[slot[p]]) = pairs[p];

  const int tiles = (n + kTileFrames - 1) / kTileFrames;
  const auto tile = [&](int p) { return pairs[p].first / kTileFrames * tiles + pairs[p].second / kTileFrames; };
  std::vector<std::uint32_t> by_tile(pairs.size()), next(static_cast<size_t>(tiles) * tiles + 1, 0);
  for (int p = 0; p < count; ++p) ++next[tile(p) + 1];
  for (size_t t = 1; t < next.size(); ++t) next[t] += next[t - 1];
  for (int p = 0; p < count; ++p) by_tile[next[tile(p)]++] = static_cast<std::uint32_t>(p);

  for (auto& d : problem.distances) d.resize(pairs.size());
  const std::vector<double> sums = chunked_sums(count, K + 1, [&](int q, double* sum) {
    const std::uint32_t p = by_tile[q];
    for (int k = 0; k < K; ++k) {
      const auto d = static_cast<float>(aspects[k](pairs[p].first, pairs[p].second));
      problem.distances[k][slot[p]] = d;
      if (p < drawn) sum[k] += static_cast<double>(d) * d;
    }
    if (p < drawn) sum[K] += 1.0;
  });
  std::array<double, K> scale{};
  for (int k = 0; k < K; ++k) {
    scale[k] = sums[k] > 0.0 ? 1.0 / std::sqrt(sums[k] / sums[K]) : 0.0;
    if (scale[k] == 0.0) {
      problem.distances[k] = {};
      continue;
    }
    const auto s = static_cast<float>(scale[k]);
    parallel_for(count, [&](int begin, int end) {
      for (int p = begin; p < end; ++p) problem.distances[k][p] *= s;
    });
  }
  return scale;
}

// The mean normalised distance of frames a and b over the aspects that move.
class MeanDistance {
 public:
  MeanDistance(std::span<const AspectDistance> aspects, const std::array<double, K>& scale)
      : aspects_(aspects), scale_(scale) {
    for (double s : scale) active_ += s > 0.0 ? 1 : 0;
  }
  double operator()(int a, int b) const {
    double sum = 0.0;
    for (int k = 0; k < K; ++k)
      if (scale_[k] > 0.0) sum += aspects_[k](a, b) * scale_[k];
    return sum / active_;
  }

 private:
  std::span<const AspectDistance> aspects_;
  std::array<double, K> scale_;
  int active_ = 0;
};

// Step 3, landmarks: rows[l * n + i] = the mean distance of landmark l to frame i.
std::vector<float> farthest_point_landmarks(const MeanDistance& distance, int n, int count,
                                            std::vector<int>& landmarks) {
  std::vector<float> rows(static_cast<size_t>(count) * n);
  std::vector<float> nearest(static_cast<size_t>(n), std::numeric_limits<float>::infinity());
  int next = 0;
  for (int l = 0; l < count; ++l) {
    landmarks.push_back(next);
    float* row = &rows[static_cast<size_t>(l) * n];
    parallel_for(n, [&](int begin, int end) {
      for (int i = begin; i < end; ++i) {
        row[i] = static_cast<float>(distance(next, i));
        nearest[i] = std::min(nearest[i], row[i]);
      }
    });
    for (int chosen : landmarks) nearest[chosen] = -1.0f;  // never picked twice, even among duplicates
    next = static_cast<int>(std::max_element(nearest.begin(), nearest.end()) - nearest.begin());
  }
  return rows;
}

// Step 3, triangulation. With X_L = V Lambda^(1/2) the classical solution of the landmarks,
// frame x goes to -1/2 Lambda^(-1/2) V^T (delta_x^2 - the landmarks' mean delta^2), which per
// dimension c is -1/2 X_L(:, c)^T (...) / lambda_c, lambda_c = |X_L(:, c)|^2 (0 when lambda_c = 0).
Eigen::MatrixXd landmark_mds(const std::vector<float>& rows, const std::vector<int>& landmarks, int n, int dims) {
  const int count = static_cast<int>(landmarks.size());
  Eigen::MatrixXf between(count, count);
  for (int a = 0; a < count; ++a)
    for (int b = 0; b < count; ++b)
      between(a, b) = rows[static_cast<size_t>(std::min(a, b)) * n + landmarks[std::max(a, b)]];
  if ((between.array() == 0.0f).all()) return Eigen::MatrixXd::Zero(n, dims);
  const Eigen::MatrixXd anchors = classical_mds(between, dims);
  const Eigen::VectorXd mean_square = between.cast<double>().array().square().rowwise().mean();
  Eigen::MatrixXd projector = Eigen::MatrixXd::Zero(count, dims);
  for (int c = 0; c < dims; ++c) {
    const double lambda = anchors.col(c).squaredNorm();
    if (lambda > 0.0) projector.col(c) = anchors.col(c) * (-0.5 / lambda);
  }
  Eigen::MatrixXd out(n, dims);
  parallel_for(n, [&](int begin, int end) {
    Eigen::RowVectorXd square(count);
    for (int i = begin; i < end; ++i) {
      for (int l = 0; l < count; ++l) {
        const double d = rows[static_cast<size_t>(l) * n + i];
        square[l] = d * d - mean_square[l];
      }
      out.row(i) = square * projector;
    }
  });
  return out;
}

// Records key << 32 | pair sorted by key: a stable LSD radix sort on the 32-bit key, in passes of
// 11, 11 and 10 bits (several times faster than std::sort at millions of pairs).
void radix_sort(std::vector<std::uint64_t>& a) {
  std::vector<std::uint64_t> b(a.size());
  for (const auto& [shift, bits] : {std::pair{32, 11}, std::pair{43, 11}, std::pair{54, 10}}) {
    const std::uint64_t mask = (std::uint64_t{1} << bits) - 1;
    std::vector<size_t> next((size_t{1} << bits) + 1, 0);
    for (std::uint64_t v : a) ++next[((v >> shift) & mask) + 1];
    for (size_t d = 1; d < next.size(); ++d) next[d] += next[d - 1];
    for (std::uint64_t v : a) b[next[(v >> shift) & mask]++] = v;
    a.swap(b);
  }
}

// Each aspect's pairs by distance. Distances are >= 0, so their float bits sort as integers; the
// pair number breaks ties.
void sort_pairs(SparseProblem& problem) {
  const int pairs = problem.pair_count();
  parallel_for(K, [&](int begin, int end) {
    for (int k = begin; k < end; ++k) {
      if (problem.distances[k].empty()) continue;
      std::vector<std::uint64_t> keys(static_cast<size_t>(pairs));
      for (int p = 0; p < pairs; ++p) {
        const std::uint32_t bits = std::bit_cast<std::uint32_t>(problem.distances[k][p]);
        keys[p] = static_cast<std::uint64_t>(bits) << 32 | static_cast<std::uint32_t>(p);
      }
      radix_sort(keys);
      problem.order[k].resize(static_cast<size_t>(pairs));
      for (int q = 0; q < pairs; ++q) problem.order[k][q] = static_cast<std::uint32_t>(keys[q]);
    }
  });
}

// Every pair's distance in `points`, by index.
std::vector<double> pair_distances(const SparseProblem& problem, const Rows& points) {
  std::vector<double> e(static_cast<size_t>(problem.pair_count()));
  parallel_for(problem.pair_count(), [&](int begin, int end) {
    for (int p = begin; p < end; ++p) e[p] = (points.row(problem.first[p]) - points.row(problem.second[p])).norm();
  });
  return e;
}

// The isotonic fits of the current distances, one per aspect that moves, in parallel, with memory
// kept across calls. fit(e) returns each aspect's residual; with `scatter`, disparities(k)[p] is
// then aspect k's fit for pair p and sum_squares(k) the sum of their squares.
class OrdinalFits {
 public:
  OrdinalFits(const SparseProblem& problem, bool scatter) : problem_(problem), scatter_(scatter), y_(K), pools_(K) {
    for (int k = 0; k < K && scatter; ++k)
      if (!problem.distances[k].empty()) disparities_[k].resize(problem.distances[k].size());
  }

  std::array<double, K> fit(const std::vector<double>& e) {
    std::array<double, K> residuals;
    residuals.fill(-1.0);
    parallel_for(K, [&](int begin, int end) {
      std::vector<double>& y = y_[begin];  // ranges run at once never share a begin
      std::vector<IsotonicPool>& pools = pools_[begin];
      y.resize(e.size());
      pools.resize(e.size());
      for (int k = begin; k < end; ++k) {
        if (problem_.distances[k].empty()) continue;
        const std::vector<std::uint32_t>& order = problem_.order[k];
        for (size_t q = 0; q < e.size(); ++q) y[q] = e[order[q]];
        residuals[k] = nonmetric_residual(y, pools);
        if (!scatter_) continue;
        sum_squares_[k] = 0.0;
        for (size_t q = 0; q < e.size(); ++q) {
          sum_squares_[k] += y[q] * y[q];
          disparities_[k][order[q]] = static_cast<float>(y[q]);
        }
      }
    });
    return residuals;
  }
  const std::vector<float>& disparities(int k) const { return disparities_[k]; }
  double sum_squares(int k) const { return sum_squares_[k]; }

 private:
  const SparseProblem& problem_;
  bool scatter_;
  std::vector<std::vector<double>> y_;
  std::vector<std::vector<IsotonicPool>> pools_;
  std::array<std::vector<float>, K> disparities_;
  std::array<double, K> sum_squares_{};
};

Fit nonmetric_fit(OrdinalFits& fits, const std::vector<double>& e) {
  double sum_e2 = 0.0;
  for (double v : e) sum_e2 += v * v;
  return fit_from_residuals(fits.fit(e), sum_e2);
}

// One epoch of SGD over the pairs in order. x is row-major, `dims` wide.
void sgd_epoch(const SparseProblem& problem, const std::vector<float>& target, double eta, int dims, double* x) {
  std::vector<double> diff(static_cast<size_t>(dims));
  const int pairs = problem.pair_count();
  for (int p = 0; p < pairs; ++p) {
    double* xi = x + static_cast<size_t>(problem.first[p]) * dims;
    double* xj = x + static_cast<size_t>(problem.second[p]) * dims;
    double e2 = 0.0;
    for (int c = 0; c < dims; ++c) {
      diff[c] = xi[c] - xj[c];
      e2 += diff[c] * diff[c];
    }
    if (e2 == 0.0) continue;  // coincident points have no direction to move apart along
    const double e = std::sqrt(e2);
    const double step = eta * (e - target[p]) / (2.0 * e);
    for (int c = 0; c < dims; ++c) {
      xi[c] -= step * diff[c];
      xj[c] += step * diff[c];
    }
  }
}

}  // namespace

SparseProblem sparse_problem(std::span<const AspectDistance> aspects, int dims, const ScalableOptions& options,
                             std::uint64_t seed, bool ordinal) {
  SYNOPSIS_CHECK_EQ(aspects.size(), K);
  SYNOPSIS_CHECK(options.partners >= 1 && options.neighbours >= 0 && options.landmarks >= 1 && options.epochs >= 0);
  const int n = aspects[0].frame_count();
  for (const AspectDistance& a : aspects) SYNOPSIS_CHECK(a.frame_count() == n);
  SYNOPSIS_CHECK(dims >= 1 && dims < n);

  SparseProblem problem;
  problem.frames = n;
  std::mt19937_64 rng(seed);
  const std::array<double, K> scale = draw_and_measure(aspects, options, rng, problem);
  if (active_count(problem) == 0) {
    problem.start = Eigen::MatrixXd::Zero(n, dims);
    return problem;
  }
  const int count = std::min(n, std::max(options.landmarks, dims + 1));
  const std::vector<float> rows = farthest_point_landmarks(MeanDistance(aspects, scale), n, count, problem.landmarks);
  problem.start = landmark_mds(rows, problem.landmarks, n, dims);
  if (ordinal) sort_pairs(problem);
  return problem;
}

std::vector<Fit> sparse_metric_fit_by_dimension(const SparseProblem& problem, const Eigen::MatrixXd& nested) {
  const int dims = static_cast<int>(nested.cols());
  const Rows x = nested;
  // The sums metric_fits reads; an aspect that never moves adds 0 and sits out.
  const int width = dims * K + dims + K;
  const std::vector<double> total = chunked_sums(problem.pair_count(), width, [&](int p, double* s) {
    std::array<double, K> delta{};
    for (int k = 0; k < K; ++k)
      if (!problem.distances[k].empty()) {
        delta[k] = problem.distances[k][p];
        s[dims * K + dims + k] += delta[k] * delta[k];
      }
    double e2 = 0.0;
    for (int d = 0; d < dims; ++d) {
      e2 += std::pow(x(problem.first[p], d) - x(problem.second[p], d), 2);
      const double e = std::sqrt(e2);
      for (int k = 0; k < K; ++k) s[d * K + k] += delta[k] * e;
      s[dims * K + d] += e2;
    }
  });
  return metric_fits(total, dims, K);
}

Fit sparse_fit(const SparseProblem& problem, const Eigen::MatrixXd& points, bool metric) {
  if (metric) return sparse_metric_fit_by_dimension(problem, points).back();
  OrdinalFits fits(problem, false);
  return nonmetric_fit(fits, pair_distances(problem, points));
}

SparseEmbedding refine_sparse(const SparseProblem& problem, const Eigen::MatrixXd& start, bool metric, int epochs) {
  SYNOPSIS_CHECK(start.rows() == problem.frames && epochs >= 0);
  const int pairs = problem.pair_count(), dims = static_cast<int>(start.cols()), active = active_count(problem);
  if (active == 0) return {start, Fit{}};
  for (int k = 0; k < K; ++k) SYNOPSIS_CHECK(metric || problem.distances[k].empty() || !problem.order[k].empty());

  // The target of a pair is its mean disparity; at first the normalised distances themselves,
  // whose sums of squares fix the scale of the refitted disparities.
  std::vector<float> target(static_cast<size_t>(pairs), 0.0f);
  std::array<double, K> sum_squares{};
  for (int k = 0; k < K; ++k) {
    if (problem.distances[k].empty()) continue;
    for (int p = 0; p < pairs; ++p) {
      target[p] += problem.distances[k][p] / static_cast<float>(active);
      sum_squares[k] += static_cast<double>(problem.distances[k][p]) * problem.distances[k][p];
    }
  }

  Rows x = start;
  OrdinalFits fits(problem, !metric);
  for (int epoch = 0; epoch < epochs; ++epoch) {
    if (!metric && epoch > 0 && epoch % kRefitEpochs == 0) {
      fits.fit(pair_distances(problem, x));
      std::array<float, K> scale{};
      for (int k = 0; k < K; ++k)
        if (!problem.distances[k].empty() && fits.sum_squares(k) > 0.0)
          scale[k] = static_cast<float>(std::sqrt(sum_squares[k] / fits.sum_squares(k)) / active);
      parallel_for(pairs, [&](int begin, int end) {
        for (int p = begin; p < end; ++p) {
          float t = 0.0f;
          for (int k = 0; k < K; ++k)
            if (scale[k] > 0.0f) t += scale[k] * fits.disparities(k)[p];
          target[p] = t;
        }
      });
    }
    const double eta = epochs > 1 ? kStepMax * std::pow(kStepMin / kStepMax, epoch / (epochs - 1.0)) : kStepMin;
    sgd_epoch(problem, target, eta, dims, x.data());
  }
  SparseEmbedding out{x, {}};
  out.fit = metric ? sparse_fit(problem, out.points, true) : nonmetric_fit(fits, pair_distances(problem, x));
  return out;
}

}  // namespace synopsis
