#include "motion/skeleton.h"

namespace synopsis {

int Skeleton::find(std::string_view name) const {
  for (int j = 0; j < joint_count(); ++j)
    if (names[j] == name) return j;
  return -1;
}

std::vector<std::vector<int>> Skeleton::children() const {
  std::vector<std::vector<int>> kids(names.size());
  for (int j = 1; j < joint_count(); ++j) kids[parents[j]].push_back(j);
  return kids;
}

bool Skeleton::valid() const {
  const size_t n = names.size();
  if (n == 0 || parents.size() != n || offsets.size() != n || parents[0] != -1) return false;
  for (size_t j = 1; j < n; ++j)
    if (parents[j] < 0 || parents[j] >= static_cast<int>(j)) return false;
  for (const EndSite& e : end_sites)
    if (e.joint < 0 || e.joint >= static_cast<int>(n)) return false;
  return true;
}

}  // namespace synopsis
