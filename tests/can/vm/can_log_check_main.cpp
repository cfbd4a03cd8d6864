// tests/can/vm/can_log_check_main.cpp — can-log-check: checks a candump -L
// log for the CiA 402 sequence (see candump_log.h). Buses and nodes come
// from the HAL description; interfaces are given in bus-id order.
//
//   can-log-check LOG --period-ms 5 [--emcy BUS:NODE:CODE] [--bus-off BUS] [--min-in-period F] vcan0 ... vcan4
#include <cstdio>
#include <fstream>
#include <sstream>
#include <string>

#include "drivers/can/bus_layout.h"
#include "tests/can/vm/candump_log.h"

int main(int argc, char** argv) {
  using namespace hrp2::can;
  if (argc < 3) {
    std::fprintf(stderr, "usage: can-log-check LOG --period-ms MS [--emcy BUS:NODE:CODE] [--bus-off BUS] IFACE...\n");
    return 2;
  }
  logcheck::Expectations e;
  std::vector<std::string> ifaces;
  for (int i = 2; i < argc; ++i) {
    const std::string a = argv[i];
    if (a == "--period-ms" && i + 1 < argc) {
      e.period_s = std::atof(argv[++i]) * 1e-3;
    } else if (a == "--emcy" && i + 1 < argc) {
      unsigned bus = 0, node = 0, code = 0;
      if (std::sscanf(argv[++i], "%u:%u:%x", &bus, &node, &code) != 3) return 2;
      e.emcy = true;
      e.emcy_bus = static_cast<int>(bus);
      e.emcy_node = static_cast<std::uint8_t>(node);
      e.emcy_code = static_cast<std::uint16_t>(code);
    } else if (a == "--min-in-period" && i + 1 < argc) {
      e.min_in_period_fraction = std::atof(argv[++i]);
    } else if (a == "--bus-off" && i + 1 < argc) {
      e.bus_off_bus = std::atoi(argv[++i]);
    } else {
      ifaces.push_back(a);
    }
  }
  auto L = layoutFromDescription();
  if (!L || static_cast<int>(ifaces.size()) != L->num_buses) {
    std::fprintf(stderr, "can-log-check: give %d interfaces\n", L ? L->num_buses : 0);
    return 2;
  }
  std::vector<logcheck::BusSpec> buses;
  for (int b = 0; b < L->num_buses; ++b) {
    logcheck::BusSpec s{ifaces[static_cast<std::size_t>(b)], {}};
    for (int k = 0; k < L->count[static_cast<std::size_t>(b)]; ++k) {
      s.nodes.push_back(L->drive[static_cast<std::size_t>(L->joints[static_cast<std::size_t>(b)][static_cast<std::size_t>(k)])].node);
    }
    buses.push_back(s);
  }
  std::ifstream in(argv[1]);
  if (!in) {
    std::fprintf(stderr, "can-log-check: cannot read %s\n", argv[1]);
    return 2;
  }
  std::stringstream ss;
  ss << in.rdbuf();
  int bad = 0;
  const auto log = logcheck::parse(ss.str(), &bad);
  std::printf("can-log-check: %zu frames (%d unparsed lines)\n", log.size(), bad);
  int failed = 0;
  for (const auto& c : logcheck::check(log, buses, e)) {
    std::printf("  %-4s %s%s%s\n", c.passed ? "ok" : "FAIL", c.name.c_str(), c.detail.empty() ? "" : ": ",
                c.detail.c_str());
    failed += c.passed ? 0 : 1;
  }
  std::printf("can-log-check: %s (%d failed)\n", failed == 0 ? "PASS" : "FAIL", failed);
  return failed == 0 ? 0 : 1;
}
