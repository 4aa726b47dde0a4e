#include "io/png.h"

#include <OpenImageIO/filesystem.h>
#include <OpenImageIO/imageio.h>
#include <cairo.h>
#include <string>
#include <vector>

#include "io/atomic_file.h"
#include "util/error.h"

namespace synopsis {

void write_png(const std::filesystem::path& path, const PngImage& image, std::string_view description,
               const ImageMetadata& metadata) {
  SYNOPSIS_CHECK(image.width > 0 && image.height > 0);
  SYNOPSIS_CHECK(image.channels == 3 || image.channels == 4);
  SYNOPSIS_CHECK(image.pixels.size() == static_cast<size_t>(image.width) * image.height * image.channels);

  // Encode in memory, so the file itself goes through the atomic writer.
  std::vector<unsigned char> png;
  OIIO::Filesystem::IOVecOutput proxy(png);
  const std::string name = path.filename().string();
  auto out = OIIO::ImageOutput::create("png", &proxy);
  if (!out) throw InternalError("OpenImageIO has no PNG writer: " + OIIO::geterror());
  OIIO::ImageSpec spec(image.width, image.height, image.channels, OIIO::TypeDesc::UINT8);
  spec.attribute("Software", "synopsis " SYNOPSIS_VERSION);
  spec.attribute("oiio:ColorSpace", "sRGB");
  // OpenImageIO takes alpha as premultiplied and would divide it out again; ours is straight.
  if (image.channels == 4) spec.attribute("oiio:UnassociatedAlpha", 1);
  if (!description.empty()) spec.attribute("ImageDescription", description);
  for (const auto& [key, value] : metadata) spec.attribute(key, value);
  if (!out->open(name, spec) || !out->write_image(OIIO::TypeDesc::UINT8, image.pixels.data()) || !out->close())
    throw InternalError("PNG encoding of " + path.string() + " failed: " + out->geterror());
  write_file_atomically(path, std::string_view(reinterpret_cast<const char*>(png.data()), png.size()));
}

void write_png(const std::filesystem::path& path, cairo_surface_t* surface, std::string_view description) {
  SYNOPSIS_CHECK(cairo_surface_status(surface) == CAIRO_STATUS_SUCCESS);  // e.g. too large to create
  const cairo_format_t format = cairo_image_surface_get_format(surface);
  SYNOPSIS_CHECK(format == CAIRO_FORMAT_RGB24 || format == CAIRO_FORMAT_ARGB32);
  cairo_surface_flush(surface);
  const int w = cairo_image_surface_get_width(surface), h = cairo_image_surface_get_height(surface);
  const int stride = cairo_image_surface_get_stride(surface);
  const unsigned char* data = cairo_image_surface_get_data(surface);
  const int channels = format == CAIRO_FORMAT_ARGB32 ? 4 : 3;
  std::vector<uint8_t> pixels(static_cast<size_t>(w) * h * channels);
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x) {
      // Native-endian 0xAARRGGBB words; RGB24 leaves the top byte undefined.
      const uint32_t v = reinterpret_cast<const uint32_t*>(data + static_cast<std::ptrdiff_t>(y) * stride)[x];
      uint8_t* out = &pixels[(static_cast<size_t>(y) * w + x) * channels];
      const uint32_t rgb[3] = {(v >> 16) & 0xff, (v >> 8) & 0xff, v & 0xff};
      if (channels == 3) {
        for (int c = 0; c < 3; ++c) out[c] = static_cast<uint8_t>(rgb[c]);
        continue;
      }
      const uint32_t a = v >> 24;
      for (int c = 0; c < 3; ++c) out[c] = static_cast<uint8_t>(a == 0 ? 0 : (rgb[c] * 255 + a / 2) / a);
      out[3] = static_cast<uint8_t>(a);
    }
  write_png(path, PngImage{w, h, channels, pixels}, description);
}

}  // namespace synopsis
