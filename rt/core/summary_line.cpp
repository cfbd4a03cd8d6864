// rt/core/summary_line.cpp — writing and reading "TAG key=value ..." lines.
#include "rt/core/summary_line.h"

#include <charconv>
#include <cstdio>

#include "rt/core/spec_args.h"

namespace hrp2::rt {
namespace {

bool validKey(std::string_view k) {
  if (k.empty()) return false;
  for (const char c : k) {
    if (!((c >= 'a' && c <= 'z') || (c >= '0' && c <= '9') || c == '_')) return false;
  }
  return true;
}

bool blank(char c) { return c == ' ' || c == '\t' || c == '\n' || c == '\r'; }

}  // namespace

void SummaryFields::add(std::string_view key, std::string_view value) {
  if (find(key) != nullptr) return;
  std::string v(value);
  for (char& c : v)
    if (blank(c)) c = '_';
  if (v.empty()) v = "-";
  items_.emplace_back(std::string(key), std::move(v));
}

void SummaryFields::add(std::string_view key, double value, int decimals) {
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.*f", decimals, value);
  add(key, std::string_view(buf));
}

const std::string* SummaryFields::find(std::string_view key) const {
  for (const auto& [k, v] : items_)
    if (k == key) return &v;
  return nullptr;
}

std::string SummaryFields::line(std::string_view tag) const {
  std::string out(tag);
  for (const auto& [k, v] : items_) {
    out += ' ';
    out += k;
    out += '=';
    out += v;
  }
  return out;
}

std::string SummaryFields::expand(std::string_view text) const {
  std::string out;
  std::size_t i = 0;
  while (i < text.size()) {
    const std::size_t open = text.find('{', i);
    const std::size_t close = open == std::string_view::npos ? open : text.find('}', open);
    if (close == std::string_view::npos) {
      out += text.substr(i);
      break;
    }
    out += text.substr(i, open - i);
    const std::string_view key = text.substr(open + 1, close - open - 1);
    if (const std::string* v = find(key)) out += *v;
    else out += "{?" + std::string(key) + "}";
    i = close + 1;
  }
  return out;
}

Expected<SummaryLine> SummaryLine::parse(std::string_view line, std::string_view tag) {
  while (!line.empty() && blank(line.back())) line.remove_suffix(1);
  const std::string t(tag);
  if (line != tag && !(line.size() > tag.size() && line.starts_with(tag) && line[tag.size()] == ' ')) {
    return makeError(ErrorCode::kInvalid, t + ": not a " + t + " line: '" + std::string(line.substr(0, 40)) + "'");
  }
  SummaryLine out;
  out.tag_ = t;
  std::size_t i = tag.size();
  while (i < line.size()) {
    while (i < line.size() && blank(line[i])) ++i;
    if (i >= line.size()) break;
    std::size_t end = i;
    while (end < line.size() && !blank(line[end])) ++end;
    const std::string_view item = line.substr(i, end - i);
    i = end;
    const std::size_t eq = item.find('=');
    if (eq == std::string_view::npos || eq == 0 || eq + 1 == item.size()) {
      return makeError(ErrorCode::kInvalid, t + ": item '" + std::string(item) + "' is not key=value");
    }
    const std::string_view key = item.substr(0, eq);
    if (!validKey(key)) return makeError(ErrorCode::kInvalid, t + ": key '" + std::string(key) + "' is not [a-z0-9_]");
    if (!out.items_.emplace(std::string(key), std::string(item.substr(eq + 1))).second) {
      return makeError(ErrorCode::kInvalid, t + ": key '" + std::string(key) + "' given twice");
    }
  }
  return out;
}

Expected<SummaryLine> SummaryLine::find(std::string_view text, std::string_view tag) {
  std::string_view last;
  bool found = false;
  std::size_t i = 0;
  while (i <= text.size()) {
    std::size_t nl = text.find('\n', i);
    if (nl == std::string_view::npos) nl = text.size();
    const std::string_view line = text.substr(i, nl - i);
    if (line.size() >= tag.size() && line.starts_with(tag) && (line.size() == tag.size() || line[tag.size()] == ' ')) {
      last = line;
      found = true;
    }
    i = nl + 1;
  }
  if (!found) return makeError(ErrorCode::kInvalid, std::string(tag) + ": no " + std::string(tag) + " line in the output");
  return parse(last, tag);
}

Error SummaryLine::missing(std::string_view key) const {
  return makeError(ErrorCode::kInvalid, tag_ + ": no key '" + std::string(key) + "'");
}

Expected<std::string> SummaryLine::text(std::string_view key) const {
  const auto it = items_.find(key);
  if (it == items_.end()) return missing(key);
  return it->second;
}

Expected<double> SummaryLine::number(std::string_view key) const {
  const auto it = items_.find(key);
  if (it == items_.end()) return missing(key);
  auto v = parseFiniteNumber(it->second);
  if (!v) return makeError(ErrorCode::kInvalid, tag_ + ": " + it->first + "='" + it->second + "' is not a finite number");
  return *v;
}

Expected<std::int64_t> SummaryLine::integer(std::string_view key) const {
  const auto it = items_.find(key);
  if (it == items_.end()) return missing(key);
  const std::string& s = it->second;
  std::int64_t v = 0;
  const auto [end, ec] = std::from_chars(s.data(), s.data() + s.size(), v);
  if (ec != std::errc() || end != s.data() + s.size()) {
    return makeError(ErrorCode::kInvalid, tag_ + ": " + it->first + "='" + s + "' is not an integer");
  }
  return v;
}

Expected<bool> SummaryLine::flag(std::string_view key) const {
  const auto it = items_.find(key);
  if (it == items_.end()) return missing(key);
  if (it->second == "0") return false;
  if (it->second == "1") return true;
  return makeError(ErrorCode::kInvalid, tag_ + ": " + it->first + "='" + it->second + "' is not 0 or 1");
}

SummaryLine SummaryLine::withPrefix(std::string_view prefix) const {
  SummaryLine out;
  out.tag_ = tag_ + " (" + std::string(prefix) + "*)";
  for (const auto& [k, v] : items_) {
    if (k.size() > prefix.size() && std::string_view(k).starts_with(prefix)) out.items_.emplace(k.substr(prefix.size()), v);
  }
  return out;
}

}  // namespace hrp2::rt
