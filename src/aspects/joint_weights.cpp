#include "aspects/joint_weights.h"

#include <algorithm>
#include <cmath>
#include <fstream>
#include <nlohmann/json.hpp>

#include "util/error.h"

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

static double weight_value(const nlohmann::json& value, const std::string& path, const std::string& key) {
  if (!value.is_number() || !std::isfinite(value.get<double>()) || value.get<double>() < 0)
    throw InputError(path, 0, 0, "weight of '" + key + "': expected a finite number >= 0");
  return value.get<double>();
}

JointWeightOverrides read_joint_weight_overrides(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw InputError(path, 0, 0, "cannot open the joint weights file");
  nlohmann::json doc;
  try {
    doc = nlohmann::json::parse(in);
  } catch (const nlohmann::json::parse_error& e) {
    throw InputError(path, 0, 0, std::string("not valid JSON: ") + e.what());
  }
  if (!doc.is_object()) throw InputError(path, 0, 0, "expected a JSON object of joint name -> weight");
  JointWeightOverrides out;
  for (const auto& [key, value] : doc.items()) {
    if (value.is_object()) {
      const auto kind = std::find_if(kAllAspects.begin(), kAllAspects.end(),
                                     [&](AspectKind k) { return key == aspect_name(k); });
      if (kind == kAllAspects.end())
        throw InputError(path, 0, 0, "'" + key + "': expected a joint weight or one of positions, angles, "
                                     "velocities, angular_speeds");
      for (const auto& [joint, w] : value.items())
        out.per_aspect[static_cast<int>(*kind)][joint] = weight_value(w, path, joint);
    } else {
      out.all[key] = weight_value(value, path, key);
    }
  }
  return out;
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
