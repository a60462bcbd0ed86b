// Diagnosis: when a check fails, which of the lab's known mistakes ([[mistakes]] in lab.toml)
// the submission looks like, and how much of it the student is told (the lab's `hints`).
#pragma once
#include <cstddef>
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "shadelab/image.hpp"
#include "shadelab/lab.hpp"

namespace shadelab {

// What a failing check's message discloses: nothing beyond the verdict, the known mistake the
// submission looks like, or that and the check's formula hint.
enum class HintLevel { none, diagnosis, full };
// "none", "diagnosis", "full".
const char* to_string(HintLevel level);
// Parses one of those three words; nullopt for anything else.
std::optional<HintLevel> parse_hint_level(const std::string& text);

// The mistakes a failure of `check` is compared with: every mistake of the check's exercise, or,
// for a whole-program check, every mistake whose exercise file is in `files_called` (the
// exercise files its program really calls).
std::vector<const MistakeSpec*> diagnosis_candidates(const Lab& lab, const CheckSpec& check,
                                                     const std::vector<std::string>& files_called);

// How a submission's view compares with a mistake's render of that view: nullopt when it breaks
// one of the check's `require` thresholds, else a closeness (higher is closer).
using MistakeViewMatch = std::function<std::optional<double>(const MistakeSpec& mistake, std::size_t view)>;

struct Diagnosis {
  const MistakeSpec* mistake = nullptr;
  double closeness = 0;      // the worst view's, as `match` returned it
  std::size_t compared = 0;  // view comparisons made (each a mistake render, cached like the reference's)
};

// The candidate every one of `views` matches (in that order: put the failing views first, a
// candidate is dropped at its first miss), the closest one when several do; nullopt when none.
Diagnosis diagnose(const std::vector<const MistakeSpec*>& candidates, const std::vector<std::size_t>& views,
                   const MistakeViewMatch& match);

// A copy of `a` and `b` where each value that is non-finite in both is set to 0 in both: a
// mistake that divides by zero where the submission does too matches it there.
void align_nonfinite(Image& a, Image& b);

// The message of a failing check: `verdict` ("3/6 views fail — view: SSIM 0.41 < 0.98"), then
// what `level` discloses: "looks like: <mistake text>" (diagnosis and full) and the hint (full).
// In `lang` (the lab's texts are loaded in it already).
std::string failure_message(const std::string& verdict, const CheckSpec& check, const Diagnosis& diagnosis,
                            HintLevel level, Lang lang);

}  // namespace shadelab
