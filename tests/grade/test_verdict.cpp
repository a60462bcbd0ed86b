// evaluate and summarize on hand-made images and views: which metrics are computed, the first
// broken threshold (fail before warn, NaN before all), and a check's points and message.
#include <fmt/format.h>

#include <cmath>

#include "../common/expect.hpp"
#include "shadelab/verdict.hpp"

using namespace shadelab;
using shadelab::test::failures;

namespace {

Image solid(float v, int size = 16) {
  Image img(size, size, 4, v);
  for (std::size_t i = 3; i < img.pixels.size(); i += 4) img.pixels[i] = 1.0f;
  return img;
}

ViewResult view(const char* name, Status s, const char* message) {
  ViewResult v;
  v.name = name;
  v.status = s;
  v.message = message;
  return v;
}

}  // namespace

int main() {
  const Image ref = solid(0.5f);

  // Raw values: rmse over RGBA, alpha equal: sqrt(3/4 * 0.1^2) = 0.0866.
  CheckSpec values;
  values.compare = "values";
  values.require.limits["rmse"] = 0.1;
  values.expect.limits["rmse"] = 0.05;
  Evaluation w = evaluate(values, ref, solid(0.6f));
  EXPECT(std::abs(w.metrics.at("rmse") - std::sqrt(0.75 * 0.01)) < 1e-6, "rmse {}", w.metrics.at("rmse"));
  EXPECT(std::abs(w.metrics.at("max_abs") - 0.1) < 1e-6 && w.metrics.at("over_tolerance") == 1.0, "max_abs / share");
  EXPECT(!w.metrics.count("ssim") && !w.metrics.count("flip_mean"), "no display metric on raw values");
  EXPECT(w.status == Status::warn && w.reason == "RMSE 0.0866 > 0.05", "{} '{}'", to_string(w.status), w.reason);
  values.require.limits["rmse"] = 0.08;
  Evaluation f = evaluate(values, ref, solid(0.6f));
  EXPECT(f.status == Status::fail && f.reason == "RMSE 0.0866 > 0.08", "require fails first: '{}'", f.reason);

  // Equal images: everything passes, PSNR is +inf, SSIM 1.
  CheckSpec image;
  image.require.limits["ssim"] = 0.99;
  image.require.limits["psnr"] = 40;
  Evaluation same = evaluate(image, ref, ref);
  EXPECT(same.status == Status::pass && same.reason.empty(), "{}", same.reason);
  EXPECT(std::isinf(same.metrics.at("psnr")) && same.metrics.at("ssim") == 1.0 && same.metrics.at("rmse") == 0.0,
         "psnr {} ssim {}", same.metrics.at("psnr"), same.metrics.at("ssim"));
  EXPECT(!same.metrics.count("flip_mean") && !same.metrics.count("neighbourhood_failure"), "nothing unasked");

  // sRGB 8-bit: 0.5 and 0.6 linear are 188 and 203 of 255: rmse 15/255 on RGB.
  Evaluation grey = evaluate(image, ref, solid(0.6f));
  EXPECT(std::abs(grey.metrics.at("rmse") - 15.0 / 255.0) < 1e-6, "rmse {}", grey.metrics.at("rmse") * 255);
  EXPECT(grey.status == Status::fail && grey.reason.rfind("PSNR 24.61 < 40", 0) == 0, "'{}'", grey.reason);

  // Thresholds and the heat map ask for FLIP and the neighbourhood compare.
  image.expect.limits["flip_mean"] = 0.5;
  image.require.limits["neighbourhood_failure"] = 0.5;
  Image heat;
  Evaluation more = evaluate(image, ref, solid(0.6f), false, &heat);
  EXPECT(more.metrics.count("flip_mean") && more.metrics.at("flip_mean") > 0 && more.metrics.at("flip_mean") < 0.5,
         "flip {}", more.metrics.count("flip_mean") ? more.metrics.at("flip_mean") : -1);
  EXPECT(more.metrics.at("neighbourhood_failure") == 1.0, "every pixel off by 15/255 > 8/255");
  EXPECT(more.status == Status::fail && more.reason == "PSNR 24.61 < 40", "'{}'", more.reason);
  EXPECT(heat.width == 16 && heat.channels == 3, "heat map {}x{}x{}", heat.width, heat.height, heat.channels);

  // NaN fails before any threshold and says where it comes from.
  Image nan = ref;
  nan.pixels[0] = std::nanf("");
  nan.pixels[5] = INFINITY;
  Evaluation n = evaluate(image, ref, nan);
  EXPECT(n.status == Status::fail && n.reason.rfind("1 NaN and 1 Inf values", 0) == 0, "'{}'", n.reason);
  EXPECT(n.metrics.at("nan") == 1 && n.metrics.at("inf") == 1, "counts");
  image.require.nan_max = 2;
  EXPECT(evaluate(image, ref, nan).reason.find("NaN") == std::string::npos, "nan_max = 2 allows two");

  // A check: the worst status, points = share passing, the first FAILING view named (the bug was
  // quoting view b, which only warned, against its warning threshold); the hint is added by the
  // check grader as the lab's `hints` says, not here.
  CheckSpec check;
  check.points = 3;
  check.hint = "Normalise the normal.";
  CheckVerdict mixed = summarize(check, {view("a", Status::pass, ""), view("b", Status::warn, "SSIM 0.991 < 0.995"),
                                         view("c", Status::fail, "SSIM 0.5 < 0.98")}, Lang::en);
  EXPECT(mixed.status == Status::fail && std::abs(mixed.points - 2.0) < 1e-12, "{} {}", to_string(mixed.status),
         mixed.points);
  EXPECT(mixed.message == "1/3 views fail — c: SSIM 0.5 < 0.98", "'{}'", mixed.message);
  CheckVerdict warn = summarize(check, {view("a", Status::pass, ""), view("b", Status::warn, "close")}, Lang::en);
  EXPECT(warn.status == Status::warn && warn.points == 3 && warn.message == "passes, close to the limit (b: close)",
         "'{}'", warn.message);
  CheckVerdict hung =
      summarize(check, {view("a", Status::timeout, "timed out"), view("b", Status::timeout, "not rendered")}, Lang::en);
  EXPECT(hung.status == Status::timeout && hung.points == 0 && hung.message == "2/2 views fail — a: timed out",
         "no hint on a timeout: '{}'", hung.message);
  // The same verdict in French: the catalogue's wording, the view's own reason kept.
  CheckVerdict mixed_fr = summarize(check, {view("a", Status::pass, ""), view("c", Status::fail, "SSIM 0.5 < 0.98")},
                                    Lang::fr);
  EXPECT(mixed_fr.message == "1/2 vues échouent — c: SSIM 0.5 < 0.98", "'{}'", mixed_fr.message);
  CheckVerdict pass = summarize(check, {view("a", Status::pass, "")}, Lang::en);
  EXPECT(pass.status == Status::pass && pass.points == 3 && pass.message.empty(), "'{}'", pass.message);

  // The status scale.
  EXPECT(worse(Status::warn, Status::crash) == Status::crash && worse(Status::skip, Status::warn) == Status::warn,
         "worse");
  EXPECT(status_from_string("timeout") == Status::timeout && std::string(to_string(Status::skip)) == "skip", "names");

  if (!failures) fmt::print("all verdict checks passed\n");
  return failures ? 1 : 0;
}
