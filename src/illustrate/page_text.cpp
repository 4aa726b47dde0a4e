#include "illustrate/page_text.h"

namespace synopsis {

namespace {

PageText::Align align_of(TextAlign a) {
  switch (a) {
    case TextAlign::kLeft: return PageText::Align::kLeft;
    case TextAlign::kCentre: return PageText::Align::kCentre;
    case TextAlign::kRight: return PageText::Align::kRight;
  }
  return PageText::Align::kLeft;
}

// A line of `size` pixels centred on the box's height: the baseline sits about a third of the
// font size below the middle (DejaVu's capitals are ~0.73 em tall).
PageText line_in(const PixelRect& box, std::string text, double size, bool bold, TextAlign align) {
  PageText t;
  t.text = std::move(text);
  t.size = size;
  t.bold = bold;
  t.align = align_of(align);
  const double pad = align == TextAlign::kLeft ? 0.25 * size : 0.0;
  t.x = align == TextAlign::kLeft     ? box.x + pad
        : align == TextAlign::kCentre ? box.x + 0.5 * box.width
                                      : box.x + box.width - 0.25 * size;
  t.y = box.y + 0.5 * box.height + 0.36 * size;
  t.clip = PageRect{box.x, box.y, box.width, box.height};
  return t;
}

}  // namespace

void add_title(const PageTemplate& layout, const PagePlacement& placement, const std::string& clip,
               const std::string& style, Page* page) {
  if (layout.title.text.empty() || placement.title.width <= 0 || placement.title.height <= 0) return;
  PanelFacts facts;
  facts.clip = clip;
  facts.panels = static_cast<int>(placement.panels.size());
  facts.style = style;
  page->texts.push_back(line_in(placement.title, expand_placeholders(layout.title.text, placeholder_values(facts)),
                                layout.title.size, layout.title.bold, layout.title.align));
}

void add_caption(const PanelPlace& place, const PanelFacts& facts, const LayoutCaption& caption, Page* page) {
  if (place.caption_text.empty() || place.caption.width <= 0 || place.caption.height <= 0) return;
  page->texts.push_back(line_in(place.caption, expand_placeholders(place.caption_text, placeholder_values(facts)),
                                caption.size, false, caption.align));
}

}  // namespace synopsis
