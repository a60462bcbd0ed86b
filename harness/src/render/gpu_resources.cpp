// The GL objects a worker keeps between renders: the RGBA32F framebuffer, meshes and textures
// (generated layers uploaded only once, and only those a render needs; mip levels made once by
// the driver and cached on disk after).
#include <epoxy/gl.h>
#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <fstream>

#include "shadelab/gl_platform.hpp"
#include "shadelab/lifecycle.hpp"

#include "render/renderer_state.hpp"
#include "shadelab/assets.hpp"
#include "shadelab/error.hpp"

namespace shadelab {

namespace {

struct FormatInfo {
  GLenum internal;
  int channels;
  GLenum type;  // the stored type: mip levels are read back and uploaded in it, bit for bit
  int bytes;    // per channel in `type`
};
FormatInfo format_info(const std::string& f) {
  constexpr GLenum u8 = GL_UNSIGNED_BYTE, u16 = GL_UNSIGNED_SHORT, f16 = GL_HALF_FLOAT, f32 = GL_FLOAT;
  static const std::map<std::string, FormatInfo> table = {
      {"r8", {GL_R8, 1, u8, 1}},          {"r16", {GL_R16, 1, u16, 2}},         {"rg8", {GL_RG8, 2, u8, 1}},
      {"rgb8", {GL_RGB8, 3, u8, 1}},      {"rgba8", {GL_RGBA8, 4, u8, 1}},      {"srgb8", {GL_SRGB8, 3, u8, 1}},
      {"srgb8_alpha8", {GL_SRGB8_ALPHA8, 4, u8, 1}},                            {"r16f", {GL_R16F, 1, f16, 2}},
      {"rgba16f", {GL_RGBA16F, 4, f16, 2}}, {"r32f", {GL_R32F, 1, f32, 4}},   {"rgba32f", {GL_RGBA32F, 4, f32, 4}}};
  return table.at(f);
}
GLenum pixel_format(int channels) {
  switch (channels) {
    case 1: return GL_RED;
    case 2: return GL_RG;
    case 3: return GL_RGB;
    default: return GL_RGBA;
  }
}

// Mip levels 1.. of one layer, as the driver's glGenerateMipmap made them. llvmpipe compiles a
// blit shader per format the first time (70-130 ms a texture, most of a worker's texture time):
// after the first worker, every worker uploads the levels instead. Keyed by the level-0 texels,
// the format, the size and the driver (renderer and version strings), so a level is only ever
// the driver's own output for those texels; a missing, short or foreign file is made again.
struct MipChain {
  std::filesystem::path file;
  int layer = 0;
  std::vector<std::vector<unsigned char>> levels;  // [level - 1]
};

constexpr char kMipMagic[8] = {'S', 'H', 'L', 'M', 'I', 'P', '0', '2'};

std::size_t level_bytes(const FormatInfo& fi, int width, int height, int level) {
  return std::size_t(std::max(1, width >> level)) * std::max(1, height >> level) * fi.channels * fi.bytes;
}

std::filesystem::path mip_file(const std::filesystem::path& dir, const std::string& driver, const FormatInfo& fi,
                               int width, int height, int levels, const float* texels, std::size_t count) {
  // 64-bit words through FNV-1a's multiply: the whole layer counts, at memory speed.
  std::uint64_t h = 0xcbf29ce484222325ull;
  auto mix = [&](std::uint64_t v) { h = (h ^ v) * 0x100000001b3ull; };
  for (unsigned char c : driver) mix(c);
  for (std::uint64_t v : {std::uint64_t(fi.internal), std::uint64_t(width), std::uint64_t(height),
                          std::uint64_t(levels), std::uint64_t(count)})
    mix(v);
  const std::size_t bytes = count * sizeof(float);
  const auto* raw = reinterpret_cast<const unsigned char*>(texels);
  for (std::size_t i = 0; i + 8 <= bytes; i += 8) {
    std::uint64_t v;
    std::memcpy(&v, raw + i, 8);
    mix(v);
  }
  for (std::size_t i = bytes / 8 * 8; i < bytes; ++i) mix(raw[i]);
  return dir / fmt::format("{:016x}.mip", h);
}

bool load_mips(MipChain& chain, const FormatInfo& fi, int width, int height, int levels) {
  std::ifstream in(chain.file, std::ios::binary);
  if (!in) return false;
  char magic[8];
  if (!in.read(magic, 8) || std::memcmp(magic, kMipMagic, 8) != 0) return false;
  chain.levels.assign(std::size_t(std::max(0, levels - 1)), {});
  for (int l = 1; l < levels; ++l) {
    auto& level = chain.levels[std::size_t(l - 1)];
    level.resize(level_bytes(fi, width, height, l));
    if (!in.read(reinterpret_cast<char*>(level.data()), std::streamsize(level.size()))) return false;
  }
  return in.peek() == std::char_traits<char>::eof();
}

void store_mips(const MipChain& chain) {
  std::error_code ec;
  std::filesystem::create_directories(chain.file.parent_path(), ec);
  if (ec) return;  // a read-only cache costs a glGenerateMipmap next time, nothing else
  try {
    TempFile tmp(chain.file);
    {
      std::ofstream out(tmp.path(), std::ios::binary);
      out.write(kMipMagic, 8);
      for (const auto& level : chain.levels)
        out.write(reinterpret_cast<const char*>(level.data()), std::streamsize(level.size()));
      out.close();
      if (!out) return;
    }
    tmp.commit(ec);
  } catch (const std::exception&) {
  }
}

// Mesa linearises an sRGB texture's values in glGetTexImage: its levels are read and written
// through a view of the same storage in the plain 8-bit format, which moves the bytes as stored.
// The texture is bound to its target on return.
class RawLevels {
public:
  RawLevels(const GpuTexture& t, const FormatInfo& fi, int levels) : target_(t.target), texture_(t.id) {
    const GLenum plain = fi.internal == GL_SRGB8 ? GL_RGB8 : fi.internal == GL_SRGB8_ALPHA8 ? GL_RGBA8 : 0;
    if (plain) {
      glGenTextures(1, &view_);
      glTextureView(view_, t.target, t.id, plain, 0, GLuint(levels), 0, GLuint(t.layers));
      glBindTexture(target_, view_);
    }
  }
  ~RawLevels() {
    glBindTexture(target_, texture_);
    if (view_) glDeleteTextures(1, &view_);
  }
  RawLevels(const RawLevels&) = delete;
  RawLevels& operator=(const RawLevels&) = delete;

private:
  GLenum target_;
  GLuint texture_, view_ = 0;
};

}  // namespace

void Renderer::State::ensure_framebuffer(int w, int h) {
  if (fbo && fbo_w == w && fbo_h == h) return;
  if (fbo) {
    glDeleteFramebuffers(1, &fbo);
    glDeleteTextures(1, &color);
    glDeleteRenderbuffers(1, &depth);
  }
  glGenFramebuffers(1, &fbo);
  glBindFramebuffer(GL_FRAMEBUFFER, fbo);
  glGenTextures(1, &color);
  glBindTexture(GL_TEXTURE_2D, color);
  // RGBA32F so NaN, Inf and out-of-range values survive until we count them.
  glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA32F, w, h, 0, GL_RGBA, GL_FLOAT, nullptr);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_NEAREST);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_NEAREST);
  glFramebufferTexture2D(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_TEXTURE_2D, color, 0);
  glGenRenderbuffers(1, &depth);
  glBindRenderbuffer(GL_RENDERBUFFER, depth);
  glRenderbufferStorage(GL_RENDERBUFFER, GL_DEPTH_COMPONENT24, w, h);
  glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_DEPTH_ATTACHMENT, GL_RENDERBUFFER, depth);
  if (glCheckFramebufferStatus(GL_FRAMEBUFFER) != GL_FRAMEBUFFER_COMPLETE)
    throw InternalError("the RGBA32F framebuffer is incomplete on this driver");
  fbo_w = w;
  fbo_h = h;
}

