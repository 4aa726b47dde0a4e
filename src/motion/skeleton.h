// skeleton.h — the joint hierarchy of a character, independent of the file it came from.
//
// Joints are stored parents-before-children (every parents[j] < j), so one forward pass over the
// arrays visits the hierarchy top-down: no recursion anywhere, whatever the depth.
// Offsets are in the file's length units times the loader's scale.
#pragma once

#include <Eigen/Core>
#include <string>
#include <string_view>
#include <vector>

namespace synopsis {

// A leaf point with no rotation of its own (BVH "End Site", the tip of an ASF bone without
// children). It hangs off `joint` at `offset` in that joint's frame.
struct EndSite {
  int joint = -1;
  Eigen::Vector3d offset = Eigen::Vector3d::Zero();
};

struct Skeleton {
  std::vector<std::string> names;        // unique joint names
  std::vector<int> parents;              // -1 for the root (joint 0)
  std::vector<Eigen::Vector3d> offsets;  // rest position of the joint in its parent's frame
  std::vector<EndSite> end_sites;

  int joint_count() const { return static_cast<int>(names.size()); }
  // Index of the joint with this name, or -1.
  int find(std::string_view name) const;
  // children()[j] lists the joints whose parent is j, in index order.
  std::vector<std::vector<int>> children() const;
  // Whether the arrays agree in size, the root is unique and first, and parents precede children.
  bool valid() const;
};

}  // namespace synopsis
