// drivers/dds/options.cpp — DdsOptions and the dds[:k=v,...] parser.
#include "drivers/dds/options.h"

#include <charconv>
#include <filesystem>

namespace hrp2::dds {

DdsSecurityFiles securityFilesIn(const std::string& dir, const std::string& identity) {
  DdsSecurityFiles f;
  f.identity_ca = dir + "/identity_ca.pem";
  f.permissions_ca = dir + "/permissions_ca.pem";
  f.governance = dir + "/governance.p7s";
  f.identity_certificate = dir + "/" + identity + "_cert.pem";
  f.private_key = dir + "/" + identity + "_key.pem";
  f.permissions = dir + "/" + identity + "_permissions.p7s";
  return f;
}

std::string configDir() { return HRP2_DDS_CONFIG_DIR; }

namespace {
bool parseInt(std::string_view s, std::int64_t& out) {
  const auto* end = s.data() + s.size();
  auto [p, ec] = std::from_chars(s.data(), end, out);
  return ec == std::errc() && p == end;
}
}  // namespace

Expected<DdsOptions> parseDdsSpec(std::string_view spec, std::string_view default_identity) {
  DdsOptions o;
  o.identity = std::string(default_identity);
  if (spec.substr(0, 3) != "dds" || (spec.size() > 3 && spec[3] != ':')) {
    return makeError("dds link: spec must be 'dds[:key=value,...]', got '" + std::string(spec) + "'");
  }
  std::string_view rest = spec.size() > 4 ? spec.substr(4) : std::string_view{};
  std::string security_dir;
  // An inline XML config may contain commas: config= must then come last.
  while (!rest.empty()) {
    const auto eq = rest.find('=');
    if (eq == std::string_view::npos) return makeError("dds link: expected key=value in '" + std::string(rest) + "'");
    const std::string_view key = rest.substr(0, eq);
    std::string_view value;
    if (key == "config" && rest.substr(eq + 1, 1) == "<") {
      value = rest.substr(eq + 1);
      rest = {};
    } else {
      const auto comma = rest.find(',', eq);
      value = rest.substr(eq + 1, comma == std::string_view::npos ? std::string_view::npos : comma - eq - 1);
      rest = comma == std::string_view::npos ? std::string_view{} : rest.substr(comma + 1);
    }
    std::int64_t n = 0;
    if (key == "domain") {
      if (!parseInt(value, n) || n < 0 || n > 232) return makeError("dds link: domain must be 0..232, got '" + std::string(value) + "'");
      o.domain_id = static_cast<std::uint32_t>(n);
    } else if (key == "config") {
      if (value == "loopback") {
        o.config = configDir() + "/loopback.xml";
      } else if (value == "two-machine") {
        o.config = configDir() + "/two_machine.xml";
      } else {
        o.config = std::string(value);
      }
    } else if (key == "security") {
      security_dir = std::string(value);
    } else if (key == "identity") {
      o.identity = std::string(value);
    } else if (key == "deadline_ms" || key == "offered_deadline_ms" || key == "lease_ms") {
      if (!parseInt(value, n) || n <= 0 || n > 3'600'000) return makeError("dds link: " + std::string(key) + " must be 1..3600000");
      const std::int64_t ns = n * 1'000'000;
      if (key == "deadline_ms") o.peer_deadline_ns = ns;
      else if (key == "offered_deadline_ms") o.offered_deadline_ns = ns;
      else o.liveliness_lease_ns = ns;
    } else {
      return makeError("dds link: unknown key '" + std::string(key) + "'");
    }
  }
  if (!security_dir.empty()) {
    if (!std::filesystem::is_directory(security_dir)) return makeError("dds link: security directory '" + security_dir + "' not found");
    o.security = securityFilesIn(security_dir, o.identity);
  }
  return o;
}

}  // namespace hrp2::dds
