// The report's view of `shadelab stress` results ("shadelab.stress/1"): per document (a lab),
// one VTK plot per swept input (the error against double precision and the largest |value| of
// each stress, the NaN/Inf count where there is any), what breaks where (each stress's `explain`
// and its first breakdown), and a table of every value, on the index page.
#pragma once
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "pages.hpp"
#include "plots.hpp"

namespace shadelab::report {

// The plots of each document, planned on `plots` (drawn with the report's other plots).
std::vector<std::vector<PlotRef>> plan_stress_plots(const std::vector<nlohmann::json>& docs, PlotSet& plots);

// The index page's sections, one per document ("stress-<lab>").
std::string stress_sections_html(const std::vector<nlohmann::json>& docs,
                                 const std::vector<std::vector<PlotRef>>& plots);

// The plot specs of one document (exposed for the report's tests).
std::vector<nlohmann::json> stress_plot_specs(const nlohmann::json& doc);

}  // namespace shadelab::report
