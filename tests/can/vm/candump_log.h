// tests/can/vm/candump_log.h — reading a `candump -L` log and checking it
// for the CiA 402 sequence this driver must put on each bus.
//
// Owns the expectations the vcan VM test asserts on the real kernel's
// record of the buses: NMT reset communication first, every node's boot-up,
// the SDO writes of CSP mode and the PDO mapping, NMT start before the
// first SYNC, each node's controlwords 0x0006 -> 0x0007 -> 0x000F, SYNC at
// the control period (median, as a ratio), one RPDO per node before each
// SYNC and TPDO1+TPDO2 from every node after it, heartbeats, and (when
// asked) an EMCY followed by fault reset and a second start-up, and a
// bus-off error frame. Pure parsing and counting; no time is asserted
// beyond the ratio of the median SYNC interval to the period.
#pragma once

#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

namespace hrp2::can::logcheck {

struct Record {
  double t = 0;          // seconds (the kernel's receive stamp)
  std::string iface;
  std::uint32_t id = 0;  // with CAN_EFF_FLAG / CAN_ERR_FLAG bits as candump prints them
  bool extended = false; // 8-digit id (EFF or error frame)
  bool rtr = false;
  std::uint8_t len = 0;
  std::uint8_t data[8] = {};
};

// Parses lines "(sec.usec) iface ID#HEX"; lines that are not records are
// counted in `bad` and skipped.
std::vector<Record> parse(std::string_view text, int* bad = nullptr);

struct BusSpec {
  std::string iface;
  std::vector<std::uint8_t> nodes;
};
struct Expectations {
  double period_s = 0.005;
  double min_period_ratio = 0.5, max_period_ratio = 2.0;  // median SYNC interval / period
  double min_answered_fraction = 0.98;  // SYNCs answered by TPDO1+TPDO2 of every node (in order)
  double min_in_period_fraction = 0.9;  // ... of them before the next SYNC
  int min_active_cycles = 50;
  bool emcy = false;  // an EMCY (code) from bus emcy_bus node emcy_node, then recovery
  int emcy_bus = -1;
  std::uint8_t emcy_node = 0;
  std::uint16_t emcy_code = 0;
  int bus_off_bus = -1;  // an error frame with CAN_ERR_BUSOFF on this bus
};

struct Check {
  std::string name;
  bool passed = false;
  std::string detail;
};
std::vector<Check> check(const std::vector<Record>& log, const std::vector<BusSpec>& buses, const Expectations& e);

// candump -L text of one frame (for tests that write a log).
std::string format(double t, std::string_view iface, std::uint32_t id, bool extended, const std::uint8_t* data,
                   int len);

}  // namespace hrp2::can::logcheck
