#include "scene/material_file.h"

#include <algorithm>
#include <cmath>
#include <set>

#include "util/error.h"
#include "util/srgb.h"
#include "util/text_scanner.h"

namespace synopsis {

MaterialLibrary::MaterialLibrary(std::vector<MaterialBlock> blocks) : blocks_(std::move(blocks)) {
  SYNOPSIS_CHECK(!blocks_.empty() && blocks_.front().first_rank == 1);
}

RankLook MaterialLibrary::look(int rank) const {
  SYNOPSIS_CHECK(rank >= 1);
  const MaterialBlock* block = &blocks_.back();
  for (const MaterialBlock& b : blocks_)
    if (rank >= b.first_rank && (b.last_rank == 0 || rank <= b.last_rank)) block = &b;
  RankLook out = block->look;
  const int last = block->last_rank == 0 ? rank : std::min(rank, block->last_rank);
  const int steps = std::max(0, last - block->first_rank);
  out.opacity = std::max(std::min(out.opacity, 0.1f), out.opacity * std::pow(block->fade, static_cast<float>(steps)));
  return out;
}

namespace {

double number_in(TextScanner& in, const char* what, double low, double high) {
  const Token t = in.peek();
  const double v = in.expect_number(what);
  if (v < low || v > high)
    in.fail(t, std::string("expected ") + what + " in [" + std::to_string(low).substr(0, 4) + ", " +
                   std::to_string(high).substr(0, 4) + "], found '" + std::string(t.text) + "'");
  return v;
}

int hex_digit(char c) {
  if (c >= '0' && c <= '9') return c - '0';
  if (c >= 'a' && c <= 'f') return c - 'a' + 10;
  if (c >= 'A' && c <= 'F') return c - 'A' + 10;
  return -1;
}

Eigen::Vector3f colour(TextScanner& in) {
  const Token t = in.peek();
  Eigen::Vector3f srgb;
  if (!t.text.empty() && t.text[0] == '#') {
    in.next();
    bool ok = t.text.size() == 7;
    for (int c = 0; ok && c < 3; ++c) {
      const int hi = hex_digit(t.text[1 + 2 * c]), lo = hex_digit(t.text[2 + 2 * c]);
      ok = hi >= 0 && lo >= 0;
      srgb[c] = static_cast<float>(hi * 16 + lo) / 255.0f;
    }
    if (!ok) in.fail(t, "expected a colour #RRGGBB, found '" + std::string(t.text) + "'");
  } else {
    for (int c = 0; c < 3; ++c) srgb[c] = static_cast<float>(number_in(in, "a colour component", 0.0, 1.0));
  }
  return linear_from_srgb(srgb);
}

// "3", "2-5" or "4-".
void ranks(TextScanner& in, MaterialBlock* block) {
  const Token t = in.expect_word("a rank range (N, N-M or N-)");
  const std::string s(t.text);
  const size_t dash = s.find('-');
  const auto whole = [&](const std::string& part) {
    if (part.empty() || part.size() > 6 ||
        !std::all_of(part.begin(), part.end(), [](char c) { return c >= '0' && c <= '9'; }))
      in.fail(t, "expected a rank range (N, N-M or N-) with ranks >= 1, found '" + s + "'");
    return std::stoi(part);
  };
  block->first_rank = whole(s.substr(0, dash));
  block->last_rank = dash == std::string::npos ? block->first_rank
                     : dash + 1 == s.size()    ? 0
                                               : whole(s.substr(dash + 1));
  if (block->first_rank < 1 || (block->last_rank != 0 && block->last_rank < block->first_rank))
    in.fail(t, "expected a rank range (N, N-M or N-) with ranks >= 1, found '" + s + "'");
}

}  // namespace

MaterialLibrary parse_material_file(const std::string& file, const std::string& text) {
  TextScanner in(file, text);
  std::vector<MaterialBlock> blocks;
  std::set<std::string> names;
  for (Token t = in.next(); !t.at_end(); t = in.next()) {
    if (t.text.front() == '#') {  // a comment: a '#' that starts a token where a key is expected
      in.rest_of_line();
      continue;
    }
    if (t.text == "material") {
      const Token name = in.expect_word("a material name");
      if (!names.insert(std::string(name.text)).second)
        in.fail(name, "material '" + std::string(name.text) + "' is defined twice");
      MaterialBlock block;
      block.look.material = std::string(name.text);
      block.line = t.line;
      block.first_rank = -1;
      blocks.push_back(block);
      continue;
    }
    if (blocks.empty()) in.fail(t, "expected 'material NAME' before '" + std::string(t.text) + "'");
    MaterialBlock& b = blocks.back();
    if (t.text == "ranks") ranks(in, &b);
    else if (t.text == "colour" || t.text == "color") b.look.colour = colour(in);
    else if (t.text == "roughness") b.look.roughness = static_cast<float>(number_in(in, "a roughness", 0.0, 1.0));
    else if (t.text == "rim") b.look.rim = static_cast<float>(number_in(in, "a rim strength", 0.0, 1.0));
    else if (t.text == "outline")
      b.look.outline = static_cast<float>(number_in(in, "an outline width in pixels", 0.0, 20.0));
    else if (t.text == "opacity") b.look.opacity = static_cast<float>(number_in(in, "an opacity", 0.0, 1.0));
    else if (t.text == "fade") b.fade = static_cast<float>(number_in(in, "a fade factor", 0.0, 1.0));
    else if (t.text == "desaturation")
      b.look.desaturation = static_cast<float>(number_in(in, "a desaturation", 0.0, 1.0));
    else
      in.fail(t,
              "expected one of material, ranks, colour, roughness, rim, outline, opacity, fade, desaturation; found '" +
                  std::string(t.text) + "'");
    const Token extra = in.peek();
    if (!in.at_line_start() && extra.text.front() != '#')
      in.fail(extra, "expected the end of the line, found '" + std::string(extra.text) + "'");
  }
  if (blocks.empty()) throw InputError(file, 0, 0, "expected at least one 'material NAME' block");
  for (const MaterialBlock& b : blocks)
    if (b.first_rank < 0) throw InputError(file, b.line, 0, "material '" + b.look.material + "' has no 'ranks' line");
  std::stable_sort(blocks.begin(), blocks.end(),
                   [](const MaterialBlock& a, const MaterialBlock& b) { return a.first_rank < b.first_rank; });
  int next = 1;
  for (size_t i = 0; i < blocks.size(); ++i) {
    const MaterialBlock& b = blocks[i];
    if (b.first_rank != next)
      throw InputError(file, b.line, 0,
                       "material '" + b.look.material + "' starts at rank " + std::to_string(b.first_rank) +
                           (b.first_rank < next ? ", which an earlier block already covers" : "") + "; expected rank " +
                           std::to_string(next));
    if (b.last_rank == 0 && i + 1 < blocks.size())
      throw InputError(file, blocks[i + 1].line, 0,
                       "material '" + blocks[i + 1].look.material + "': ranks already covered by '" + b.look.material +
                           "' (" + std::to_string(b.first_rank) + "-)");
    next = b.last_rank + 1;
  }
  return MaterialLibrary(std::move(blocks));
}

MaterialLibrary read_material_file(const std::string& path) {
  return parse_material_file(path, read_text_file(path, Limit::kSettingsBytes));
}

const MaterialLibrary& default_materials() {
  static const MaterialLibrary library = parse_material_file("materials/default.txt (built in)",
#include "default_materials.inc"
  );
  return library;
}

}  // namespace synopsis
