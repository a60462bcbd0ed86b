// The metrics by name: one table drives lab.toml's thresholds (NAME_min / NAME_max), the
// verdicts and their messages, sweeps (`metric = NAME`), `compare` (its --json keys, its table
// and --fail/--warn) and the report's metric tables. A new metric is one row of this table
// (metrics/registry.cpp) and, when it is new mathematics, its function in metrics.hpp.
#pragma once
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "shadelab/image.hpp"
#include "shadelab/metrics.hpp"

namespace shadelab {

// Two images compared, and what several metrics share computed at most once (the difference
// statistics, FLIP). Both images must have the same size and channels.
class MetricInputs {
public:
  // `tolerance`: per channel, for over_tolerance; `match_tolerance`: the neighbourhood compare's.
  MetricInputs(const Image& reference, const Image& test, double tolerance = 2.0 / 255.0,
               double match_tolerance = 8.0 / 255.0);
  const Image& reference() const { return reference_; }
  const Image& test() const { return test_; }
  double tolerance() const { return tolerance_; }
  double match_tolerance() const { return match_tolerance_; }
  const DifferenceStats& difference();
  const FlipResult& flip();
  bool has_flip() const { return flip_.has_value(); }

private:
  const Image& reference_;
  const Image& test_;
  double tolerance_, match_tolerance_;
  std::optional<DifferenceStats> difference_;
  std::optional<FlipResult> flip_;
};

enum class Better { higher, lower };
// When a check computes it: every view, only when a threshold of the check names it (costly),
// or never (compare shows it).
enum class MetricUse { always, when_thresholded, compare_only };
// How it is printed: a plain value, a share (compare: a percentage), a count, decibels.
enum class MetricKind { value, share, count, decibel };

struct MetricSpec {
  std::string_view name;         // JSON key, sweep `metric`, compare's METRIC
  std::string_view threshold;    // lab.toml key prefix: THRESHOLD_min (higher is better) or _max; "" = none
  std::string_view label;        // verdict messages: "SSIM 0.71 < 0.98"
  std::string_view label_fr;     // the same in French (--lang fr)
  std::string_view table_label;  // the report's metric table
  std::string_view column;       // the report's per-view table heading; "" = not a column
  std::string_view note;         // compare's table: what it measures
  Better better;
  MetricUse use;
  MetricKind kind;
  bool display;  // measured on sRGB 8-bit images: image checks only (not compare = "values")
  bool raw;      // measured on the raw floats even in an image check (the NaN/Inf counts)
  bool heatmap;  // computing it yields the heat map shown (FLIP): computed whenever images are written
  double (*compute)(MetricInputs&);

  // The lab.toml / compare key of its threshold: "ssim_min", "rmse_max", "neighbourhood_max".
  std::string threshold_key() const;
};

// Every metric, in the order verdicts test thresholds (the first broken one is the message).
const std::vector<MetricSpec>& metric_registry();
// The metric named `name` (its name, or its threshold prefix: "neighbourhood"); null when none.
const MetricSpec* find_metric(std::string_view name);
// "ssim_min, psnr_min, ...": the threshold keys lab.toml takes, for messages.
std::string threshold_keys();
// "rmse, psnr, ...": the names of the metrics `pick` accepts, for messages.
std::string metric_names(bool (*pick)(const MetricSpec&) = nullptr);

}  // namespace shadelab
