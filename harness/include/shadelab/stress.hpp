// stress: numerical stability of the exercises over the extreme inputs a lab declares in
// [[stress]] (study module). A stress program writes the exercise's float result in (r, g) and
// the same formula in double precision in (b, a); each input value is one render.
#pragma once
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "shadelab/lab.hpp"
#include "shadelab/study.hpp"

namespace shadelab {

// One render of a stress sweep: what came out at one input value.
struct StressPoint {
  double value = 0;
  std::string outcome = "ok", message;  // a submission's render can fail
  long nan_count = 0, inf_count = 0;    // in the float result (r, g)
  double max_error = 0;                 // max |float - double| over the finite pixels
  double max_abs = 0;                   // max |float result|
  std::string breakdown;                // why this value breaks down ("" = it holds)
};

struct StressInputResult {
  std::string label, kind, name;
  std::vector<StressPoint> points;
  std::optional<double> first_breakdown;  // the first value (in lab.toml order) that breaks down
};

struct StressResult {
  std::string name, title, exercise, source = "reference", explain;
  double bound = 0;
  std::optional<double> finite_max;
  std::vector<StressInputResult> inputs;
};

// The float and double results of one stress render compared: NaN/Inf, error, magnitude.
StressPoint measure_stress(const Image& linear, const StressSpec& stress);

// Every input of `stress` swept on the reference's exercise (through `reference`'s cache), or
// with `submission_dir` on the submission's file for the exercise (on `submission_worker`).
StressResult run_stress(ReferenceRenders& reference, const StressSpec& stress,
                        const std::filesystem::path& submission_dir = {}, RenderWorker* submission_worker = nullptr);

// "shadelab.stress/1": {schema, lab, submission, run, stresses: [...]}.
nlohmann::json stress_to_json(const std::string& lab, const std::vector<StressResult>& results,
                              const nlohmann::json& run, const std::string& submission = {});
// The table `shadelab stress` prints for one stress.
std::string stress_table(const StressResult& result);

}  // namespace shadelab
