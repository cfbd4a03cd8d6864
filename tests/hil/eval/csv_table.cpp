// tests/hil/eval/csv_table.cpp — the CSV reader.
#include "tests/hil/eval/csv_table.h"

#include <cmath>
#include <cstdlib>
#include <fstream>
#include <sstream>

namespace hrp2::hil {
namespace {
std::vector<std::string> split(const std::string& line) {
  std::vector<std::string> out;
  std::string cell;
  std::istringstream in(line);
  while (std::getline(in, cell, ',')) out.push_back(cell);
  if (!line.empty() && line.back() == ',') out.emplace_back();
  return out;
}
}  // namespace

Expected<CsvTable> CsvTable::read(const std::string& path) {
  std::ifstream in(path);
  if (!in) return makeError(path + ": cannot open");
  CsvTable t;
  t.path_ = path;
  std::string line;
  if (!std::getline(in, line)) return makeError(path + ": empty file (no header)");
  t.header_ = split(line);
  std::size_t lineno = 1;
  while (std::getline(in, line)) {
    ++lineno;
    if (line.empty()) continue;
    auto cells = split(line);
    if (cells.size() != t.header_.size()) {
      // A log cut off mid-line by a killed process: keep what is complete.
      if (in.peek() == EOF) break;
      return makeError(path + ":" + std::to_string(lineno) + ": " + std::to_string(cells.size()) + " cells, header has " +
                       std::to_string(t.header_.size()));
    }
    std::vector<double> v(cells.size());
    for (std::size_t i = 0; i < cells.size(); ++i) {
      char* end = nullptr;
      v[i] = std::strtod(cells[i].c_str(), &end);
      if (cells[i].empty() || end != cells[i].c_str() + cells[i].size()) v[i] = std::nan("");
    }
    t.values_.push_back(std::move(v));
    t.texts_.push_back(std::move(cells));
  }
  if (t.values_.empty()) return makeError(path + ": no data rows");
  return t;
}

Expected<int> CsvTable::column(const std::string& name) const {
  for (std::size_t i = 0; i < header_.size(); ++i) {
    if (header_[i] == name) return static_cast<int>(i);
  }
  return makeError(path_ + ": no column '" + name + "'");
}

}  // namespace hrp2::hil
