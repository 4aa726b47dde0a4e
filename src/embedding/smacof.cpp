// Eigen must not spread its products over threads of its own: parallel_for hands out the pieces,
// and each piece must be computed the same way whatever the thread count.
#define EIGEN_DONT_PARALLELIZE

#include "embedding/smacof.h"

#include <Eigen/Cholesky>
#include <Eigen/QR>
#include <algorithm>
#include <array>
#include <bit>
#include <cmath>
#include <cstdint>
#include <string>
#include <tuple>
#include <utility>

#include "embedding/isotonic.h"
#include "util/error.h"
#include "util/parallel.h"

namespace synopsis {

namespace {

using detail::HugeArray;
using Pair = std::uint32_t;  // a pair's number in the triangle
using MatrixMap = Eigen::Map<Eigen::MatrixXd, Eigen::Aligned16>;

constexpr int kRowBlocks = 32;         // pieces of the triangle, fixed whatever the thread count
constexpr int kTile = 128;             // rows per piece of a product with V^+
constexpr int kConvergenceWindow = 5;  // iterations over which progress is judged

// The pairs i < j, numbered row by row: row i holds (i, i+1) ... (i, N-1). A matrix's row i of
// the triangle is its column i below the diagonal (the matrices are symmetric), which Eigen's
// column-major storage keeps contiguous.
struct Triangle {
  int n = 0;
  std::size_t pairs() const { return static_cast<std::size_t>(n) * (n - 1) / 2; }
  std::size_t row_start(int i) const {
    return static_cast<std::size_t>(i) * (2 * static_cast<std::size_t>(n) - i - 1) / 2;
  }
  const float* row(const Eigen::MatrixXf& m, int i) const { return m.data() + static_cast<std::size_t>(i) * n + i + 1; }
};

// Row ranges [starts[b], starts[b + 1]) of about equal pair counts, fixed by N alone.
std::vector<int> row_blocks(const Triangle& tri) {
  std::vector<int> starts{0};
  for (int b = 1; b < kRowBlocks; ++b) {
    const std::size_t target = tri.pairs() * b / kRowBlocks;
    int i = starts.back();
    while (i < tri.n - 1 && tri.row_start(i) < target) ++i;
    if (i > starts.back() && i < tri.n - 1) starts.push_back(i);
  }
  starts.push_back(tri.n - 1);  // the last row has no pairs
  return starts;
}

// Non-negative floats order as their bits do; -0 becomes +0 so that it ties with 0.
std::uint32_t order_key(float v) { return v == 0.0f ? 0u : std::bit_cast<std::uint32_t>(v); }

// One matrix of a non-metric fit: its pairs of weight > 0 in the order of its dissimilarities.
struct Ordinal {
  int matrix = 0;                                         // index into the caller's span
  HugeArray<Pair> order;                                  // sorted by Delta; runs of ties by current e
  std::vector<std::pair<std::size_t, std::size_t>> ties;  // [begin, end) runs of equal Delta
  HugeArray<double> weight;                               // w in `order`'s order (general weights only)
  HugeArray<float> fit;                                   // isotonic fit, by pair, before normalisation
  double norm = 0.0;                                      // sum w fit^2
  HugeArray<std::uint32_t> ends;                          // the fit's pools, to start the next one from
  std::size_t pools = 0;
};

// Working memory of one parallel_for range of matrices, reused across iterations.
struct FitScratch {
  HugeArray<double> y;
  HugeArray<IsotonicPool> pools;
  std::vector<std::tuple<double, Pair, double>> tied;
};

// Pairs (index < 2^32) sorted by (Delta, pair): a stable LSD radix sort on 32-bit keys, 11 + 11
// + 10 bits, over records key << 32 | pair. Passes where every key has the same digit are
// skipped (the exponents of a matrix's values span little).
void sort_pairs(const Triangle& tri, const Eigen::MatrixXf& delta, const HugeArray<float>& w, Ordinal& o) {
  const std::size_t m =
      w.size() == 0
          ? tri.pairs()
          : static_cast<std::size_t>(std::count_if(w.data(), w.data() + w.size(), [](float v) { return v > 0.0f; }));
  HugeArray<std::uint64_t> a(m), b(m);
  std::size_t k = 0;
  for (int i = 0; i + 1 < tri.n; ++i) {
    const float* v = tri.row(delta, i);
    const std::size_t p0 = tri.row_start(i);
    for (int t = 0; t < tri.n - i - 1; ++t)
      if (w.size() == 0 || w[p0 + t] > 0.0f) a[k++] = static_cast<std::uint64_t>(order_key(v[t])) << 32 | (p0 + t);
  }
  constexpr std::array<int, 3> kShift{32, 43, 54};
  constexpr std::array<int, 3> kBits{11, 11, 10};
  std::array<std::vector<std::size_t>, 3> count;
  for (int pass = 0; pass < 3; ++pass) count[pass].assign(std::size_t{1} << kBits[pass], 0);
  for (std::size_t t = 0; t < m; ++t)
    for (int pass = 0; pass < 3; ++pass) ++count[pass][(a[t] >> kShift[pass]) & ((1u << kBits[pass]) - 1)];
  for (int pass = 0; pass < 3; ++pass) {
    std::vector<std::size_t>& c = count[pass];
    if (std::find(c.begin(), c.end(), m) != c.end()) continue;
    std::size_t sum = 0;
    for (std::size_t& x : c) sum += std::exchange(x, sum);
    for (std::size_t t = 0; t < m; ++t) b[c[(a[t] >> kShift[pass]) & ((1u << kBits[pass]) - 1)]++] = a[t];
    std::swap(a, b);
  }
  o.order = HugeArray<Pair>(m);
  for (std::size_t t = 0; t < m; ++t) o.order[t] = static_cast<Pair>(a[t]);
  for (std::size_t t = 0; t < m;) {
    std::size_t end = t + 1;
    while (end < m && a[end] >> 32 == a[t] >> 32) ++end;
    if (end - t > 1) o.ties.emplace_back(t, end);
    t = end;
  }
}

// Primary ties: orders the run [first, last) of tied dissimilarities by (e, pair), carrying the
// weights along. Float rounding makes most runs: 2M values collide in ~100k pairs and triples, so
// short runs are insertion-sorted in place and only long ones go through `tied`.
void untie(double* y, Pair* order, double* weight, std::size_t first, std::size_t last,
           std::vector<std::tuple<double, Pair, double>>& tied) {
  constexpr std::size_t kShort = 16;
  if (last - first > kShort) {
    tied.clear();
    for (std::size_t t = first; t < last; ++t) tied.emplace_back(y[t], order[t], weight ? weight[t] : 1.0);
    std::sort(tied.begin(), tied.end());
    for (std::size_t t = first; t < last; ++t) {
      std::tie(y[t], order[t], std::ignore) = tied[t - first];
      if (weight) weight[t] = std::get<2>(tied[t - first]);
    }
    return;
  }
  for (std::size_t t = first + 1; t < last; ++t) {
    const double ey = y[t];
    const Pair p = order[t];
    const double w = weight ? weight[t] : 1.0;
    std::size_t u = t;
    for (; u > first && (y[u - 1] > ey || (y[u - 1] == ey && order[u - 1] > p)); --u) {
      y[u] = y[u - 1], order[u] = order[u - 1];
      if (weight) weight[u] = weight[u - 1];
    }
    y[u] = ey, order[u] = p;
    if (weight) weight[u] = w;
  }
}

// Anderson acceleration (Walker & Ni 2011, "type II") of a fixed-point map T over its last
// kMemory steps: from x_k and T(x_k), the next point is T(x_k) - dG gamma, gamma minimising
// |f_k - dF gamma| with f_i = T(x_i) - x_i and dF, dG the differences of consecutive f and T(x).
class Anderson {
 public:
  Eigen::MatrixXd extrapolate(const Eigen::MatrixXd& x, const Eigen::MatrixXd& image) {
    if (images_.size() > kMemory) images_.erase(images_.begin()), residuals_.erase(residuals_.begin());
    images_.push_back(image);
    residuals_.push_back(image - x);
    const int h = static_cast<int>(images_.size()) - 1;
    if (h == 0) return image;
    const Eigen::Index size = x.size();
    df_.resize(size, h);
    dg_.resize(size, h);
    for (int c = 0; c < h; ++c) {
      df_.col(c) = (residuals_[c + 1] - residuals_[c]).reshaped();
      dg_.col(c) = (images_[c + 1] - images_[c]).reshaped();
    }
    const Eigen::VectorXd gamma = df_.colPivHouseholderQr().solve(residuals_.back().reshaped().eval());
    Eigen::MatrixXd next = image;
    next.reshaped() -= dg_ * gamma;
    return next;
  }

