// page_file.h — a Page (render/page.h) as a file: a raster picture (PNG, or EXR with the
// panels' AOVs) or a vector figure (PDF, SVG).
//
// The extension decides (.png, .exr, .pdf or .svg, any case); anything else is an InputError.
//
// Raster (compose_page, then write_frame of frame_file.h):
//   panels   each panel's frame is copied to its rect, every buffer of it: rgba, depth, id, rank,
//            normal, mask. An EXR page therefore keeps the AOVs of every panel.
//   gutters  the gutters and margins (everything outside the panels) are the page background,
//            opaque, or transparent when page.alpha; there depth is +inf, id and rank -1, normal
//            0, mask 0, as where a render hits nothing.
//   opacity  without page.alpha, each panel is flattened over the page background first (the
//            page's background is the scene's), so the whole page is opaque. With it, panels keep
//            their own alpha.
//   marks    borders, marks and texts are drawn by cairo on a transparent 8-bit overlay of the
//            page size, then composited over the page in linear light: the overlay's
//            premultiplied sRGB is unpremultiplied, decoded to linear, premultiplied again, and
//            out = overlay + (1 - overlay alpha) page, alpha likewise. The AOVs are left as the
//            panels made them: a caption over a pose does not hide the pose's id.
//   PNG      8-bit sRGB, RGB (or RGBA with page.alpha); EXR linear, as frame_file.h describes.
//   bare     a page that is one panel covering it, with no border, marks or texts (a strobe
//            without cues) is written from the panel's frame as it is: no copy, and an EXR
//            keeps the render's alpha for compositing, as a single render always has.
//
// Vector (a cairo PDF or SVG surface of width x height points; SVG in CSS pixels, so a browser
// shows it at the PNG's size):
//   The background is painted (unless page.alpha), each panel's frame is placed as an embedded
//   image (8-bit sRGB, its alpha kept; flattened like the raster page unless page.alpha), and
//   the borders, marks and texts are drawn as vector paths and text, by the very function that
//   draws the raster overlay, so both kinds of file show the same figure.
//
// Drawing (sRGB colours, page pixels, page.h's order: borders with their panels, then marks, then
// texts):
//   border   a rectangle stroke of border_width centred on the rect's edge, in border_colour.
//   kLine    the polyline through the points, round joins and caps; dashed: dashes and gaps of
//            3 x width. Fewer than two points draw nothing (a pose that never moved).
//   kArrow   kLine with a filled triangular head at the last point, pointing along the last
//            segment, 4 x width + 6 long; the line stops at the head's base.
//   kMarker  a filled disc of `radius` at points[0] with a thin white ring and `label` centred
//            on it in white bold (1.1 x radius).
//   opacity  applies to a mark as a whole: overlapping parts of one mark do not double up.
//   text     DejaVu Sans (figure.h), the anchor on the baseline at the left end, centre or right
//            end of the text's advance, rounded to whole pixels (crisp glyphs wherever it falls).
//   clip     a mark or text with a clip rect is drawn only inside it.
//
// Metadata: Software always. PNG and EXR carry the caller's attributes (write_frame); PDF carries
// the creator and, when `metadata` has an "ImageDescription", it as the title; SVG carries that
// title as its <title>.
//
// Determinism: the same page gives the same bytes in every format. PDF dates are fixed
// (kPdfDate) instead of the time of writing; the process-wide serial numbers cairo gives the
// images' surfaces in SVG are renumbered in document order.
//
// Errors: a page of no pixels, a panel whose frame is not its rect's size or whose rect leaves
// the page, buffers of the wrong size, a marker without a point fail SYNOPSIS_CHECK (pages come
// from synopsis itself). An unknown extension and output failures throw InputError. Every file is
// written atomically (atomic_file.h): nothing half-written is left on failure.
#pragma once

#include <filesystem>

#include "io/frame_file.h"
#include "render/frame.h"
#include "render/image_metadata.h"
#include "render/page.h"

namespace synopsis {

// The creation and modification date of every PDF page (ISO 8601, as cairo takes it).
inline constexpr char kPdfDate[] = "2000-01-01T00:00:00Z";

// The page as one Frame of page.width x page.height (its stats are zero: a page is not rendered).
Frame compose_page(const Page& page);

// Whether `path` names a file write_page can write (by its extension).
bool is_page_file(const std::filesystem::path& path);

void write_page(const std::filesystem::path& path, const Page& page, const ImageMetadata& metadata);

// What write_page writes a PNG or EXR from: the frame (a bare page's one panel as rendered, else
// compose_page's) and the file options (the page's background and alpha, and `metadata`).
// png_pixels(frame, options) (frame_file.h) are then the PNG's pixels, for a caller that wants
// them without a file.
struct RasterPage {
  Frame frame;
  FrameFileOptions options;
};
RasterPage raster_page(const Page& page, const ImageMetadata& metadata = {});

}  // namespace synopsis
