#include "gl/detail/shader_log.hpp"

#include <cctype>
#include <optional>
#include <sstream>

namespace littoral::gl::detail {
namespace {

struct Located {
  int source;
  int line;
  std::string message;
};

// Parses "S:L(C): message" (Mesa) or "S(L) : message" (NVIDIA): S the source string, L the line.
std::optional<Located> parse_location(const std::string& text) {
  std::size_t i = text.find_first_not_of(" \t");
  auto digits = [&text, &i]() -> std::optional<int> {
    const std::size_t start = i;
    while (i < text.size() && std::isdigit(static_cast<unsigned char>(text[i]))) ++i;
    if (i == start) return std::nullopt;
    return std::stoi(text.substr(start, i - start));
  };
  if (i == std::string::npos) return std::nullopt;
  const std::optional<int> source = digits();
  if (!source || i >= text.size()) return std::nullopt;
  const char separator = text[i++];
  if (separator != ':' && separator != '(') return std::nullopt;
  const std::optional<int> line = digits();
  if (!line) return std::nullopt;
  if (separator == '(' && i < text.size() && text[i] == ')') ++i;  // NVIDIA "0(12)"
  if (i < text.size() && text[i] == '(') {                          // Mesa column "(5)"
    const std::size_t close = text.find(')', i);
    if (close == std::string::npos) return std::nullopt;
    i = close + 1;
  }
  const std::size_t colon = text.find_first_not_of(" \t", i);
  if (colon == std::string::npos || text[colon] != ':') return std::nullopt;
  const std::size_t message = text.find_first_not_of(" \t", colon + 1);
  return Located{*source, *line, message == std::string::npos ? "" : text.substr(message)};
}

}  // namespace

std::string annotate_shader_log(const std::string& log, const std::vector<std::string>& files,
                                int defines_source) {
  const std::string& shader = files.empty() ? std::string() : files.front();
  std::istringstream lines(log);
  std::ostringstream annotated;
  std::string line;
  while (std::getline(lines, line)) {
    if (line.empty()) continue;
    const std::optional<Located> located = parse_location(line);
    if (!located) {
      annotated << shader << ": " << line << '\n';
      continue;
    }
    if (located->source == defines_source) {
      annotated << shader << " (injected #define " << located->line << ")";
    } else if (located->source >= 0 && located->source < static_cast<int>(files.size())) {
      annotated << files[static_cast<std::size_t>(located->source)] << ":" << located->line;
    } else {
      annotated << shader << " (source " << located->source << "):" << located->line;
    }
    annotated << ": " << located->message << '\n';
  }
  return annotated.str();
}

}  // namespace littoral::gl::detail
