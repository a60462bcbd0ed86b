#include "shadelab/image.hpp"

#include <dlfcn.h>
#include <fmt/format.h>
#include <fmt/ranges.h>
#include <unistd.h>

#include <algorithm>
#include <atomic>
#include <cctype>
#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <cstring>
#include <mutex>
#include <system_error>

#include "shadelab/error.hpp"
#include "shadelab/lifecycle.hpp"
#include "image/oiio/oiio_io.h"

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

// The image file module (harness/oiio/oiio_io.cpp), loaded on first use: OpenImageIO's hundreds
// of shared libraries cost every process half a second of CPU at start, and most never read or
// write an image file (renders are cached as raw floats). Looked for in $SHADELAB_OIIO_MODULE,
// beside the running executable, then where the build put it.
struct OiioModule {
  shadelab_oiio_read_fn read = nullptr;
  shadelab_oiio_write_fn write = nullptr;
};

const OiioModule& oiio() {
  static OiioModule module;
  static std::once_flag once;
  static std::string failure;
  std::call_once(once, [] {
    std::vector<std::string> candidates;
    if (const char* env = std::getenv("SHADELAB_OIIO_MODULE"); env && *env) candidates.push_back(env);
    std::error_code ec;
    const std::filesystem::path exe = std::filesystem::read_symlink("/proc/self/exe", ec);
    if (!ec) candidates.push_back((exe.parent_path() / "libshadelab_oiio.so").string());
    candidates.push_back(SHADELAB_OIIO_MODULE_PATH);
    for (const std::string& path : candidates) {
      if (!std::filesystem::exists(path, ec)) continue;
      void* handle = ::dlopen(path.c_str(), RTLD_NOW | RTLD_LOCAL);
      if (!handle) {
        failure += fmt::format("{}: {}; ", path, ::dlerror());
        continue;
      }
      module.read = reinterpret_cast<shadelab_oiio_read_fn>(::dlsym(handle, "shadelab_oiio_read"));
      module.write = reinterpret_cast<shadelab_oiio_write_fn>(::dlsym(handle, "shadelab_oiio_write"));
      if (module.read && module.write) return;
      failure += fmt::format("{}: not the shadelab image module; ", path);
    }
    failure += fmt::format("looked in {}", fmt::join(candidates, ", "));
  });
  if (!module.read)
    throw InternalError(fmt::format("cannot load the image file module libshadelab_oiio.so (build it with the "
                                    "shadelab target, or set SHADELAB_OIIO_MODULE): {}",
                                    failure));
  return module;
}

float* allocate_image(void* ctx, int width, int height, int channels) {
  Image& image = *static_cast<Image*>(ctx);
  image = Image(width, height, channels);
  return image.pixels.data();
}

}  // namespace

Image read_image(const std::filesystem::path& path) {
  std::error_code ec;
  if (!std::filesystem::exists(path, ec))
    throw InputError("image file does not exist (check the path)", path);
  if (std::filesystem::is_directory(path, ec))
    throw InputError("expected an image file, found a folder", path);

  Image image;
  char err[1024] = "";
  switch (oiio().read(path.c_str(), &image, allocate_image, err, sizeof err)) {
    case SHADELAB_OIIO_OK:
      return image;
    case SHADELAB_OIIO_CANNOT_OPEN:
      throw InputError(fmt::format("cannot read image: {}", *err ? err : "unknown format"), path);
    case SHADELAB_OIIO_NO_PIXELS:
      throw InputError("image has no pixels", path);
    default:
      throw InputError(fmt::format("cannot decode image: {}", err), path);
  }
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
  const OiioModule& io = oiio();
  const bool as_float = is_float_format(path);
  std::vector<std::uint8_t> bytes;
  if (!as_float) {
    bytes.resize(image.pixels.size());
    for (std::size_t i = 0; i < bytes.size(); ++i)
      bytes[i] = std::uint8_t(std::lround(to_unit_8bit(image.pixels[i]) * 255.0f));
  }
  // Unique across processes and threads sharing a folder (pid + counter); removed on failure and
  // by the SIGINT/SIGTERM handler; a killed earlier run's leftover beside it is swept first.
  remove_stale_temps(path);
  TempFile tmp(path);
  char err[1024] = "";
  const int rc = io.write(path.c_str(), tmp.path().c_str(), image.width, image.height, image.channels,
                          as_float ? image.pixels.data() : nullptr, as_float ? nullptr : bytes.data(), err, sizeof err);
  if (rc == SHADELAB_OIIO_NO_WRITER)
    throw InputError(fmt::format("no image writer for this extension ({})", err), path);
  if (rc != SHADELAB_OIIO_OK) throw InputError(fmt::format("cannot write image: {} (is the folder writable?)", err), path);
  tmp.commit(ec);
  if (ec) throw InputError(fmt::format("cannot move the finished image into place: {}", ec.message()), path);
}

