// library.h — the clips of a library folder for `synopsis batch`, where each one's picture
// goes, and which of them a shard takes.
//
// Clips: every regular file under the folder, at any depth, ending in .bvh or .amc (any case; an
// .amc finds its .asf when it is loaded, an .asf alone is not a clip). Symbolic links to files
// count; links to folders are not followed (a link back up would loop). Sorted by relative path
// in byte order, so every run, on every machine, sees them in the same order.
//
// Outputs: <relative path without its extension>.png under OUTDIR, folders mirrored. Where two
// clips would share one (walk.bvh and walk.amc side by side, as CMU ships them), each of them
// keeps its extension instead: walk.amc.png, walk.bvh.png. A clip at the top whose picture would
// be named like the contact sheet (contact-sheet*.png) keeps its extension too. Names are decided
// over the whole library, before sharding, so they do not depend on the shard.
//
// Shards: --shard I/N takes the clips whose FNV-1a 64-bit hash of the relative path (forward
// slashes, UTF-8 bytes as stored) is I-1 modulo N. Unlike splitting the sorted list by index, a
// clip stays in its shard when others are added to or removed from the library, so a resumed run
// of a grown library finds its earlier pictures where it left them.
#pragma once

#include <cstdint>
#include <filesystem>
#include <string>
#include <string_view>
#include <vector>

namespace synopsis {

struct LibraryClip {
  std::string relative;        // under the library folder, forward slashes: "walks/cmu_02_01.bvh"
  std::filesystem::path file;  // the library folder / relative
  std::string output;          // under OUTDIR, forward slashes: "walks/cmu_02_01.png"
};

// Throws InputError if `dir` is missing, not a folder, cannot be read, or holds no clips, or if two
// clips would still write the same picture.
std::vector<LibraryClip> find_clips(const std::filesystem::path& dir);

struct Shard {
  int index = 1, count = 1;  // 1 <= index <= count
  bool whole() const { return count == 1; }
  // "" for the whole library, else "-I-of-N": manifest-I-of-N.json, contact-sheet-I-of-N.png.
  std::string suffix() const;
};

// "I/N" with 1 <= I <= N (decimal integers, nothing else). InputError otherwise.
Shard parse_shard(const std::string& text);

std::uint64_t fnv1a64(std::string_view bytes);
bool in_shard(const LibraryClip& clip, const Shard& shard);

}  // namespace synopsis
