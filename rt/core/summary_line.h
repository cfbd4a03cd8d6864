// rt/core/summary_line.h — one machine-readable line per process: "TAG key=value ...".
//
// Owns the format every binary ends its run with (hrp2-rt's RTSUMMARY,
// hrp2-mpc's MPCSUMMARY, hrp2-sim's SIMSUMMARY) and its one reader:
//   SummaryFields  the ordered list of (key, value) a binary fills, written
//                  as the line by one loop; the human summary is written
//                  from the same values (expand(): "{key}" in a text).
//                  Keys are [a-z0-9_]; a value never contains a blank (one
//                  is written '_'), an empty value is written '-'.
//   SummaryLine    the parser a script or the launcher reads such a line
//                  back with: the last "TAG ..." line of an output, a map,
//                  typed getters, and one clear error line naming the tag
//                  and the key when a key is missing or its value is not of
//                  the type asked for. Nothing ever parses the prose.
// Not for the RT path (it allocates).
#pragma once

#include <cstdint>
#include <map>
#include <string>
#include <string_view>
#include <type_traits>
#include <utility>
#include <vector>

#include "rt/core/error.h"

namespace hrp2::rt {

class SummaryFields {
 public:
  // A key given twice keeps its first value (tests check every line parses).
  void add(std::string_view key, std::string_view value);
  void add(std::string_view key, const char* value) { add(key, std::string_view(value)); }
  void add(std::string_view key, const std::string& value) { add(key, std::string_view(value)); }
  template <class T>
    requires(std::is_integral_v<T> && !std::is_same_v<T, bool>)
  void add(std::string_view key, T value) {
    add(key, std::string_view(std::to_string(value)));
  }
  void add(std::string_view key, bool value) { add(key, std::string_view(value ? "1" : "0")); }
  // A number with `decimals` digits after the point ("%.*f").
  void add(std::string_view key, double value, int decimals);

  // The value of `key`, or null.
  const std::string* find(std::string_view key) const;
  const std::vector<std::pair<std::string, std::string>>& items() const noexcept { return items_; }
  // "TAG k=v k=v ..." (no newline).
  std::string line(std::string_view tag) const;
  // `text` with every "{key}" replaced by that key's value ("{?key}" where
  // there is no such key: a test catches it).
  std::string expand(std::string_view text) const;

 private:
  std::vector<std::pair<std::string, std::string>> items_;
};

class SummaryLine {
 public:
  // "TAG k=v k=v": the tag first, items separated by blanks; refuses an item
  // that is not k=v, a key that is not [a-z0-9_], and a key given twice.
  static Expected<SummaryLine> parse(std::string_view line, std::string_view tag);
  // The last line of `text` (a process's output) that starts with "TAG ".
  static Expected<SummaryLine> find(std::string_view text, std::string_view tag);

  const std::string& tag() const noexcept { return tag_; }
  bool has(std::string_view key) const { return items_.find(key) != items_.end(); }
  Expected<std::string> text(std::string_view key) const;
  // A finite decimal number.
  Expected<double> number(std::string_view key) const;
  // A decimal integer (no fraction, no exponent).
  Expected<std::int64_t> integer(std::string_view key) const;
  // 0 or 1.
  Expected<bool> flag(std::string_view key) const;
  // The items whose key starts with `prefix`, with the prefix cut (the
  // in-process robot's "robot_ticks" in MPCSUMMARY -> "ticks", as in RTSUMMARY).
  SummaryLine withPrefix(std::string_view prefix) const;
  const std::map<std::string, std::string, std::less<>>& items() const noexcept { return items_; }

 private:
  Error missing(std::string_view key) const;
  std::string tag_;
  std::map<std::string, std::string, std::less<>> items_;
};

}  // namespace hrp2::rt
