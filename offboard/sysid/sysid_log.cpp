// offboard/sysid/sysid_log.cpp — CSV in and out, with every refusal named.
#include "offboard/sysid/sysid_log.h"

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <sstream>

namespace hrp2::sysid {
namespace {

std::vector<std::string> splitCsv(const std::string& line) {
  std::vector<std::string> out;
  std::size_t start = 0;
  for (;;) {
    const std::size_t comma = line.find(',', start);
    std::string cell = line.substr(start, comma == std::string::npos ? std::string::npos : comma - start);
    while (!cell.empty() && (cell.back() == '\r' || cell.back() == ' ')) cell.pop_back();
    while (!cell.empty() && cell.front() == ' ') cell.erase(cell.begin());
    out.push_back(std::move(cell));
    if (comma == std::string::npos) return out;
    start = comma + 1;
  }
}

enum class Kind { kU, kQ, kQd };
struct Column {
  int joint;  // -1: t
  Kind kind;
};

}  // namespace

Expected<SysidLog> readLogCsv(const std::string& path) {
  std::ifstream in(path);
  if (!in) return makeError("log " + path + ": cannot be read");
  std::string line;
  if (!std::getline(in, line)) return makeError("log " + path + ": empty (expected a header line)");
  const std::vector<std::string> header = splitCsv(line);
  std::vector<Column> cols(header.size(), Column{-2, Kind::kU});  // -2: ignored
  SysidLog log;
  bool has_t = false;
  for (std::size_t c = 0; c < header.size(); ++c) {
    const std::string& h = header[c];
    if (h == "t") {
      cols[c] = {-1, Kind::kU};
      has_t = true;
      continue;
    }
    Kind kind;
    std::string name;
    if (h.rfind("qd_", 0) == 0) {
      kind = Kind::kQd;
      name = h.substr(3);
    } else if (h.rfind("u_", 0) == 0) {
      kind = Kind::kU;
      name = h.substr(2);
    } else if (h.rfind("q_", 0) == 0) {
      kind = Kind::kQ;
      name = h.substr(2);
    } else {
      continue;
    }
    const auto j = hal::jointIndex(name);
    if (!j) return makeError("log " + path + ": column '" + h + "' names no joint of the HRP-2");
    JointSeries& s = log.joint[static_cast<std::size_t>(*j)];
    bool& has = kind == Kind::kU ? s.has_u : kind == Kind::kQ ? s.has_q : s.has_qd;
    if (has) return makeError("log " + path + ": column '" + h + "' appears twice");
    has = true;
    cols[c] = {*j, kind};
  }
  if (!has_t) return makeError("log " + path + ": missing column 't' (time in seconds)");
  bool any = false;
  for (int j = 0; j < hal::kNumJoints; ++j) {
    const JointSeries& s = log.joint[static_cast<std::size_t>(j)];
    const std::string name(hal::joints()[static_cast<std::size_t>(j)].name);
    if (s.has_u && !s.has_q) return makeError("log " + path + ": missing column q_" + name + " (u_" + name + " has no measurement)");
    if (s.has_q && !s.has_u) return makeError("log " + path + ": missing column u_" + name + " (q_" + name + " has no command)");
    if (s.has_qd && !s.has_q) return makeError("log " + path + ": missing column q_" + name + " (qd_" + name + " alone)");
    any = any || (s.has_u && s.has_q);
  }
  if (!any) return makeError("log " + path + ": no joint has both a u_NAME and a q_NAME column");

  int line_no = 1;
  while (std::getline(in, line)) {
    ++line_no;
    if (line.empty() || line == "\r") continue;
    const std::vector<std::string> cells = splitCsv(line);
    if (cells.size() != header.size()) {
      return makeError("log " + path + " line " + std::to_string(line_no) + ": " + std::to_string(cells.size()) +
                       " fields, the header has " + std::to_string(header.size()));
    }
    for (std::size_t c = 0; c < cells.size(); ++c) {
      if (cols[c].joint == -2) continue;
      char* end = nullptr;
      const double v = std::strtod(cells[c].c_str(), &end);
      if (cells[c].empty() || end != cells[c].c_str() + cells[c].size()) {
        return makeError("log " + path + " line " + std::to_string(line_no) + ": " + header[c] + " = '" + cells[c] +
                         "' is not a number");
      }
      if (!std::isfinite(v)) {
        return makeError("log " + path + " line " + std::to_string(line_no) + ": " + header[c] + " is " +
                         (std::isnan(v) ? "NaN" : "infinite"));
      }
      if (cols[c].joint == -1) {
        if (!log.t.empty() && !(v > log.t.back())) {
          return makeError("log " + path + " line " + std::to_string(line_no) + ": t = " + cells[c] +
                           " does not increase");
        }
        log.t.push_back(v);
        continue;
      }
      JointSeries& s = log.joint[static_cast<std::size_t>(cols[c].joint)];
      (cols[c].kind == Kind::kU ? s.u : cols[c].kind == Kind::kQ ? s.q : s.qd).push_back(v);
    }
  }
  if (log.rows() < 2) return makeError("log " + path + ": fewer than two rows of data");
  return log;
}

Status writeLogCsv(const std::string& path, const SysidLog& log) {
  std::FILE* f = std::fopen(path.c_str(), "w");
  if (f == nullptr) return makeError("log " + path + ": cannot be written");
  std::fputs("t", f);
  for (std::size_t j = 0; j < log.joint.size(); ++j) {
    const JointSeries& s = log.joint[j];
    const std::string name(hal::joints()[j].name);
    if (s.has_u) std::fprintf(f, ",u_%s", name.c_str());
    if (s.has_q) std::fprintf(f, ",q_%s", name.c_str());
    if (s.has_qd) std::fprintf(f, ",qd_%s", name.c_str());
  }
  std::fputc('\n', f);
  for (std::size_t r = 0; r < log.rows(); ++r) {
    std::fprintf(f, "%.6f", log.t[r]);
    for (const JointSeries& s : log.joint) {
      if (s.has_u) std::fprintf(f, ",%.9g", s.u[r]);
      if (s.has_q) std::fprintf(f, ",%.9g", s.q[r]);
      if (s.has_qd) std::fprintf(f, ",%.7g", s.qd[r]);
    }
    std::fputc('\n', f);
  }
  const bool ok = std::fclose(f) == 0;
  if (!ok) return makeError("log " + path + ": write failed");
  return Status::Ok();
}

}  // namespace hrp2::sysid
