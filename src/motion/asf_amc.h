// asf_amc.h — the Acclaim skeleton (ASF) and motion (AMC) reader, CMU's native format.
//
// ASF: `:units` (length scale, angle deg|rad), `:root` with `order` and `axis`, per-bone
// `direction`, `length`, `axis X Y Z ORDER` and `dof`, and `:hierarchy`. AMC: frames numbered
// from 1, one line per bone that has dofs.
//
// Conversion to synopsis's Skeleton + Motion (the same joints a cgspeed BVH has): every ASF bone
// becomes a joint at the bone's start, carrying the bone's rotation; its children sit at the
// bone's end (direction * length), and a bone without children gets an end site there. With C the
// bone's axis rotation and M its AMC dofs composed in the dof order (`rx ry rz` is Rz*Ry*Rx), the
// joint's local rotation is C * M * C^-1. The root's translation is the AMC root position (plus
// the ASF root `position`), its rotation composed in the root `order` and conjugated by its `axis`
// orientation. Lengths are kept in the file's units (CMU: 1/0.45 inch), times the loader's scale.
// Joints are ordered depth-first from the root in :hierarchy order, which for a CMU skeleton is
// the joint order of cgspeed's BVH conversion.
//
// Bone translation dofs (tx ty tz) move the bone in its axis frame (C * t added to the offset);
// the root's TX TY TZ add to its ASF `position` as they are. The stretch dof `l` is refused.
// `limits` are checked for shape and ignored. AMC angles are in the ASF's angle unit unless the
// AMC header says :DEGREES or :RADIANS. Every bone that has dofs needs a line in every frame.
#pragma once

#include <string>
#include <string_view>

#include "motion/motion.h"
#include "motion/skeleton.h"

namespace synopsis {

// AMC files carry no frame rate; CMU captured at 120 fps.
inline constexpr double kAmcFrameTime = 1.0 / 120.0;

struct AsfAmcData {
  Skeleton skeleton;
  Motion motion;
};

// `asf_file`/`amc_file` name the sources in error messages. Throws InputError.
AsfAmcData parse_asf_amc(std::string_view asf_text, const std::string& asf_file, std::string_view amc_text,
                         const std::string& amc_file, double scale = 1.0);
AsfAmcData read_asf_amc(const std::string& asf_path, const std::string& amc_path, double scale = 1.0);

}  // namespace synopsis
