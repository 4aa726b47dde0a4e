// clip_summary_of.h — what the mocap targets do with what a reader returned: the summary
// `synopsis info` prints (forward kinematics of every frame, reference frame, units).
#pragma once

#include <string>
#include <utility>

#include "motion/clip_summary.h"

namespace synopsis::fuzz {

template <class Read>  // BvhData or AsfAmcData
void summarize_read(Read read, ClipFormat format) {
  Clip clip;
  clip.path = "fuzz";
  clip.format = format;
  clip.skeleton = std::move(read.skeleton);
  clip.motion = std::move(read.motion);
  summarize(clip);
}

}  // namespace synopsis::fuzz