namespace {

// The byte a display shows for linear v (NaN 0, clamped): the sRGB transfer, rounded. The
// definition; the grade uses the table below, which gives the same byte.
int srgb8_code(float v) {
  v = to_unit_8bit(v);
  v = v <= 0.0031308f ? v * 12.92f : 1.055f * std::pow(v, 1.0f / 2.4f) - 0.055f;
  return int(std::lround(std::clamp(v, 0.0f, 1.0f) * 255.0f));
}

// srgb8_code without a pow per value (a grade encodes two images a view; the pow and lround
// were most of the metrics' time). Over [0, 1] the code rises with v and so with v's bit
// pattern: code k starts at the pattern first[k], found once by bisection; bucket[] holds the
// code at the start of each 2^16 patterns, from where at most a few thresholds are passed.
// tests/metrics/test_metrics.cpp compares it with the formula around every threshold and on a
// grid of patterns; every float in [0, 1] was compared once when it was written (identical).
struct Srgb8Table {
  static constexpr std::uint32_t kOne = 0x3F800000u;  // the bit pattern of 1.0f
  std::uint32_t first[257];
  std::uint8_t bucket[(kOne >> 16) + 1];
  float value[256];

  Srgb8Table() {
    auto code_of = [](std::uint32_t bits) {
      float v;
      std::memcpy(&v, &bits, 4);
      return srgb8_code(v);
    };
    first[0] = 0;
    for (int k = 1; k <= 256; ++k) {
      std::uint32_t lo = first[k - 1], hi = kOne + 1;  // the first pattern in [lo, hi) whose code is >= k
      while (lo < hi) {
        const std::uint32_t mid = lo + (hi - lo) / 2;
        if (code_of(mid) >= k) hi = mid;
        else lo = mid + 1;
      }
      first[k] = lo;
    }
    for (std::uint32_t i = 0; i <= (kOne >> 16); ++i) {
      int k = 0;
      while (k < 255 && first[k + 1] <= (i << 16)) ++k;
      bucket[i] = std::uint8_t(k);
    }
    for (int k = 0; k < 256; ++k) value[k] = float(k) / 255.0f;
  }

  int code(float v) const {
    if (!(v > 0.0f)) return 0;  // NaN, negative, zero (and -0)
    std::uint32_t bits;
    std::memcpy(&bits, &v, 4);
    bits = std::min(bits, kOne);  // > 1 and +Inf clamp to 1
    int k = bucket[bits >> 16];
    while (bits >= first[k + 1]) ++k;  // first[256] is past 1.0f
    return k;
  }
};

const Srgb8Table& srgb8_table() {
  static const Srgb8Table table;
  return table;
}

// Alpha is quantised, not encoded.
float quantise8(float v) { return float(std::lround(to_unit_8bit(v) * 255.0f)) / 255.0f; }

}  // namespace

Image encode_srgb8(const Image& linear) {
  const Srgb8Table& table = srgb8_table();
  Image out = linear;
  const int colour_channels = std::min(linear.channels, 3);
  const std::size_t pixel_count = std::size_t(linear.width) * linear.height;
  for (std::size_t p = 0; p < pixel_count; ++p) {
    float* px = &out.pixels[p * out.channels];
    for (int c = 0; c < out.channels; ++c)
      px[c] = c < colour_channels ? table.value[table.code(px[c])] : quantise8(px[c]);
  }
  return out;
}

Image display_srgb8(const Image& linear) {
  if (linear.channels < 3) return display_srgb8(linear);  // says what is wrong
  const Srgb8Table& table = srgb8_table();
  Image out(linear.width, linear.height, 3);
  const std::size_t pixel_count = std::size_t(linear.width) * linear.height;
  const int stride = linear.channels;
  const float* in = linear.pixels.data();
  float* o = out.pixels.data();
  for (std::size_t p = 0; p < pixel_count; ++p)
    for (int c = 0; c < 3; ++c) o[p * 3 + c] = table.value[table.code(in[p * stride + c])];
  return out;
}

int srgb8_code_by_formula(float v) { return srgb8_code(v); }
int srgb8_code_by_table(float v) { return srgb8_table().code(v); }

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
