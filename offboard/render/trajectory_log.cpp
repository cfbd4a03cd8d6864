// offboard/render/trajectory_log.cpp — runtime log -> qpos samples.
#include "offboard/render/trajectory_log.h"

#include <algorithm>
#include <cerrno>
#include <cmath>
#include <cstring>
#include <fstream>
#include <unordered_map>

#include "offboard/render/csv_fields.h"

namespace hrp2::render {

std::size_t Trajectory::indexAt(double time) const {
  const auto it = std::upper_bound(t.begin(), t.end(), time);
  return it == t.begin() ? 0 : static_cast<std::size_t>(it - t.begin()) - 1;
}

Expected<Trajectory> readTrajectory(const std::string& path, double from, double to) {
  std::ifstream in(path);
  if (!in) return makeError(path + ": cannot open (" + std::strerror(errno) + ")");
  std::string header;
  if (!std::getline(in, header) || header.empty()) return makeError(path + ": empty (no header line)");
  const std::vector<std::string_view> names = splitCsv(header);
  std::unordered_map<std::string_view, std::size_t> col;
  for (std::size_t i = 0; i < names.size(); ++i) col.emplace(names[i], i);

  // qpos index -> column index; the time column.
  std::vector<std::string> wanted = {"base_x", "base_y", "base_z", "base_qw", "base_qx", "base_qy", "base_qz"};
  for (int j = 0; j < hal::kNumJoints; ++j) wanted.push_back("q" + std::to_string(j));
  std::array<std::size_t, kQposSize> qcol{};
  for (int k = 0; k < kQposSize; ++k) {
    const auto it = col.find(wanted[static_cast<std::size_t>(k)]);
    if (it == col.end()) return makeError(path + ": missing column '" + wanted[static_cast<std::size_t>(k)] + "'");
    qcol[static_cast<std::size_t>(k)] = it->second;
  }
  const auto tit = col.find("t_s");
  if (tit == col.end()) return makeError(path + ": missing column 't_s'");
  const std::size_t tcol = tit->second;
  const auto mit = col.find("mode");

  Trajectory tr;
  std::string line;
  std::string pending_error;  // a bad row is an error unless it is the (partial) last line
  int line_no = 1;
  while (std::getline(in, line)) {
    ++line_no;
    if (!pending_error.empty()) return makeError(pending_error);
    if (line.empty()) continue;
    const std::vector<std::string_view> f = splitCsv(line);
    if (f.size() < names.size()) {
      pending_error = path + ": line " + std::to_string(line_no) + " has " + std::to_string(f.size()) + " fields, the header " +
                      std::to_string(names.size());
      continue;
    }
    double t = 0;
    if (!parseNumber(f[tcol], t)) return makeError(path + ": line " + std::to_string(line_no) + ": t_s is not a number");
    if (!std::isnan(from) && t < from) continue;
    if (!std::isnan(to) && t > to) break;
    Qpos q{};
    for (int k = 0; k < kQposSize; ++k) {
      const std::size_t c = qcol[static_cast<std::size_t>(k)];
      if (!parseNumber(f[c], q[static_cast<std::size_t>(k)]))
        return makeError(path + ": line " + std::to_string(line_no) + ": " + std::string(names[c]) + " is not a number");
    }
    const double n = std::sqrt(q[3] * q[3] + q[4] * q[4] + q[5] * q[5] + q[6] * q[6]);
    if (n < 0.5) return makeError(path + ": line " + std::to_string(line_no) + ": the base quaternion is not a rotation");
    for (int k = 3; k < 7; ++k) q[static_cast<std::size_t>(k)] /= n;
    if (!tr.t.empty() && t < tr.t.back())
      return makeError(path + ": line " + std::to_string(line_no) + ": t_s goes backwards");
    tr.t.push_back(t);
    tr.qpos.push_back(q);
    tr.mode.emplace_back(mit == col.end() ? std::string_view{} : f[mit->second]);
  }
  if (tr.t.empty()) {
    if (line_no == 1) return makeError(path + ": no data rows (header only)");
    return makeError(path + ": no rows with t_s in the window");
  }
  return tr;
}

}  // namespace hrp2::render