const GpuMesh& Renderer::State::mesh(const Lab& lab, const std::string& name) {
  std::string key = lab.name + "/" + name;
  auto it = meshes.find(key);
  if (it != meshes.end()) return it->second;
  const MeshSpec& spec = lab.meshes.at(name);
  Mesh m = spec.file.empty() ? generate_mesh(spec.generator, spec.params) : load_obj(spec.file);
  GpuMesh g;
  glGenVertexArrays(1, &g.vao);
  glBindVertexArray(g.vao);
  glGenBuffers(1, &g.vbo);
  glBindBuffer(GL_ARRAY_BUFFER, g.vbo);
  glBufferData(GL_ARRAY_BUFFER, GLsizeiptr(m.vertices.size() * sizeof(Vertex)), m.vertices.data(), GL_STATIC_DRAW);
  glGenBuffers(1, &g.ebo);
  glBindBuffer(GL_ELEMENT_ARRAY_BUFFER, g.ebo);
  glBufferData(GL_ELEMENT_ARRAY_BUFFER, GLsizeiptr(m.indices.size() * sizeof(uint32_t)), m.indices.data(),
               GL_STATIC_DRAW);
  auto attrib = [](GLuint loc, int n, std::size_t offset) {
    glEnableVertexAttribArray(loc);
    glVertexAttribPointer(loc, n, GL_FLOAT, GL_FALSE, sizeof(Vertex), reinterpret_cast<void*>(offset));
  };
  attrib(0, 3, offsetof(Vertex, position));
  attrib(1, 3, offsetof(Vertex, normal));
  attrib(2, 2, offsetof(Vertex, uv));
  attrib(3, 4, offsetof(Vertex, tangent));
  g.count = GLsizei(m.indices.size());
  glBindVertexArray(0);
  return meshes[key] = g;
}

