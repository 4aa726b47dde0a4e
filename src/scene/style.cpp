#include "scene/style.h"

#include <array>

namespace synopsis {

namespace {

constexpr std::array<Style, 9> kStyles = {Style::kAuto,     Style::kStrobe,    Style::kPlain,
                                          Style::kExpanded, Style::kThumbnail, Style::kStrip,
                                          Style::kRows,     Style::kPanels,    Style::kSegments};

}  // namespace

const char* style_name(Style style) {
  switch (style) {
    case Style::kAuto: return "auto";
    case Style::kStrobe: return "strobe";
    case Style::kPlain: return "plain";
    case Style::kExpanded: return "expanded";
    case Style::kThumbnail: return "thumbnail";
    case Style::kStrip: return "strip";
    case Style::kRows: return "rows";
    case Style::kPanels: return "panels";
    case Style::kSegments: return "segments";
  }
  return "?";
}

std::optional<Style> find_style(std::string_view name) {
  for (const Style s : kStyles)
    if (name == style_name(s)) return s;
  return std::nullopt;
}

const std::vector<std::string>& style_names() {
  static const std::vector<std::string> names = [] {
    std::vector<std::string> out;
    for (const Style s : kStyles) out.emplace_back(style_name(s));
    return out;
  }();
  return names;
}

bool style_uses(Style style, StyleSetting setting) {
  switch (setting) {
    case StyleSetting::kExtraPoses:
      return style == Style::kAuto || style == Style::kStrobe || style == Style::kSegments;
    case StyleSetting::kOpaqueOverlap:
    case StyleSetting::kHideLimit:
      return style == Style::kAuto || style == Style::kStrobe || style == Style::kThumbnail ||
             style == Style::kSegments;
    case StyleSetting::kRows: return style == Style::kRows;
    case StyleSetting::kLayout: return style == Style::kPanels;
    case StyleSetting::kMaxSegments: return style == Style::kSegments;
    case StyleSetting::kBestView:
      return style == Style::kAuto || style == Style::kStrobe || style == Style::kPlain || style == Style::kThumbnail;
  }
  return false;
}

std::string styles_using(StyleSetting setting) {
  std::vector<const char*> names;
  for (const Style s : kStyles)
    if (style_uses(s, setting)) names.push_back(style_name(s));
  std::string out;
  for (size_t i = 0; i < names.size(); ++i)
    out += (i == 0 ? "" : i + 1 == names.size() ? " or " : ", ") + std::string(names[i]);
  return out;
}

}  // namespace synopsis
