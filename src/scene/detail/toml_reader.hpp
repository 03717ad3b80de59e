#pragma once
// Reads one TOML table key by key, checking type and range as it goes, and rejects the keys it
// was never asked for. Every error is a SceneError naming file, line, dotted key, the value and
// what was expected. Used by scene_reader.cpp; not part of the public interface.

#include <toml++/toml.h>

#include <cstdint>
#include <filesystem>
#include <optional>
#include <set>
#include <span>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

namespace littoral::detail {

// A closed or open interval of admissible values, with the unit used in messages.
struct NumberRange {
  double min;
  double max;
  std::string_view unit;  // e.g. "degrees", "metres"; empty for none
  bool min_open = false;
  bool max_open = false;

  bool contains(double value) const;
  std::string describe() const;  // "a number in (0, 180] degrees"
};

struct TomlSource {
  std::filesystem::path file;
  std::set<std::string>* keys_read = nullptr;  // when set, every dotted key read is recorded
};

class TomlTableReader {
 public:
  TomlTableReader(const toml::table& table, std::string prefix, const TomlSource& source);

  bool has(std::string_view key) const;
  int line() const;
  int line_of(std::string_view key) const;
  std::string dotted(std::string_view key) const;

  double number(std::string_view key, const NumberRange& range);
  double number_or(std::string_view key, double fallback, const NumberRange& range);
  std::optional<double> optional_number(std::string_view key, const NumberRange& range);
  std::int64_t integer_or(std::string_view key, std::int64_t fallback, std::int64_t min,
                          std::int64_t max);
  bool boolean_or(std::string_view key, bool fallback);
  std::string string(std::string_view key, std::string_view expected);
  std::optional<std::string> optional_string(std::string_view key, std::string_view expected);
  std::vector<std::string> string_array(std::string_view key, std::string_view expected);
  std::optional<std::vector<std::string>> optional_string_array(std::string_view key,
                                                                std::string_view expected);
  // An array of numbers, each in `range`, of at most `max_count` elements.
  std::optional<std::vector<double>> optional_number_array(std::string_view key,
                                                           const NumberRange& range,
                                                           std::size_t max_count);

  // A string that must be one of `names`; returns its index.
  std::size_t choice(std::string_view key, std::span<const std::string_view> names,
                     std::size_t fallback_index);

  TomlTableReader table(std::string_view key, std::string_view expected);
  std::optional<TomlTableReader> optional_table(std::string_view key);
  std::vector<TomlTableReader> array_of_tables(std::string_view key, std::string_view expected);

  // Throws for the first key (in file order) that no accessor above has read.
  void finish() const;

  [[noreturn]] void fail(std::string_view key, const std::string& message) const;
  // "key 'a.b' = VALUE: expected EXPECTED"
  [[noreturn]] void fail_value(std::string_view key, const std::string& expected) const;

 private:
  const toml::node* take(std::string_view key);
  const toml::node& take_required(std::string_view key, std::string_view expected);
  std::string value_text(std::string_view key) const;

  const toml::table* table_;
  std::string prefix_;
  const TomlSource* source_;
  std::set<std::string, std::less<>> consumed_;
};

bool is_virtual_path(const std::string& path);  // a GDAL /vsi... path

// A path relative to the scene file, which must exist (GDAL virtual paths are passed through).
std::string existing_file(TomlTableReader& table, std::string_view key, std::string_view expected,
                          const std::filesystem::path& scene_dir);

}  // namespace littoral::detail
