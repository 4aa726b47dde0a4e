#include "illustrate/expanded_layout.h"

#include <algorithm>
#include <cmath>
#include <random>
#include <string>

#include "util/error.h"

namespace synopsis {

namespace {

using Eigen::Vector2d;

// A centre distance below this (pixels) has no direction.
constexpr double kTiny = 1e-9;

// The quadratic form A of an ellipse: x^T A x = 1 on its boundary (x relative to the centre).
Eigen::Matrix2d quadratic_form(const PoseEllipse& e) {
  const double c = std::cos(e.angle), s = std::sin(e.angle);
  Eigen::Matrix2d r;
  r << c, -s, s, c;
  const Eigen::Vector2d inv(1.0 / (e.axes.x() * e.axes.x()), 1.0 / (e.axes.y() * e.axes.y()));
  return r * inv.asDiagonal() * r.transpose();
}

// Half-extents of the ellipse's axis-aligned bounding box.
Vector2d half_extent(const PoseEllipse& e) {
  const double c = std::cos(e.angle), s = std::sin(e.angle);
  const double a = e.axes.x(), b = e.axes.y();
  return {std::sqrt(a * a * c * c + b * b * s * s), std::sqrt(a * a * s * s + b * b * c * c)};
}

struct Pair {
  double distance;  // |D|
  double reach;     // R = r_i(u) + r_j(u)
};

// The energy as the annealer needs it: per-pose pieces, so that a move's change costs O(n).
class Energy {
 public:
  Energy(const std::vector<PoseEllipse>& ellipses, const LayoutOptions& options) : e_(ellipses), o_(options) {
    for (const PoseEllipse& e : ellipses) forms_.push_back(quadratic_form(e));
  }

  size_t size() const { return e_.size(); }

  Pair pair(size_t i, size_t j, const std::vector<Vector2d>& p) const {
    const Vector2d d = p[j] - p[i];
    const double n = d.norm();
    const Vector2d u = n > kTiny ? Vector2d(d / n) : Vector2d::UnitX();
    const double r = 1.0 / std::sqrt(u.dot(forms_[i] * u)) + 1.0 / std::sqrt(u.dot(forms_[j] * u));
    return {n, r};
  }

  // Orientation, distance and occlusion between consecutive poses i and i + 1.
  void consecutive(size_t i, const std::vector<Vector2d>& p, LayoutEnergy& out) const {
    const Vector2d d0 = e_[i + 1].centre - e_[i].centre;
    const Vector2d d1 = p[i + 1] - p[i];
    const double n0 = d0.norm(), n1 = d1.norm();
    if (n0 > kTiny) out.orientation += o_.orientation_weight * (1.0 - (n1 > kTiny ? d0.dot(d1) / (n0 * n1) : 0.0));
    const Pair q = pair(i, i + 1, p);
    const double gap = q.distance - q.reach;
    const double excess = std::max(0.0, o_.gap - gap) + std::max(0.0, gap - o_.gap - o_.gap_slack);
    out.distance += o_.distance_weight * (excess / q.reach) * (excess / q.reach);
    const double inside = std::max(0.0, 1.0 - q.distance / q.reach);
    out.occlusion += o_.occlusion_weight * inside * inside;
  }

  double repulsion(size_t i, size_t j, const std::vector<Vector2d>& p) const {
    const Pair q = pair(i, j, p);
    const double s = q.distance / q.reach / o_.repulsion_range;
    return o_.repulsion_weight * std::exp(-s * s);
  }

  double anchor(size_t i, const std::vector<Vector2d>& p) const {
    const double a = e_[i].axes.x();
    return o_.anchor_weight * (p[i] - e_[i].centre).squaredNorm() / (a * a);
  }

