#include "shadelab/image.hpp"

#include <OpenImageIO/imageio.h>
#include <fmt/format.h>
#include <unistd.h>

#include <algorithm>
#include <atomic>
#include <cctype>
#include <cmath>
#include <cstdint>
#include <system_error>

#include "shadelab/error.hpp"
#include "shadelab/lifecycle.hpp"

namespace shadelab {
namespace {

std::string lower_extension(const std::filesystem::path& path) {
  std::string ext = path.extension().string();
  std::transform(ext.begin(), ext.end(), ext.begin(), [](unsigned char c) { return char(std::tolower(c)); });
  return ext;
}

bool is_float_format(const std::filesystem::path& path) {
  const std::string ext = lower_extension(path);
  return ext == ".exr" || ext == ".hdr";
}

float to_unit_8bit(float v) {
  // NaN would become an arbitrary byte; 0 is what a display shows for garbage.
  if (std::isnan(v)) return 0.0f;
  return std::clamp(v, 0.0f, 1.0f);
}

}  // namespace

Image read_image(const std::filesystem::path& path) {
  std::error_code ec;
  if (!std::filesystem::exists(path, ec))
    throw InputError("image file does not exist (check the path)", path);
  if (std::filesystem::is_directory(path, ec))
    throw InputError("expected an image file, found a folder", path);

  // PNG readers premultiply by alpha unless told otherwise; we compare stored values.
  OIIO::ImageSpec config;
  config.attribute("oiio:UnassociatedAlpha", 1);
  auto input = OIIO::ImageInput::open(path.string(), &config);
  if (!input) {
    std::string why = OIIO::geterror();
    throw InputError(fmt::format("cannot read image: {}", why.empty() ? "unknown format" : why), path);
  }
  const OIIO::ImageSpec& spec = input->spec();
  if (spec.width <= 0 || spec.height <= 0 || spec.nchannels <= 0)
    throw InputError("image has no pixels", path);

  Image image(spec.width, spec.height, spec.nchannels);
  const std::size_t count = image.pixels.size();
  const OIIO::TypeDesc::BASETYPE base = OIIO::TypeDesc::BASETYPE(spec.format.basetype);
  bool ok = false;
  // Integer files are read natively and divided here: OIIO's own conversion multiplies by
  // 1/255, which is not always the float nearest to value/255 that the metrics assume.
  if (base == OIIO::TypeDesc::UINT8) {
    std::vector<std::uint8_t> raw(count);
    ok = input->read_image(0, 0, 0, spec.nchannels, OIIO::TypeDesc::UINT8, raw.data());
    for (std::size_t i = 0; i < count; ++i) image.pixels[i] = float(raw[i]) / 255.0f;
  } else if (base == OIIO::TypeDesc::UINT16) {
    std::vector<std::uint16_t> raw(count);
    ok = input->read_image(0, 0, 0, spec.nchannels, OIIO::TypeDesc::UINT16, raw.data());
    for (std::size_t i = 0; i < count; ++i) image.pixels[i] = float(raw[i]) / 65535.0f;
  } else {
    ok = input->read_image(0, 0, 0, spec.nchannels, OIIO::TypeDesc::FLOAT, image.pixels.data());
  }
  if (!ok) throw InputError(fmt::format("cannot decode image: {}", input->geterror()), path);
  input->close();
  return image;
}

void write_image(const std::filesystem::path& path, const Image& image) {
  if (image.empty() || image.width <= 0 || image.height <= 0 || image.channels <= 0)
    throw InputError("refusing to write an empty image", path);
  if (image.pixels.size() != std::size_t(image.width) * image.height * image.channels)
    throw InternalError(fmt::format("image buffer size {} does not match {}x{}x{} when writing {}",
                                    image.pixels.size(), image.width, image.height, image.channels,
                                    path.string()));

  std::error_code ec;
  if (path.has_parent_path()) std::filesystem::create_directories(path.parent_path(), ec);

  // The writer is chosen from the final name; the bytes go to a temp file beside it so a reader
  // never sees a half-written image, and rename within one folder is atomic on POSIX.
  auto output = OIIO::ImageOutput::create(path.string());
  if (!output)
    throw InputError(fmt::format("no image writer for this extension ({})", OIIO::geterror()), path);

  const bool as_float = is_float_format(path);
  OIIO::ImageSpec spec(image.width, image.height, image.channels,
                       as_float ? OIIO::TypeDesc::FLOAT : OIIO::TypeDesc::UINT8);
  spec.attribute("oiio:UnassociatedAlpha", 1);  // our RGBA is straight alpha, do not un-premultiply
  // Unique across processes and threads sharing a folder (pid + counter); removed on failure and
  // by the SIGINT/SIGTERM handler; a killed earlier run's leftover beside it is swept first.
  remove_stale_temps(path);
  TempFile tmp(path);

  bool ok = output->open(tmp.path().string(), spec);
  if (ok) {
    if (as_float) {
      ok = output->write_image(OIIO::TypeDesc::FLOAT, image.pixels.data());
    } else {
      std::vector<std::uint8_t> bytes(image.pixels.size());
      for (std::size_t i = 0; i < bytes.size(); ++i)
        bytes[i] = std::uint8_t(std::lround(to_unit_8bit(image.pixels[i]) * 255.0f));
      ok = output->write_image(OIIO::TypeDesc::UINT8, bytes.data());
    }
    ok = output->close() && ok;
  }
  if (!ok) throw InputError(fmt::format("cannot write image: {} (is the folder writable?)", output->geterror()), path);
  tmp.commit(ec);
  if (ec) throw InputError(fmt::format("cannot move the finished image into place: {}", ec.message()), path);
}

Image encode_srgb8(const Image& linear) {
  Image out = linear;
  const int colour_channels = std::min(linear.channels, 3);
  const std::size_t pixel_count = std::size_t(linear.width) * linear.height;
  for (std::size_t p = 0; p < pixel_count; ++p) {
    float* px = &out.pixels[p * out.channels];
    for (int c = 0; c < out.channels; ++c) {
      float v = to_unit_8bit(px[c]);
      if (c < colour_channels)
        v = v <= 0.0031308f ? v * 12.92f : 1.055f * std::pow(v, 1.0f / 2.4f) - 0.055f;
      px[c] = float(std::lround(std::clamp(v, 0.0f, 1.0f) * 255.0f)) / 255.0f;
    }
  }
  return out;
}

Image take_channels(const Image& image, int n) {
  if (n <= 0 || n > image.channels)
    throw InternalError(fmt::format("take_channels: asked for {} channels of a {}-channel image", n,
                                    image.channels));
  Image out(image.width, image.height, n);
  const std::size_t pixel_count = std::size_t(image.width) * image.height;
  for (std::size_t p = 0; p < pixel_count; ++p)
    for (int c = 0; c < n; ++c) out.pixels[p * n + c] = image.pixels[p * image.channels + c];
  return out;
}

}  // namespace shadelab
