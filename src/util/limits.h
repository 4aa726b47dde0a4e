// limits.h — how large an input synopsis accepts.
//
// A broken or hostile file (a BVH claiming 10^9 frames, an OBJ of 10^9 faces) or request (a
// 10^6 x 10^6 picture, 10^9 samples a pixel) is refused before anything is allocated for it, with
// one line naming the limit and how to raise it. The defaults are far beyond real work on a
// desktop (two and a half hours of 120 fps capture of a 31-joint skeleton, an 8K picture) and
// keep memory within a few GB.
//
// Each limit can be changed for a process with an environment variable, read once on first use:
//   SYNOPSIS_MAX_FILE_BYTES=4000000000 synopsis select long.bvh
// A value that is not a whole number >= 1 is an InputError naming the variable.
//
//   limit                 variable                       default        what it bounds
//   kFileBytes            SYNOPSIS_MAX_FILE_BYTES        1 GiB          a clip, mesh or points file
//   kSettingsBytes        SYNOPSIS_MAX_SETTINGS_BYTES    16 MiB         a JSON, materials or layout file
//   kJoints               SYNOPSIS_MAX_JOINTS            1024           joints (bones) of a skeleton
//   kDepth                SYNOPSIS_MAX_DEPTH             256            joints from the root to a leaf
//   kJointPoses           SYNOPSIS_MAX_JOINT_POSES       2^25           frames x joints of a clip
//   kTriangles            SYNOPSIS_MAX_TRIANGLES         2^24           triangles of one mesh
//   kImageSide            SYNOPSIS_MAX_IMAGE_SIDE        16384          pixels, either side of a picture
//   kImagePixels          SYNOPSIS_MAX_IMAGE_PIXELS      2^25           pixels of a picture or page
//   kSpp                  SYNOPSIS_MAX_SPP               4096           samples a pixel
//   kSamples              SYNOPSIS_MAX_SAMPLES           2^33           pixels x samples of one render
//   kPanels               SYNOPSIS_MAX_PANELS            64             panels of a page layout
//   kSalientFrames        SYNOPSIS_MAX_SALIENT_FRAMES    4000           analysis frames of --method salient
//   kWarpCells            SYNOPSIS_MAX_WARP_CELLS        2^25           frames x frames of a time warp (diff)
//
// kSalientFrames bounds the Salient Poses baseline (selection/salient.h), whose error table takes
// N^3 / 6 steps and about 10 N^2 bytes: 4000 analysis frames (2 min 13 s of motion at the default
// 30 fps) take 3-5 s of a 2-core machine and 160 MB, and each doubling of N costs 8x the time.
// kWarpCells bounds the time warp of `synopsis diff` (pipeline/time_warp.h), one float a cell:
// 2^25 cells are 128 MB, two clips of 3 min 13 s each at the default 30 analysis frames a second.
#pragma once

#include <cstdint>
#include <string>

namespace synopsis {

enum class Limit {
  kFileBytes,
  kSettingsBytes,
  kJoints,
  kDepth,
  kJointPoses,
  kTriangles,
  kImageSide,
  kImagePixels,
  kSpp,
  kSamples,
  kPanels,
  kSalientFrames,
  kWarpCells
};

// The limit in force: the default, or the environment's value. Throws InputError for a malformed
// environment value.
std::int64_t limit(Limit which);
// limit() as an int, for limits that are counts of things indexed by int (joints, pixels a side,
// spp, panels); clamped to INT32_MAX.
int int_limit(Limit which);

// The environment variable that sets a limit: "SYNOPSIS_MAX_JOINTS".
const char* limit_variable(Limit which);

// The end of a message about a value over a limit: "the limit is 1024 (SYNOPSIS_MAX_JOINTS raises
// it)", as in "too many joints: the limit is 1024 (SYNOPSIS_MAX_JOINTS raises it)".
std::string over_limit(Limit which);

}  // namespace synopsis