  LayoutEnergy full(const std::vector<Vector2d>& p) const {
    LayoutEnergy out;
    const size_t n = size();
    for (size_t i = 0; i + 1 < n; ++i) consecutive(i, p, out);
    for (size_t i = 0; i < n; ++i)
      for (size_t j = i + 2; j < n; ++j) out.repulsion += repulsion(i, j, p);
    for (size_t i = 0; i < n; ++i) out.anchor += anchor(i, p);
    out.total = out.orientation + out.repulsion + out.distance + out.occlusion + out.anchor;
    return out;
  }

  // Every term that involves pose m.
  double local(size_t m, const std::vector<Vector2d>& p) const {
    LayoutEnergy out;
    if (m > 0) consecutive(m - 1, p, out);
    if (m + 1 < size()) consecutive(m, p, out);
    double sum = out.orientation + out.distance + out.occlusion + anchor(m, p);
    for (size_t j = 0; j < size(); ++j)
      if (j + 1 < m || j > m + 1) sum += repulsion(std::min(j, m), std::max(j, m), p);
    return sum;
  }

 private:
  const std::vector<PoseEllipse>& e_;
  const LayoutOptions& o_;
  std::vector<Eigen::Matrix2d> forms_;
};

void check_ellipses(const std::vector<PoseEllipse>& ellipses) {
  if (ellipses.empty()) throw InputError("expanded layout: no poses");
  for (size_t i = 0; i < ellipses.size(); ++i) {
    const PoseEllipse& e = ellipses[i];
    if (!e.centre.allFinite() || !e.axes.allFinite() || !std::isfinite(e.angle) || !(e.axes.minCoeff() > 0))
      throw InputError("expanded layout: pose " + std::to_string(i) +
                       ": the ellipse needs a finite centre and angle and finite axes > 0");
  }
}

void check_offsets(const std::vector<PoseEllipse>& ellipses, const std::vector<Vector2d>& offsets) {
  if (offsets.size() != ellipses.size())
    throw InputError("expanded layout: " + std::to_string(offsets.size()) + " offsets for " +
                     std::to_string(ellipses.size()) + " poses");
  for (const Vector2d& o : offsets)
    if (!o.allFinite()) throw InputError("expanded layout: an offset is not finite");
}

// The options come from synopsis itself (no file or flag sets them): a bad one is a bug.
void check_options(const LayoutOptions& o) {
  for (const double v : {o.orientation_weight, o.repulsion_weight, o.distance_weight, o.occlusion_weight,
                         o.anchor_weight, o.gap, o.gap_slack})
    SYNOPSIS_CHECK(std::isfinite(v) && v >= 0);
  for (const double v : {o.repulsion_range, o.step, o.start_temperature, o.end_temperature})
    SYNOPSIS_CHECK(std::isfinite(v) && v > 0);
  SYNOPSIS_CHECK(o.iterations >= 1);
  SYNOPSIS_CHECK(o.end_temperature <= o.start_temperature);
  if (o.canvas) {
    const std::array<double, 4>& c = *o.canvas;
    SYNOPSIS_CHECK(std::all_of(c.begin(), c.end(), [](double v) { return std::isfinite(v); }));
    SYNOPSIS_CHECK(c[2] > c[0] && c[3] > c[1]);
  }
}

// How far a pose's bounding box sticks out of the canvas, summed over the four sides.
double outside(const Vector2d& p, const Vector2d& half, const std::array<double, 4>& c) {
  return std::max(0.0, c[0] - (p.x() - half.x())) + std::max(0.0, p.x() + half.x() - c[2]) +
         std::max(0.0, c[1] - (p.y() - half.y())) + std::max(0.0, p.y() + half.y() - c[3]);
}

// Uniform in [0, 1) from the engine's raw output: the same sequence with any standard library.
double uniform(std::mt19937_64& engine) { return static_cast<double>(engine() >> 11) * 0x1.0p-53; }

std::vector<Vector2d> centres(const std::vector<PoseEllipse>& ellipses, const std::vector<Vector2d>& offsets) {
  std::vector<Vector2d> p;
  for (size_t i = 0; i < ellipses.size(); ++i) p.push_back(ellipses[i].centre + offsets[i]);
  return p;
}

}  // namespace

std::optional<PoseEllipse> ellipse_of(std::span<const std::uint64_t> masks, int width, int height, int instance) {
  SYNOPSIS_CHECK(width > 0 && height > 0 && instance >= 0 && instance < 64);
  SYNOPSIS_CHECK(masks.size() == static_cast<size_t>(width) * static_cast<size_t>(height));
  const std::uint64_t bit = std::uint64_t{1} << instance;
  const auto at = [&](int x, int y) {
    return (masks[static_cast<size_t>(y) * static_cast<size_t>(width) + static_cast<size_t>(x)] & bit) != 0;
  };
  // Two passes: the centred second pass keeps the covariance exact enough for any picture size.
  double count = 0, sx = 0, sy = 0;
  for (int y = 0; y < height; ++y)
    for (int x = 0; x < width; ++x)
      if (at(x, y)) {
        count += 1;
        sx += x;
        sy += y;
      }
  if (count == 0) return std::nullopt;
  const double mx = sx / count, my = sy / count;
  double xx = 0, xy = 0, yy = 0;
  for (int y = 0; y < height; ++y)
    for (int x = 0; x < width; ++x)
      if (at(x, y)) {
        const double dx = x - mx, dy = y - my;
        xx += dx * dx;
        xy += dx * dy;
        yy += dy * dy;
      }
  xx = xx / count + 1.0 / 12;  // + the variance of a unit square
  yy = yy / count + 1.0 / 12;
  xy /= count;
  const double mean = (xx + yy) / 2, half = std::hypot((xx - yy) / 2, xy);
  PoseEllipse e;
  e.centre = {mx + 0.5, my + 0.5};
  e.axes = {2 * std::sqrt(mean + half), 2 * std::sqrt(std::max(mean - half, 0.0))};
  e.angle = 0.5 * std::atan2(2 * xy, xx - yy);
  if (e.angle <= -1.5707963267948966) e.angle += 3.14159265358979323846;  // keep (-pi/2, pi/2]
  return e;
}

Eigen::Vector2d layout_direction(const std::vector<PoseEllipse>& ellipses) {
  check_ellipses(ellipses);
  Vector2d mean = Vector2d::Zero();
  for (const PoseEllipse& e : ellipses) mean += e.centre;
  mean /= static_cast<double>(ellipses.size());
  double xx = 0, xy = 0, yy = 0;
  for (const PoseEllipse& e : ellipses) {
    const Vector2d d = e.centre - mean;
    xx += d.x() * d.x();
    xy += d.x() * d.y();
    yy += d.y() * d.y();
  }
  if (xx + yy <= kTiny * kTiny) return Vector2d::UnitX();
  const double angle = 0.5 * std::atan2(2 * xy, xx - yy);
  Vector2d dir(std::cos(angle), std::sin(angle));
  if (dir.dot(ellipses.back().centre - ellipses.front().centre) < 0) dir = -dir;
  return dir;
}

LayoutEnergy layout_energy(const std::vector<PoseEllipse>& ellipses, const std::vector<Vector2d>& offsets,
                           const LayoutOptions& options) {
  check_ellipses(ellipses);
  check_offsets(ellipses, offsets);
  check_options(options);
  return Energy(ellipses, options).full(centres(ellipses, offsets));
}

double ellipse_overlap(const std::vector<PoseEllipse>& ellipses, const std::vector<Vector2d>& offsets) {
  check_ellipses(ellipses);
  check_offsets(ellipses, offsets);
  constexpr int kGrid = 16;
  std::vector<Vector2d> disc;
  for (int y = 0; y < kGrid; ++y)
    for (int x = 0; x < kGrid; ++x) {
      const Vector2d q(2 * (x + 0.5) / kGrid - 1, 2 * (y + 0.5) / kGrid - 1);
      if (q.squaredNorm() <= 1) disc.push_back(q);
    }
  const std::vector<Vector2d> p = centres(ellipses, offsets);
  std::vector<Eigen::Matrix2d> forms, maps;
  for (const PoseEllipse& e : ellipses) {
    forms.push_back(quadratic_form(e));
    Eigen::Matrix2d m;  // unit disc -> ellipse
    m << std::cos(e.angle), -std::sin(e.angle), std::sin(e.angle), std::cos(e.angle);
    maps.push_back(m * e.axes.asDiagonal());
  }
  double sum = 0;
  for (size_t i = 0; i < ellipses.size(); ++i)
    for (size_t j = i + 1; j < ellipses.size(); ++j) {
      const bool i_smaller = ellipses[i].axes.prod() <= ellipses[j].axes.prod();
      const size_t small = i_smaller ? i : j, big = i_smaller ? j : i;
      int inside = 0;
      for (const Vector2d& q : disc) {
        const Vector2d d = p[small] + maps[small] * q - p[big];
        if (d.dot(forms[big] * d) <= 1) ++inside;
      }
      sum += inside / static_cast<double>(disc.size());
    }
  return sum;
}

LayoutResult expand_layout(const std::vector<PoseEllipse>& ellipses, const LayoutOptions& options) {
  check_ellipses(ellipses);
  check_options(options);
  const size_t n = ellipses.size();
  const Energy energy(ellipses, options);
  const Vector2d dir = options.horizontal_only ? Vector2d::UnitX() : layout_direction(ellipses);

  LayoutResult out;
  const std::vector<Vector2d> zero(n, Vector2d::Zero());
  out.energy_before = energy.full(centres(ellipses, zero)).total;
  out.overlap_before = ellipse_overlap(ellipses, zero);

  // Start from the order-repaired layout.
  std::vector<Vector2d> p = centres(ellipses, zero);
  for (size_t i = 1; i < n; ++i) {
    const double behind = dir.dot(p[i - 1] - p[i]);
    if (behind > 0) p[i] += behind * dir;
  }
  std::vector<Vector2d> half;
  for (const PoseEllipse& e : ellipses) half.push_back(half_extent(e));

  std::mt19937_64 engine(options.seed);
  double current = energy.full(p).total;
  double best = current;
  std::vector<Vector2d> best_p = p;
  const double ratio = options.end_temperature / options.start_temperature;
  const double last = std::max(1, options.iterations - 1);
  for (int k = 0; k < options.iterations; ++k) {
    const double t = options.start_temperature * std::pow(ratio, k / last);
    const size_t m = std::min(n - 1, static_cast<size_t>(uniform(engine) * static_cast<double>(n)));
    const double reach = options.step * ellipses[m].axes.x() * std::sqrt(t / options.start_temperature);
    const double mx = (2 * uniform(engine) - 1) * reach, my = (2 * uniform(engine) - 1) * reach;
    const Vector2d move(mx, options.horizontal_only ? 0.0 : my);
    const double accept = uniform(engine);  // drawn every iteration, so the sequence never depends on rejections

    const Vector2d old = p[m];
    const Vector2d moved = old + move;
    const double along = dir.dot(moved);
    if ((m > 0 && along < dir.dot(p[m - 1])) || (m + 1 < n && along > dir.dot(p[m + 1]))) continue;
    if (options.canvas && outside(moved, half[m], *options.canvas) > outside(old, half[m], *options.canvas)) continue;

    const double before = energy.local(m, p);
    p[m] = moved;
    const double change = energy.local(m, p) - before;
    if (change <= 0 || accept < std::exp(-change / t)) {
      current += change;
      if (current < best) {
        best = current;
        best_p = p;
      }
    } else {
      p[m] = old;
    }
  }

  for (size_t i = 0; i < n; ++i) out.offsets.push_back(best_p[i] - ellipses[i].centre);
  out.energy_after = energy.full(best_p).total;
  out.overlap_after = ellipse_overlap(ellipses, out.offsets);
  return out;
}

}  // namespace synopsis
