// contact_sheet.h — many pictures on one page: the overview of a batch over a clip library (the
// paper's Figure 14, "an animation directory illustrated using thumbnails").
//
// The pictures are read back from their files (OpenImageIO), not handed over in memory, so a
// resumed batch puts the pictures it skipped as up to date on the sheet exactly like the ones it
// has just rendered, and the sheet can be drawn from any folder of pictures.
//
// Layout (contact_sheet_layout; every number in pixels):
//   a title line across the top (the folder and the count), then a grid of `columns` columns
//   (0 = ceil(sqrt(n)): about as many rows as columns) and as many rows as the entries need, in
//   entry order, left to right, then top to bottom. Each cell is an image box of cell_width x
//   cell_height with the caption (the entry's name) on a line below it; gutters between cells,
//   a margin around everything. A picture is scaled to fit its box keeping its aspect (up or
//   down, cairo's GOOD filter) and centred in it; a picture with alpha is composited over white.
//   A sheet side would pass kMaxSheetSide: the boxes shrink (keeping their aspect) until it fits.
//   Captions and the title are cut with "…" to fit: the title at its end; a caption (a path) by
//   its folders first, then in the middle of its file name, which keeps how the name starts
//   (e.g. CMU's subject and trial) and ends.
// Error cells: an entry marked as an error, or whose picture cannot be read, gets a grey box
// with "error" (or "unreadable") in it, and its name below.
//
// Output: PNG (png.h), 8-bit RGB on white, written atomically. The bytes depend only on the
// entries' pictures, names and order and the options, so re-drawing a sheet gives the same file.
//
// Errors: an output failure throws InputError (png.h); unreadable input pictures are drawn as
// error cells, never thrown: one bad file must not cost the overview of the rest.
#pragma once

#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "render/image_metadata.h"

namespace synopsis {

struct ContactSheetEntry {
  std::filesystem::path image;  // the picture (empty for an error entry)
  std::string name;             // the caption, e.g. the clip's path in the library
  bool error = false;           // draw an error cell instead of the picture
};

struct ContactSheetOptions {
  std::string title;     // e.g. "mocap — 11 clips"
  int columns = 0;       // 0 = automatic
  int cell_width = 240;  // the image box of a cell
  int cell_height = 135;
};

inline constexpr int kMaxSheetSide = 16384;

struct SheetBox {
  int x = 0, y = 0, width = 0, height = 0;
};

struct ContactSheetLayout {
  int count = 0, columns = 0, rows = 0;
  int width = 0, height = 0;            // the whole sheet
  int cell_width = 0, cell_height = 0;  // the image boxes, after any shrinking
  SheetBox title;                       // the title line
  std::vector<SheetBox> images;         // one per entry: its image box
  std::vector<SheetBox> captions;       // one per entry: its caption line, under the image box
};

ContactSheetLayout contact_sheet_layout(int count, const ContactSheetOptions& options);

void write_contact_sheet(const std::filesystem::path& path, const std::vector<ContactSheetEntry>& entries,
                         const ContactSheetOptions& options);

// The caption a cell `width` pixels wide shows for an entry's name: the whole name if it fits;
// else its folder kept and the file name elided in the middle ("sub/cmu_14_06_jum…ches.amc"),
// so clips of two folders stay apart; else the file name alone, elided in the middle.
std::string contact_sheet_caption(const std::string& name, double width);

// The string attributes of a picture file (PNG text chunks, EXR header attributes), as written
// through image_metadata.h; nullopt when the file cannot be opened as a picture. Beside the sheet
// because both read pictures back through OpenImageIO, which stays private to the io stage.
std::optional<ImageMetadata> read_image_metadata(const std::filesystem::path& path);

}  // namespace synopsis