GpuTexture& Renderer::State::texture(const Lab& lab, const TextureSpec& spec, const std::vector<int>& needed,
                                     int& generated) {
  std::string key = lab.name + "/" + spec.name;
  GpuTexture& t = textures[key];
  bool complete = t.id && (needed.empty() ? int(t.present.size()) == t.layers
                                          : std::all_of(needed.begin(), needed.end(),
                                                        [&](int l) { return t.present.count(l); }));
  if (complete) return t;
  FormatInfo fi = format_info(spec.format);
  TextureData data;
  if (!spec.file.empty()) {
    Image img = read_image(spec.file);
    data.width = img.width;
    data.height = img.height;
    data.channels = img.channels;
    data.layers = 1;
    // Files store the top row first; GL expects the bottom row (v = 0) first.
    data.texels.resize(img.pixels.size());
    std::size_t row = std::size_t(img.width) * img.channels;
    for (int y = 0; y < img.height; ++y)
      std::copy_n(&img.pixels[std::size_t(img.height - 1 - y) * row], row, &data.texels[std::size_t(y) * row]);
    data.present = {true};
  } else {
    TextureRequest request = spec.request;
    request.layers = needed;
    data = cached_texture(request, cache_dir / "textures");
  }
  ++generated;
  const int levels = spec.filter == "trilinear" ? 1 + int(std::floor(std::log2(std::max(data.width, data.height)))) : 1;
  if (!t.id) {
    glGenTextures(1, &t.id);
    t.layers = data.layers;
    t.target = data.layers > 1 ? GL_TEXTURE_2D_ARRAY : GL_TEXTURE_2D;
    glBindTexture(t.target, t.id);
    if (t.target == GL_TEXTURE_2D)
      glTexStorage2D(GL_TEXTURE_2D, levels, fi.internal, data.width, data.height);
    else
      glTexStorage3D(GL_TEXTURE_2D_ARRAY, levels, fi.internal, data.width, data.height, data.layers);
    GLenum wrap = spec.wrap == "repeat" ? GL_REPEAT : spec.wrap == "mirror" ? GL_MIRRORED_REPEAT : GL_CLAMP_TO_EDGE;
    glTexParameteri(t.target, GL_TEXTURE_WRAP_S, wrap);
    glTexParameteri(t.target, GL_TEXTURE_WRAP_T, wrap);
    glTexParameteri(t.target, GL_TEXTURE_MAG_FILTER, spec.filter == "nearest" ? GL_NEAREST : GL_LINEAR);
    glTexParameteri(t.target, GL_TEXTURE_MIN_FILTER,
                    spec.filter == "nearest" ? GL_NEAREST
                    : spec.filter == "linear" ? GL_LINEAR
                                              : GL_LINEAR_MIPMAP_LINEAR);
  }
  glBindTexture(t.target, t.id);
  glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
  glPixelStorei(GL_PACK_ALIGNMENT, 1);
  const std::size_t layer_size = std::size_t(data.width) * data.height * data.channels;
  std::vector<MipChain> missing;  // layers uploaded now whose levels are not cached yet
  for (int l = 0; l < data.layers; ++l) {
    bool have = data.present.empty() || data.present[std::size_t(l)];
    if (!have || t.present.count(l)) continue;
    const float* texels = data.texels.data() + layer_size * std::size_t(l);
    if (t.target == GL_TEXTURE_2D)
      glTexSubImage2D(GL_TEXTURE_2D, 0, 0, 0, data.width, data.height, pixel_format(data.channels), GL_FLOAT, texels);
    else
      glTexSubImage3D(GL_TEXTURE_2D_ARRAY, 0, 0, 0, l, data.width, data.height, 1, pixel_format(data.channels),
                      GL_FLOAT, texels);
    t.present.insert(l);
    if (levels == 1) continue;
    if (driver.empty()) driver = platform->gl_renderer() + "\n" + platform->gl_version();
    MipChain chain{mip_file(cache_dir / "textures" / "mips", driver, fi, data.width, data.height, levels, texels,
                            layer_size),
                   l, {}};
    if (!load_mips(chain, fi, data.width, data.height, levels)) {
      missing.push_back(std::move(chain));
      continue;
    }
    RawLevels raw(t, fi, levels);
    for (int level = 1; level < levels; ++level) {
      const int w = std::max(1, data.width >> level), h = std::max(1, data.height >> level);
      const unsigned char* bytes = chain.levels[std::size_t(level - 1)].data();
      if (t.target == GL_TEXTURE_2D)
        glTexSubImage2D(GL_TEXTURE_2D, level, 0, 0, w, h, pixel_format(fi.channels), fi.type, bytes);
      else
        glTexSubImage3D(GL_TEXTURE_2D_ARRAY, level, 0, 0, l, w, h, 1, pixel_format(fi.channels), fi.type, bytes);
    }
  }
  if (missing.empty()) return t;
  glGenerateMipmap(t.target);
  // llvmpipe queues the generation as draws; a read through the sRGB view below does not wait for
  // them (it read zeros when the machine was busy), so wait here.
  glFinish();
  // Read back in the stored type, so that uploading it later gives the same texels bit for bit.
  bool ok = true;
  RawLevels raw(t, fi, levels);
  for (MipChain& chain : missing) chain.levels.assign(std::size_t(levels - 1), {});
  for (int level = 1; level < levels && ok; ++level) {
    const std::size_t bytes = level_bytes(fi, data.width, data.height, level);
    std::vector<unsigned char> all(bytes * std::size_t(t.target == GL_TEXTURE_2D ? 1 : data.layers));
    glGetTexImage(t.target, level, pixel_format(fi.channels), fi.type, all.data());
    ok = glGetError() == GL_NO_ERROR;
    for (MipChain& chain : missing)
      chain.levels[std::size_t(level - 1)].assign(all.begin() + std::ptrdiff_t(bytes * std::size_t(chain.layer)),
                                                  all.begin() + std::ptrdiff_t(bytes * std::size_t(chain.layer + 1)));
  }
  if (ok)
    for (const MipChain& chain : missing) store_mips(chain);
  return t;
}

}  // namespace shadelab
