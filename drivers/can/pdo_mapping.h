// drivers/can/pdo_mapping.h — the PDO set this driver configures on every
// drive (the one place it is written down).
//
// Owns the cyclic frames of cyclic synchronous position that fit classic
// 8-byte frames: RPDO1 = controlword (16) + target position (32); TPDO1 =
// statusword (16) + position actual (32); TPDO2 = velocity actual (32); all
// with transmission type 1 (RPDOs applied at, TPDOs sent after, every SYNC).
// The master's SDO configuration, its frame decoding, the virtual drives'
// defaults check and the bus-load arithmetic all read it from here.
#pragma once

#include <array>
#include <cstdint>

#include "drivers/can/canopen.h"
#include "drivers/can/cia402.h"

namespace hrp2::can::pdo {

inline constexpr std::array<std::uint32_t, 2> kRpdo1 = {co::mapEntry(cia402::kControlword, 0, 16),
                                                        co::mapEntry(cia402::kTargetPosition, 0, 32)};
inline constexpr std::array<std::uint32_t, 2> kTpdo1 = {co::mapEntry(cia402::kStatusword, 0, 16),
                                                        co::mapEntry(cia402::kPositionActual, 0, 32)};
inline constexpr std::array<std::uint32_t, 1> kTpdo2 = {co::mapEntry(cia402::kVelocityActual, 0, 32)};
inline constexpr std::uint8_t kRpdo1Len = 6, kTpdo1Len = 6, kTpdo2Len = 4;
inline constexpr std::uint8_t kSynchronousEverySync = 1;  // transmission type
inline constexpr int kNumRpdos = 4, kNumTpdos = 4;         // the drive's PDO slots; unused ones are disabled

}  // namespace hrp2::can::pdo
