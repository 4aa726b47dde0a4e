// mannequin.h — an artist's mannequin fitted to any skeleton: a smooth, closed body to render
// key poses with when no character mesh is given.
//
// What it builds (in the skeleton's rest pose, in the clip's world units; +Y is up, as in BVH and
// ASF files). Names are never looked at: the body plan comes from the hierarchy and the rest pose.
//   spine   the path from the root towards the highest point of the rest pose (the crown).
//   limbs   the side branches of the spine. Each follows its longest reach outwards; its last
//           bones within 26% of its length are the extremity (hand, foot), the two bones before
//           them the upper and lower limb, and any before those the girdle (collar bone, hip
//           bone). Branches leaving the lowest branching spine joint are legs, the highest arms.
//           A branch that forks into two children each reaching 25% of the height or more (a
//           hip joint beside the spine that carries both legs) is one limb per fork.
//   torso   one lofted trunk from just below the hip joints to the shoulder joints, centred on
//           the spine (and, at the pelvis, on the hip joints, which in a CMU skeleton sit 4 cm in
//           front of it): its half-widths come from how far apart the hips and shoulders sit,
//           with a waist and a chest between them, and a rounded-rectangle cross-section. The
//           top slopes up towards the neck but stays below the chin.
//   neck    capsules on the spine bones above the joint the arms leave from (or, where the spine
//           goes from it straight to the head joint, on that bone); the head is an
//           ellipsoid hanging from the end of the spine (the crown), rigid with the last joint:
//           13% of the height tall, or less where the crown sits close above the shoulders
//           (CMU's ASF skeletons: 19 cm), so the chin clears them; and a small nose, or the
//           figure would look the same from the front and from the back.
//   capsules tapered, one per limb bone, whose ends are balls centred on the joints: radius
//           10% of upper + lower limb length at the root, 6.8-7.4% at the elbow or knee, 4.4-5.5%
//           at the wrist or ankle. A ball centred on a joint turns into itself, so no bend
//           opens a gap or crack; neighbouring capsules overlap.
//   hands   a flat mitten along the hand's bones, at least 3/4 of the forearm long (a cgspeed
//           hand is its finger bones only, 5 cm), and a thumb along the first side bone that
//           points away from it; other finger bones lie inside the mitten.
//   feet    a shoe at least 15% of the height long: a sole from a heel behind the ankle to the
//           ball of the foot, an instep from the ankle down to it, and the toes.
//   rest    any bone no part took gets a thin capsule. Bones shorter than kColocated x size are
//           not bones (bones.h), so zero-length links (LHipJoint, FingerBase) make no geometry.
//   Without two legs and arms to measure a trunk by, the spine gets plain thick capsules.
//
// Weights: every part is a tube along a coordinate (the height for the torso, the distance along
// the bone for a capsule, the distance forward from the ankle for a shoe) split into intervals,
// one joint each, cross-faded with a smoothstep around each joint (over about 0.8 of the radius
// there; 5% of the height along the spine): the parent's and child's weights blend near every
// joint and the limb bends smoothly. A bone's first half follows its owner (bones.h). At most
// two joints move a vertex; dual-quaternion skinning (skinning.h) keeps the balls round.
//
// Size: rings and sectors about 1% of the height apart x 1 / detail, 10 to 40 sectors around a
// limb, 64 around the trunk. A 31-joint CMU skeleton gives 28k-32k triangles at detail 1 (the
// tests check 10k-40k); building takes about 2 ms.
//
// Errors: InputError when the rest pose has no extent (every joint at one point).
// SYNOPSIS_CHECK: an invalid skeleton, detail or girth <= 0.
#pragma once

#include "motion/skeleton.h"
#include "rig/skinning.h"

namespace synopsis {

struct MannequinOptions {
  double detail = 1.0;  // tessellation density: rings and sectors scale with it
  double girth = 1.0;   // multiplies every radius: limbs, head, the trunk past the joints
};

// The mannequin bound to `skeleton` in its rest pose (rest_pose()).
Rig make_mannequin(const Skeleton& skeleton, const MannequinOptions& options = {});

}  // namespace synopsis
