#pragma once
// The cells of one line of a simple CSV table (comma-separated, no quoting), each trimmed of
// surrounding blanks: what the project's data tables (materials, atmosphere) are written in.

#include <sstream>
#include <string>
#include <vector>

namespace littoral {

inline std::vector<std::string> csv_cells(const std::string& line) {
  std::vector<std::string> cells;
  std::stringstream stream(line);
  std::string cell;
  while (std::getline(stream, cell, ',')) {
    const auto a = cell.find_first_not_of(" \t\r"), b = cell.find_last_not_of(" \t\r");
    cells.push_back(a == std::string::npos ? std::string() : cell.substr(a, b - a + 1));
  }
  return cells;
}

}  // namespace littoral
