// obj_export.h — posed meshes as a Wavefront OBJ file with its MTL materials, to open the
// figure's geometry in other tools (Blender, MeshLab) or check it by eye.
//
// What write_obj(path, groups) writes:
//   path (x.obj)  "mtllib x.mtl", then per group in order: "o name", "g name", "usemtl name",
//                 its vertices "v x y z", its normals "vn x y z", its triangles
//                 "f a//a b//b c//c": 1-based indices counted from the start of the file, wound
//                 as in the mesh (counter-clockwise seen from outside).
//   x.mtl beside it (the path with its extension replaced), one material per group, named like
//                 it: "Kd r g b" the base colour in linear RGB (how Blender reads Kd), "d" the
//                 opacity (the MTL standard's dissolve; not also "Tr", its non-standard inverse:
//                 readers warn when both are given), "Ns" = 1000 (1 - roughness)^2 (the inverse
//                 of Blender's importer, roughness = 1 - sqrt(Ns / 1000)), "Ka 0 0 0",
//                 "Ks 0.04 0.04 0.04", "illum 2".
// Units: every position is multiplied by ObjUnits::scale (the renders are in clip units; a CMU
// figure 30 units tall would be a 30 m giant in Blender, whose unit is the metre), and its note
// goes in both files' headers as a comment ("# units: metres ..."). A scale of 1 writes the
// positions exactly.
// Names: whitespace and '#' become '_'; names must be non-empty and unique after that.
// Numbers: the shortest decimal that reads back as the same float (std::to_chars), so a round
// trip keeps every bit of the positions and normals.
// Both files go through write_file_atomically (atomic_file.h), the MTL first: an OBJ that exists
// never names a missing library.
//
// Errors: SYNOPSIS_CHECK (the groups come from synopsis itself) for no groups, a group without a
// mesh, normals not one per position, a triangle indexing outside its mesh, a colour, opacity or
// roughness outside [0, 1], an empty or repeated name. Output failures throw InputError.
#pragma once

#include <Eigen/Core>
#include <filesystem>
#include <string>
#include <vector>

#include "rig/mesh.h"

namespace synopsis {

struct ObjGroup {
  std::string name;
  const TriangleMesh* mesh = nullptr;
  Eigen::Vector3f base_colour = Eigen::Vector3f::Constant(0.8f);  // linear RGB, each in [0, 1]
  float opacity = 1.0f;                                           // 1 = opaque
  float roughness = 0.5f;                                         // 0 = mirror, 1 = matte
};

struct ObjUnits {
  double scale = 1.0;  // file length per mesh length, > 0
  std::string note;    // one line for the headers; empty = none
};

void write_obj(const std::filesystem::path& path, const std::vector<ObjGroup>& groups, const ObjUnits& units = {});

}  // namespace synopsis
