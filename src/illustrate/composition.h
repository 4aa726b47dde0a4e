// composition.h — digital strobing as section 6 describes it: which ranked poses go into one
// picture, and how, judged by their silhouettes.
//
// "The most important poses are composed first. Poses that are selected later are added with high
// transparency, such that they will not occlude the most important key poses ... We use the simple
// image silhouette to measure the amount of poses overlapping." And the strobe "identifies image
// space redundancy and adds more views if possible."
//
// Input: the silhouettes of candidate poses in rank order (bit i of a pixel's mask = candidate i,
// from a cheap low-resolution pass of the renderer; overlap.h), the number the user asked for, and
// the options. Walking the candidates in rank order, with U = the union of the silhouettes kept
// so far:
//   overlap(i) = |S_i ∩ U| / |S_i|             how much of pose i lands on poses already placed
//   hides(i)   = max over kept j of |S_i ∩ S_j| / |S_j|
//                                             how much of a more important pose it would cover
//   rank 1                                    opaque, always kept
//   requested ranks 2..K: left out if hides(i) > hide_limit (it would bury a more important pose);
//                         otherwise opaque if overlap(i) <= opaque_overlap (free space), else a
//                         ghost (its material's transparency)
//   extra ranks K+1..:    added only where they land in free space (overlap(i) <=
//                         opaque_overlap and hides(i) <= hide_limit), at most extra_poses of them,
//                         and as ghosts: an extra pose looks like the later rank it is, never
//                         stronger than the requested ranks before it
//   a candidate with no silhouette (outside the picture) is left out.
// Defaults: opaque_overlap 0.1 (a tenth of a pose may touch others and still read on its own),
// hide_limit 0.5 (burying half of a more important pose hides what made it important),
// extra_poses 4. Deterministic: a pure function of the masks.
//
// Errors: InputError for options out of range (opaque_overlap, hide_limit outside [0, 1],
// extra_poses < 0); SYNOPSIS_CHECK for masks that do not match the image or candidate count.
#pragma once

#include <cstdint>
#include <span>
#include <vector>

namespace synopsis {

struct CompositionOptions {
  double opaque_overlap = 0.1;
  double hide_limit = 0.5;
  int extra_poses = 4;
};

enum class PoseState { kOpaque, kGhost, kLeftOut };
const char* pose_state_name(PoseState state);  // "opaque", "ghost", "left out"

struct PoseDecision {
  int candidate = 0;  // rank - 1
  PoseState state = PoseState::kLeftOut;
  double overlap = 0.0;
  double hides = 0.0;
};

// One decision per candidate, in rank order. `requested` <= candidates.
std::vector<PoseDecision> compose_strobe(std::span<const std::uint64_t> masks, int width, int height, int candidates,
                                         int requested, const CompositionOptions& options = {});

}  // namespace synopsis
