// bone_heat.h — automatic skinning weights by heat diffusion over the surface (Baran & Popovic
// 2007, "Automatic rigging and animation of 3D characters", section 4).
//
// Each bone is a heat source; its weights w_i solve (L + M H) w_i = M H p_i over the vertices:
//   L   the cotangent Laplacian (stiffness), M the lumped vertex areas (a third of each
//       triangle's area to each corner), so M^-1 L is the surface Laplacian;
//   H   diagonal, H_jj = c / d_j^2 with d_j the distance from vertex j to the nearest bone it can
//       see: the segment from the vertex to the bone's nearest point crosses no triangle, and the
//       vertex faces away from the bone (where two limbs touch or overlap, the other limb's bone
//       lies outside the skin). c = 4: the heat spreads about d / sqrt(c) from where it is put,
//       and with the paper's c = 1 a CMU-bound MakeHuman keeps 25% of one thigh's weight in the
//       other at the crotch and 10% of an arm's in the side of the chest; at 4 both halve, and
//       knees and elbows still blend over about a limb's radius;
//   p_i 1 at the vertices whose nearest visible bone is i (split evenly between bones within
//       0.1% of the same distance, so both bones at a joint share its skin), else 0.
// A vertex that sees no bone (deep in an armpit or between the toes) gets H = 0 and takes the
// weights of the surface around it; a connected part of the mesh with no vertex seeing any bone
// gets heat from its nearest bones regardless. Heat travels along the surface only: an arm does
// not pull the torso skin it merely lies close to, nor a thigh the other thigh.
//
// The weights of each vertex sum to 1 up to the solver's precision; small negative values (from
// obtuse triangles, whose cotangents are negative) are clamped to 0 and each vertex renormalised.
// Triangles without area add nothing to L or M, nor join parts of the mesh.
//
// Errors: InputError when the system has no solution for the mesh (it does for any mesh of real
// triangles; the fuzzer found meshes whose parts only a zero-area triangle joined).
//
// Cost: one sparse Cholesky factorisation (Eigen's SimplicialLDLT, fill-reducing ordering) and
// one solve per bone; visibility tests on a TriangleTree (in parallel over vertices). About 0.1 s
// for 13k vertices and 41 bones.
#pragma once

#include <Eigen/Core>
#include <vector>

#include "rig/mesh.h"

namespace synopsis {

struct HeatBone {
  Eigen::Vector3d start = Eigen::Vector3d::Zero();
  Eigen::Vector3d end = Eigen::Vector3d::Zero();
};

// Row v holds vertex v's weight for each bone. SYNOPSIS_CHECK: at least one bone, a mesh with
// triangles and normals (for the visibility tests' inward start), the solver succeeding.
Eigen::MatrixXd bone_heat_weights(const TriangleMesh& mesh, const std::vector<HeatBone>& bones);

}  // namespace synopsis
