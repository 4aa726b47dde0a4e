// obj_rig.h — a character mesh from an OBJ file, fitted and bound to a motion skeleton.
//
// What bind_obj_mesh does:
//   1. Reads the OBJ (obj_mesh.h: triangulated, positions and faces only), the joint map (below)
//      and its reference points.
//   2. Fits the skeleton to the mesh: the local rotations that turn every bone towards the
//      segment between its joints' reference points (pose_fit.h), the skeleton keeping its own
//      bone lengths. For MakeHuman's mesh that is its A-pose. This is the bind pose.
//   3. Scales the mesh into the clip's units by the skeleton's total bone length over the mesh's
//      (the bones whose two ends both have reference points) and places it by least squares on
//      the joints.
//   4. Weights by bone heat (bone_heat.h) on the mesh's own skeleton, the bones between the
//      reference points. A bone whose first half belongs to an owner (bones.h: the pelvis half of
//      LHipJoint -> LeftUpLeg belongs to Hips) is two heat sources, one per half; an owner where
//      a mirrored pair of limbs branches off (the hips, the shoulders) also gets a bone to the
//      middle of that pair, so that the crotch and the upper chest follow it.
//   5. Fits the mesh to the skeleton's proportions, so that rotations turn it about the
//      skeleton's joints: the region of each bone (by the weights) is moved and stretched along
//      the bone until the mesh's bone lies on the skeleton's, the regions blending by weight.
//      (A mesh's joints never sit quite where a capture's do; a cgspeed BVH's thorax has no
//      length at all.) Below a joint listed in "keep_proportions" the mesh keeps its shape and
//      moves with that joint: a cgspeed hand is 5 cm long, and the mesh's should not shrink to it.
//   6. Keeps each vertex's four strongest joints, each less the fifth's weight (and at least 1%),
//      renormalised: a joint enters or leaves a vertex's four at weight zero, so neighbouring
//      vertices that keep different fours still move alike.
// The rig is then posed with the skeleton's motion like any other (skinning.h).
//
// The joint map, a user-editable JSON file:
//   {
//     "comment": "...",                               optional, ignored
//     "reference_points": "points.txt",               relative to the map's folder
//     "joints": {"Hips": "joint-pelvis", "LeftUpLeg": "joint-l-upper-leg", ...},
//     "end_sites": {"Head": "joint-head-2", ...},     optional: where a joint's end site reaches
//     "keep_proportions": ["LeftHand", "RightHand"]   optional
//   }
// Every joint of the skeleton needs an entry in "joints"; a joint sitting on its parent (a zero
// offset, bones.h) must name its parent's point, any other joint a different point. An
// "end_sites" key is a joint with exactly one end site; without an entry the last bone keeps the
// skeleton's direction and length. scenes/rigs/makehuman_cmu.json maps CMU's cgspeed BVH joints
// to MakeHuman's hm08 mesh.
// The reference points file: one point a line, "name x y z" in the OBJ's coordinates; '#' starts
// a comment, blank lines are skipped.
//
// Errors (InputError, naming the file, the line where there is one, and what was expected): a
// missing or unreadable file; an OBJ that read_obj_mesh refuses (obj_mesh.h); a map that is not
// JSON of that shape; a skeleton joint missing from "joints"; a joint name in the map the
// skeleton lacks; a point name the points file lacks; a points line that is not a name and three
// finite numbers, or a name given twice; a zero-length joint mapped away from its parent's point
// or a real bone mapped onto one point; an "end_sites" key whose joint has not exactly one end
// site.
//
// Cost: about 0.2 s for MakeHuman's 13k-vertex body and a 31-joint skeleton, most of it reading
// the OBJ and the heat solve; the result does not depend on the thread count.
#pragma once

#include <Eigen/Core>
#include <filesystem>
#include <map>
#include <string>
#include <vector>

#include "motion/skeleton.h"
#include "rig/mesh.h"
#include "rig/skinning.h"

namespace synopsis {

// The joint map file, parsed.
struct JointMap {
  std::string file;    // for messages
  std::string points;  // the reference points file, resolved against the map's folder
  std::map<std::string, std::string> joints, end_sites;
  std::vector<std::string> keep_proportions;
};

// Point name -> position, in the mesh's coordinates.
using ReferencePoints = std::map<std::string, Eigen::Vector3d>;

JointMap read_joint_map(const std::string& path);
JointMap parse_joint_map(const std::string& file, const std::string& text);  // file: for messages and the folder
ReferencePoints read_reference_points(const std::string& path);
ReferencePoints parse_reference_points(const std::string& file, const std::string& text);

struct ObjBindOptions {
  std::filesystem::path joint_map;  // the JSON file above
};

// What binding found, for checking a map: the scale from mesh to clip units, and where each
// joint's reference point landed in the bind pose before the mesh was fitted to the skeleton's
// proportions (step 5): its distance from the joint says how much the proportions differ.
struct ObjBindReport {
  double scale = 0.0;
  std::vector<Eigen::Vector3d> reference_points;  // one per joint
};

// Reads the OBJ, the map and its points, and binds.
Rig bind_obj_mesh(const std::filesystem::path& obj, const Skeleton& skeleton, const ObjBindOptions& options,
                  ObjBindReport* report = nullptr);
// Binds a mesh already read (steps 2-6) with a map and points already read.
Rig bind_mesh(TriangleMesh mesh, const Skeleton& skeleton, const JointMap& map, const ReferencePoints& points,
              ObjBindReport* report = nullptr);

}  // namespace synopsis
