// offboard/launch/text_file.h — a child's output file, whole or by lines.
//
// The launcher reads what its children wrote (their summary lines, their
// human summaries to show, the last error line) after they ended; a file
// that does not exist reads as empty.
#pragma once

#include <fstream>
#include <iterator>
#include <string>
#include <vector>

namespace hrp2::launch {

inline std::string readText(const std::string& path) {
  std::ifstream in(path);
  return std::string(std::istreambuf_iterator<char>(in), {});
}

inline std::vector<std::string> readLines(const std::string& path) {
  std::vector<std::string> out;
  std::ifstream in(path);
  std::string l;
  while (std::getline(in, l)) out.push_back(l);
  return out;
}

}  // namespace hrp2::launch
