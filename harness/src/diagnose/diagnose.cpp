// Known mistakes matched against a failing submission, and the message that names them.
#include "shadelab/diagnose.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>

namespace shadelab {

const char* to_string(HintLevel level) {
  switch (level) {
    case HintLevel::none: return "none";
    case HintLevel::diagnosis: return "diagnosis";
    case HintLevel::full: return "full";
  }
  return "?";
}

std::optional<HintLevel> parse_hint_level(const std::string& text) {
  for (HintLevel l : {HintLevel::none, HintLevel::diagnosis, HintLevel::full})
    if (text == to_string(l)) return l;
  return std::nullopt;
}

std::vector<const MistakeSpec*> diagnosis_candidates(const Lab& lab, const CheckSpec& check,
                                                     const std::vector<std::string>& files_called) {
  std::vector<const MistakeSpec*> out;
  for (const MistakeSpec& m : lab.mistakes) {
    if (check.exercise != "all") {
      if (m.exercise == check.exercise) out.push_back(&m);
      continue;
    }
    const ExerciseSpec* e = lab.find_exercise(m.exercise);
    if (e && std::find(files_called.begin(), files_called.end(), e->file) != files_called.end()) out.push_back(&m);
  }
  return out;
}

Diagnosis diagnose(const std::vector<const MistakeSpec*>& candidates, const std::vector<std::size_t>& views,
                   const MistakeViewMatch& match) {
  Diagnosis best;
  if (views.empty()) return best;
  std::size_t compared = 0;
  for (const MistakeSpec* m : candidates) {
    double worst = INFINITY;
    bool all = true;
    for (std::size_t v : views) {
      ++compared;
      std::optional<double> c = match(*m, v);
      if (!c) {
        all = false;
        break;
      }
      worst = std::min(worst, *c);
    }
    if (all && (!best.mistake || worst > best.closeness)) best = {m, worst, 0};
  }
  best.compared = compared;
  return best;
}

void align_nonfinite(Image& a, Image& b) {
  if (a.pixels.size() != b.pixels.size()) return;
  for (std::size_t i = 0; i < a.pixels.size(); ++i)
    if (!std::isfinite(a.pixels[i]) && !std::isfinite(b.pixels[i])) a.pixels[i] = b.pixels[i] = 0.0f;
}

std::string failure_message(const std::string& verdict, const CheckSpec& check, const Diagnosis& diagnosis,
                            HintLevel level, Lang lang) {
  std::string message = verdict;
  if (level != HintLevel::none && diagnosis.mistake) {
    message += tr(lang, Msg::looks_like, diagnosis.mistake->text);
    // In a whole-program check the student needs to know which of their files it is in.
    if (check.exercise == "all") message += tr(lang, Msg::in_exercise, diagnosis.mistake->exercise);
  }
  if (level == HintLevel::full && !check.hint.empty()) message += tr(lang, Msg::hint, check.hint);
  return message;
}

}  // namespace shadelab
