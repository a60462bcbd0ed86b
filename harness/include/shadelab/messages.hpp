// Student-facing wording in the course's two languages. Every message the harness shows a
// student (check verdicts, diagnoses, the grade table, the report's headings and status names) is
// a key of one catalogue with an English and a French text; the lab's own text (titles, hints,
// known mistakes) comes from lab.toml in the same two languages (labs/SCHEMA.md, [lab] lang).
// Machine-readable output (JSON keys, CSV headers, exit codes, status words in JSON) never changes.
#pragma once
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include <fmt/format.h>

namespace shadelab {

enum class Lang { en, fr };
inline constexpr Lang kLangs[] = {Lang::en, Lang::fr};

// "en" / "fr".
std::string_view lang_code(Lang lang);
// The language of a code ("en", "fr"); nullopt for any other.
std::optional<Lang> parse_lang(std::string_view code);
// "en, fr": for error messages naming the valid codes.
std::string lang_codes();

// One key per message. The texts are fmt format strings; both languages take the same arguments
// in the same order (tests/messages checks the placeholders match).
enum class Msg {
  views_fail, passes_close, nonfinite_values, looks_like, in_exercise, hint,
  not_attempted_file, not_attempted_all, not_rendered_hung, not_rendered_view_timeout, not_rendered_calls_hung, out_of_memory,
  accepted_as, budget_spent, stress_nonfinite, stress_unbounded, stress_error, stress_breaks_down,
  status_pass, status_warn, status_fail, status_timeout, status_crash, status_skip,
  table_check, table_status, table_points, table_message, table_score, table_bonus,
  compile_error_below, compile_error_same, compile_error_same_line,
  report_class_title, report_class_heading, report_scores, report_sort_hint, report_distribution, report_not_graded,
  report_submission_title, report_submission_heading, report_submission_line, report_run_line, report_plots, report_checks, report_showcase, report_view,
  report_compare, report_submission, report_reference, report_flip_error, report_points_per_check,
  report_points_caption, report_total_distribution, report_score_per_check, report_lab, report_generated, report_not_attempted, report_compile_error,
  plot_axis_check, plot_axis_points, plot_series_earned, plot_axis_score_share, plot_axis_submissions,
  plot_axis_share_of_submissions, plot_series_mean_points, plot_series_passed,
  sweep_axis_view_angle, sweep_metric_against, sweep_ground_truth,
  viewer_keys_title, viewer_key_mouse, viewer_key_time, viewer_key_time_none, viewer_key_tab, viewer_key_flip, viewer_key_screenshot, viewer_key_camera,
  viewer_key_help, viewer_key_quit, viewer_compile_error, viewer_compiles_again, viewer_showing_reference, viewer_showing_submission, viewer_flip_mean, viewer_frame_ms,
  viewer_panel_compile_error, viewer_help_line, viewer_owner_reference_flag, viewer_owner_missing, viewer_owner_template, viewer_owner_yours, viewer_playing,
  count_  // not a message: the number of keys
};

struct MessageText {
  Msg key;
  std::string_view name;   // the key as a word, for tests and error messages
  std::string_view en, fr;
};
// Every message, in the order of Msg.
const std::vector<MessageText>& message_catalogue();

// The text of `key` in `lang` (a format string).
std::string_view message_text(Msg key, Lang lang);

// The text of `key` in `lang` with `args` put in.
template <class... Args>
std::string tr(Lang lang, Msg key, Args&&... args) {
  return fmt::format(fmt::runtime(message_text(key, lang)), std::forward<Args>(args)...);
}

}  // namespace shadelab
