// feature_panel.h — a comic page's largest panel shows the most important pose.
//
// A page template with one panel larger than all the others (page-3rows' wide opening panel)
// features that panel; the panels still read in time order. Rank 1 goes there by choosing the
// page's poses around it: with the feature at reading position f of K panels, the page needs f
// poses before rank 1 in time and K - 1 - f after it. Walking a longer ranking in rank order
// (rankings nest, so its first K are the K-pose answer), a pose is taken while its side of rank 1
// has room. When the clip has too few candidates on one side (rank 1 is its first moment and
// the feature is not the first panel), the rest are taken in rank order from either side, and
// rank 1 lands where time puts it.
// A page of equal panels (grids, strips) has no feature, and a page with prior frames keeps its
// first K ranks (the priors are shown wherever they fall).
#pragma once

#include <optional>
#include <span>
#include <vector>

#include "pipeline/key_poses.h"
#include "scene/layout_file.h"

namespace synopsis {

// The index of the one panel whose image is larger than every other's, or none.
std::optional<int> feature_panel(const PagePlacement& placement);

// K poses of `ranked` (rank order, rank 1 first, at least K of them) for a page featuring
// reading position `feature` (0 <= feature < K); returned in rank order.
std::vector<KeyPose> poses_around(std::span<const KeyPose> ranked, int k, int feature);

}  // namespace synopsis
