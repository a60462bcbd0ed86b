// `shadelab compare A B`: every image metric between a reference and a test image.
#include <fmt/format.h>

#include <cmath>
#include <iostream>
#include <memory>
#include <nlohmann/json.hpp>
#include <string>

#include "shadelab/error.hpp"
#include "shadelab/image.hpp"
#include "shadelab/metrics.hpp"
#include "options.hpp"
#include "verbs.hpp"

namespace shadelab::cli {
namespace {

struct CompareOptions {
  std::string reference_path;
  std::string test_path;
  std::string heatmap_path;
  bool json = false;
  double tolerance = 2.0 / 255.0;
};

// The LDR metrics compare RGB: drop alpha, and spread a grey image over R, G and B.
Image as_rgb(const Image& image) {
  if (image.channels >= 3) return take_channels(image, 3);
  Image rgb(image.width, image.height, 3);
  const std::size_t pixel_count = std::size_t(image.width) * image.height;
  for (std::size_t p = 0; p < pixel_count; ++p)
    for (int c = 0; c < 3; ++c) rgb.pixels[p * 3 + c] = image.pixels[p * image.channels];
  return rgb;
}

// JSON has no infinity; identical images get a large finite PSNR instead.
double json_psnr(double psnr) { return std::isfinite(psnr) ? psnr : 999.0; }

int run_compare(const CompareOptions& options) {
  check_outputs({{"--heatmap", options.heatmap_path}}, {options.reference_path, options.test_path});
  const Image reference = as_rgb(read_image(options.reference_path));
  const Image test = as_rgb(read_image(options.test_path));
  if (reference.width != test.width || reference.height != test.height)
    throw InputError(fmt::format("test image is {}x{} but the reference {} is {}x{}; compare images of "
                                 "the same size",
                                 test.width, test.height, options.reference_path, reference.width,
                                 reference.height),
                     options.test_path);

  const DifferenceStats stats = difference_stats(reference, test, options.tolerance);
  const double neighbourhood = neighbourhood_failure(reference, test);
  const bool ssim_defined = reference.width >= 11 && reference.height >= 11;
  const double ssim_value = ssim_defined ? ssim(reference, test) : std::nan("");
  const FlipResult flip_result = flip(reference, test);

  if (!options.heatmap_path.empty()) write_image(options.heatmap_path, apply_magma(flip_result.error_map));

  if (options.json) {
    nlohmann::json out = {
        {"reference", options.reference_path},
        {"test", options.test_path},
        {"width", reference.width},
        {"height", reference.height},
        {"tolerance", options.tolerance},
        {"rmse", stats.rmse},
        {"psnr", json_psnr(stats.psnr)},
        {"ssim", ssim_defined ? nlohmann::json(ssim_value) : nlohmann::json(nullptr)},
        {"max_abs", stats.max_abs},
        {"over_tolerance", stats.over_tolerance},
        {"nan", stats.nan_count},
        {"inf", stats.inf_count},
        {"neighbourhood_failure", neighbourhood},
        {"flip_mean", flip_result.mean},
        {"flip_median", flip_result.weighted_median},
        {"flip_q1", flip_result.first_quartile},
        {"flip_q3", flip_result.third_quartile},
        {"flip_min", flip_result.min},
        {"flip_max", flip_result.max},
    };
    if (!options.heatmap_path.empty()) out["heatmap"] = options.heatmap_path;
    std::cout << out.dump(2) << "\n";
    return int(ExitCode::ok);
  }

  const std::string psnr_text = std::isfinite(stats.psnr) ? fmt::format("{:.4f} dB", stats.psnr)
                                                          : std::string("inf (identical)");
  std::cout << fmt::format("reference  {}\ntest       {}\nsize       {}x{} (RGB, values/255)\n\n",
                           options.reference_path, options.test_path, reference.width, reference.height);
  auto row = [](const std::string& name, const std::string& value, const std::string& note) {
    std::cout << fmt::format("  {:<22} {:>19}  {}\n", name, value, note);
  };
  row("rmse", fmt::format("{:.6f}", stats.rmse), "");
  row("psnr", psnr_text, "data range 1");
  row("ssim", ssim_defined ? fmt::format("{:.6f}", ssim_value) : "n/a", "Gaussian 11x11, sigma 1.5");
  row("max_abs", fmt::format("{:.6f}", stats.max_abs), "largest channel difference");
  row("over_tolerance", fmt::format("{:.4f}%", 100.0 * stats.over_tolerance),
      fmt::format("pixels with a channel off by more than {:.5f}", options.tolerance));
  row("nan", fmt::format("{}", stats.nan_count), "values in the test image");
  row("inf", fmt::format("{}", stats.inf_count), "values in the test image");
  row("neighbourhood_failure", fmt::format("{:.4f}%", 100.0 * neighbourhood),
      "pixels with no match within 1 px (8/255)");
  row("flip_mean", fmt::format("{:.6f}", flip_result.mean), "LDR-FLIP, 67.02 ppd");
  row("flip_median", fmt::format("{:.6f}", flip_result.weighted_median), "weighted");
  row("flip_quartiles", fmt::format("{:.6f} / {:.6f}", flip_result.first_quartile, flip_result.third_quartile),
      "weighted, 1st / 3rd");
  row("flip_min / max", fmt::format("{:.6f} / {:.6f}", flip_result.min, flip_result.max), "");
  if (!options.heatmap_path.empty()) std::cout << "\nFLIP heat map (magma) written to " << options.heatmap_path << "\n";
  return int(ExitCode::ok);
}

}  // namespace

void add_compare_verb(CLI::App& app, int& exit_code) {
  auto options = std::make_shared<CompareOptions>();
  CLI::App* verb = app.add_subcommand("compare", "Compare two images: RMSE, PSNR, SSIM, FLIP and more");
  verb->add_option("reference", options->reference_path, "Reference image (PNG, EXR, ...)")->required();
  verb->add_option("test", options->test_path, "Test image, same size as the reference")->required();
  verb->add_option("--heatmap", options->heatmap_path, "Write the FLIP error map (magma) to this PNG");
  verb->add_flag("--json", options->json, "Print one JSON object instead of a table");
  verb->add_option("--tolerance", options->tolerance, "Per-channel tolerance for over_tolerance (default 2/255)")
      ->check(CLI::NonNegativeNumber);
  verb->callback([options, &exit_code] { exit_code = run_compare(*options); });
}

}  // namespace shadelab::cli
