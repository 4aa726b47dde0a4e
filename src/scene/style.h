// style.h — the illustration styles, and which style settings each one uses.
//
// A style is chosen once, by name, in a scene ("style": {"name": ...}) or with --style; from then
// on it is this type. style_uses() is the one table of which style-dependent settings a style
// honours: a scene key or a flag for a setting its style does not use is refused (scene_file.cpp,
// the CLI), never dropped quietly. What each style then does with the settings is decided in
// illustrate/style_plan.h.
#pragma once

#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace synopsis {

enum class Style { kAuto, kStrobe, kPlain, kExpanded, kThumbnail, kStrip, kRows, kPanels, kSegments };

// kAuto, the default, is a strobe or the expanded layout, whichever the measured overlap says
// reads (illustrate/layout_choice.h); it uses the strobe's settings.
const char* style_name(Style style);  // "auto", "strobe", ...
std::optional<Style> find_style(std::string_view name);
const std::vector<std::string>& style_names();  // every name, in the order above

// The settings that only some styles use.
enum class StyleSetting {
  kExtraPoses,     // auto, strobe, segments: candidates beyond the K poses
  kOpaqueOverlap,  // auto, strobe, thumbnail, segments: the silhouette composition's rules
  kHideLimit,
  kRows,         // rows
  kLayout,       // panels
  kMaxSegments,  // segments
  kBestView,     // auto, strobe, plain, thumbnail: the view searched (camera best_view, --fixed-view)
};

bool style_uses(Style style, StyleSetting setting);

// The styles that use a setting, for a message: "strobe, thumbnail or segments".
std::string styles_using(StyleSetting setting);

}  // namespace synopsis
