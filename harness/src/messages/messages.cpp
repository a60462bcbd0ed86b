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
