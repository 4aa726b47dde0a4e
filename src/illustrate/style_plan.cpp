#include "illustrate/style_plan.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <string>

#include "util/error.h"
#include "util/limits.h"

namespace synopsis {

namespace {

// The key and flag a user writes for a setting, for messages.
const char* key_of(StyleSetting setting) {
  switch (setting) {
    case StyleSetting::kExtraPoses: return "extra_poses";
    case StyleSetting::kOpaqueOverlap: return "opaque_overlap";
    case StyleSetting::kHideLimit: return "hide_limit";
    case StyleSetting::kRows: return "rows (--rows)";
    case StyleSetting::kLayout: return "layout (--layout)";
    case StyleSetting::kMaxSegments: return "max_segments (--segments)";
    case StyleSetting::kBestView: return "the camera's best_view (--fixed-view)";
  }
  return "?";
}

void refuse_unused(const SceneSpec& s) {
  const auto check = [&](bool given, StyleSetting setting) {
    if (given && !style_uses(s.style, setting))
      throw InputError(std::string("the ") + style_name(s.style) + " style does not use " + key_of(setting) +
                       "; it is for " + styles_using(setting));
  };
  check(s.extra_poses.has_value(), StyleSetting::kExtraPoses);
  check(s.opaque_overlap.has_value(), StyleSetting::kOpaqueOverlap);
  check(s.hide_limit.has_value(), StyleSetting::kHideLimit);
  check(s.rows.has_value(), StyleSetting::kRows);
  check(s.layout.has_value(), StyleSetting::kLayout);
  check(s.max_segments.has_value(), StyleSetting::kMaxSegments);
  check(s.camera.best_view.has_value(), StyleSetting::kBestView);
  if (s.image.alpha && s.background)
    throw InputError("a transparent picture (alpha) has no background colour: leave out \"background\" or alpha");
  if (s.image.alpha && s.floor.colour)
    throw InputError(
        "a transparent picture (alpha) draws the floor as its shadows only: leave out the floor colour or alpha");
}

// The size a scene asks for: both sides, or one side and the style's proportions, else `own`.
std::pair<int, int> picture_size(const SceneSpec& s, std::pair<int, int> own) {
  if (s.image.width <= 0 && s.image.height <= 0) return own;
  return keep_proportions(s.image.width, s.image.height, own);
}

// How many poses a style with a fixed count shows, or the refusal of another count.
int fixed_poses(const SceneSpec& s, int count, const std::string& why, const std::string& otherwise) {
  if (s.selection.poses && *s.selection.poses != count)
    throw InputError(why + ": poses (--poses) must be " + std::to_string(count) + " or left out, not " +
                     std::to_string(*s.selection.poses) + " (" + otherwise + ")");
  return count;
}

}  // namespace

StylePlan plan_style(const SceneSpec& s) {
  refuse_unused(s);
  StylePlan p;
  p.style = s.style;
  p.background = s.background.value_or(Eigen::Vector3f::Ones());
  p.spp = s.image.spp.value_or(s.style == Style::kThumbnail ? 8 : 16);
  p.composition.opaque_overlap = s.opaque_overlap.value_or(p.composition.opaque_overlap);
  p.composition.hide_limit = s.hide_limit.value_or(p.composition.hide_limit);
  p.composition.extra_poses = style_uses(s.style, StyleSetting::kExtraPoses) ? s.extra_poses.value_or(4) : 0;
  p.probe = s.style == Style::kAuto || s.style == Style::kStrobe || s.style == Style::kExpanded ||
            s.style == Style::kThumbnail || s.style == Style::kSegments;
  p.max_segments = s.max_segments.value_or(4);

  const int side = int_limit(Limit::kImageSide);
  std::pair<int, int> own{1280, 720};
  switch (s.style) {
    case Style::kAuto:
    case Style::kStrobe:
    case Style::kPlain:
    case Style::kExpanded: p.poses = s.selection.poses.value_or(7); break;
    case Style::kThumbnail:
      p.poses = s.selection.poses.value_or(3);
      own = {320, 180};
      break;
    case Style::kStrip:
      p.poses = s.selection.poses.value_or(7);
      p.layout = grid_template(1, p.poses);
      p.layout->caption.text = "#{rank} \u00b7 {time} s";
      own = {std::min(side, 240 * p.poses + 2 * kPageMargin), 420};
      break;
    case Style::kRows: {
      p.rows = s.rows.value_or(std::vector<int>{3, 5, 7});
      SYNOPSIS_CHECK(!p.rows.empty());
      const int rows = static_cast<int>(p.rows.size());
      p.poses = fixed_poses(s, p.rows.back(),
                            "rows shows the first " + std::to_string(p.rows.back()) + " ranked poses at most",
                            "--rows sets the poses of each row");
      if (static_cast<std::int64_t>(rows) * p.poses > limit(Limit::kPanels))
        throw InputError("rows: " + std::to_string(rows) + " rows of " + std::to_string(p.poses) +
                         " columns are too many panels: " + over_limit(Limit::kPanels));
      p.layout = grid_template(rows, p.poses);
      p.layout->caption.text = "#{rank}";
      own = {std::min(side, 200 * p.poses + 2 * kPageMargin), 300 * rows + 2 * kPageMargin};
      break;
    }
    case Style::kPanels: {
      const std::string name = s.layout.value_or("grid-2x2");
      p.layout = read_layout_file(find_layout(name, SYNOPSIS_LAYOUT_DIR));
      const int panels = static_cast<int>(p.layout->panels.size());
      p.poses = fixed_poses(s, panels, "the layout " + name + " has " + std::to_string(panels) + " panels",
                            "or choose a layout with that many panels");
      own = {p.layout->page.width, p.layout->page.height};
      if (s.background) p.layout->page.background = *s.background;
      p.background = p.layout->page.background;
      break;
    }
    case Style::kSegments:
      p.poses = s.selection.poses.value_or(4);
      own = {1600, 900};
      break;
  }
  // Priors are the first poses picked, so there can be no more of them than poses shown (the
  // segments style has its own K a view, checked per view once the clip is cut).
  const size_t priors = s.selection.priors.size();
  if (s.style != Style::kSegments && priors > static_cast<size_t>(p.poses)) {
    const std::string more = s.style == Style::kRows     ? "a larger last row (--rows)"
                             : s.style == Style::kPanels ? "a layout with more panels (--layout)"
                                                         : "more poses (--poses)";
    throw InputError(counted(static_cast<long>(priors), "prior frame") + " (--prior) but the " + style_name(s.style) +
                     " style shows " + counted(p.poses, "pose") + ": give at most " + counted(p.poses, "prior frame") +
                     ", or " + more);
  }
  if (p.layout && s.style != Style::kPanels) {
    p.layout->page.margin = kPageMargin;
    p.layout->page.background = p.background;
  }
  std::tie(p.width, p.height) = picture_size(s, own);
  p.fit_height = (s.style == Style::kExpanded || s.style == Style::kAuto) && s.image.height <= 0;
  p.best_view = style_uses(s.style, StyleSetting::kBestView) && s.camera.best_view.value_or(true) && !s.camera.eye;
  // A page drawn at another size keeps its proportions: margins, fonts, borders scale with it.
  p.page_scale = std::clamp(
      std::min(static_cast<double>(p.width) / own.first, static_cast<double>(p.height) / own.second), 0.3, 4.0);
  if (p.layout) p.layout = scaled_template(*p.layout, p.page_scale);

  const std::int64_t pixels = static_cast<std::int64_t>(p.width) * p.height;
  if (pixels > limit(Limit::kImagePixels))
    throw InputError("a picture of " + std::to_string(p.width) + " x " + std::to_string(p.height) +
                     " pixels is too large: " + over_limit(Limit::kImagePixels));
  if (pixels * p.spp > limit(Limit::kSamples))
    throw InputError(std::to_string(p.width) + " x " + std::to_string(p.height) + " pixels at " +
                     std::to_string(p.spp) + " samples are too many samples: " + over_limit(Limit::kSamples));
  return p;
}

std::vector<std::string> bundled_layouts() { return layout_names(SYNOPSIS_LAYOUT_DIR); }

}  // namespace synopsis
