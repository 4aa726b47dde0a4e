// acclaim.h — what the ASF and AMC readers (asf.cpp, amc.cpp) share; internal to motion.
//
// The ASF reader turns the skeleton file into a Skeleton and, per joint, the channels the AMC
// reader needs to turn a frame's values into local transforms. asf_amc.h is the public entry.
#pragma once

#include <Eigen/Geometry>
#include <string>
#include <string_view>
#include <vector>

#include "motion/motion.h"
#include "motion/skeleton.h"
#include "util/text_scanner.h"

namespace synopsis::acclaim {

// Far beyond any capture (a CMU unit is ~5.6 cm), small enough that no later product overflows.
constexpr double kMaxMagnitude = 1e6;

struct Dof {
  bool translation = false;
  int axis = 0;  // 0, 1, 2 = x, y, z
  bool operator==(const Dof&) const = default;
};

// What the AMC reader needs to turn one joint's values into its local transform.
struct JointChannels {
  std::string name;
  std::vector<Dof> dofs;
  Eigen::Quaterniond axis;  // C
  Eigen::Vector3d offset;   // scaled rest translation
  size_t first_value = 0;   // into the per-frame value array
};

struct AsfSkeleton {
  Skeleton skeleton;
  std::vector<JointChannels> channels;  // one per joint, in joint order
  double angle_scale = 1.0;             // radians per unit of the ASF's angles
};

// The ASF file's skeleton, lengths times `scale`.
AsfSkeleton parse_asf(std::string_view text, const std::string& file, double scale);
// The AMC file's frames, for the joints of `asf` (read from asf_file, named in messages).
Motion parse_amc(std::string_view text, const std::string& file, const std::string& asf_file, const AsfSkeleton& asf,
                 double scale);

// Text shared by the two readers.

inline std::string quoted(std::string_view s) {
  if (s.empty()) return "the end of the file";
  std::string q = "'";
  q.append(s.substr(0, 40)).append(s.size() > 40 ? "...'" : "'");
  return q;
}

inline bool starts_with(std::string_view s, char c) { return !s.empty() && s.front() == c; }

inline std::string dof_name(const Dof& d) {
  std::string name = "rx";
  if (d.translation) name[0] = 't';
  name[1] = "xyz"[d.axis];
  return name;
}

inline std::string dof_names(const std::vector<Dof>& dofs) {
  std::string s;
  for (const Dof& d : dofs) {
    if (!s.empty()) s += ' ';
    s += dof_name(d);
  }
  return s;
}

inline Eigen::Quaterniond axis_rotation(int axis, double radians) {
  return Eigen::Quaterniond(Eigen::AngleAxisd(radians, Eigen::Vector3d::Unit(axis)));
}

// The format's only comments are whole lines starting with '#'.
inline void skip_comments(TextScanner& in) {
  while (in.at_line_start() && starts_with(in.peek().text, '#')) {
    in.next();
    in.rest_of_line();
  }
}

}  // namespace synopsis::acclaim
