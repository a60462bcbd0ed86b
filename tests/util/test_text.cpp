// printable / escape_markup / csv_field: a student's bytes never reach an output raw.
#include <fmt/format.h>

#include <string>

#include "../common/expect.hpp"
#include "shadelab/text.hpp"

using namespace shadelab;
using shadelab::test::failures;

// No C0 control but \t and \n, no DEL, no C1 control, and valid UTF-8.
static bool clean(const std::string& s) {
  for (std::size_t i = 0; i < s.size(); ++i) {
    unsigned char c = static_cast<unsigned char>(s[i]);
    if ((c < 0x20 && c != '\t' && c != '\n') || c == 0x7F) return false;
    if (c == 0xC2 && i + 1 < s.size() && static_cast<unsigned char>(s[i + 1]) <= 0x9F) return false;  // C1
  }
  return printable(s) == s;  // idempotent only on valid, clean UTF-8
}

int main() {
  // The fixture line of the CLI test: ESC[2K, form feed, \x01, DEL and an invalid byte.
  const std::string evil = "return c \x1b[2K\f\x01\x7f\xff forged\r";
  std::string p = printable(evil);
  EXPECT(p == "return c \\x1B[2K\\x0C\\x01\\x7F\\xFF forged\\x0D", "printable: {}", p);
  EXPECT(clean(p), "printable leaves control bytes: {}", p);
  EXPECT(printable(p) == p, "printable is idempotent: {}", printable(p));

  // Valid UTF-8 stays, tab and newline stay; one-line mode escapes the newline.
  EXPECT(printable("café\t→ ok\n") == "café\t→ ok\n", "UTF-8 kept: {}", printable("café\t→ ok\n"));
  EXPECT(printable("a\nb", false) == "a\\x0Ab", "one line: {}", printable("a\nb", false));
  // Latin-1, truncated, overlong, surrogate sequences and C1 controls are escaped byte by byte.
  EXPECT(printable("caf\xe9") == "caf\\xE9", "{}", printable("caf\xe9"));
  EXPECT(printable("\xe2\x82") == "\\xE2\\x82", "{}", printable("\xe2\x82"));
  EXPECT(printable("\xc0\xaf") == "\\xC0\\xAF", "{}", printable("\xc0\xaf"));
  EXPECT(printable("\xed\xa0\x80") == "\\xED\\xA0\\x80", "{}", printable("\xed\xa0\x80"));
  EXPECT(printable("\xc2\x9b" "2J") == "\\x9B2J", "C1 CSI: {}", printable("\xc2\x9b" "2J"));
  // Right-to-left override (Trojan Source): shown, never obeyed.
  EXPECT(printable("a\xe2\x80\xae" "b") == "a\\u202Eb", "bidi: {}", printable("a\xe2\x80\xae" "b"));
  EXPECT(printable(std::string("a\0b", 3)) == "a\\x00b", "NUL: {}", printable(std::string("a\0b", 3)));

  // Markup (JUnit XML and the HTML report): entities, and no control byte XML 1.0 refuses.
  std::string m = escape_markup("<b a=\"x\" c='y'>&" + evil);
  EXPECT(m == "&lt;b a=&quot;x&quot; c=&#39;y&#39;&gt;&amp;return c \\x1B[2K\\x0C\\x01\\x7F\\xFF forged\\x0D",
         "markup: {}", m);
  EXPECT(clean(m), "markup leaves control bytes: {}", m);

  // CSV: quoted when needed, quotes doubled, control bytes escaped.
  EXPECT(csv_field("plain") == "plain", "{}", csv_field("plain"));
  EXPECT(csv_field("a,b") == "\"a,b\"", "{}", csv_field("a,b"));
  EXPECT(csv_field("say \"hi\"\n") == "\"say \"\"hi\"\"\n\"", "{}", csv_field("say \"hi\"\n"));
  EXPECT(csv_field(evil) == p, "{}", csv_field(evil));

  if (failures == 0) fmt::print("all text checks passed\n");
  return failures == 0 ? 0 : 1;
}
