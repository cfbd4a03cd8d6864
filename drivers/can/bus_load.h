// drivers/can/bus_load.h — bits on the wire per control cycle, and what
// fraction of a bus they take.
//
// Owns the arithmetic behind the bus split: the length of a classic CAN
// 2.0A data frame (11-bit id) with no stuff bits and with the worst case of
// bit stuffing (Davis, Burns, Bril, Lukkien 2007: 8n + 47 + floor((34 + 8n
// - 1) / 4) bits for n data bytes, 3-bit interframe space included), and the
// traffic of this driver's PDO set per drive and per cycle. Pure functions.
#pragma once

#include <string>

#include "drivers/can/bus_layout.h"
#include "drivers/can/pdo_mapping.h"

namespace hrp2::can {

int frameBitsNominal(int data_bytes) noexcept;
int frameBitsWorstCase(int data_bytes) noexcept;

// The cyclic traffic of the mapping the master configures:
//   per drive: RPDO1 (controlword 2 B + target 4 B), TPDO1 (statusword 2 B +
//   position 4 B), TPDO2 (velocity 4 B); per bus: one SYNC (0 B);
//   heartbeat (1 B) per drive every heartbeat period.
inline constexpr int kRpdo1Bytes = pdo::kRpdo1Len, kTpdo1Bytes = pdo::kTpdo1Len, kTpdo2Bytes = pdo::kTpdo2Len;
inline constexpr int kSyncBytes = 0, kHeartbeatBytes = 1;
inline constexpr int kFramesPerDrivePerCycle = 3;

struct BusTraffic {
  int drives = 0;
  int frames_per_cycle = 0;      // RPDOs + SYNC + TPDOs
  double bits_per_cycle_nominal = 0;
  double bits_per_cycle_worst = 0;
  double heartbeat_bits_per_s_worst = 0;
  // Fraction of `bitrate` used at `rate_hz` (cyclic + heartbeats).
  double load(double rate_hz, double bitrate, bool worst_case) const noexcept;
  // Highest control rate that keeps the worst-case load at or below `budget`.
  double maxRateHz(double bitrate, double budget, bool worst_case = true) const noexcept;
};
BusTraffic busTraffic(int drives, double heartbeat_period_s) noexcept;

// The bus-load table (markdown) for a layout: one row per bus and one for all
// drives on a single bus, at each of `rates`.
std::string busLoadTable(const BusLayout& layout, double bitrate, double heartbeat_period_s,
                         const double* rates_hz, int n_rates);

}  // namespace hrp2::can
