// offboard/render/target_schedule.cpp — the targets CSV and its lookup.
#include "offboard/render/target_schedule.h"

#include <algorithm>
#include <cerrno>
#include <cstring>
#include <fstream>
#include <unordered_map>

#include "offboard/render/csv_fields.h"

namespace hrp2::render {

void TargetSchedule::add(Hand hand, double t, const Vec3& p) {
  auto& v = rows_[static_cast<std::size_t>(hand)];
  const auto it = std::upper_bound(v.begin(), v.end(), t, [](double a, const Row& r) { return a < r.t; });
  v.insert(it, Row{t, p});
}

std::optional<TargetSchedule::Vec3> TargetSchedule::at(Hand hand, double time) const {
  const auto& v = rows_[static_cast<std::size_t>(hand)];
  const auto it = std::upper_bound(v.begin(), v.end(), time, [](double a, const Row& r) { return a < r.t; });
  if (it == v.begin()) return std::nullopt;
  return std::prev(it)->p;
}

Expected<TargetSchedule> readTargets(const std::string& path) {
  std::ifstream in(path);
  if (!in) return makeError(path + ": cannot open (" + std::strerror(errno) + ")");
  std::string header;
  if (!std::getline(in, header) || header.empty()) return makeError(path + ": empty (no header line)");
  const std::vector<std::string_view> names = splitCsv(header);
  std::unordered_map<std::string_view, std::size_t> col;
  for (std::size_t i = 0; i < names.size(); ++i) col.emplace(names[i], i);
  std::array<std::size_t, 5> c{};
  const char* wanted[5] = {"t", "name", "x", "y", "z"};
  for (std::size_t k = 0; k < 5; ++k) {
    const auto it = col.find(wanted[k]);
    if (it == col.end()) return makeError(path + ": missing column '" + wanted[k] + "'");
    c[k] = it->second;
  }
  TargetSchedule s;
  std::string line;
  int line_no = 1;
  while (std::getline(in, line)) {
    ++line_no;
    if (line.empty() || line == "\r") continue;
    const std::vector<std::string_view> f = splitCsv(line);
    const std::string where = path + ": line " + std::to_string(line_no);
    if (f.size() < names.size()) return makeError(where + " has " + std::to_string(f.size()) + " fields, the header " + std::to_string(names.size()));
    Hand hand;
    if (f[c[1]] == "right_hand") hand = Hand::kRight;
    else if (f[c[1]] == "left_hand") hand = Hand::kLeft;
    else return makeError(where + ": unknown target '" + std::string(f[c[1]]) + "' (right_hand or left_hand)");
    double t = 0;
    TargetSchedule::Vec3 p{};
    if (!parseNumber(f[c[0]], t)) return makeError(where + ": t is not a number");
    for (std::size_t k = 0; k < 3; ++k)
      if (!parseNumber(f[c[2 + k]], p[k])) return makeError(where + ": " + wanted[2 + k] + " is not a number");
    s.add(hand, t, p);
  }
  if (s.empty()) return makeError(path + ": no target rows");
  return s;
}

}  // namespace hrp2::render