  void clear() { images_.clear(), residuals_.clear(); }

 private:
  static constexpr std::size_t kMemory = 5;
  std::vector<Eigen::MatrixXd> images_, residuals_;
  Eigen::MatrixXd df_, dg_;
};

class Smacof {
 public:
  Smacof(std::span<const Eigen::MatrixXf> deltas, const Eigen::MatrixXf& weights, int dims, bool metric);

  SmacofResult run(Eigen::MatrixXd x, const SmacofOptions& options);

 private:
  void distances(const Eigen::MatrixXd& x);
  void fit();
  double normalised_stress() const;
  Eigen::MatrixXd guttman(const Eigen::MatrixXd& x);
  std::vector<double> kruskal_stress() const;

  std::span<const Eigen::MatrixXf> deltas_;
  Triangle tri_;
  int dims_;
  bool metric_;
  double norm_;  // N(N-1)/2: sum w dhat^2 of every matrix
  std::vector<int> blocks_;
  std::vector<int> active_;  // the matrices with something to fit
  HugeArray<float> w_;       // by pair; empty when every weight is 1
  HugeArray<double> vplus_;  // N x N, general weights only

  HugeArray<float> e_;       // distances of the current X, by pair
  double sum_e2_ = 0.0;      // sum w e^2
  HugeArray<float> mean_;    // metric: mean_k c_k Delta_k, by pair
  double sum_mean_e_ = 0.0;  // metric: sum w mean e
  std::vector<Ordinal> ordinals_;
  std::vector<FitScratch> scratch_;
  HugeArray<double> partial_;  // per row block: accumulators of B(X)X, then of sums
};

Smacof::Smacof(std::span<const Eigen::MatrixXf> deltas, const Eigen::MatrixXf& weights, int dims, bool metric)
    : deltas_(deltas), tri_{static_cast<int>(deltas[0].rows())}, dims_(dims), metric_(metric) {
  const int n = tri_.n;
  norm_ = static_cast<double>(tri_.pairs());
  blocks_ = row_blocks(tri_);
  const int nb = static_cast<int>(blocks_.size()) - 1;

  const bool unit = weights.size() == 0 || (weights.array() == 1.0f).all();
  if (!unit) {
    w_ = HugeArray<float>(tri_.pairs());
    for (int i = 0; i + 1 < n; ++i) std::copy_n(tri_.row(weights, i), n - i - 1, w_.data() + tri_.row_start(i));
  }
  const auto weight = [&](std::size_t p) { return unit ? 1.0 : static_cast<double>(w_[p]); };

  // sum w Delta_k^2 per matrix, by row blocks in order.
  std::vector<double> squares(deltas.size(), 0.0);
  for (std::size_t k = 0; k < deltas.size(); ++k) {
    std::vector<double> part(static_cast<std::size_t>(nb), 0.0);
    parallel_for(nb, [&](int begin, int end) {
      for (int b = begin; b < end; ++b)
        for (int i = blocks_[b]; i < blocks_[b + 1]; ++i) {
          const float* v = tri_.row(deltas[k], i);
          const std::size_t p0 = tri_.row_start(i);
          for (int t = 0; t < n - i - 1; ++t) part[b] += weight(p0 + t) * static_cast<double>(v[t]) * v[t];
        }
    });
    for (double s : part) squares[k] += s;
    if (squares[k] > 0.0) active_.push_back(static_cast<int>(k));
  }
  if (active_.empty()) throw InputError("every dissimilarity matrix is 0 on every pair: there is nothing to fit");

  e_ = HugeArray<float>(tri_.pairs());
  partial_ = HugeArray<double>(static_cast<std::size_t>(nb) * (dims + 1) * n);
  if (metric_) {
    mean_ = HugeArray<float>(tri_.pairs());
    std::vector<double> c;
    for (int k : active_) c.push_back(std::sqrt(norm_ / squares[k]) / static_cast<double>(active_.size()));
    parallel_for(n - 1, [&](int begin, int end) {
      for (int i = begin; i < end; ++i) {
        float* out = mean_.data() + tri_.row_start(i);
        for (int t = 0; t < n - i - 1; ++t) {
          double s = 0.0;
          for (std::size_t a = 0; a < active_.size(); ++a) s += c[a] * tri_.row(deltas[active_[a]], i)[t];
          out[t] = static_cast<float>(s);
        }
      }
    });
  } else {
    ordinals_.resize(active_.size());
    scratch_.resize(active_.size());
    parallel_for(static_cast<int>(active_.size()), [&](int begin, int end) {
      for (int a = begin; a < end; ++a) {
        Ordinal& o = ordinals_[a];
        o.matrix = active_[a];
        sort_pairs(tri_, deltas[o.matrix], w_, o);
        if (!unit) {
          o.weight = HugeArray<double>(o.order.size());
          for (std::size_t t = 0; t < o.order.size(); ++t) o.weight[t] = w_[o.order[t]];
        }
        o.fit = HugeArray<float>(tri_.pairs());
        std::fill_n(o.fit.data(), o.fit.size(), 0.0f);  // pairs of weight 0 keep 0
      }
    });
  }

  if (!unit) {
    // V + 11'/N, factored in place; its inverse less 11'/N is V^+.
    HugeArray<double> storage(static_cast<std::size_t>(n) * n);
    MatrixMap m(storage.data(), n, n);
    m = (-weights.cast<double>().array() + 1.0 / n).matrix();
    for (int i = 0; i < n; ++i) m(i, i) = weights.col(i).cast<double>().sum() - weights(i, i) + 1.0 / n;
    Eigen::LLT<Eigen::Ref<Eigen::MatrixXd>> llt(m);
    if (llt.info() != Eigen::Success)
      throw InputError("the pairs of weight > 0 do not connect all " + std::to_string(n) + " points");
    vplus_ = HugeArray<double>(static_cast<std::size_t>(n) * n);
    MatrixMap v(vplus_.data(), n, n);
    parallel_for((n + kTile - 1) / kTile, [&](int begin, int end) {
      for (int t = begin; t < end; ++t) {
        const int first = t * kTile, cols = std::min(kTile, n - first);
        auto block = v.middleCols(first, cols);
        block.setZero();
        for (int c = 0; c < cols; ++c) block(first + c, c) = 1.0;
        llt.solveInPlace(block);
      }
    });
    v.array() -= 1.0 / n;
  }
}

// e by rows; sum w e^2 (and sum w mean e) per row block, then added in block order.
void Smacof::distances(const Eigen::MatrixXd& x) {
  const int n = tri_.n, nb = static_cast<int>(blocks_.size()) - 1;
  double* sums = partial_.data();  // [b]: sum w e^2, [nb + b]: sum w mean e
  parallel_for(nb, [&](int begin, int end) {
    Eigen::ArrayXd squares(n), weighted(n);
    for (int b = begin; b < end; ++b) {
      double e2 = 0.0, me = 0.0;
      for (int i = blocks_[b]; i < blocks_[b + 1]; ++i) {
        const int m = n - i - 1;
        const std::size_t p0 = tri_.row_start(i);
        double* s = squares.data();
        const double* x0 = x.col(0).data() + i + 1;
        for (int t = 0; t < m; ++t) s[t] = (x(i, 0) - x0[t]) * (x(i, 0) - x0[t]);
        for (int c = 1; c < dims_; ++c) {
          const double* xc = x.col(c).data() + i + 1;
          for (int t = 0; t < m; ++t) s[t] += (x(i, c) - xc[t]) * (x(i, c) - xc[t]);
        }
        // e is stored as float; every sum below uses the stored values, so that a perfect fit
        // (the fit equal to e) gives sigma = 0 to double precision, not float.
        Eigen::Map<Eigen::ArrayXd> row(s, m);
        row = row.sqrt();
        float* e = e_.data() + p0;
        for (int t = 0; t < m; ++t) e[t] = static_cast<float>(s[t]), s[t] = e[t];
        if (w_.size() == 0) {
          e2 += row.square().sum();
        } else {
          const float* w = w_.data() + p0;
          for (int t = 0; t < m; ++t) weighted[t] = w[t] * s[t] * s[t];
          e2 += weighted.head(m).sum();
        }
        if (metric_) {
          const float* mean = mean_.data() + p0;
          const float* w = w_.size() ? w_.data() + p0 : nullptr;
          for (int t = 0; t < m; ++t) weighted[t] = (w ? w[t] : 1.0) * mean[t] * s[t];
          me += weighted.head(m).sum();
        }
      }
      sums[b] = e2;
      sums[nb + b] = me;
    }
  });
  sum_e2_ = sum_mean_e_ = 0.0;
  for (int b = 0; b < nb; ++b) sum_e2_ += sums[b], sum_mean_e_ += sums[nb + b];
}

// Non-metric: each matrix's isotonic regression of e along its order, ties untied by e.
void Smacof::fit() {
  const bool weighted = w_.size() > 0;
  parallel_for(static_cast<int>(ordinals_.size()), [&](int begin, int end) {
    FitScratch& s = scratch_[begin];  // ranges run at once never share a begin
    for (int a = begin; a < end; ++a) {
      Ordinal& o = ordinals_[a];
      const std::size_t m = o.order.size();
      if (s.y.size() < m) s.y = HugeArray<double>(m), s.pools = HugeArray<IsotonicPool>(m);
      double* y = s.y.data();
      // Random reads of a 4 (or more) MB array: ask for each line well before it is needed.
      constexpr std::size_t kAhead = 64;
      for (std::size_t t = 0; t < m; ++t) {
        if (t + kAhead < m) __builtin_prefetch(e_.data() + o.order[t + kAhead]);
        y[t] = e_[o.order[t]];
      }
      for (const auto& [first, last] : o.ties)
        untie(y, o.order.data(), weighted ? o.weight.data() : nullptr, first, last, s.tied);
      // The fit goes straight from the pools to the pairs: sum w fit^2 is sum over pools of
      // weight mean^2, and no sorted copy of the fit is written.
      if (o.ends.size() == 0) o.ends = HugeArray<std::uint32_t>(m);
      o.pools = isotonic_regression({y, m}, weighted ? o.weight.span().first(m) : std::span<const double>{}, {},
                                    s.pools.span(), o.ends.span().first(o.pools));
      double norm = 0.0;
      std::size_t t = 0;
      for (std::size_t k = 0; k < o.pools; ++k) {
        const IsotonicPool& pool = s.pools[k];
        o.ends[k] = static_cast<std::uint32_t>(pool.end);
        norm += pool.weight * pool.mean * pool.mean;
        const float value = static_cast<float>(pool.mean);
        for (; t < pool.end; ++t) {
          if (t + kAhead < m) __builtin_prefetch(o.fit.data() + o.order[t + kAhead], 1);
          o.fit[o.order[t]] = value;
        }
      }
      o.norm = norm;
    }
  });
}

// sqrt(sigma / (K N(N-1)/2)). With dhat = s fit and s^2 sum w fit^2 = C: sum w dhat e = s sum w
// fit^2 (a property of the isotonic fit), so sigma_k = C - 2 sqrt(C norm_k) + sum w e^2.
double Smacof::normalised_stress() const {
  double sigma = 0.0;
  if (metric_) {
    sigma = norm_ - 2.0 * sum_mean_e_ + sum_e2_;
  } else {
    for (const Ordinal& o : ordinals_) sigma += norm_ - 2.0 * std::sqrt(norm_ * o.norm) + sum_e2_;
    sigma /= static_cast<double>(ordinals_.size());
  }
  return std::sqrt(std::max(sigma, 0.0) / norm_);
}

// X <- V^+ B(X) X. B(X)X_i = (sum_j b_ij) x_i - sum_j b_ij x_j: each row block accumulates both
// sums for every point it touches, and the blocks are added in order.
Eigen::MatrixXd Smacof::guttman(const Eigen::MatrixXd& x) {
  const int n = tri_.n, nb = static_cast<int>(blocks_.size()) - 1, d = dims_;
  struct Source {
    const float* values;
    double scale;
  };
  std::vector<Source> sources;
  if (metric_) {
    sources.push_back({mean_.data(), 1.0});
  } else {
    for (const Ordinal& o : ordinals_)
      sources.push_back({o.fit.data(), std::sqrt(norm_ / o.norm) / static_cast<double>(ordinals_.size())});
  }
  const std::size_t stride = static_cast<std::size_t>(d + 1) * n;
  parallel_for(nb, [&](int begin, int end) {
    Eigen::ArrayXd ratio(n);
    for (int b = begin; b < end; ++b) {
      // Column 0: sum_j b_ij; column c + 1: sum_j b_ij x_jc.
      Eigen::Map<Eigen::ArrayXXd> acc(partial_.data() + b * stride, n,
                                      d + 1);  // b * stride doubles: not always 16-byte aligned
      acc.setZero();
      for (int i = blocks_[b]; i < blocks_[b + 1]; ++i) {
        const int m = n - i - 1;
        const std::size_t p0 = tri_.row_start(i);
        // b_ij, a loop the compiler vectorises: both selects happen before the division.
        double* r = ratio.data();
        const float* first = sources[0].values + p0;
        for (int t = 0; t < m; ++t) r[t] = sources[0].scale * first[t];
        for (std::size_t k = 1; k < sources.size(); ++k) {
          const float* v = sources[k].values + p0;
          for (int t = 0; t < m; ++t) r[t] += sources[k].scale * v[t];
        }
        if (w_.size()) {
          const float* w = w_.data() + p0;
          for (int t = 0; t < m; ++t) r[t] *= w[t];
        }
        const float* e = e_.data() + p0;
        for (int t = 0; t < m; ++t) {
          const bool apart = e[t] > 0.0f;
          r[t] = (apart ? r[t] : 0.0) / (apart ? static_cast<double>(e[t]) : 1.0);
        }
        const auto rs = ratio.head(m);
        acc(i, 0) += rs.sum();
        acc.col(0).segment(i + 1, m) += rs;
        for (int c = 0; c < d; ++c) {
          acc(i, c + 1) += (rs * x.col(c).segment(i + 1, m).array()).sum();
          acc.col(c + 1).segment(i + 1, m) += rs * x(i, c);
        }
      }
    }
  });
  Eigen::MatrixXd bx(n, d);
  parallel_for(n, [&](int begin, int end) {
    for (int i = begin; i < end; ++i)
      for (int c = 0; c < d; ++c) {
        double row = 0.0, weighted = 0.0;
        for (int b = 0; b < nb; ++b) {
          row += partial_[b * stride + i];
          weighted += partial_[b * stride + static_cast<std::size_t>(c + 1) * n + i];
        }
        bx(i, c) = row * x(i, c) - weighted;
      }
  });
  if (vplus_.size() == 0) return bx / n;
  const Eigen::Map<const Eigen::MatrixXd, Eigen::Aligned16> v(vplus_.data(), n, n);
  Eigen::MatrixXd next(n, d);
  parallel_for((n + kTile - 1) / kTile, [&](int begin, int end) {
    for (int t = begin; t < end; ++t) {
      const int first = t * kTile, rows = std::min(kTile, n - first);
      next.middleRows(first, rows).noalias() = v.middleCols(first, rows).transpose() * bx;
    }
  });
  return next;
}

// Kruskal's stress-1 of the current X against each matrix, at the best fit the model allows.
std::vector<double> Smacof::kruskal_stress() const {
  std::vector<double> stress(deltas_.size(), 0.0);
  if (!metric_) {
    for (const Ordinal& o : ordinals_) stress[o.matrix] = std::sqrt(std::max(0.0, 1.0 - o.norm / sum_e2_));
    return stress;
  }
  // 1 - <Delta, e>^2 / (|Delta|^2 |e|^2), weighted, by row blocks in order.
  const int n = tri_.n, nb = static_cast<int>(blocks_.size()) - 1;
  for (int k : active_) {
    std::vector<std::array<double, 2>> part(static_cast<std::size_t>(nb), {0.0, 0.0});
    parallel_for(nb, [&](int begin, int end) {
      for (int b = begin; b < end; ++b)
        for (int i = blocks_[b]; i < blocks_[b + 1]; ++i) {
          const float* v = tri_.row(deltas_[k], i);
          const std::size_t p0 = tri_.row_start(i);
          for (int t = 0; t < n - i - 1; ++t) {
            const double w = w_.size() ? w_[p0 + t] : 1.0;
            part[b][0] += w * v[t] * static_cast<double>(e_[p0 + t]);
            part[b][1] += w * static_cast<double>(v[t]) * v[t];
          }
        }
    });
    double de = 0.0, dd = 0.0;
    for (const auto& [x, y] : part) de += x, dd += y;
    stress[k] = std::sqrt(std::max(0.0, 1.0 - de * de / (dd * sum_e2_)));
  }
  return stress;
}

SmacofResult Smacof::run(Eigen::MatrixXd x, const SmacofOptions& options) {
  distances(x);
  SYNOPSIS_CHECK(sum_e2_ > 0.0);  // the start has two distinct points
  if (!metric_) fit();
  // G(aX) = G(X), so the start need not be rescaled; it is judged at its best scale, where
  // sigma / (K C) = 1 - g^2 / (C sum w e^2), g = mean_k sum w dhat^k e (smacof's first step).
  double g = sum_mean_e_;
  if (!metric_) {
    g = 0.0;
    for (const Ordinal& o : ordinals_) g += std::sqrt(norm_ * o.norm) / static_cast<double>(ordinals_.size());
  }
  const double best_scale = g / sum_e2_;
  SmacofResult result;
  const double start = std::sqrt(std::max(0.0, 1.0 - g * g / (norm_ * sum_e2_)));
  double previous = start;
  Anderson anderson;
  while (result.iterations < options.max_iterations) {
    const Eigen::MatrixXd step = guttman(x);
    Eigen::MatrixXd next = anderson.extrapolate(x, step);
    distances(next);
    if (!metric_) fit();
    double current = normalised_stress();
    if (current > previous) {  // extrapolated too far: take the step majorization guarantees
      anderson.clear();
      next = step;
      distances(next);
      if (!metric_) fit();
      current = normalised_stress();
      if (current > previous) {  // float rounding now outweighs any progress: stay where we were
        distances(x);
        if (!metric_) fit();
        if (result.iterations == 0) x *= best_scale;  // the scale `previous` was judged at
        result.converged = true;
        break;
      }
    }
    x = std::move(next);
    ++result.iterations;
    result.history.push_back(current);
    // Extrapolated steps gain unevenly, so progress is judged over the last few.
    const int window = std::min(result.iterations, kConvergenceWindow);
    const double before = window == result.iterations ? start : result.history[result.iterations - 1 - window];
    if (before - current <= window * options.tolerance * before) {
      result.converged = true;
      break;
    }
    previous = current;
  }
  result.per_matrix = kruskal_stress();
  double pooled = 0.0;
  for (int k : active_) pooled += result.per_matrix[k] * result.per_matrix[k];
  result.stress = std::sqrt(pooled / static_cast<double>(active_.size()));
  result.points = std::move(x);
  return result;
}

}  // namespace

SmacofResult smacof(std::span<const Eigen::MatrixXf> dissimilarities, const Eigen::MatrixXd& initial,
                    const SmacofOptions& options, const Eigen::MatrixXf& weights) {
  SYNOPSIS_CHECK(!dissimilarities.empty());
  const Eigen::Index n = dissimilarities[0].rows();
  for (std::size_t k = 0; k < dissimilarities.size(); ++k) {
    SYNOPSIS_CHECK(dissimilarities[k].rows() == n && dissimilarities[k].cols() == n);
    detail::check_dissimilarity(dissimilarities[k], "dissimilarity matrix " + std::to_string(k));
  }
  SYNOPSIS_CHECK(n <= 92681);  // pair numbers fit 32 bits
  detail::check_dims(static_cast<int>(initial.cols()), static_cast<int>(n));
  SYNOPSIS_CHECK(initial.rows() == n && initial.allFinite());
  if (!(options.tolerance >= 0.0))
    throw InputError("SMACOF tolerance must be >= 0, not " + std::to_string(options.tolerance));
  if (options.max_iterations < 1)
    throw InputError("SMACOF needs at least 1 iteration, not " + std::to_string(options.max_iterations));
  if (weights.size() > 0) {
    SYNOPSIS_CHECK(weights.rows() == n && weights.cols() == n);
    SYNOPSIS_CHECK(weights.allFinite() && (weights.array() >= 0.0f).all());
    SYNOPSIS_CHECK(weights == weights.transpose());
  }
  Smacof problem(dissimilarities, weights, static_cast<int>(initial.cols()), options.metric);
  return problem.run(initial, options);
}

}  // namespace synopsis
