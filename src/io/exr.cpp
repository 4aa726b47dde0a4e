#include "io/exr.h"

#include <OpenImageIO/filesystem.h>
#include <OpenImageIO/imageio.h>
#include <set>

#include "io/atomic_file.h"
#include "util/error.h"

namespace synopsis {

const ImageChannel* FloatImage::find(const std::string& name) const {
  for (const ImageChannel& c : channels)
    if (c.name == name) return &c;
  return nullptr;
}

void write_exr(const std::filesystem::path& path, const FloatImage& image) {
  SYNOPSIS_CHECK(image.width > 0 && image.height > 0 && !image.channels.empty());
  const size_t pixels = static_cast<size_t>(image.width) * static_cast<size_t>(image.height);
  std::set<std::string> names;
  for (const ImageChannel& c : image.channels) {
    SYNOPSIS_CHECK_EQ(c.values.size(), pixels);
    SYNOPSIS_CHECK(names.insert(c.name).second);
  }
  const int n = static_cast<int>(image.channels.size());
  OIIO::ImageSpec spec(image.width, image.height, n, OIIO::TypeDesc::FLOAT);
  spec.channelnames.clear();
  spec.channelformats.clear();
  for (const ImageChannel& c : image.channels) {
    spec.channelnames.push_back(c.name);
    spec.channelformats.push_back(c.half ? OIIO::TypeDesc::HALF : OIIO::TypeDesc::FLOAT);
    if (c.name == "A") spec.alpha_channel = static_cast<int>(spec.channelnames.size()) - 1;
    if (c.name == "Z") spec.z_channel = static_cast<int>(spec.channelnames.size()) - 1;
  }
  spec.attribute("compression", "zip");
  spec.attribute("Software", "synopsis " SYNOPSIS_VERSION);
  for (const auto& [key, value] : image.metadata) spec.attribute(key, value);

  // Interleave, since OpenImageIO writes whole scanlines of all channels at once.
  std::vector<float> interleaved(pixels * static_cast<size_t>(n));
  for (size_t p = 0; p < pixels; ++p)
    for (int c = 0; c < n; ++c)
      interleaved[p * static_cast<size_t>(n) + static_cast<size_t>(c)] = image.channels[c].values[p];

  std::vector<unsigned char> bytes;
  OIIO::Filesystem::IOVecOutput proxy(bytes);
  auto out = OIIO::ImageOutput::create("openexr", &proxy);
  if (!out) throw InternalError("OpenImageIO has no OpenEXR writer: " + OIIO::geterror());
  if (!out->supports("ioproxy")) throw InternalError("OpenImageIO's OpenEXR writer cannot write to memory");
  if (!out->open(path.filename().string(), spec) || !out->write_image(OIIO::TypeDesc::FLOAT, interleaved.data()) ||
      !out->close())
    throw InternalError("EXR encoding of " + path.string() + " failed: " + out->geterror());
  write_file_atomically(path, std::string_view(reinterpret_cast<const char*>(bytes.data()), bytes.size()));
}

FloatImage read_exr(const std::filesystem::path& path) {
  auto in = OIIO::ImageInput::open(path.string());
  if (!in) throw InputError(path.string() + ": cannot read as an image: " + OIIO::geterror());
  const OIIO::ImageSpec& spec = in->spec();
  FloatImage image;
  image.width = spec.width;
  image.height = spec.height;
  const size_t pixels = static_cast<size_t>(spec.width) * static_cast<size_t>(spec.height);
  const size_t n = static_cast<size_t>(spec.nchannels);
  std::vector<float> interleaved(pixels * n);
  if (!in->read_image(0, 0, 0, spec.nchannels, OIIO::TypeDesc::FLOAT, interleaved.data()))
    throw InputError(path.string() + ": cannot read its pixels: " + in->geterror());
  for (size_t c = 0; c < n; ++c) {
    ImageChannel channel{spec.channelnames[c], std::vector<float>(pixels),
                         spec.channelformat(static_cast<int>(c)) == OIIO::TypeDesc::HALF};
    for (size_t p = 0; p < pixels; ++p) channel.values[p] = interleaved[p * n + c];
    image.channels.push_back(std::move(channel));
  }
  for (const OIIO::ParamValue& p : spec.extra_attribs)
    if (p.type() == OIIO::TypeDesc::STRING) image.metadata.emplace_back(p.name().string(), p.get_string());
  return image;
}

}  // namespace synopsis
