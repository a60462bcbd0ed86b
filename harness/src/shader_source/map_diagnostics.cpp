// map_diagnostics: driver info logs -> Diagnostics located in the student's files.
#include "shadelab/shader_source.hpp"
#include "shader_source/line_encoding.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <regex>
#include <sstream>

namespace shadelab {

namespace {

// The three location styles seen in practice; the first number is the #line source-string id.
// Mesa (llvmpipe):  0:12(5): error: syntax error, unexpected ...   (also "preprocessor error")
const std::regex mesa_line(R"(^\s*(\d{1,10}):(-?\d{1,10})\(\d{1,10}\):\s*(?:preprocessor\s+)?(error|warning):\s*(.*)$)");
// glslang and several mobile drivers:  ERROR: 0:12: 'x' : undeclared identifier
const std::regex glslang_line(R"(^\s*(ERROR|WARNING):\s*(\d{1,10}):(-?\d{1,10}):\s*(.*)$)");
// NVIDIA:  0(12) : error C0000: syntax error, unexpected ...
const std::regex nvidia_line(R"(^\s*(\d{1,10})\((-?\d{1,10})\)\s*:\s*(error|warning)\s*([A-Z]\d+)?\s*:\s*(.*)$)");
// Unlocated messages that still say what they are:  error: linking with uncompiled shader
const std::regex severity_prefix(R"(^\s*(error|warning)\s*:\s*(.*)$)", std::regex::icase);

std::string lower(std::string text) {
  for (char& c : text) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  return text;
}

Diagnostic located(const AssembledSource& source, const std::string& id_text, const std::string& line_text,
                   std::string severity, std::string message) {
  Diagnostic diagnostic;
  diagnostic.severity = lower(std::move(severity));
  diagnostic.message = std::move(message);
  // The line number carries the source string (see line_encoding.hpp); the driver's own id is
  // only trusted for the glue's lines, since Mesa reports 0 for most messages.
  const long reported_line = std::stol(line_text);
  const auto id = reported_line >= source_line_stride ? static_cast<unsigned long>(reported_line / source_line_stride)
                                                      : std::stoul(id_text);
  diagnostic.line = static_cast<int>(reported_line % source_line_stride);
  if (id >= source.display_names.size()) {
    diagnostic.file = fmt::format("<source string {}>", id);  // a driver quirk; keep the raw location
    return diagnostic;
  }
  diagnostic.file = source.display_names[id];
  // An instructor's file is named, never quoted: its lines are the answers.
  if (id < source.confidential.size() && source.confidential[id]) {
    diagnostic.instructor_code = true;
    return diagnostic;
  }
  const auto& lines = source.lines[id];
  const int count = static_cast<int>(lines.size());
  if (diagnostic.line >= 1 && diagnostic.line <= count) {
    diagnostic.source_line = lines[diagnostic.line - 1];
    diagnostic.excerpt_first = std::max(1, diagnostic.line - 3);
    for (int n = diagnostic.excerpt_first; n <= std::min(count, diagnostic.line + 2); ++n)
      diagnostic.excerpt.push_back(lines[n - 1]);
  }
  return diagnostic;
}

}  // namespace

std::string Diagnostic::format() const {
  std::string text;
  if (!file.empty()) text = line > 0 ? fmt::format("{}:{}: ", file, line) : fmt::format("{}: ", file);
  text += fmt::format("{}: {}", severity.empty() ? "error" : severity, message);
  if (instructor_code) text += " (in instructor code, not shown)";
  if (!source_line.empty()) text += "\n    " + source_line;
  return text;
}

std::vector<Diagnostic> map_diagnostics(const std::string& info_log, const AssembledSource& source) {
  std::vector<Diagnostic> diagnostics;
  std::istringstream stream(info_log);
  std::string line;
  while (std::getline(stream, line)) {
    if (!line.empty() && line.back() == '\r') line.pop_back();
    if (line.find_first_not_of(" \t") == std::string::npos) continue;
    std::smatch match;
    if (std::regex_match(line, match, mesa_line)) {
      diagnostics.push_back(located(source, match[1], match[2], match[3], match[4]));
    } else if (std::regex_match(line, match, glslang_line)) {
      diagnostics.push_back(located(source, match[2], match[3], match[1], match[4]));
    } else if (std::regex_match(line, match, nvidia_line)) {
      const std::string code = match[4].matched ? match[4].str() + ": " : "";
      diagnostics.push_back(located(source, match[1], match[2], match[3], code + match[5].str()));
    } else {
      // Unlocated text (linker messages, driver notes) is kept whole so nothing is hidden.
      Diagnostic unknown;
      std::smatch prefix;
      if (std::regex_match(line, prefix, severity_prefix)) {
        unknown.severity = lower(prefix[1]);
        unknown.message = prefix[2];
      } else {
        unknown.severity = "error";
        unknown.message = line.substr(line.find_first_not_of(" \t"));
      }
      diagnostics.push_back(std::move(unknown));
    }
  }
  return diagnostics;
}

}  // namespace shadelab
