// The text of a GLSL file without its comments, for the grade's render cache keys.
#include "shadelab/shader_source.hpp"

namespace shadelab {

std::optional<std::string> code_without_comments(const std::string& s) {
  std::string out;
  out.reserve(s.size());
  bool in_quotes = false;  // #include "a//b": a path, not a comment
  for (std::size_t i = 0; i < s.size();) {
    const char c = s[i];
    if (c == '\n') in_quotes = false;
    if (c == '"') in_quotes = !in_quotes;
    if (!in_quotes && c == '/' && i + 1 < s.size() && s[i + 1] == '/') {
      std::size_t end = s.find('\n', i);
      if (end == std::string::npos) end = s.size();
      std::size_t last = end;
      while (last > i && (s[last - 1] == ' ' || s[last - 1] == '\t' || s[last - 1] == '\r')) --last;
      if (last > i && s[last - 1] == '\\') return std::nullopt;
      out += ' ';
      i = end;
      continue;
    }
    if (!in_quotes && c == '/' && i + 1 < s.size() && s[i + 1] == '*') {
      const std::size_t end = s.find("*/", i + 2);
      if (end == std::string::npos) return std::nullopt;  // unterminated: the compiler's error, keyed exactly
      out += ' ';
      for (std::size_t k = i; k < end; ++k)
        if (s[k] == '\n') out += '\n';
      i = end + 2;
      continue;
    }
    out += c;
    ++i;
  }
  // Trailing blanks of each line, then blank lines at the end.
  std::string trimmed;
  trimmed.reserve(out.size());
  std::size_t line_start = 0;
  for (std::size_t i = 0; i <= out.size(); ++i) {
    if (i == out.size() || out[i] == '\n') {
      std::size_t end = i;
      while (end > line_start && (out[end - 1] == ' ' || out[end - 1] == '\t' || out[end - 1] == '\r')) --end;
      trimmed.append(out, line_start, end - line_start);
      if (i < out.size()) trimmed += '\n';
      line_start = i + 1;
    }
  }
  while (!trimmed.empty() && trimmed.back() == '\n') trimmed.pop_back();
  return trimmed;
}

}  // namespace shadelab
