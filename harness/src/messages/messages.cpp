// The message catalogue: one row per key, English then French. The French follows the course's
// own handout (../shared/lab-text/): "vue", "exercice", "indice", "carte de normales".
#include "shadelab/messages.hpp"

#include <stdexcept>

namespace shadelab {

std::string_view lang_code(Lang lang) { return lang == Lang::fr ? "fr" : "en"; }

std::optional<Lang> parse_lang(std::string_view code) {
  if (code == "en") return Lang::en;
  if (code == "fr") return Lang::fr;
  return std::nullopt;
}

std::string lang_codes() { return "en, fr"; }

const std::vector<MessageText>& message_catalogue() {
  static const std::vector<MessageText> rows = {
      {Msg::views_fail, "views_fail", "{}/{} views fail — {}", "{}/{} vues échouent — {}"},
      {Msg::passes_close, "passes_close", "passes, close to the limit ({})", "réussi, près de la limite ({})"},
      {Msg::nonfinite_values, "nonfinite_values",
       "{} NaN and {} Inf values in the output (a division by zero, sqrt or pow of a negative, normalize of a "
       "zero vector?)",
       "{} valeurs NaN et {} valeurs Inf dans la sortie (une division par zéro, sqrt ou pow d'un nombre négatif, "
       "normalize d'un vecteur nul ?)"},
      {Msg::looks_like, "looks_like", ". Looks like: {}", ". Cela ressemble à : {}"},
      {Msg::in_exercise, "in_exercise", " (exercise {})", " (exercice {})"},
      {Msg::hint, "hint", ". Hint: {}", ". Indice : {}"},
      {Msg::not_attempted_file, "not_attempted_file", "not attempted: the file is its template, unchanged",
       "non tenté : le fichier est son modèle, inchangé"},
      {Msg::not_attempted_all, "not_attempted_all", "not attempted: every exercise file is its template, unchanged",
       "non tenté : chaque fichier d'exercice est son modèle, inchangé"},
      {Msg::not_rendered_hung, "not_rendered_hung",
       "not rendered: the same program, with the same files, timed out in {} (an endless loop?)",
       "pas de rendu : le même programme, avec les mêmes fichiers, a dépassé le temps limite dans {} (une boucle "
       "sans fin ?)"},
      {Msg::not_rendered_view_timeout, "not_rendered_view_timeout",
       "not rendered: view {} timed out, and the same program would again",
       "pas de rendu : la vue {} a dépassé le temps limite, et le même programme le dépasserait encore"},
      {Msg::not_rendered_calls_hung, "not_rendered_calls_hung",
       "not rendered: {} timed out in {} (an endless loop?), and this program calls it",
       "pas de rendu : {} a dépassé le temps limite dans {} (une boucle sans fin ?), et ce programme l'appelle"},
      {Msg::out_of_memory, "out_of_memory", "the render ran out of memory (std::bad_alloc; the memory limit is {} MB)",
       "le rendu a manqué de mémoire (std::bad_alloc ; la limite mémoire est de {} Mo)"},
      {Msg::accepted_as, "accepted_as", "accepted as {}{}", "accepté comme {}{}"},
      {Msg::budget_spent, "budget_spent",
       "not rendered: budget exhausted (this submission's time budget, --budget {:g} s, is spent)",
       "pas de rendu : budget épuisé (le temps accordé à ce rendu de TP, --budget {:g} s, est écoulé)"},
      {Msg::stress_nonfinite, "stress_nonfinite", "{} NaN and {} Inf among its {} results",
       "{} NaN et {} Inf parmi ses {} résultats"},
      {Msg::stress_unbounded, "stress_unbounded", "the result reaches |{:.4g}|, over the bound {:g}",
       "le résultat atteint |{:.4g}|, au-delà de la borne {:g}"},
      {Msg::stress_error, "stress_error",
       "the result is {:.3g} from the exact value (the formula in double precision), over {:g}",
       "le résultat est à {:.3g} de la valeur exacte (la formule en double précision), au-delà de {:g}"},
      {Msg::stress_breaks_down, "stress_breaks_down", "breaks down at {}: {} ({}/{} input values break down)",
       "cède en {} : {} ({}/{} valeurs d'entrée cèdent)"},
      {Msg::status_pass, "status_pass", "pass", "réussi"},
      {Msg::status_warn, "status_warn", "warn", "limite"},
      {Msg::status_fail, "status_fail", "fail", "échec"},
      {Msg::status_timeout, "status_timeout", "timeout", "temps dépassé"},
      {Msg::status_crash, "status_crash", "crash", "plantage"},
      {Msg::status_skip, "status_skip", "skip", "non tenté"},
      {Msg::table_check, "table_check", "check", "test"},
      {Msg::table_status, "table_status", "status", "statut"},
      {Msg::table_points, "table_points", "points", "points"},
      {Msg::table_message, "table_message", "message", "message"},
      {Msg::table_score, "table_score", "score {:.2f} / {:.2f}", "note {:.2f} / {:.2f}"},
      {Msg::table_bonus, "table_bonus", "  (of which {:.2f} from bonus checks, marked +)",
       "  (dont {:.2f} de tests bonus, marqués +)"},
      {Msg::compile_error_below, "compile_error_below", "does not compile (below)", "ne compile pas (ci-dessous)"},
      {Msg::compile_error_same, "compile_error_same", "does not compile (same compile error as above)",
       "ne compile pas (même erreur de compilation que ci-dessus)"},
      {Msg::compile_error_same_line, "compile_error_same_line", "(same compile error as above)",
       "(même erreur de compilation que ci-dessus)"},
      {Msg::report_class_title, "report_class_title", "shadelab — class report", "shadelab — rapport de la promotion"},
      {Msg::report_class_heading, "report_class_heading", "shadelab report — class", "rapport shadelab — promotion"},
      {Msg::report_scores, "report_scores", "Scores", "Notes"},
      {Msg::report_sort_hint, "report_sort_hint", "(click a heading to sort)", "(cliquez sur un en-tête pour trier)"},
      {Msg::report_distribution, "report_distribution", "Distribution", "Répartition"},
      {Msg::report_not_graded, "report_not_graded", "not graded", "non noté"},
      {Msg::report_submission_title, "report_submission_title", "shadelab — {}", "shadelab — {}"},
      {Msg::report_submission_heading, "report_submission_heading", "shadelab report — {}", "rapport shadelab — {}"},
      {Msg::report_submission_line, "report_submission_line", "submission {} · seed {}", "copie {} · graine {}"},
      {Msg::report_run_line, "report_run_line", "shadelab {} · {} · {} · graded {}", "shadelab {} · {} · {} · noté le {}"},
      {Msg::report_plots, "report_plots", "Plots", "Graphiques"},
      {Msg::report_checks, "report_checks", "Checks", "Tests"},
      {Msg::report_showcase, "report_showcase", "What each technique does", "Ce que fait chaque technique"},
      {Msg::report_view, "report_view", "view", "vue"},
      {Msg::report_compare, "report_compare", "compare submission / reference", "comparer rendu / référence"},
      {Msg::report_submission, "report_submission", "submission", "rendu"},
      {Msg::report_reference, "report_reference", "reference", "référence"},
      {Msg::report_flip_error, "report_flip_error", "FLIP error", "erreur FLIP"},
      {Msg::report_points_per_check, "report_points_per_check", "Points per check — {}", "Points par test — {}"},
      {Msg::report_points_caption, "report_points_caption", "Points per check", "Points par test"},
      {Msg::report_total_distribution, "report_total_distribution", "Total score distribution", "Répartition des notes totales"},
      {Msg::report_score_per_check, "report_score_per_check", "Score per check across the class", "Note par test sur la promotion"},
      {Msg::report_lab, "report_lab", "lab", "TP"},
      {Msg::report_generated, "report_generated", "shadelab report · generated {}", "rapport shadelab · généré le {}"},
      {Msg::report_not_attempted, "report_not_attempted", "not attempted", "non tenté"},
      {Msg::report_compile_error, "report_compile_error", "compile error", "erreur de compilation"},
      // The report's plot axes and series (its VTK plots are in the report's language too).
      {Msg::plot_axis_check, "plot_axis_check", "check", "test"},
      {Msg::plot_axis_points, "plot_axis_points", "points", "points"},
      {Msg::plot_series_earned, "plot_series_earned", "earned", "obtenus"},
      {Msg::plot_axis_score_share, "plot_axis_score_share", "score (% of max)", "note (% du maximum)"},
      {Msg::plot_axis_submissions, "plot_axis_submissions", "submissions", "copies"},
      {Msg::plot_axis_share_of_submissions, "plot_axis_share_of_submissions", "% of submissions / of points",
       "% des copies / des points"},
      {Msg::plot_series_mean_points, "plot_series_mean_points", "mean points (%)", "points moyens (%)"},
      {Msg::plot_series_passed, "plot_series_passed", "passed (%)", "réussis (%)"},
      // A sweep's default axis labels (lab.toml's y_label, when given, is used as written).
      {Msg::sweep_axis_view_angle, "sweep_axis_view_angle", "view angle from the normal (degrees)",
       "angle de vue depuis la normale (degrés)"},
      {Msg::sweep_metric_against, "sweep_metric_against", "{} against {}", "{} par rapport à {}"},
      {Msg::sweep_ground_truth, "sweep_ground_truth", "the ground truth", "la vérité terrain"},
      // The viewer's window and terminal (shadelab view).
      {Msg::viewer_keys_title, "viewer_keys_title", "shadelab view {}: keys", "shadelab view {} : touches"},
      {Msg::viewer_key_mouse, "viewer_key_mouse", "drag: orbit, wheel: zoom", "glisser : orbite, molette : zoom"},
      {Msg::viewer_key_time, "viewer_key_time", "play/pause time", "lecture/pause du temps"},
      {Msg::viewer_key_time_none, "viewer_key_time_none", "play/pause time (this lab has none)", "lecture/pause du temps (ce TP n'en a pas)"},
      {Msg::viewer_key_tab, "viewer_key_tab", "your code <-> the reference", "votre code <-> la référence"},
      {Msg::viewer_key_flip, "viewer_key_flip", "live FLIP difference (your code against the reference)", "différence FLIP en direct (votre code contre la référence)"},
      {Msg::viewer_key_screenshot, "viewer_key_screenshot", "screenshot (shadelab-view-N.png)", "capture d'écran (shadelab-view-N.png)"},
      {Msg::viewer_key_camera, "viewer_key_camera", "reset the camera", "réinitialiser la caméra"},
      {Msg::viewer_key_help, "viewer_key_help", "this list", "cette liste"},
      {Msg::viewer_key_quit, "viewer_key_quit", "quit", "quitter"},
      {Msg::viewer_compile_error, "viewer_compile_error", "compile error (the last good program stays on screen):", "erreur de compilation (le dernier programme valide reste affiché) :"},
      {Msg::viewer_compiles_again, "viewer_compiles_again", "compiles again", "compile de nouveau"},
      {Msg::viewer_showing_reference, "viewer_showing_reference", "showing: the reference{}", "affiché : la référence{}"},
      {Msg::viewer_showing_submission, "viewer_showing_submission", "showing: your code{}", "affiché : votre code{}"},
      {Msg::viewer_flip_mean, "viewer_flip_mean", "FLIP mean {:.4f} (0 = identical)", "FLIP moyen {:.4f} (0 = identique)"},
      {Msg::viewer_frame_ms, "viewer_frame_ms", "{:.1f} ms/frame, draw {:.1f} ms", "{:.1f} ms/image, dessin {:.1f} ms"},
      {Msg::viewer_panel_compile_error, "viewer_panel_compile_error", "compile error, last good program shown:\n{}", "erreur de compilation, dernier programme valide affiché :\n{}"},
      {Msg::viewer_help_line, "viewer_help_line", "T time, TAB your code/reference, D FLIP, S screenshot, R camera, H keys, Q quit; drag to orbit, wheel to zoom", "T temps, TAB votre code/référence, D FLIP, S capture, R caméra, H touches, Q quitter ; glisser pour orbiter, molette pour zoomer"},
      {Msg::viewer_owner_reference_flag, "viewer_owner_reference_flag", "reference (--reference)", "référence (--reference)"},
      {Msg::viewer_owner_missing, "viewer_owner_missing", "reference: not in your folder", "référence : absent de votre dossier"},
      {Msg::viewer_owner_template, "viewer_owner_template", "reference: the template, not written yet", "référence : le modèle, pas encore écrit"},
      {Msg::viewer_owner_yours, "viewer_owner_yours", "yours", "le vôtre"},
      {Msg::viewer_playing, "viewer_playing", " (playing)", " (en lecture)"},
  };
  return rows;
}

std::string_view message_text(Msg key, Lang lang) {
  const auto& rows = message_catalogue();
  const std::size_t i = static_cast<std::size_t>(key);
  // The rows are in the order of Msg (tests/messages checks it); a mismatch is a harness bug.
  if (i >= rows.size() || rows[i].key != key) throw std::logic_error("message catalogue out of order");
  return lang == Lang::fr ? rows[i].fr : rows[i].en;
}

}  // namespace shadelab
