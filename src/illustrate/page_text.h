// page_text.h — a layout template's title and captions as the texts of a Page: placeholders
// expanded (scene/layout_file.h), each line set on its band's vertical middle, aligned as the
// template says.
#pragma once

#include "render/page.h"
#include "scene/layout_file.h"

namespace synopsis {

// The template's title, if it has one, in the placement's title band.
void add_title(const PageTemplate& layout, const PagePlacement& placement, const std::string& clip,
               const std::string& style, Page* page);

// The panel's caption, if it has one, in its caption box (clipped to it).
void add_caption(const PanelPlace& place, const PanelFacts& facts, const LayoutCaption& caption, Page* page);

}  // namespace synopsis
