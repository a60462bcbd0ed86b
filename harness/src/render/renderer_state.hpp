// The renderer's state (private to the render module): the labs it has read and the GL objects
// it keeps between renders of one worker. Uploading meshes, textures and framebuffers is
// gpu_resources.cpp's; assembling and linking a draw's program is program_sources.cpp's; the
// draws themselves are renderer.cpp's.
#pragma once
#include <epoxy/gl.h>

#include <chrono>
#include <filesystem>
#include <map>
#include <set>
#include <string>
#include <vector>

#include <glm/glm.hpp>
#include <nlohmann/json.hpp>

#include "render/link_program.hpp"
#include "shadelab/lab.hpp"
#include "shadelab/renderer.hpp"

namespace shadelab {

using RenderClock = std::chrono::steady_clock;
inline double ms_since(RenderClock::time_point t0) {
  return std::chrono::duration<double, std::milli>(RenderClock::now() - t0).count();
}

struct GpuMesh {
  GLuint vao = 0, vbo = 0, ebo = 0;
  GLsizei count = 0;
};

struct GpuTexture {
  GLuint id = 0;
  GLenum target = GL_TEXTURE_2D;
  int layers = 1;
  std::set<int> present;
};

// What one frame's uniforms are set from, and where setting them adds its costs.
struct DrawUniforms {
  const RenderJob& job;
  const Lab& lab;
  const nlohmann::json& values;  // the job's final uniform values
  glm::mat4 view, projection;
  float time;
  std::vector<std::string>& uniforms_read;  // value uniforms set (the blind-spot test's)
  int& generated;                           // textures generated
  double& textures_ms;
};

// A draw's assembled program as a worker last saw it, and the text of every file it was
// assembled from: when those read the same, assembling again (includes resolved, paths
// confined, lines split: a tenth of a worker's time per render) would give the same program.
struct CachedSources {
  ProgramSources sources;
  std::string program_key;  // the key of `programs`
  std::vector<std::pair<std::filesystem::path, std::string>> files;
};

struct Renderer::State {
  std::filesystem::path root, cache_dir, display_base;
  GLPlatform* platform = nullptr;
  std::map<std::string, Lab> labs;
  std::map<std::string, CompiledProgram> programs;   // key: assembled sources
  std::map<std::string, CachedSources> assembled;     // key: the draw's glue, defines and exercise files
  std::map<std::string, GpuMesh> meshes;             // key: lab/mesh
  std::map<std::string, GpuTexture> textures;        // key: lab/texture name
  GLuint fbo = 0, color = 0, depth = 0;
  int fbo_w = 0, fbo_h = 0;
  int textures_generated_total = 0;
  std::string driver;  // GL_RENDERER and GL_VERSION: part of a cached mip level's key

  const Lab& lab(const std::string& name) {
    auto it = labs.find(name);
    if (it == labs.end()) it = labs.emplace(name, load_lab(root / "labs" / name)).first;
    return it->second;
  }

  // The RGBA32F framebuffer at w x h (recreated when the size changes).
  void ensure_framebuffer(int w, int h);
  // The lab's mesh, generated or loaded and uploaded on first use.
  const GpuMesh& mesh(const Lab& lab, const std::string& name);
  // Generates or loads only the layers in `needed` (empty = all) that are not uploaded yet.
  GpuTexture& texture(const Lab& lab, const TextureSpec& spec, const std::vector<int>& needed, int& generated);
  // Assembles the program of one draw as shader objects: per stage the glue, and one object per
  // exercise file its #includes name (see shader_source.hpp for why they are separate).
  ProgramSources sources(const RenderJob& job, const Lab& lab, const DrawSpec& draw);
  // Sets every active uniform of `p` for draw `d` (draw_uniforms.cpp); samplers bind the lab's
  // textures, generated or uploaded on first use.
  void set_uniforms(const DrawSpec& d, const CompiledProgram& p, const DrawUniforms& u);
  // The draw's program, compiled and linked once per distinct source (compile_ms: time spent).
  const CompiledProgram& program(const RenderJob& job, const Lab& lab, const DrawSpec& draw, double& compile_ms);
};

}  // namespace shadelab
