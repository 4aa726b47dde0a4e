// material_file.h — the look of each pose rank, read from a materials file (materials/*.txt).
//
// The format (materials/default.txt documents it for users): blocks `material NAME` followed by
// `key value` lines — ranks, colour, roughness, rim, outline, opacity, fade, desaturation. Every
// rank from 1 up must be covered by exactly one block, with no gaps; the last block may end open
// (`4-`), otherwise ranks past the last covered one reuse the last block.
//
// Colours are written in sRGB (what a colour picker shows) and stored linear (what the renderer
// shades with). A rank's opacity is the block's opacity x fade^(rank - block's first rank), never
// below 0.1, so later ranks fade progressively (the paper's Figure 13).
//
// Errors: InputError "file:line:col: expected ..." for an unknown key, a value out of range, a
// malformed colour or rank range, a key before any `material`, overlapping or missing ranks, a
// duplicate name, or a file with no material.
#pragma once

#include <Eigen/Core>
#include <string>
#include <vector>

namespace synopsis {

// What one rank looks like.
struct RankLook {
  std::string material;                                      // the block's name
  Eigen::Vector3f colour = Eigen::Vector3f::Constant(0.5f);  // linear RGB
  float roughness = 0.5f;
  float rim = 0.3f;
  float outline = 1.0f;  // pixels
  float opacity = 1.0f;
  float desaturation = 0.0f;
};

struct MaterialBlock {
  RankLook look;  // opacity = the block's first rank's
  int first_rank = 1;
  int last_rank = 0;  // 0 = open-ended
  float fade = 1.0f;
  long line = 0;  // where the block starts, for messages
};

class MaterialLibrary {
 public:
  explicit MaterialLibrary(std::vector<MaterialBlock> blocks);  // blocks validated by the reader
  // The look of a rank >= 1.
  RankLook look(int rank) const;
  const std::vector<MaterialBlock>& blocks() const { return blocks_; }

 private:
  std::vector<MaterialBlock> blocks_;  // by first rank
};

MaterialLibrary read_material_file(const std::string& path);
MaterialLibrary parse_material_file(const std::string& file, const std::string& text);  // file: for messages

// The built-in look, equal to materials/default.txt.
const MaterialLibrary& default_materials();

}  // namespace synopsis
