#include "scene/detail/toml_reader.hpp"

#include "core/closest_match.hpp"
#include "core/error.hpp"

#include <algorithm>
#include <array>
#include <charconv>
#include <cmath>
#include <limits>
#include <sstream>

namespace littoral::detail {
namespace {

// The shortest text that reads back as the same double (0.1, not 0.10000000000000001).
std::string format_number(double value) {
  std::array<char, 32> text{};
  const auto result = std::to_chars(text.data(), text.data() + text.size(), value);
  return std::string(text.data(), result.ptr);
}

const char* type_name(const toml::node& node) {
  switch (node.type()) {
    case toml::node_type::table: return "a table";
    case toml::node_type::array: return "an array";
    case toml::node_type::string: return "a string";
    case toml::node_type::integer: return "an integer";
    case toml::node_type::floating_point: return "a floating-point number";
    case toml::node_type::boolean: return "a boolean";
    case toml::node_type::date: return "a date";
    case toml::node_type::time: return "a time";
    case toml::node_type::date_time: return "a date-time";
    case toml::node_type::none: break;
  }
  return "nothing";
}

}  // namespace

bool NumberRange::contains(double value) const {
  const bool above = min_open ? value > min : value >= min;
  const bool below = max_open ? value < max : value <= max;
  return above && below;
}

std::string NumberRange::describe() const {
  std::string text = "a number in ";
  text += min_open ? "(" : "[";
  text += format_number(min) + ", " + format_number(max);
  text += max_open ? ")" : "]";
  if (!unit.empty()) text += " " + std::string(unit);
  return text;
}

TomlTableReader::TomlTableReader(const toml::table& table, std::string prefix,
                                 const TomlSource& source)
    : table_(&table), prefix_(std::move(prefix)), source_(&source) {}

bool TomlTableReader::has(std::string_view key) const { return table_->contains(key); }

int TomlTableReader::line() const { return static_cast<int>(table_->source().begin.line); }

int TomlTableReader::line_of(std::string_view key) const {
  const toml::node* node = table_->get(key);
  return node ? static_cast<int>(node->source().begin.line) : line();
}

std::string TomlTableReader::dotted(std::string_view key) const {
  return prefix_.empty() ? std::string(key) : prefix_ + "." + std::string(key);
}

std::string TomlTableReader::value_text(std::string_view key) const {
  const toml::node* node = table_->get(key);
  if (!node) return "<missing>";
  if (const auto* text = node->as_string()) return "\"" + text->get() + "\"";
  std::ostringstream out;
  node->visit([&out](const auto& value) { out << value; });
  std::string text = out.str();
  if (text.size() > 60) text = text.substr(0, 57) + "...";
  return text;
}

void TomlTableReader::fail(std::string_view key, const std::string& message) const {
  throw SceneError(source_->file, line_of(key), dotted(key), message);
}

void TomlTableReader::fail_value(std::string_view key, const std::string& expected) const {
  fail(key, "key '" + dotted(key) + "' = " + value_text(key) + ": expected " + expected);
}

const toml::node* TomlTableReader::take(std::string_view key) {
  consumed_.emplace(key);
  if (source_->keys_read) source_->keys_read->insert(dotted(key));
  return table_->get(key);
}

const toml::node& TomlTableReader::take_required(std::string_view key, std::string_view expected) {
  const toml::node* node = take(key);
  if (!node) {
    const std::string where = prefix_.empty() ? "the scene file" : "table [" + prefix_ + "]";
    throw SceneError(source_->file, line(), dotted(key),
                     where + " has no key '" + std::string(key) + "'; expected " +
                         std::string(expected));
  }
  return *node;
}

double TomlTableReader::number(std::string_view key, const NumberRange& range) {
  const toml::node& node = take_required(key, range.describe());
  double value = 0.0;
  if (const auto* integer = node.as_integer()) {
    value = static_cast<double>(integer->get());
  } else if (const auto* floating = node.as_floating_point()) {
    value = floating->get();
  } else {
    fail_value(key, range.describe() + ", not " + type_name(node));
  }
  if (!std::isfinite(value)) fail_value(key, "a finite number: " + range.describe());
  if (!range.contains(value)) fail_value(key, range.describe());
  return value;
}

double TomlTableReader::number_or(std::string_view key, double fallback, const NumberRange& range) {
  return has(key) ? number(key, range) : (take(key), fallback);
}

std::optional<double> TomlTableReader::optional_number(std::string_view key,
                                                       const NumberRange& range) {
  if (!has(key)) {
    take(key);
    return std::nullopt;
  }
  return number(key, range);
}

std::int64_t TomlTableReader::integer_or(std::string_view key, std::int64_t fallback,
                                         std::int64_t min, std::int64_t max) {
  const toml::node* node = take(key);
  if (!node) return fallback;
  const std::string expected =
      "an integer in [" + std::to_string(min) + ", " + std::to_string(max) + "]";
  const auto* integer = node->as_integer();
  if (!integer) fail_value(key, expected + ", not " + type_name(*node));
  const std::int64_t value = integer->get();
  if (value < min || value > max) fail_value(key, expected);
  return value;
}

bool TomlTableReader::boolean_or(std::string_view key, bool fallback) {
  const toml::node* node = take(key);
  if (!node) return fallback;
  const auto* boolean = node->as_boolean();
  if (!boolean) fail_value(key, std::string("true or false, not ") + type_name(*node));
  return boolean->get();
}

std::string TomlTableReader::string(std::string_view key, std::string_view expected) {
  const toml::node& node = take_required(key, expected);
  const auto* text = node.as_string();
  if (!text) fail_value(key, std::string(expected) + ", not " + type_name(node));
  if (text->get().empty()) fail_value(key, std::string(expected) + ", not an empty string");
  return text->get();
}

std::optional<std::string> TomlTableReader::optional_string(std::string_view key,
                                                            std::string_view expected) {
  if (!has(key)) {
    take(key);
    return std::nullopt;
  }
  return string(key, expected);
}

std::vector<std::string> TomlTableReader::string_array(std::string_view key,
                                                       std::string_view expected) {
  const toml::node& node = take_required(key, expected);
  const auto* array = node.as_array();
  if (!array) fail_value(key, std::string(expected) + ", not " + type_name(node));
  std::vector<std::string> values;
  for (const toml::node& element : *array) {
    const auto* text = element.as_string();
    if (!text) fail_value(key, std::string(expected) + " (every element a string)");
    values.push_back(text->get());
  }
  return values;
}

std::optional<std::vector<std::string>> TomlTableReader::optional_string_array(
    std::string_view key, std::string_view expected) {
  if (!has(key)) {
    take(key);
    return std::nullopt;
  }
  return string_array(key, expected);
}

std::optional<std::vector<double>> TomlTableReader::optional_number_array(
    std::string_view key, const NumberRange& range, std::size_t max_count) {
  const std::string expected = "an array of at most " + std::to_string(max_count) +
                               " numbers, each " + range.describe();
  const toml::node* node = take(key);
  if (!node) return std::nullopt;
  const auto* array = node->as_array();
  if (!array || array->size() > max_count) fail_value(key, expected);
  std::vector<double> values;
  for (const toml::node& element : *array) {
    double value = 0.0;
    if (const auto* integer = element.as_integer()) {
      value = static_cast<double>(integer->get());
    } else if (const auto* floating = element.as_floating_point()) {
      value = floating->get();
    } else {
      fail_value(key, expected);
    }
    if (!std::isfinite(value) || !range.contains(value)) fail_value(key, expected);
    values.push_back(value);
  }
  return values;
}

std::size_t TomlTableReader::choice(std::string_view key, std::span<const std::string_view> names,
                                    std::size_t fallback_index) {
  std::string expected = "one of";
  for (std::size_t i = 0; i < names.size(); ++i) {
    expected += (i == 0 ? " \"" : ", \"") + std::string(names[i]) + "\"";
  }
  const toml::node* node = take(key);
  if (!node) return fallback_index;
  const auto* text = node->as_string();
  if (!text) fail_value(key, expected);
  const auto found = std::find(names.begin(), names.end(), text->get());
  if (found == names.end()) {
    if (auto suggestion = closest_match(text->get(), names)) {
      fail_value(key, expected + " (did you mean \"" + *suggestion + "\"?)");
    }
    fail_value(key, expected);
  }
  return static_cast<std::size_t>(found - names.begin());
}

TomlTableReader TomlTableReader::table(std::string_view key, std::string_view expected) {
  const toml::node& node = take_required(key, expected);
  const auto* sub = node.as_table();
  if (!sub) fail_value(key, std::string(expected) + ", not " + type_name(node));
  return TomlTableReader(*sub, dotted(key), *source_);
}

std::optional<TomlTableReader> TomlTableReader::optional_table(std::string_view key) {
  const toml::node* node = take(key);
  if (!node) return std::nullopt;
  const auto* sub = node->as_table();
  if (!sub) fail_value(key, std::string("a table, not ") + type_name(*node));
  return TomlTableReader(*sub, dotted(key), *source_);
}

std::vector<TomlTableReader> TomlTableReader::array_of_tables(std::string_view key,
                                                              std::string_view expected) {
  const toml::node& node = take_required(key, expected);
  const auto* array = node.as_array();
  if (!array || !array->is_array_of_tables() || array->empty()) {
    fail_value(key, std::string(expected));
  }
  std::vector<TomlTableReader> tables;
  for (std::size_t i = 0; i < array->size(); ++i) {
    const toml::table* element = array->get_as<toml::table>(i);
    if (!element) fail_value(key, std::string(expected));
    tables.emplace_back(*element, dotted(key) + "[" + std::to_string(i) + "]", *source_);
  }
  return tables;
}

void TomlTableReader::finish() const {
  std::vector<std::string_view> known(consumed_.begin(), consumed_.end());
  const toml::key* first_unknown = nullptr;
  for (const auto& [key, node] : *table_) {
    if (consumed_.contains(key.str())) continue;
    if (!first_unknown || key.source().begin < first_unknown->source().begin) {
      first_unknown = &key;
    }
  }
  if (!first_unknown) return;
  const std::string name(first_unknown->str());
  std::string message = "unknown key '" + dotted(name) + "'";
  if (auto suggestion = closest_match(name, known)) {
    message += "; did you mean '" + dotted(*suggestion) + "'?";
  } else {
    message += "; known keys here:";
    for (const std::string_view candidate : known) message += " " + std::string(candidate);
  }
  throw SceneError(source_->file, static_cast<int>(first_unknown->source().begin.line),
                   dotted(name), message);
}

bool is_virtual_path(const std::string& path) { return path.rfind("/vsi", 0) == 0; }

std::string existing_file(TomlTableReader& table, std::string_view key, std::string_view expected,
                          const std::filesystem::path& scene_dir) {
  const std::string text = table.string(key, expected);
  if (is_virtual_path(text)) return text;
  const std::filesystem::path resolved = (scene_dir / text).lexically_normal();
  std::error_code error;
  if (!std::filesystem::is_regular_file(resolved, error)) {
    table.fail_value(key, std::string(expected) + "; no such file: " + resolved.string());
  }
  return resolved.string();
}

}  // namespace littoral::detail
