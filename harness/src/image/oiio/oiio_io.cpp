// The image files' reader and writer, OpenImageIO behind a C interface. Built as a module that
// image.cpp loads on the first image read or write: OpenImageIO pulls in some 260 shared
// libraries (ffmpeg, GDAL, OpenCV, GStreamer...), half a second of CPU at every process start,
// which a grade served from its caches (raw-float renders) never needs.
#include <OpenImageIO/imageio.h>

#include <cstdint>
#include <cstring>
#include <string>
#include <vector>

#include "oiio_io.h"

namespace {
void set_error(char* err, std::size_t size, const std::string& text) {
  if (!err || size == 0) return;
  std::strncpy(err, text.c_str(), size - 1);
  err[size - 1] = '\0';
}
}  // namespace

extern "C" int shadelab_oiio_read(const char* path, void* ctx, shadelab_oiio_alloc alloc, char* err,
                                  std::size_t err_size) {
  // PNG readers premultiply by alpha unless told otherwise; we compare stored values.
  OIIO::ImageSpec config;
  config.attribute("oiio:UnassociatedAlpha", 1);
  auto input = OIIO::ImageInput::open(path, &config);
  if (!input) {
    set_error(err, err_size, OIIO::geterror());
    return SHADELAB_OIIO_CANNOT_OPEN;
  }
  const OIIO::ImageSpec& spec = input->spec();
  if (spec.width <= 0 || spec.height <= 0 || spec.nchannels <= 0) return SHADELAB_OIIO_NO_PIXELS;
  float* pixels = alloc(ctx, spec.width, spec.height, spec.nchannels);
  const std::size_t count = std::size_t(spec.width) * spec.height * spec.nchannels;
  const OIIO::TypeDesc::BASETYPE base = OIIO::TypeDesc::BASETYPE(spec.format.basetype);
  bool ok = false;
  // Integer files are read natively and divided here: OIIO's own conversion multiplies by
  // 1/255, which is not always the float nearest to value/255 that the metrics assume.
  if (base == OIIO::TypeDesc::UINT8) {
    std::vector<std::uint8_t> raw(count);
    ok = input->read_image(0, 0, 0, spec.nchannels, OIIO::TypeDesc::UINT8, raw.data());
    for (std::size_t i = 0; i < count; ++i) pixels[i] = float(raw[i]) / 255.0f;
  } else if (base == OIIO::TypeDesc::UINT16) {
    std::vector<std::uint16_t> raw(count);
    ok = input->read_image(0, 0, 0, spec.nchannels, OIIO::TypeDesc::UINT16, raw.data());
    for (std::size_t i = 0; i < count; ++i) pixels[i] = float(raw[i]) / 65535.0f;
  } else {
    ok = input->read_image(0, 0, 0, spec.nchannels, OIIO::TypeDesc::FLOAT, pixels);
  }
  if (!ok) {
    set_error(err, err_size, input->geterror());
    return SHADELAB_OIIO_CANNOT_DECODE;
  }
  input->close();
  return SHADELAB_OIIO_OK;
}

extern "C" int shadelab_oiio_write(const char* final_path, const char* temp_path, int width, int height, int channels,
                                   const float* pixels, const unsigned char* bytes, char* err, std::size_t err_size) {
  // The writer is chosen from the final name; the bytes go to the temp file beside it.
  auto output = OIIO::ImageOutput::create(final_path);
  if (!output) {
    set_error(err, err_size, OIIO::geterror());
    return SHADELAB_OIIO_NO_WRITER;
  }
  OIIO::ImageSpec spec(width, height, channels, pixels ? OIIO::TypeDesc::FLOAT : OIIO::TypeDesc::UINT8);
  spec.attribute("oiio:UnassociatedAlpha", 1);  // our RGBA is straight alpha, do not un-premultiply
  bool ok = output->open(temp_path, spec);
  if (ok) {
    ok = pixels ? output->write_image(OIIO::TypeDesc::FLOAT, pixels) : output->write_image(OIIO::TypeDesc::UINT8, bytes);
    ok = output->close() && ok;
  }
  if (!ok) {
    set_error(err, err_size, output->geterror());
    return SHADELAB_OIIO_CANNOT_WRITE;
  }
  return SHADELAB_OIIO_OK;
}
