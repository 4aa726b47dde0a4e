// sampling.h — the renderer's random numbers: where each sample of a pixel goes and which
// directions it tries. Internal to the render stage.
//
// Determinism: every number is a pure function of (seed, pixel, sample index, dimension), so
// a pixel's value does not depend on which thread renders it or in what order.
//
// Stratification: the spp samples of a pixel use correlated multi-jittered patterns (Kensler,
// "Correlated Multi-Jittered Sampling", Pixar 2013): for any spp (not only squares) a jittered
// m x n grid that is also stratified in each axis alone (N-rooks). Building a pattern costs
// three hashed permutations a point, too much per sample, so a render builds a table of them
// once (PatternTable). Each 2-D dimension of a pixel's samples (film position, key-light disc,
// fill-light disc, ambient direction, for each transparency layer) takes one pattern of the
// table and a toroidal shift (Cranley-Patterson rotation), both chosen by a hash of (seed,
// pixel, dimension): the shift keeps the pattern stratified, and dimensions and neighbouring
// pixels are decorrelated.
#pragma once

#include <Eigen/Core>
#include <algorithm>
#include <cmath>
#include <cstdint>
#include <numbers>
#include <vector>

namespace synopsis::render_detail {

// splitmix64's finaliser: a bijective 64-bit mix with full avalanche.
inline std::uint64_t mix64(std::uint64_t z) {
  z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ULL;
  z = (z ^ (z >> 27)) * 0x94d049bb133111ebULL;
  return z ^ (z >> 31);
}

inline std::uint32_t hash(std::uint64_t seed, std::uint32_t a, std::uint32_t b, std::uint32_t c) {
  std::uint64_t h = mix64(seed + 0x9e3779b97f4a7c15ULL);
  h = mix64(h ^ a);
  h = mix64(h ^ (static_cast<std::uint64_t>(b) << 32 | c));
  return static_cast<std::uint32_t>(h >> 32);
}

// A permutation of [0, l) chosen by p (Kensler's hash, cycle-walking to stay below l). Every
// step is a bijection on the low bits selected by w, so the loop ends.
inline std::uint32_t permute(std::uint32_t i, std::uint32_t l, std::uint32_t p) {
  std::uint32_t w = l - 1;
  w |= w >> 1;
  w |= w >> 2;
  w |= w >> 4;
  w |= w >> 8;
  w |= w >> 16;
  do {
    i ^= p;
    i *= 0xe170893du;
    i ^= p >> 16;
    i ^= (i & w) >> 4;
    i ^= p >> 8;
    i *= 0x0929eb3fu;
    i ^= p >> 23;
    i ^= (i & w) >> 1;
    i *= 1u | p >> 27;
    i *= 0x6935fa69u;
    i ^= (i & w) >> 11;
    i *= 0x74dcb303u;
    i ^= (i & w) >> 2;
    i *= 0x9e501cc3u;
    i ^= (i & w) >> 2;
    i *= 0xc860a3dfu;
    i &= w;
    i ^= i >> 5;
  } while (i >= l);
  return (i + p) % l;
}

// A number in [0, 1) from (i, p).
inline float unit_float(std::uint32_t i, std::uint32_t p) {
  i ^= p;
  i ^= i >> 17;
  i ^= i >> 10;
  i *= 0xb36534e5u;
  i ^= i >> 12;
  i ^= i >> 21;
  i *= 0x93fc4795u;
  i ^= 0xdf6e307fu;
  i ^= i >> 17;
  i *= 1u | p >> 18;
  return static_cast<float>(i >> 8) * (1.0f / 16777216.0f);
}

// Sample s of n (0 <= s < n) of the pattern p: a point in [0, 1)^2.
inline Eigen::Vector2f cmj(std::uint32_t s, std::uint32_t n, std::uint32_t p) {
  const auto m = static_cast<std::uint32_t>(std::sqrt(static_cast<float>(n)));
  const std::uint32_t rows = (n + m - 1) / m;
  s = permute(s, n, p * 0x51633e2du);
  const std::uint32_t sx = permute(s % m, m, p * 0x68bc21ebu);
  const std::uint32_t sy = permute(s / m, rows, p * 0x02e5be93u);
  const float jx = unit_float(s, p * 0x967a889bu), jy = unit_float(s, p * 0x368cc8b7u);
  const float x =
      (static_cast<float>(sx) + (static_cast<float>(sy) + jx) / static_cast<float>(rows)) / static_cast<float>(m);
  const float y = (static_cast<float>(s) + jy) / static_cast<float>(n);
  // Rounding can reach 1 in float; keep the half-open interval.
  return {std::min(x, 0x1.fffffep-1f), std::min(y, 0x1.fffffep-1f)};
}

// A table of CMJ patterns of n points, and the (pattern, shift) of one dimension of a pixel.
class PatternTable {
 public:
  struct Pick {
    const Eigen::Vector2f* points;
    Eigen::Vector2f shift;
    Eigen::Vector2f operator[](std::uint32_t s) const {
      Eigen::Vector2f u = points[s] + shift;
      if (u.x() >= 1.0f) u.x() -= 1.0f;
      if (u.y() >= 1.0f) u.y() -= 1.0f;
      return u;
    }
  };

