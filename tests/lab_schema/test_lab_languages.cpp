// The bundled labs speak the course's two languages: every student-facing text of labs/*/lab.toml
// (titles, hints, known mistakes, accepted variants, showcase and sweep labels) is a
// { fr = "…", en = "…" } table, and loading in either language gives each text in that language.
#include <fmt/format.h>
#include <fmt/ranges.h>

#include <filesystem>
#include <string>

#include "../common/expect.hpp"
#include "shadelab/error.hpp"
#include "shadelab/lab.hpp"

namespace fs = std::filesystem;
using namespace shadelab;
using shadelab::test::failures;

int main() {
  const fs::path labs = fs::path(SHADELAB_SOURCE_DIR) / "labs";
  const std::vector<std::string> names = list_labs(labs);
  EXPECT(names.size() >= 3, "the bundled labs: {}", fmt::join(names, ", "));
  for (const std::string& name : names) {
    Lab fr = load_lab(labs / name, Lang::fr), en = load_lab(labs / name, Lang::en);
    EXPECT(fr.languages.size() == 2, "{}: [lab] languages must be [\"fr\", \"en\"]", name);
    EXPECT(fr.untranslated.empty(), "{}: texts in one language only (write {{ fr = \"…\", en = \"…\" }}):\n  {}", name,
           fmt::join(fr.untranslated, "\n  "));
    EXPECT(fr.title != en.title, "{}: the title is the same in both languages: '{}'", name, fr.title);
    // Same texts present in both: a hint or a label missing in one language would vanish from its pages.
    for (std::size_t i = 0; i < fr.checks.size(); ++i)
      EXPECT(fr.checks[i].hint.empty() == en.checks[i].hint.empty(), "{}: check {} has a hint in one language only",
             name, fr.checks[i].name);
    std::size_t differ = 0, total = 0;
    for (std::size_t i = 0; i < fr.mistakes.size(); ++i, ++total) differ += fr.mistakes[i].text != en.mistakes[i].text;
    for (std::size_t i = 0; i < fr.checks.size(); ++i)
      if (!fr.checks[i].hint.empty()) ++total, differ += fr.checks[i].hint != en.checks[i].hint;
    // Translated, not copied: every mistake text and hint reads differently in French.
    EXPECT(differ == total, "{}: {} of {} mistake texts and hints are the same in French and English", name,
           total - differ, total);
    for (std::size_t i = 0; i < fr.showcases.size(); ++i)
      for (std::size_t j = 0; j < fr.showcases[i].steps.size(); ++j)
        EXPECT(!fr.showcases[i].steps[j].label.empty() && !en.showcases[i].steps[j].label.empty(),
               "{}: showcase {} step {} has no label", name, fr.showcases[i].name, j);
  }
  if (failures == 0) fmt::print("every bundled lab's text is in French and English\n");
  return failures == 0 ? 0 : 1;
}
