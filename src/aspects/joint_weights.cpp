#include "aspects/joint_weights.h"

#include <algorithm>
#include <cmath>

#include "util/error.h"
#include "util/json_reader.h"
#include "util/text_scanner.h"

namespace synopsis {

const char* aspect_name(AspectKind kind) {
  switch (kind) {
    case AspectKind::kPositions: return "positions";
    case AspectKind::kAngles: return "angles";
    case AspectKind::kVelocities: return "velocities";
    case AspectKind::kAngularSpeeds: return "angular_speeds";
  }
  return "?";
}

bool JointWeightOverrides::empty() const {
  return all.empty() && std::all_of(per_aspect.begin(), per_aspect.end(), [](const auto& m) { return m.empty(); });
}

JointWeightOverrides parse_joint_weight_overrides(const std::string& file, const std::string& text) {
  const JsonReader reader(file, text);
  const JsonObject root = reader.root();
  // A weight given as null would otherwise read as absent and be dropped without a word.
  const auto weight = [](const JsonObject& o, const std::string& joint) {
    if (!o.has(joint)) o.fail(joint, "a weight (a number in [0, 1000000])");
    return o.number(joint, 0.0, 0.0, 1e6);
  };
  JointWeightOverrides out;
  for (const std::string& key : root.keys()) {
    if (!root.is_object(key)) {
      out.all[key] = weight(root, key);
      continue;
    }
    const auto kind =
        std::find_if(kAllAspects.begin(), kAllAspects.end(), [&](AspectKind k) { return key == aspect_name(k); });
    if (kind == kAllAspects.end())
      root.fail(key, "a joint weight, or an object named positions, angles, velocities or angular_speeds");
    const JsonObject aspect = root.object(key);
    for (const std::string& joint : aspect.keys())
      out.per_aspect[static_cast<int>(*kind)][joint] = weight(aspect, joint);
  }
  return out;
}

JointWeightOverrides read_joint_weight_overrides(const std::string& path) {
  return parse_joint_weight_overrides(path, read_text_file(path, Limit::kSettingsBytes));
}

// reach[j]: the longest chain of bones (and end-site offsets) below joint j. Children follow their
// parents in index order, so one backward pass sees every child before its parent.
static std::vector<double> reaches(const Skeleton& s) {
  std::vector<double> reach(s.joint_count(), 0.0);
  for (const EndSite& e : s.end_sites) reach[e.joint] = std::max(reach[e.joint], e.offset.norm());
  for (int j = s.joint_count() - 1; j > 0; --j) {
    const int p = s.parents[j];
    reach[p] = std::max(reach[p], s.offsets[j].norm() + reach[j]);
  }
  return reach;
}

JointWeights joint_weights(const Skeleton& skeleton, const JointWeightOverrides& overrides) {
  const int n = skeleton.joint_count();
  std::vector<double> bones;
  for (int j = 1; j < n; ++j)
    if (skeleton.offsets[j].norm() > 0) bones.push_back(skeleton.offsets[j].norm());
  double median = 1.0;
  if (!bones.empty()) {
    std::nth_element(bones.begin(), bones.begin() + static_cast<ptrdiff_t>(bones.size() / 2), bones.end());
    median = bones[bones.size() / 2];
  }
  std::vector<double> place(n, 1.0);  // the root always counts fully
  for (int j = 1; j < n; ++j) place[j] = std::min(1.0, skeleton.offsets[j].norm() / median);

  const std::vector<double> reach = reaches(skeleton);
  const double max_reach = *std::max_element(reach.begin(), reach.end());
  std::vector<double> lever(n, 0.0);
  for (int j = 0; j < n; ++j) lever[j] = max_reach > 0 ? reach[j] / max_reach : 1.0;

  JointWeights w;
  w.per_aspect[static_cast<int>(AspectKind::kPositions)] = place;
  w.per_aspect[static_cast<int>(AspectKind::kVelocities)] = place;
  w.per_aspect[static_cast<int>(AspectKind::kAngles)] = lever;
  w.per_aspect[static_cast<int>(AspectKind::kAngularSpeeds)] = lever;

  auto apply = [&](const std::map<std::string, double>& m, int aspect) {
    if (const auto every = m.find("*"); every != m.end()) {
      if (!std::isfinite(every->second) || every->second < 0)
        throw InputError("joint weights: weight of '*' must be a finite number >= 0");
      std::fill(w.per_aspect[aspect].begin(), w.per_aspect[aspect].end(), every->second);
    }
    for (const auto& [name, value] : m) {
      if (name == "*") continue;
      const int j = skeleton.find(name);
      if (j < 0) throw InputError("joint weights: no joint named '" + name + "' in the skeleton");
      if (!std::isfinite(value) || value < 0)
        throw InputError("joint weights: weight of '" + name + "' must be a finite number >= 0");
      w.per_aspect[aspect][j] = value;
    }
  };
  for (int a = 0; a < kAspectCount; ++a) apply(overrides.all, a);
  for (int a = 0; a < kAspectCount; ++a) apply(overrides.per_aspect[a], a);
  return w;
}

}  // namespace synopsis
