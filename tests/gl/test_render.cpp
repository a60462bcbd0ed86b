// The renderer: deterministic (the same frame twice is bit-identical), RGBA32F keeps NaN,
// textures the program does not sample are never generated, bad uniforms name the glue file.
#include <fmt/format.h>

#include <cmath>
#include <cstring>
#include <filesystem>

#include "../common/expect.hpp"
#include "shadelab/error.hpp"
#include "shadelab/metrics.hpp"
#include "shadelab/render.hpp"
#include "shadelab/renderer.hpp"
#include "shadelab/views.hpp"

namespace fs = std::filesystem;
using namespace shadelab;
using shadelab::test::failures;


int main(int argc, char** argv) {
  if (argc < 3) {
    fmt::print("usage: test_render FIXTURES CACHE [BACKEND]\n");
    return 2;
  }
  fs::path fixtures = argv[1], cache = argv[2];
  std::unique_ptr<GLPlatform> platform = create_offscreen_platform(argc > 3 ? argv[3] : "osmesa");
  fmt::print("{}\n", platform->description());
  fs::path root = fixtures / "root";
  Lab lab = load_lab(root / "labs" / "tiny");
  fs::remove_all(cache / "textures" / "mips");  // the first renderer makes the mip levels, the second loads them
  Renderer renderer(*platform, root, cache, fs::current_path());
  const ViewInstance side = view_instance(lab, "side");
  auto job_for = [&](const fs::path& submission) {
    return make_render_job(lab, root / "reference" / "tiny", submission / "tiny", "main", {}, side, "all", {}, {64, 48});
  };

  // Bit-identical twice, and identical to a fresh renderer (no state leaks between renders).
  RenderResult a = renderer.render(job_for(root / "reference"));
  RenderResult b = renderer.render(job_for(root / "reference"));
  EXPECT(a.outcome == RenderOutcome::ok, "{}", a.message);
  EXPECT(a.image.width == 64 && a.image.height == 48 && a.image.channels == 4, "size {}x{}", a.image.width, a.image.height);
  EXPECT(a.image.pixels.size() == b.image.pixels.size() &&
             std::memcmp(a.image.pixels.data(), b.image.pixels.data(), a.image.pixels.size() * sizeof(float)) == 0,
         "two renders differ");
  EXPECT(a.stats["textures_generated"].get<int>() == 1, "the checker is generated once: {}", a.stats.dump());
  EXPECT(b.stats["textures_generated"].get<int>() == 0, "and reused: {}", b.stats.dump());
  // The reference tints the checker by (1, .5, .25): blue is a quarter of red wherever lit.
  double red = 0, blue = 0;
  for (int y = 0; y < 48; ++y)
    for (int x = 0; x < 64; ++x) red += a.image.at(x, y, 0), blue += a.image.at(x, y, 2);
  EXPECT(red > 10 && std::abs(blue / red - 0.25) < 1e-3, "tint ratio {}", blue / red);

  // A second worker uploads the mip levels the first one cached (read back after glGenerateMipmap):
  // the same texels, so the same frame (the quad is minified here: levels above 0 are sampled).
  std::size_t mip_files = 0;
  for (auto& f : fs::directory_iterator(cache / "textures" / "mips")) mip_files += f.path().extension() == ".mip";
  EXPECT(mip_files == 1, "the checker's mip levels are cached once: {} files", mip_files);
  {
    Renderer second(*platform, root, cache, fs::current_path());
    RenderResult c = second.render(job_for(root / "reference"));
    EXPECT(c.outcome == RenderOutcome::ok && c.image.pixels.size() == a.image.pixels.size() &&
               std::memcmp(a.image.pixels.data(), c.image.pixels.data(), a.image.pixels.size() * sizeof(float)) == 0,
           "a render with the cached mip levels differs from the one that made them");
  }

  // The template samples no texture: nothing is generated for it.
  Renderer fresh(*platform, root, cache / "fresh", fs::current_path());
  RenderResult t = fresh.render(job_for(root / "student"));
  EXPECT(t.outcome == RenderOutcome::ok && t.stats["textures_generated"].get<int>() == 0, "{}", t.stats.dump());

  // NaN survives the float target and is counted.
  RenderResult n = renderer.render(job_for(fixtures / "submissions" / "nan_output"));
  DifferenceStats d = difference_stats(a.image, n.image);
  EXPECT(n.outcome == RenderOutcome::ok && d.nan_count > 100, "NaN count {}", d.nan_count);

  // A compile error is a value with a location, not an exception.
  RenderResult s = renderer.render(job_for(fixtures / "submissions" / "syntax_error"));
  EXPECT(s.outcome == RenderOutcome::compile_error && !s.diagnostics.empty() && s.diagnostics[0].line == 4,
         "{}", s.message);

  // A uniform value of the wrong type names the uniform and lab.toml.
  RenderJob wrong = job_for(root / "reference");
  wrong.uniforms["tint"] = 3.0;
  try {
    renderer.render(wrong);
    EXPECT(false, "a float for a vec3 uniform was accepted");
  } catch (const InputError& e) {
    EXPECT(std::string(e.located()).find("'tint'") != std::string::npos, "{}", e.located());
  }

  if (!failures) fmt::print("all render checks passed\n");
  return failures ? 1 : 0;
}
