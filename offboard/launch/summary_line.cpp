// offboard/launch/summary_line.cpp — key=value lines.
#include "offboard/launch/summary_line.h"

#include <fstream>
#include <sstream>

#include "offboard/csv/csv_table.h"

namespace hrp2::launch {

Expected<Summary> parseSummaryLine(const std::string& line, std::size_t tag_words) {
  Summary out;
  std::istringstream in(line);
  std::string word;
  for (std::size_t i = 0; i < tag_words; ++i) in >> word;  // the tag
  while (in >> word) {
    const auto eq = word.find('=');
    if (eq == std::string::npos || eq == 0) return makeError("summary line: '" + word + "' is not key=value");
    out[word.substr(0, eq)] = word.substr(eq + 1);
  }
  return out;
}

Expected<Summary> readSummaryLine(const std::string& path, const std::string& tag) {
  std::ifstream in(path);
  if (!in) return makeError(path + ": cannot open");
  std::string line, last;
  while (std::getline(in, line)) {
    if (line.rfind(tag + " ", 0) == 0) last = line;
  }
  if (last.empty()) return makeError(path + ": no " + tag + " line (did the process finish?)");
  std::size_t words = 1;
  for (char c : tag) words += c == ' ' ? 1 : 0;
  return parseSummaryLine(last, words);
}

Expected<double> summaryNumber(const Summary& s, const std::string& key) {
  const auto it = s.find(key);
  if (it == s.end()) return makeError("the summary has no '" + key + "'");
  const auto v = csv::parseNumber(it->second);
  if (!v) return makeError("the summary's '" + key + "' is not a number: " + it->second);
  return *v;
}

}  // namespace hrp2::launch
