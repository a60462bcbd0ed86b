// Times each metric on the shared 512x512 FLIP pair: median and fastest of 9 runs, wall and
// process CPU time (CPU time sums all threads; on a machine shared with other jobs the fastest
// wall time and the CPU time show the work that the median wall time hides). Where scikit-image
// is installed, times its SSIM on the same pair in the same run and prints the ratio.
// Usage: metrics_timing [DATA_DIR [PYTHON]]
#include <malloc.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <ctime>
#include <filesystem>
#include <fstream>
#include <functional>
#include <string>
#include <vector>

#include "shadelab/image.hpp"
#include "shadelab/metrics.hpp"
#include "shadelab/thread_pool.hpp"

namespace {

constexpr int kRuns = 9;

struct Timing {
  double median_ms, fastest_ms, cpu_ms;
};

double cpu_ms() {
  timespec t{};
  clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &t);
  return t.tv_sec * 1e3 + t.tv_nsec / 1e6;
}

Timing time_runs(const std::function<void()>& body) {
  std::vector<double> wall, cpu;
  for (int run = 0; run < kRuns; ++run) {
    const auto start = std::chrono::steady_clock::now();
    const double cpu_start = cpu_ms();
    body();
    cpu.push_back(cpu_ms() - cpu_start);
    wall.push_back(std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count());
  }
  std::sort(wall.begin(), wall.end());
  std::sort(cpu.begin(), cpu.end());
  return {wall[kRuns / 2], wall[0], cpu[kRuns / 2]};
}

void write_f64(const std::filesystem::path& path, const shadelab::Image& image) {
  std::vector<double> values(image.pixels.begin(), image.pixels.end());
  std::ofstream out(path, std::ios::binary);
  out.write(reinterpret_cast<const char*>(values.data()), std::streamsize(values.size() * sizeof(double)));
}

// scikit-image's SSIM timed by skimage_ssim_timing.py; false when python or skimage is missing.
bool time_skimage(const std::string& python, const shadelab::Image& reference, const shadelab::Image& test,
                  double& median_ms, double& fastest_ms, double& value) {
  const std::filesystem::path dir =
      std::filesystem::temp_directory_path() / ("shadelab_metrics_timing_" + std::to_string(getpid()));
  std::filesystem::create_directories(dir);
  write_f64(dir / "reference.f64", reference);
  write_f64(dir / "test.f64", test);
  const std::string command = "'" + python + "' '" SHADELAB_SKIMAGE_TIMING_SCRIPT "' " +
                              std::to_string(reference.width) + "," + std::to_string(reference.height) + "," +
                              std::to_string(reference.channels) + "," + (dir / "reference.f64").string() + "," +
                              (dir / "test.f64").string() + " " + std::to_string(kRuns) + " 2>/dev/null";
  bool ok = false;
  if (FILE* pipe = popen(command.c_str(), "r")) {
    ok = std::fscanf(pipe, "%lf %lf %lf", &median_ms, &fastest_ms, &value) == 3;
    ok = pclose(pipe) == 0 && ok;
  }
  std::filesystem::remove_all(dir);
  return ok;
}

}  // namespace

int main(int argc, char** argv) {
  // As shadelab's main does (cli/main.cpp): freed images are kept for reuse, not unmapped, so a
  // run times the metric and not the page faults of a fresh buffer.
  mallopt(M_MMAP_THRESHOLD, 32 << 20);
  mallopt(M_TRIM_THRESHOLD, 128 << 20);
  const std::filesystem::path dir = argc > 1 ? argv[1] : SHADELAB_SOURCE_DIR "/../shared/data/flip";
  const std::string python = argc > 2 ? argv[2] : SHADELAB_TIMING_PYTHON;
  using namespace shadelab;
  const Image reference = take_channels(read_image(dir / "reference_512.png"), 3);
  const Image test = take_channels(read_image(dir / "test_512.png"), 3);
  Image reference_rgba(reference.width, reference.height, 4, 1.0f);  // as a render: RGBA in, RGB out
  for (std::size_t p = 0; p < std::size_t(reference.width) * reference.height; ++p)
    for (int c = 0; c < 3; ++c) reference_rgba.pixels[p * 4 + c] = reference.pixels[p * 3 + c];
  const double megapixels = double(reference.width) * reference.height / 1e6;

  volatile double sink = 0;
  struct Row {
    const char* name;
    std::function<void()> body;
  };
  const std::vector<Row> rows = {
      {"flip", [&] { sink = flip(reference, test).mean; }},
      {"ssim", [&] { sink = ssim(reference, test); }},
      {"ssim_map", [&] { sink = ssim_map(reference, test).pixels[0]; }},
      {"difference_stats", [&] { sink = difference_stats(reference, test).rmse; }},
      {"neighbourhood_failure", [&] { sink = neighbourhood_failure(reference, test); }},
      {"encode_srgb8", [&] { sink = encode_srgb8(reference).pixels[0]; }},
      {"display_srgb8 (RGBA)", [&] { sink = display_srgb8(reference_rgba).pixels[0]; }},
  };
  std::printf("%dx%d pair, %d runs, %u threads; Mpixel/s from the median and the fastest wall time, and per\n"
              "CPU-second (all threads)\n%-22s %9s %9s %9s %9s %9s %11s\n",
              reference.width, reference.height, kRuns, pool_threads(), "metric", "median ms", "best ms",
              "Mpx/s", "best Mpx/s", "cpu ms", "Mpx/cpu-s");
  double ssim_median_ms = 0, ssim_fastest_ms = 0;
  for (const Row& row : rows) {
    const Timing t = time_runs(row.body);
    if (std::string(row.name) == "ssim") ssim_median_ms = t.median_ms, ssim_fastest_ms = t.fastest_ms;
    std::printf("%-22s %9.2f %9.2f %9.1f %9.1f %9.2f %11.1f\n", row.name, t.median_ms, t.fastest_ms,
                megapixels / (t.median_ms / 1000.0), megapixels / (t.fastest_ms / 1000.0), t.cpu_ms,
                megapixels / (t.cpu_ms / 1000.0));
  }
  double sk_median = 0, sk_fastest = 0, sk_value = 0;
  if (time_skimage(python, reference, test, sk_median, sk_fastest, sk_value))
    std::printf("scikit-image structural_similarity (same run, one thread): median %.2f ms, best %.2f ms, value "
                "%.6f (ours %.6f); ours is %.1fx faster (median), %.1fx (best)\n",
                sk_median, sk_fastest, sk_value, double(ssim(reference, test)), sk_median / ssim_median_ms,
                sk_fastest / ssim_fastest_ms);
  else
    std::printf("scikit-image not found with '%s': no SSIM ratio\n", python.c_str());
  std::printf("NVIDIA's FLIP tool is not packaged for Debian: no FLIP ratio\n");
  return 0;
}
