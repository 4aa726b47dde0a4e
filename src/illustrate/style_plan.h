// style_plan.h — what a style does with a request, decided once for every style.
//
// plan_style() takes the scene as asked (scene_file.h: a style-dependent setting is unset where
// neither the file nor a flag gave it) and returns everything the style renders with. It refuses
// what the style would not honour, so nothing asked for is dropped quietly.
//
//   style      poses (unset)     extra  probe  size (unset)                   spp   also uses
//   auto       7                 4      yes    1280 x 720                     16    opaque_overlap, hide_limit
//   strobe     7                 4      yes    1280 x 720                     16    opaque_overlap, hide_limit
//   plain      7                 -      no     1280 x 720                     16
//   expanded   7                 -      yes    1280 x 720                     16
//   thumbnail  3 (1 + ghosts)    -      yes    320 x 180                      8     opaque_overlap, hide_limit
//   strip      7                 -      no     240 K + 32 x 420               16
//   rows       the largest row   -      no     200 max + 32 x 300 rows + 32   16    rows (3 5 7)
//   panels     the layout's      -      no     the layout's page              16    layout (grid-2x2)
//   segments   4 a view          4      yes    1600 x 900                     16    opaque_overlap, hide_limit,
//   max_segments (4)
// Expanded and auto pictures of no given height are as tall as their laid-out row needs, at most
// the style's proportions (fit_height). Auto, strobe, plain and thumbnail search the view around
// an automatic camera unless the scene turns best_view off (best_view). "extra" is the strobe's
// extra candidates (kept only where they land in free space); "probe" a 320-pixel silhouette
// pass before the picture. One side of the size given keeps the style's
// proportions. A page drawn at another size than its own scales its margins, gutters, fonts and
// borders by page_scale.
//
// Refused (InputError, one line saying what would work): a setting the style does not use
// (scene/style.h style_uses); rows with poses other than the largest row, panels with poses
// other than the layout's panel count; rows of more panels than the panel limit; a background
// or a floor colour on a transparent picture; more prior frames (selection.priors) than the
// poses shown (segments: checked per view, render_segments); a picture over the pixel or sample
// limits (util/limits.h). A panels layout is read here (find_layout, read_layout_file).
#pragma once

#include <Eigen/Core>
#include <optional>
#include <vector>

#include "illustrate/composition.h"
#include "scene/layout_file.h"
#include "scene/scene_file.h"
#include "scene/style.h"

namespace synopsis {

// Pages of panels keep this free border around everything, pixels.
inline constexpr int kPageMargin = 16;

struct StylePlan {
  Style style = Style::kAuto;
  int poses = 7;                   // the K poses shown (segments: in each view)
  CompositionOptions composition;  // extra_poses 0 where the style adds none
  bool probe = false;              // a silhouette pass first
  int width = 1280, height = 720;  // the whole picture or page, pixels
  // expanded and auto with no height asked: when the poses are laid out, the height shrinks to
  // the row they make (down to width / 4), so a wide row still shows large figures.
  bool fit_height = false;
  // auto, strobe, plain, thumbnail with an automatic camera and best_view on: search the view.
  bool best_view = false;
  int spp = 16;
  std::vector<int> rows;                                 // rows: poses per row
  std::optional<PageTemplate> layout;                    // strip, rows, panels: the page, scaled to its size
  double page_scale = 1.0;                               // strip, rows, panels, segments
  int max_segments = 4;                                  // segments
  Eigen::Vector3f background = Eigen::Vector3f::Ones();  // sRGB
};

StylePlan plan_style(const SceneSpec& scene);

// The names of the layout templates the panels style finds by name (the repository's layout/).
std::vector<std::string> bundled_layouts();

}  // namespace synopsis
