// test_skeletons.h — hand-built humanoid skeletons and motion for tests that need a body of a
// known shape, including the awkward hierarchies real exporters write.
#pragma once

#include <Eigen/Geometry>
#include <random>
#include <string>

#include "motion/motion.h"
#include "motion/skeleton.h"

namespace synopsis::testing {

// What the awkward variant adds to the plain humanoid.
struct Awkwardness {
  bool zero_length_links = false;  // a zero-offset joint before each thigh and each hand's fingers
  bool helper_joints = false;      // "__" joints at the start of each limb bone (MakeHuman)
  bool root_above_hips = false;    // a root with the hips (both legs) and the spine as siblings
  bool fingers = false;            // three finger bones at each hand: several children at one joint
};

// A Y-up humanoid 1.7 units tall, hips at 0.9: two legs, a spine of three, arms held down.
inline Skeleton humanoid(const Awkwardness& a = {}) {
  Skeleton s;
  auto add = [&s](const std::string& name, int parent, Eigen::Vector3d offset) {
    s.names.push_back(name), s.parents.push_back(parent), s.offsets.push_back(offset);
    return s.joint_count() - 1;
  };
  // Joint `name` under `parent` at `offset`, behind a helper at the same point when asked.
  auto bone = [&](const std::string& name, int parent, Eigen::Vector3d offset) {
    if (a.helper_joints) parent = add("__" + name, parent, offset), offset = Eigen::Vector3d::Zero();
    return add(name, parent, offset);
  };
  const int root = add(a.root_above_hips ? "Root" : "Hips", -1, {0, 0.95, 0});
  const int hips = a.root_above_hips ? add("Hips", root, {0, -0.05, 0}) : root;
  for (double side : {1.0, -1.0}) {
    const std::string n = side > 0 ? "L" : "R";
    int at = hips;
    if (a.zero_length_links) at = add(n + "HipLink", at, {0, 0, 0});
    const int thigh = bone(n + "Thigh", at, {0.1 * side, 0, 0});
    const int shin = bone(n + "Shin", thigh, {0, -0.45, 0});
    const int foot = bone(n + "Foot", shin, {0, -0.4, 0});
    s.end_sites.push_back({foot, {0, -0.05, 0.15}});
  }
  const int spine = add("Spine", root, {0, a.root_above_hips ? 0.15 : 0.2, 0});
  const int chest = add("Chest", spine, {0, 0.3, 0});
  const int head = add("Head", chest, {0, 0.15, 0});
  s.end_sites.push_back({head, {0, 0.15, 0}});
  for (double side : {1.0, -1.0}) {
    const std::string n = side > 0 ? "L" : "R";
    const int arm = bone(n + "Arm", chest, {0.2 * side, 0, 0});
    const int fore = bone(n + "Fore", arm, {0, -0.3, 0});
    const int hand = bone(n + "Hand", fore, {0, -0.25, 0});
    if (!a.fingers) {
      s.end_sites.push_back({hand, {0, -0.1, 0}});
      continue;
    }
    const int base = a.zero_length_links ? add(n + "FingerBase", hand, {0, 0, 0}) : hand;
    for (int f = 0; f < 3; ++f) {
      const int finger = add(n + "Finger" + std::to_string(f), base, {0.02 * (f - 1), -0.04, 0});
      s.end_sites.push_back({finger, {0, -0.05, 0}});
    }
  }
  return s;
}

// `frames` frames of small random rotations about the rest pose, the root walking along +X.
inline Motion wobble(const Skeleton& s, int frames, unsigned seed) {
  Motion m(frames, s.joint_count(), 1.0 / 30);
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> angle(-0.3, 0.3);
  for (int f = 0; f < frames; ++f)
    for (int j = 0; j < s.joint_count(); ++j) {
      m.translation(f, j) = s.offsets[j] + (j == 0 ? Eigen::Vector3d(0.02 * f, 0, 0) : Eigen::Vector3d::Zero());
      const Eigen::Vector3d axis = Eigen::Vector3d(angle(rng), 1, angle(rng)).normalized();
      m.rotation(f, j) = Eigen::Quaterniond(Eigen::AngleAxisd(angle(rng), axis));
    }
  return m;
}

}  // namespace synopsis::testing
