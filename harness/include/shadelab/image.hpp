// Float images: the one pixel container every module passes around.
#pragma once
#include <cstddef>
#include <filesystem>
#include <vector>

namespace shadelab {

// Row-major float image, top row first, `channels` interleaved values per pixel.
// Rendered images are linear RGBA; images read from 8-bit files hold the file's values / 255.
struct Image {
  int width = 0;
  int height = 0;
  int channels = 4;
  std::vector<float> pixels;

  Image() = default;
  Image(int w, int h, int c, float fill = 0.0f)
      : width(w), height(h), channels(c), pixels(std::size_t(w) * h * c, fill) {}
  float& at(int x, int y, int c) { return pixels[(std::size_t(y) * width + x) * channels + c]; }
  float at(int x, int y, int c) const { return pixels[(std::size_t(y) * width + x) * channels + c]; }
  bool empty() const { return pixels.empty(); }
};

// Reads any file OpenImageIO reads; 8/16-bit integer files become value / max. Throws InputError.
Image read_image(const std::filesystem::path& path);
// Writes PNG (8-bit, values clamped to [0,1] and rounded) or EXR (float) by extension,
// atomically (temp file + rename). Throws InputError on failure.
void write_image(const std::filesystem::path& path, const Image& image);
// Linear → sRGB transfer on the first three channels, alpha kept; result quantised to 8 bits
// (what a display shows and what the LDR metrics compare). NaN becomes 0, Inf clamps.
Image encode_srgb8(const Image& linear);
// display_srgb8(linear) in one pass: the RGB a display shows, what the image
// metrics compare.
Image display_srgb8(const Image& linear);
// The byte encode_srgb8 gives one colour value, by its formula and by the table it uses (tests).
int srgb8_code_by_formula(float v);
int srgb8_code_by_table(float v);
// The first `n` channels of an image (e.g. RGB of an RGBA render).
Image take_channels(const Image& image, int n);

}  // namespace shadelab
