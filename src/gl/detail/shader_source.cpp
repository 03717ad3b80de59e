#include "gl/detail/shader_source.hpp"

#include "gl/shader_error.hpp"

#include <algorithm>
#include <optional>
#include <sstream>

namespace littoral::gl::detail {
namespace {

constexpr std::size_t kMaxIncludeDepth = 16;

bool is_directive(const std::string& line, const std::string& name) {
  std::size_t i = line.find_first_not_of(" \t");
  if (i == std::string::npos || line[i] != '#') return false;
  i = line.find_first_not_of(" \t", i + 1);
  return i != std::string::npos && line.compare(i, name.size(), name) == 0;
}

// The quoted name of an `#include "name"` line; nothing for any other line.
std::optional<std::string> include_name(const std::string& line, const std::string& where) {
  if (!is_directive(line, "include")) return std::nullopt;
  const std::size_t open = line.find_first_not_of(" \t", line.find("include") + 7);
  const std::size_t close =
      open == std::string::npos || line[open] != '"' ? std::string::npos : line.find('"', open + 1);
  if (close == std::string::npos || close == open + 1 ||
      line.find_first_not_of(" \t\r", close + 1) != std::string::npos) {
    throw ShaderError(where + ": expected #include \"file\", got: " + line);
  }
  return line.substr(open + 1, close - open - 1);
}

bool has_include(const std::string& text) {
  std::istringstream lines(text);
  std::string line;
  while (std::getline(lines, line)) {
    if (is_directive(line, "include")) return true;
  }
  return false;
}

class Assembler {
 public:
  Assembler(ShaderSource& source, const IncludeReader& read) : source_(source), read_(read) {}

  // Appends the lines of `text` as source string `number`, the first of them line `first_line`.
  void append(const std::string& text, int number, int first_line, std::string& out) {
    std::istringstream lines(text);
    std::string line;
    for (int at = first_line; std::getline(lines, line); ++at) {
      const std::string where =
          source_.files[static_cast<std::size_t>(number)] + ":" + std::to_string(at);
      const std::optional<std::string> name = include_name(line, where);
      if (!name) {
        out += line + '\n';
        continue;
      }
      const int child = open(*name, where);
      out += "#line 1 " + std::to_string(child) + '\n';
      const std::string included = read_(*name);
      if (is_directive(included.substr(0, included.find('\n')), "version")) {
        throw ShaderError(where + ": included " + *name + " must not have a #version line");
      }
      append(included, child, 1, out);
      chain_.pop_back();
      out += "#line " + std::to_string(at + 1) + ' ' + std::to_string(number) + '\n';
    }
  }

 private:
  // Numbers the included file (each inclusion its own source string) and checks the chain.
  int open(const std::string& name, const std::string& where) {
    if (std::find(chain_.begin(), chain_.end(), name) != chain_.end() || name == source_.files[0]) {
      throw ShaderError(where + ": #include \"" + name + "\" includes itself");
    }
    if (chain_.size() >= kMaxIncludeDepth) {
      throw ShaderError(where + ": #include \"" + name + "\" nests deeper than " +
                        std::to_string(kMaxIncludeDepth) + " files");
    }
    chain_.push_back(name);
    source_.files.push_back(name);
    return static_cast<int>(source_.files.size()) - 1;
  }

  ShaderSource& source_;
  const IncludeReader& read_;
  std::vector<std::string> chain_;
};

}  // namespace

ShaderSource assemble_shader_source(const std::string& file, const std::string& text,
                                    const std::vector<std::string>& defines,
                                    const IncludeReader& read_include) {
  if (text.rfind("#version", 0) != 0) {
    throw ShaderError(file + ":1: a shader must start with its #version line");
  }
  ShaderSource source{.text = {}, .files = {file}, .defines_source = -1};
  if (defines.empty() && !has_include(text)) {
    source.text = text;
    return source;
  }
  const std::size_t first_newline = text.find('\n');
  const std::string version = text.substr(0, first_newline);
  std::string body;
  if (first_newline != std::string::npos) {
    Assembler(source, read_include).append(text.substr(first_newline + 1), 0, 2, body);
  }
  source.text = version + '\n';
  if (!defines.empty()) {
    source.defines_source = static_cast<int>(source.files.size());
    source.text += "#line 1 " + std::to_string(source.defines_source) + '\n';
    for (const std::string& define : defines) source.text += "#define " + define + '\n';
    source.text += "#line 2 0\n";
  }
  source.text += body;
  return source;
}

}  // namespace littoral::gl::detail
