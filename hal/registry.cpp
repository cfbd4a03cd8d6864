// hal/registry.cpp — backend lookup and argument splitting.
#include "hal/registry.h"

#include <charconv>
#include <cstdlib>

namespace hrp2::hal {

void Registry::add(std::string name, std::string help, BackendFactory factory) {
  entries_[std::move(name)] = Entry{std::move(help), std::move(factory)};
}

std::vector<std::string> Registry::names() const {
  std::vector<std::string> out;
  for (const auto& [name, e] : entries_) out.push_back(name);
  return out;
}

std::string Registry::help() const {
  std::string out;
  for (const auto& [name, e] : entries_) out += "  " + name + ": " + e.help + "\n";
  return out;
}

Expected<std::unique_ptr<Backend>> Registry::create(std::string_view spec, const BackendContext& ctx) const {
  const auto colon = spec.find(':');
  const std::string_view name = spec.substr(0, colon);
  const std::string_view args = colon == std::string_view::npos ? std::string_view{} : spec.substr(colon + 1);
  const auto it = entries_.find(name);
  if (it == entries_.end()) {
    std::string known;
    for (const auto& n : names()) known += (known.empty() ? "" : ", ") + n;
    return makeError("unknown HAL backend '" + std::string(name) + "' (this build has: " + known + ")");
  }
  return it->second.factory(args, ctx);
}

Expected<BackendArgs> parseArgs(std::string_view args, std::string_view backend) {
  BackendArgs out;
  std::size_t pos = 0;
  while (pos <= args.size() && !args.empty()) {
    const std::size_t comma = args.find(',', pos);
    const std::string_view item = args.substr(pos, comma == std::string_view::npos ? std::string_view::npos : comma - pos);
    if (item.empty()) {
      return makeError(std::string(backend) + ": empty item in arguments '" + std::string(args) + "'");
    }
    const std::size_t eq = item.find('=');
    if (eq == std::string_view::npos) {
      out.positional.emplace_back(item);
    } else {
      if (eq == 0) return makeError(std::string(backend) + ": argument '" + std::string(item) + "' has no key");
      out.named[std::string(item.substr(0, eq))] = std::string(item.substr(eq + 1));
    }
    if (comma == std::string_view::npos) break;
    pos = comma + 1;
  }
  return out;
}

Expected<double> BackendArgs::number(std::string_view key, double fallback, std::string_view backend) const {
  const auto it = named.find(key);
  if (it == named.end()) return fallback;
  const std::string& text = it->second;
  char* end = nullptr;
  const double v = std::strtod(text.c_str(), &end);
  if (text.empty() || end != text.c_str() + text.size()) {
    return makeError(std::string(backend) + ": argument " + std::string(key) + "='" + text + "' is not a number");
  }
  return v;
}

}  // namespace hrp2::hal
