// Text from untrusted files (a student's source line, a file name, a driver message quoting
// them) on its way to a terminal, JUnit XML, CSV, HTML or JSON. Every writer goes through
// these, so one rule decides what reaches the instructor: valid UTF-8, no control characters.
#pragma once
#include <string>
#include <string_view>

namespace shadelab {

// `text` as valid UTF-8 that cannot drive a terminal or break a parser: a C0 control byte
// (ESC, form feed, CR, ...), DEL, a byte that is not valid UTF-8 and a C1 control become "\xNN";
// bidirectional overrides (U+202A-202E, U+2066-2069) and U+FFFE/U+FFFF become "\uNNNN".
// '\t' stays, and so does '\n' unless `keep_newlines` is false (then "\x0A": one line per value).
std::string printable(std::string_view text, bool keep_newlines = true);

// printable(text), then & < > " ' as entities: safe in XML and HTML text and quoted attributes.
std::string escape_markup(std::string_view text);

// printable(text) as one RFC 4180 field: quoted when it holds a comma, a quote or a newline.
std::string csv_field(std::string_view text);

}  // namespace shadelab
