// loft.h — closed tube surfaces through a sequence of rings: the mannequin's building block.
//
// A loft is a start pole, one or more rings, and an end pole. Ring i is the closed curve
//   centre_i + f(cos phi) u_i + f(sin phi) v_i,   phi = 2 pi k / sectors, k = 0 .. sectors - 1,
// with f(c) = sign(c) |c|^(2 / p): p = 2 is an ellipse, a larger p a rounded rectangle
// (a superellipse). Consecutive rings are joined by two triangles a sector and the poles by fans,
// so the surface is closed; it is wound counter-clockwise seen from outside when every u_i x v_i
// points from the start pole towards the end pole. Every vertex carries the coordinate of its
// ring (or pole), from which the caller derives its skinning weights.
//
// capsule_loft: the convex hull of two spheres, (a, ra) and (b, rb), the tapered limb segment
// whose ends are balls centred on the joints; flattened by `flatten` across the axis along
// `flat_axis` (a foot, a hand). Where one sphere holds the other the hull is that sphere. Rings
// lie about `spacing` apart along the profile; coordinates are distances along a -> b from a.
// ellipsoid_loft: centre + x pole + y u + z v over the unit sphere; coordinates run from -1 at
// centre - pole to +1 at centre + pole.
#pragma once

#include <Eigen/Core>
#include <vector>

#include "rig/mesh.h"

namespace synopsis {

struct LoftRing {
  Eigen::Vector3d centre = Eigen::Vector3d::Zero();
  Eigen::Vector3d u = Eigen::Vector3d::UnitX();
  Eigen::Vector3d v = Eigen::Vector3d::UnitY();
  double coordinate = 0.0;
};

struct Loft {
  Eigen::Vector3d start_pole = Eigen::Vector3d::Zero();
  Eigen::Vector3d end_pole = Eigen::Vector3d::Zero();
  double start_coordinate = 0.0;
  double end_coordinate = 0.0;
  std::vector<LoftRing> rings;  // at least one
  double squareness = 2.0;      // p above, >= 2
};

// Appends the loft's vertices and triangles to `mesh` (normals untouched) and one coordinate per
// new vertex to `coordinates`. sectors >= 3.
void append_loft(const Loft& loft, int sectors, TriangleMesh* mesh, std::vector<double>* coordinates);

Loft capsule_loft(const Eigen::Vector3d& a, const Eigen::Vector3d& b, double ra, double rb,
                  const Eigen::Vector3d& flat_axis, double flatten, double spacing);

Loft ellipsoid_loft(const Eigen::Vector3d& centre, const Eigen::Vector3d& pole, const Eigen::Vector3d& u,
                    const Eigen::Vector3d& v, double spacing);

}  // namespace synopsis
