#include "rig/loft.h"

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <numbers>

#include "util/error.h"

namespace synopsis {

namespace {

double superellipse(double c, double p) { return p == 2.0 ? c : std::copysign(std::pow(std::abs(c), 2.0 / p), c); }

int steps(double length, double spacing, int at_least) {
  return std::max(at_least, static_cast<int>(std::ceil(length / spacing - 1e-9)));
}

// Any unit vector perpendicular to e, preferring the part of `hint` perpendicular to it.
Eigen::Vector3d perpendicular(const Eigen::Vector3d& e, const Eigen::Vector3d& hint) {
  Eigen::Vector3d v = hint - hint.dot(e) * e;
  if (v.norm() < 1e-6 * std::max(1.0, hint.norm())) {
    const Eigen::Vector3d other = std::abs(e.x()) < 0.9 ? Eigen::Vector3d::UnitX() : Eigen::Vector3d::UnitY();
    v = other - other.dot(e) * e;
  }
  return v.normalized();
}

// A surface of revolution about `axis` (unit) through `origin`: profile points (x along the
// axis, radius), poles at x_start and x_end, cross-sections squashed by `flatten` along `flat`.
Loft revolve(const Eigen::Vector3d& origin, const Eigen::Vector3d& axis, const Eigen::Vector3d& flat, double flatten,
             double x_start, double x_end, const std::vector<Eigen::Vector2d>& profile) {
  const Eigen::Vector3d v = perpendicular(axis, flat);
  const Eigen::Vector3d u = v.cross(axis);  // u x v = axis: outward winding
  Loft loft;
  loft.start_pole = origin + x_start * axis;
  loft.end_pole = origin + x_end * axis;
  loft.start_coordinate = x_start;
  loft.end_coordinate = x_end;
  for (const Eigen::Vector2d& p : profile)
    loft.rings.push_back({origin + p.x() * axis, p.y() * u, p.y() * flatten * v, p.x()});
  return loft;
}

}  // namespace

void append_loft(const Loft& loft, int sectors, TriangleMesh* mesh, std::vector<double>* coordinates) {
  SYNOPSIS_CHECK(sectors >= 3 && !loft.rings.empty() && loft.squareness >= 2.0);
  const int base = mesh->vertex_count();
  const int ring_count = static_cast<int>(loft.rings.size());
  auto vertex = [&](const Eigen::Vector3d& p, double coordinate) {
    mesh->positions.push_back(p.cast<float>());
    coordinates->push_back(coordinate);
  };
  vertex(loft.start_pole, loft.start_coordinate);
  for (const LoftRing& r : loft.rings)
    for (int k = 0; k < sectors; ++k) {
      const double phi = 2.0 * std::numbers::pi * k / sectors;
      vertex(r.centre + superellipse(std::cos(phi), loft.squareness) * r.u +
                 superellipse(std::sin(phi), loft.squareness) * r.v,
             r.coordinate);
    }
  vertex(loft.end_pole, loft.end_coordinate);

  const int start = base, end = base + 1 + ring_count * sectors;
  auto at = [&](int ring, int k) { return base + 1 + ring * sectors + (k % sectors); };
  for (int k = 0; k < sectors; ++k) mesh->triangles.emplace_back(start, at(0, k + 1), at(0, k));
  for (int i = 0; i + 1 < ring_count; ++i)
    for (int k = 0; k < sectors; ++k) {
      mesh->triangles.emplace_back(at(i, k), at(i, k + 1), at(i + 1, k + 1));
      mesh->triangles.emplace_back(at(i, k), at(i + 1, k + 1), at(i + 1, k));
    }
  for (int k = 0; k < sectors; ++k) mesh->triangles.emplace_back(at(ring_count - 1, k), at(ring_count - 1, k + 1), end);
}

Loft capsule_loft(const Eigen::Vector3d& a, const Eigen::Vector3d& b, double ra, double rb,
                  const Eigen::Vector3d& flat_axis, double flatten, double spacing) {
  SYNOPSIS_CHECK(ra > 0 && rb > 0 && spacing > 0 && flatten > 0);
  const double length = (b - a).norm();
  const Eigen::Vector3d axis = length > 0 ? Eigen::Vector3d((b - a) / length) : perpendicular(flat_axis, flat_axis);
  std::vector<Eigen::Vector2d> profile;
  if (length <= std::abs(ra - rb) * 1.0001) {
    // One ball holds the other: the hull is the larger ball.
    const double r = std::max(ra, rb);
    const double centre = ra >= rb ? 0.0 : length;
    const int n = steps(std::numbers::pi * r, spacing, 6);
    for (int i = 1; i < n; ++i) {
      const double theta = std::numbers::pi * (1.0 - static_cast<double>(i) / n);
      profile.emplace_back(centre + r * std::cos(theta), r * std::sin(theta));
    }
    return revolve(a, axis, flat_axis, flatten, centre - r, centre + r, profile);
  }
  // The common tangent touches both balls at the polar angle beta (from the a -> b direction).
  const double beta = std::acos((ra - rb) / length);
  const int cap_a = steps(ra * (std::numbers::pi - beta), spacing, 3);
  for (int i = 1; i <= cap_a; ++i) {
    const double theta = std::numbers::pi - (std::numbers::pi - beta) * i / cap_a;
    profile.emplace_back(ra * std::cos(theta), ra * std::sin(theta));
  }
  const Eigen::Vector2d from(ra * std::cos(beta), ra * std::sin(beta));
  const Eigen::Vector2d to(length + rb * std::cos(beta), rb * std::sin(beta));
  const int cone = steps((to - from).norm(), spacing, 1);
  for (int i = 1; i <= cone; ++i) profile.push_back(from + (to - from) * (static_cast<double>(i) / cone));
  const int cap_b = steps(rb * beta, spacing, 3);
  for (int i = 1; i < cap_b; ++i) {
    const double theta = beta * (1.0 - static_cast<double>(i) / cap_b);
    profile.emplace_back(length + rb * std::cos(theta), rb * std::sin(theta));
  }
  return revolve(a, axis, flat_axis, flatten, -ra, length + rb, profile);
}

Loft ellipsoid_loft(const Eigen::Vector3d& centre, const Eigen::Vector3d& pole, const Eigen::Vector3d& u,
                    const Eigen::Vector3d& v, double spacing) {
  SYNOPSIS_CHECK(spacing > 0);
  // Winding needs u x v along +pole; a mirrored frame is the same ellipsoid.
  const Eigen::Vector3d w = u.cross(v).dot(pole) >= 0 ? v : Eigen::Vector3d(-v);
  const double longest = std::max({pole.norm(), u.norm(), v.norm()});
  const int n = steps(std::numbers::pi * longest, spacing, 6);
  Loft loft;
  loft.start_pole = centre - pole;
  loft.end_pole = centre + pole;
  loft.start_coordinate = -1.0;
  loft.end_coordinate = 1.0;
  for (int i = 1; i < n; ++i) {
    const double theta = std::numbers::pi * (1.0 - static_cast<double>(i) / n);
    loft.rings.push_back({centre + std::cos(theta) * pole, std::sin(theta) * u, std::sin(theta) * w, std::cos(theta)});
  }
  return loft;
}

}  // namespace synopsis
