// Verdicts: a view's metrics against a check's thresholds, and a check's views summed into its
// status, points and message. Pure functions of images and numbers (no rendering), so they are
// unit-tested directly (tests/grade).
#pragma once
#include <map>
#include <string>
#include <vector>

#include "shadelab/image.hpp"
#include "shadelab/lab.hpp"
#include "shadelab/messages.hpp"
#include "shadelab/render.hpp"
#include "shadelab/results.hpp"

namespace shadelab {

// One view's verdict: its status, the first broken threshold ("SSIM 0.71 < 0.98") and every
// metric computed (name -> value, the metric registry's names).
struct Evaluation {
  Status status = Status::pass;
  std::string reason;
  std::map<std::string, double> metrics;
};

// Compares `submission` with `reference` as `check` says (compare = "image": sRGB 8-bit RGB
// metrics; "values": the raw floats), then against check.require (fail) and check.expect (warn).
// NaN/Inf in the submission above require.nan_max fail first. `want_flip` computes FLIP even
// when no threshold needs it; `heatmap`, when given, receives the error map to show.
// `lang`: the language of the reason (shadelab/messages.hpp).
Evaluation evaluate(const CheckSpec& check, const Image& reference, const Image& submission, bool want_flip = false,
                    Image* heatmap = nullptr, Lang lang = Lang::en);

// The first threshold of `thresholds` that `metrics` breaks, as "LABEL value < limit" (the label
// in `lang`); "" when all hold.
std::string broken_threshold(const Thresholds& thresholds, const std::map<std::string, double>& metrics,
                             Lang lang = Lang::en);

// The verdict of a render that gave no image: timeout, crash, otherwise fail.
Status status_of(RenderOutcome outcome);

// A check's status, points and message from its views: the worst status; points = the share of
// views that pass or warn; the message names how many views fail and the first failing view (the
// first warning view when the check only warns). What else a failing check's message discloses
// (the known mistake it looks like, the hint) is the lab's `hints` (shadelab/diagnose.hpp).
struct CheckVerdict {
  Status status = Status::pass;
  double points = 0;
  std::string message;
};
CheckVerdict summarize(const CheckSpec& check, const std::vector<ViewResult>& views, Lang lang);

}  // namespace shadelab
