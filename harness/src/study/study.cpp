// Showcases and sweeps: reference renders along a progression or an axis.
#include <fmt/format.h>

#include "shadelab/error.hpp"
#include "shadelab/image.hpp"
#include "shadelab/messages.hpp"
#include "shadelab/metric_registry.hpp"
#include "shadelab/study.hpp"
#include "shadelab/util.hpp"

namespace shadelab {
namespace fs = std::filesystem;

namespace {

RenderResult step_render(ReferenceRenders& reference, const std::string& program, const RenderStep& step,
                         ViewInstance view) {
  for (auto& [k, x] : step.params.items()) view.uniforms[k] = x;
  const Lab& lab = reference.lab();
  return reference.render_or_throw(reference.job(program, step.defines, view, step.variants, lab.resolution),
                                   fmt::format("lab {} showcase/sweep step '{}'", lab.name, step.label));
}

}  // namespace

ShowcaseResult run_showcase(ReferenceRenders& reference, const ShowcaseSpec& s, const fs::path& image_dir) {
  const Lab& lab = reference.lab();
  ShowcaseResult out{s.name, s.title, s.view, {}};
  ViewInstance view = view_instance(lab, s.view);
  for (std::size_t i = 0; i < s.steps.size(); ++i) {
    RenderResult r = step_render(reference, s.program, s.steps[i], view);
    fs::path rel = fs::path(file_slug(lab.name)) / "showcase" / fmt::format("{}_{}.png", file_slug(s.name), i);
    if (!image_dir.empty() && !r.image.empty()) write_image(image_dir / rel, display_srgb8(r.image));
    out.steps.push_back({s.steps[i].label, image_dir.empty() ? "" : rel.string()});
  }
  return out;
}

ViewInstance sweep_view(const Lab& lab, const SweepSpec& s, double value) {
  ViewInstance view = view_instance(lab, s.view, s.params);
  if (s.axis == "polar_deg")
    return tilted(view, lab.random_views ? lab.random_views->axis : glm::vec3(0, 0, 1), float(value));
  view.uniforms[s.axis] = value;
  return view;
}

Image sweep_image(const SweepSpec& s, const Image& linear) {
  // Display metrics on sRGB images; `values` compares the raw floats (e.g. an offset > 1).
  return take_channels(s.compare == "values" ? linear : encode_srgb8(linear), 3);
}

double sweep_metric(const SweepSpec& s, const Image& truth, const Image& image) {
  const MetricSpec* metric = find_metric(s.metric);  // lab.toml's reader checked the name
  if (!metric) throw InputError(fmt::format("sweep {}: no metric '{}' ({})", s.name, s.metric, metric_names()));
  MetricInputs inputs(truth, image);
  return metric->compute(inputs);
}

SweepResult run_sweep(ReferenceRenders& reference, const SweepSpec& s) {
  const Lab& lab = reference.lab();
  std::vector<std::vector<double>> ys(s.series.size());
  for (double value : s.values) {
    ViewInstance view = sweep_view(lab, s, value);
    Image truth = sweep_image(s, step_render(reference, s.program, s.truth, view).image);
    for (std::size_t k = 0; k < s.series.size(); ++k)
      ys[k].push_back(
          sweep_metric(s, truth, sweep_image(s, step_render(reference, s.program, s.series[k], view).image)));
  }
  SweepResult out;
  out.name = s.name;
  out.title = s.title;
  out.x_label = s.axis == "polar_deg" ? tr(lab.lang, Msg::sweep_axis_view_angle) : s.axis;
  out.y_label = !s.y_label.empty() ? s.y_label
                                   : tr(lab.lang, Msg::sweep_metric_against, s.metric,
                                        s.truth.label.empty() ? tr(lab.lang, Msg::sweep_ground_truth) : s.truth.label);
  for (std::size_t k = 0; k < s.series.size(); ++k) out.series.push_back({s.series[k].label, s.values, ys[k]});
  return out;
}

}  // namespace shadelab
