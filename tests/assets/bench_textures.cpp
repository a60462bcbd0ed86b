// Generation time of each texture at the sizes the labs use (median of --runs runs), and of the
// cache path (cold write, warm read); then of the labs' meshes. Prints tables; asserts nothing
// about time.
#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <time.h>
#include <unistd.h>

#include "shadelab/assets.hpp"

using namespace shadelab;
namespace fs = std::filesystem;

namespace {

// Process CPU time, not wall time: the build machine is shared, and generation is single-threaded,
// so CPU time is the stable figure (wall time is printed for the generation column too).
double cpu_ms() {
  timespec now{};
  clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &now);
  return double(now.tv_sec) * 1e3 + double(now.tv_nsec) * 1e-6;
}

struct Timing {
  double cpu, wall;
};

template <class Fn>
Timing median_ms(int runs, Fn&& fn) {
  std::vector<double> cpu, wall;
  for (int r = 0; r < runs; ++r) {
    auto start = std::chrono::steady_clock::now();
    double cpu_start = cpu_ms();
    fn();
    cpu.push_back(cpu_ms() - cpu_start);
    wall.push_back(std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count());
  }
  std::sort(cpu.begin(), cpu.end());
  std::sort(wall.begin(), wall.end());
  return {cpu[cpu.size() / 2], wall[wall.size() / 2]};
}

}  // namespace

int main(int argc, char** argv) {
  int runs = 5;
  for (int a = 1; a + 1 < argc; ++a)
    if (std::strcmp(argv[a], "--runs") == 0) runs = std::max(1, std::atoi(argv[a + 1]));
  struct Case {
    const char* generator;
    int size;
    std::vector<int> layers;
    nlohmann::json params = nlohmann::json::object();
  };
  const Case cases[] = {
      {"bricks", 512, {}},        {"normal_from_height", 512, {}}, {"brick_albedo", 512, {}},
      {"label_decal", 512, {}},   {"label_decal", 1024, {}},       {"brushed_metal", 512, {}},      {"rust", 512, {}},
      {"blend_map", 512, {}},     {"pebble_albedo", 512, {}},      {"caustics", 256, {0}},
      {"caustics", 256, {0, 1}},  {"caustics", 256, {}},           {"checker", 256, {}},
      {"constant", 256, {}},
      {"water_height", 256, {}},  {"river_bed", 256, {}},
      {"relaxed_cone_map", 256, {}},
      // The parallax lab's cone map: 256 cones of the 512 height map.
      {"relaxed_cone_map", 256, {}, {{"source", {{"generator", "bricks"}, {"params", {{"level_low", 0.115}, {"level_high", 0.97}}}}},
                                     {"source_scale", 2}}},
  };
  fs::path cache = fs::temp_directory_path() / ("shadelab-assets-bench-" + std::to_string(::getpid()));
  std::printf("%-20s %5s %7s %14s %14s %14s %14s   (milliseconds, median of %d runs)\n", "generator", "size", "layers",
              "generate cpu", "generate wall", "cache cold cpu", "cache warm cpu", runs);
  for (const Case& c : cases) {
    TextureRequest request;
    request.generator = c.generator;
    request.size = c.size;
    request.layers = c.layers;
    request.params = c.params;
    Timing generate = median_ms(runs, [&] { generate_texture(request); });
    Timing cold = median_ms(runs, [&] {
      fs::remove_all(cache);
      cached_texture(request, cache);
    });
    Timing warm = median_ms(runs, [&] { cached_texture(request, cache); });
    std::string name = std::string(c.generator) + (c.params.contains("source_scale") ? " x2" : "");
    std::printf("%-20s %5d %7s %14.2f %14.2f %14.2f %14.2f\n", name.c_str(), c.size,
                c.layers.empty() ? "all" : std::to_string(c.layers.size()).c_str(), generate.cpu, generate.wall, cold.cpu,
                warm.cpu);
  }
  fs::remove_all(cache);
  // Meshes are generated on every load (not cached): the labs' own, at the labs' parameters.
  struct MeshCase {
    const char* generator;
    nlohmann::json params;
  };
  const MeshCase meshes[] = {
      {"can", {{"segments", 128}, {"rings", 64}}},
      {"ellipsoid", nlohmann::json::object()},
  };
  std::printf("\n%-20s %9s %9s %14s %14s   (milliseconds, median of %d runs)\n", "mesh generator", "vertices", "triangles",
              "generate cpu", "generate wall", runs);
  for (const MeshCase& m : meshes) {
    Mesh mesh;
    Timing generate = median_ms(runs, [&] { mesh = generate_mesh(m.generator, m.params); });
    std::printf("%-20s %9zu %9zu %14.2f %14.2f\n", m.generator, mesh.vertices.size(), mesh.indices.size() / 3, generate.cpu,
                generate.wall);
  }
  return 0;
}