  PatternTable(std::uint32_t n, std::uint64_t seed)
      : n_(n), count_(std::max(4u, std::min(64u, 65536u / n))), seed_(seed), points_(static_cast<size_t>(n) * count_) {
    for (std::uint32_t p = 0; p < count_; ++p)
      for (std::uint32_t s = 0; s < n; ++s)
        points_[static_cast<size_t>(p) * n + s] = cmj(s, n, hash(seed, p, 0xffffffffu, 0));
  }

  Pick pick(std::uint32_t pixel, std::uint32_t dimension) const {
    const std::uint64_t h =
        mix64(mix64(seed_ ^ 0x5851f42d4c957f2dULL) ^ (static_cast<std::uint64_t>(dimension) << 32 | pixel));
    const auto shift = [](std::uint64_t bits) { return static_cast<float>(bits & 0xffffff) * (1.0f / 16777216.0f); };
    return {&points_[static_cast<size_t>((h >> 48) % count_) * n_], {shift(h), shift(h >> 24)}};
  }

 private:
  std::uint32_t n_, count_;
  std::uint64_t seed_;
  std::vector<Eigen::Vector2f> points_;
};

// Inverse CDF of the tent filter of radius r: u in [0, 1) -> offset in (-r, r) distributed as
// (r - |x|) / r^2, so an average of equally weighted samples is the tent-filtered image.
inline float tent(float u, float r) {
  return u < 0.5f ? r * (std::sqrt(2.0f * u) - 1.0f) : r * (1.0f - std::sqrt(2.0f - 2.0f * u));
}

// An orthonormal basis (t, b, n) around unit n (Duff et al. 2017).
inline void basis(const Eigen::Vector3f& n, Eigen::Vector3f& t, Eigen::Vector3f& b) {
  const float sign = std::copysign(1.0f, n.z());
  const float a = -1.0f / (sign + n.z());
  const float c = n.x() * n.y() * a;
  t = {1.0f + sign * n.x() * n.x() * a, sign * c, -sign * n.x()};
  b = {c, sign + n.y() * n.y() * a, -n.y()};
}

// (cos 2 pi u, sin 2 pi u) for u in [0, 1): reduced to within 1/8 turn of a quarter turn, then
// Taylor polynomials (error < 4e-7): the samplers below call it millions of times a frame,
// where sincosf would cost several percent of a render.
inline Eigen::Vector2f unit_circle(float u) {
  const float q = static_cast<float>(static_cast<int>(4.0f * u + 0.5f));  // floor: the argument is >= 0
  const float r = (u - 0.25f * q) * (2.0f * std::numbers::pi_v<float>);
  const float r2 = r * r;
  const float s = r * (1.0f + r2 * (-1.0f / 6.0f + r2 * (1.0f / 120.0f + r2 * (-1.0f / 5040.0f))));
  const float c = 1.0f + r2 * (-0.5f + r2 * (1.0f / 24.0f + r2 * (-1.0f / 720.0f + r2 * (1.0f / 40320.0f))));
  switch (static_cast<int>(q) & 3) {
    case 0: return {c, s};
    case 1: return {-s, c};
    case 2: return {-c, -s};
    default: return {s, -c};
  }
}

// A direction uniform over the cone of half-angle acos(cos_max) around unit axis.
inline Eigen::Vector3f in_cone(const Eigen::Vector3f& axis, float cos_max, const Eigen::Vector2f& u) {
  const float cos_t = 1.0f - u.x() * (1.0f - cos_max);
  const float sin_t = std::sqrt(std::max(0.0f, 1.0f - cos_t * cos_t));
  const Eigen::Vector2f phi = unit_circle(u.y());
  Eigen::Vector3f t, b;
  basis(axis, t, b);
  return (phi.x() * sin_t) * t + (phi.y() * sin_t) * b + cos_t * axis;
}

// A cosine-distributed direction in the hemisphere around unit n.
inline Eigen::Vector3f cosine_hemisphere(const Eigen::Vector3f& n, const Eigen::Vector2f& u) {
  const float r = std::sqrt(u.x());
  const Eigen::Vector2f phi = unit_circle(u.y());
  Eigen::Vector3f t, b;
  basis(n, t, b);
  return (r * phi.x()) * t + (r * phi.y()) * b + std::sqrt(std::max(0.0f, 1.0f - u.x())) * n;
}

}  // namespace synopsis::render_detail
