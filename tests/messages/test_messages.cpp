// Every key of the message catalogue has an English and a French text, both taking the same
// arguments (the same placeholders, in the same order), and the rows follow the Msg order.
#include <fmt/args.h>
#include <fmt/format.h>

#include <string>
#include <vector>

#include "../common/expect.hpp"
#include "shadelab/messages.hpp"

using namespace shadelab;
using shadelab::test::failures;

// The replacement fields of a format string, in order ("{}", "{:.2f}"); "{{" and "}}" are text.
static std::vector<std::string> placeholders(std::string_view text) {
  std::vector<std::string> out;
  for (std::size_t i = 0; i < text.size(); ++i) {
    if (text[i] == '{' && i + 1 < text.size() && text[i + 1] == '{') { ++i; continue; }
    if (text[i] == '}' && i + 1 < text.size() && text[i + 1] == '}') { ++i; continue; }
    if (text[i] != '{') continue;
    std::size_t end = text.find('}', i);
    if (end == std::string_view::npos) { out.push_back("<unclosed>"); break; }
    out.emplace_back(text.substr(i, end - i + 1));
    i = end;
  }
  return out;
}

int main() {
  const auto& rows = message_catalogue();
  EXPECT(rows.size() == std::size_t(Msg::count_), "{} rows for {} keys", rows.size(), std::size_t(Msg::count_));
  for (std::size_t i = 0; i < rows.size(); ++i) {
    const MessageText& row = rows[i];
    EXPECT(std::size_t(row.key) == i, "row {} ('{}') is out of the Msg order", i, row.name);
    EXPECT(!row.name.empty(), "row {} has no name", i);
    EXPECT(!row.en.empty(), "'{}' has no English text", row.name);
    EXPECT(!row.fr.empty(), "'{}' has no French text", row.name);
    EXPECT(placeholders(row.en) == placeholders(row.fr), "'{}': placeholders differ: '{}' vs '{}'", row.name, row.en,
           row.fr);
    // Both texts format with the arguments the English one takes (a bad field throws).
    try {
      fmt::dynamic_format_arg_store<fmt::format_context> store;
      for (std::size_t a = 0; a < placeholders(row.en).size(); ++a) store.push_back(1.5);
      (void)fmt::vformat(row.en, store);
      (void)fmt::vformat(row.fr, store);
    } catch (const fmt::format_error& e) {
      // "{}" takes a double too; only a malformed field lands here.
      EXPECT(false, "'{}' does not format: {}", row.name, e.what());
    }
  }
  // The placeholder reader itself can fail: a French text that dropped an argument is caught.
  EXPECT(placeholders("{}/{} views fail — {}") != placeholders("{}/{} vues échouent"), "dropped placeholder unseen");
  EXPECT(placeholders("score {:.2f}") != placeholders("note {}"), "changed format spec unseen");
  // Lookup and codes.
  EXPECT(tr(Lang::fr, Msg::views_fail, 1, 3, "v: SSIM 0.5 < 0.98") == "1/3 vues échouent — v: SSIM 0.5 < 0.98", "{}",
         tr(Lang::fr, Msg::views_fail, 1, 3, "v"));
  EXPECT(tr(Lang::en, Msg::views_fail, 1, 3, "v: SSIM 0.5 < 0.98") == "1/3 views fail — v: SSIM 0.5 < 0.98", "en");
  EXPECT(parse_lang("fr") == Lang::fr && parse_lang("en") == Lang::en && !parse_lang("de") && !parse_lang("FR"),
         "language codes");
  EXPECT(lang_code(Lang::fr) == "fr", "fr code");
  if (failures == 0) fmt::print("{} messages, each in English and French\n", rows.size());
  return failures == 0 ? 0 : 1;
}
