#include "illustrate/composition.h"

#include <algorithm>
#include <bit>

#include "util/error.h"

namespace synopsis {

const char* pose_state_name(PoseState state) {
  switch (state) {
    case PoseState::kOpaque: return "opaque";
    case PoseState::kGhost: return "ghost";
    case PoseState::kLeftOut: return "left out";
  }
  return "?";
}

std::vector<PoseDecision> compose_strobe(std::span<const std::uint64_t> masks, int width, int height, int candidates,
                                         int requested, const CompositionOptions& options) {
  if (!(options.opaque_overlap >= 0.0 && options.opaque_overlap <= 1.0))
    throw InputError("strobe: the opaque overlap limit must be in [0, 1]");
  if (!(options.hide_limit >= 0.0 && options.hide_limit <= 1.0))
    throw InputError("strobe: the hide limit must be in [0, 1]");
  if (options.extra_poses < 0) throw InputError("strobe: extra poses must be >= 0");
  SYNOPSIS_CHECK(width > 0 && height > 0 && masks.size() == static_cast<size_t>(width) * static_cast<size_t>(height));
  SYNOPSIS_CHECK(candidates >= 1 && candidates <= 64 && requested >= 1 && requested <= candidates);

  const size_t n = static_cast<size_t>(candidates);
  std::vector<long> area(n, 0), shared(n * n, 0);  // shared[i * n + j] = |S_i ∩ S_j|
  for (std::uint64_t m : masks)
    for (std::uint64_t bits = m; bits != 0; bits &= bits - 1) {
      const size_t i = static_cast<size_t>(std::countr_zero(bits));
      SYNOPSIS_CHECK(i < n);
      ++area[i];
      for (std::uint64_t other = m; other != 0; other &= other - 1)
        ++shared[i * n + static_cast<size_t>(std::countr_zero(other))];
    }

  std::vector<PoseDecision> out(n);
  std::uint64_t kept = 0;
  int extras = 0;
  for (size_t i = 0; i < n; ++i) {
    PoseDecision& d = out[i];
    d.candidate = static_cast<int>(i);
    if (area[i] == 0) continue;  // not in the picture
    long on_kept = 0;
    const std::uint64_t own = std::uint64_t{1} << i;
    for (std::uint64_t m : masks)
      if ((m & own) && (m & kept)) ++on_kept;
    d.overlap = static_cast<double>(on_kept) / static_cast<double>(area[i]);
    for (std::uint64_t bits = kept; bits != 0; bits &= bits - 1) {
      const size_t j = static_cast<size_t>(std::countr_zero(bits));
      d.hides = std::max(d.hides, static_cast<double>(shared[i * n + j]) / static_cast<double>(area[j]));
    }
    const bool free_space = d.overlap <= options.opaque_overlap;
    const bool buries = d.hides > options.hide_limit;
    if (i == 0) d.state = PoseState::kOpaque;
    else if (static_cast<int>(i) < requested)
      d.state = buries ? PoseState::kLeftOut : free_space ? PoseState::kOpaque : PoseState::kGhost;
    else if (free_space && !buries && extras < options.extra_poses) {
      d.state = PoseState::kGhost;  // drawn as its rank: never stronger than the ranks before it
      ++extras;
    }
    if (d.state != PoseState::kLeftOut) kept |= own;
  }
  return out;
}

}  // namespace synopsis
