// skinning.h — a mesh bound to a skeleton (a Rig), and posing it by dual-quaternion skinning.
//
// A Rig holds the bind mesh (the surface in the bind pose, in the clip's world units), up to four
// (joint, weight) influences per vertex, and per joint the inverse of its world transform in the
// bind pose. Joint j carries a bind-pose point x to S_j x = W_j B_j^-1 x, W_j being the joint's
// world transform in the pose and B_j in the bind pose; a vertex moves by the blend of the S_j of
// its joints. A pose equal to the bind pose gives back the bind mesh (to float rounding).
//
// Why dual quaternions. Linear blend skinning (LBS) averages the matrices S_j, and an average of
// rotations is no rotation: it shrinks. A vertex weighted half and half across a joint bent by
// theta is pulled towards the joint axis by cos(theta / 2) (71% at 90 degrees), and at a joint
// twisted by 180 degrees (a forearm turning the hand over) the cross-section collapses to a line,
// the "candy wrapper". Dual-quaternion skinning (DQS) blends the S_j as unit dual quaternions and
// normalises (dual_quaternion.h), so every vertex moves rigidly: a twisted joint keeps its
// cross-section, a bent one keeps its thickness (bulging slightly on the outside instead).
// Antipodality: q and -q are the same rotation; each vertex flips its terms into the hemisphere
// of its strongest influence before summing, or two joints whose quaternions happen to have
// opposite signs would blend the long way round (a spin through 360 degrees at the joint).
//
// Normals are recomputed from the posed triangles (vertex_normals.h), so shading always matches
// the deformed surface; a vertex whose triangles all have zero area in the pose keeps its bind
// normal turned by its blended rotation.
//
// Determinism and cost: each vertex is computed on its own from fixed inputs, in parallel over
// vertices (parallel_for), so the output does not depend on the thread count. Cost O(vertices x
// influences + triangles) per pose: about 1 ms for 30k triangles on one core. pose_frames poses
// several frames, in parallel over frames.
//
// Errors: SYNOPSIS_CHECK (rigs and poses come from synopsis itself): make_rig for a rig that is
// not valid(); pose for a pose with another number of joints than the rig or influences not one
// per vertex (a Rig assembled by hand should pass valid() first); pose_frames for a frame outside
// the motion.
#pragma once

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <array>
#include <utility>
#include <vector>

#include "motion/kinematics.h"
#include "motion/motion.h"
#include "motion/skeleton.h"
#include "rig/mesh.h"

namespace synopsis {

inline constexpr int kMaxInfluences = 4;

// The joints that move one vertex: weights >= 0 summing to 1, largest first; unused slots have
// weight 0 (and joint 0).
struct VertexInfluences {
  std::array<int, kMaxInfluences> joints{};
  std::array<float, kMaxInfluences> weights{};
};

// The inverse of a joint's world transform in the bind pose: a bind-pose world point x has joint
// coordinates rotation * x + translation.
struct InverseBind {
  Eigen::Quaterniond rotation = Eigen::Quaterniond::Identity();
  Eigen::Vector3d translation = Eigen::Vector3d::Zero();
};

struct Rig {
  TriangleMesh bind_mesh;
  std::vector<VertexInfluences> influences;  // one per bind-mesh vertex
  std::vector<InverseBind> inverse_bind;     // one per skeleton joint

  int joint_count() const { return static_cast<int>(inverse_bind.size()); }

  // Fills `out` (reusing its storage) with the mesh in `pose`.
  void pose(const WorldPose& pose, TriangleMesh* out) const;
  TriangleMesh pose(const WorldPose& pose) const;

  // Whether the sizes agree, every triangle indexes the mesh, every normal is unit, and every
  // vertex's influences are valid joints with weights >= 0 summing to 1 (to 1e-5).
  bool valid() const;
};

// A rig from a bind mesh (positions and triangles; its normals are recomputed) with influences and
// the pose it was bound in.
Rig make_rig(TriangleMesh bind_mesh, std::vector<VertexInfluences> influences, const WorldPose& bind_pose);

// The kMaxInfluences largest of (joint, weight) pairs (weights >= 0, a positive sum, each joint
// once), renormalised to sum 1; equal weights keep the lower joint first.
VertexInfluences strongest_influences(std::vector<std::pair<int, double>> weights);

// The rig posed at each of `frames` (indices into `motion`), in that order.
std::vector<TriangleMesh> pose_frames(const Rig& rig, const Skeleton& skeleton, const Motion& motion,
                                      const std::vector<int>& frames);

}  // namespace synopsis
