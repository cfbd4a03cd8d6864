// drivers/can/canopen.h — CiA 301 frames: COB-IDs, NMT, SYNC, heartbeat,
// EMCY, expedited SDO, and the little-endian payload helpers.
//
// Owns the wire encoding both sides of the bus share (the master and the
// virtual drives): building and parsing frames of the predefined connection
// set (function code in id bits 7..10, node id in bits 0..6). Pure functions
// on struct can_frame: no I/O, no allocation, RT-safe.
#pragma once

#include <linux/can.h>

#include <cstdint>
#include <cstring>
#include <string_view>

namespace hrp2::can::co {

// Function codes of the predefined connection set (COB-ID = code + node).
inline constexpr canid_t kNmt = 0x000;
inline constexpr canid_t kSync = 0x080;  // node 0
inline constexpr canid_t kEmcy = 0x080;  // + node 1..127
inline constexpr canid_t kTpdo1 = 0x180, kRpdo1 = 0x200, kTpdo2 = 0x280, kRpdo2 = 0x300;
inline constexpr canid_t kTpdo3 = 0x380, kRpdo3 = 0x400, kTpdo4 = 0x480, kRpdo4 = 0x500;
inline constexpr canid_t kSdoTx = 0x580;  // server (drive) -> client (master)
inline constexpr canid_t kSdoRx = 0x600;  // client -> server
inline constexpr canid_t kHeartbeat = 0x700;
inline constexpr canid_t kFunctionMask = 0x780;
inline constexpr canid_t kNodeMask = 0x07F;
inline constexpr canid_t kPdoInvalid = 0x80000000u;  // bit 31 of a PDO COB-ID entry

inline canid_t functionOf(canid_t id) noexcept { return id & kFunctionMask; }
inline std::uint8_t nodeOf(canid_t id) noexcept { return static_cast<std::uint8_t>(id & kNodeMask); }
// A standard-format data frame (not extended, not RTR, not an error frame).
inline bool isStandardData(const can_frame& f) noexcept {
  return (f.can_id & (CAN_EFF_FLAG | CAN_RTR_FLAG | CAN_ERR_FLAG)) == 0;
}

enum class NmtCommand : std::uint8_t {
  kStart = 0x01, kStop = 0x02, kEnterPreOperational = 0x80, kResetNode = 0x81, kResetCommunication = 0x82,
};
enum class NmtState : std::uint8_t { kBootUp = 0x00, kStopped = 0x04, kOperational = 0x05, kPreOperational = 0x7F };
std::string_view toString(NmtState s) noexcept;

// Little-endian payload access.
inline std::uint16_t getU16(const std::uint8_t* p) noexcept {
  return static_cast<std::uint16_t>(p[0] | (p[1] << 8));
}
inline std::uint32_t getU32(const std::uint8_t* p) noexcept {
  return static_cast<std::uint32_t>(p[0]) | (static_cast<std::uint32_t>(p[1]) << 8) |
         (static_cast<std::uint32_t>(p[2]) << 16) | (static_cast<std::uint32_t>(p[3]) << 24);
}
inline std::int32_t getI32(const std::uint8_t* p) noexcept { return static_cast<std::int32_t>(getU32(p)); }
inline void putU16(std::uint8_t* p, std::uint16_t v) noexcept {
  p[0] = static_cast<std::uint8_t>(v);
  p[1] = static_cast<std::uint8_t>(v >> 8);
}
inline void putU32(std::uint8_t* p, std::uint32_t v) noexcept {
  for (int i = 0; i < 4; ++i) p[i] = static_cast<std::uint8_t>(v >> (8 * i));
}

inline can_frame frame(canid_t id, std::uint8_t len) noexcept {
  can_frame f{};
  f.can_id = id;
  f.len = len;
  return f;
}
inline can_frame nmt(NmtCommand cmd, std::uint8_t node) noexcept {
  can_frame f = frame(kNmt, 2);
  f.data[0] = static_cast<std::uint8_t>(cmd);
  f.data[1] = node;  // 0: all nodes
  return f;
}
inline can_frame sync() noexcept { return frame(kSync, 0); }
inline can_frame heartbeat(std::uint8_t node, NmtState s) noexcept {
  can_frame f = frame(kHeartbeat + node, 1);
  f.data[0] = static_cast<std::uint8_t>(s);
  return f;
}
can_frame emcy(std::uint8_t node, std::uint16_t code, std::uint8_t error_register) noexcept;

// EMCY payload: error code (2 B), error register (1 B), manufacturer (5 B).
struct Emergency {
  std::uint16_t code = 0;
  std::uint8_t error_register = 0;
};
// Short text for the error-code class of CiA 301/402 (e.g. "current").
std::string_view emcyClass(std::uint16_t code) noexcept;

// --- Expedited SDO (up to 4 data bytes) --------------------------------------
// Requests (client -> server, COB-ID 0x600 + node).
can_frame sdoDownload(std::uint8_t node, std::uint16_t index, std::uint8_t sub, std::uint32_t value,
                      int size) noexcept;  // size 1, 2 or 4 bytes
can_frame sdoUpload(std::uint8_t node, std::uint16_t index, std::uint8_t sub) noexcept;
// Responses (server -> client, COB-ID 0x580 + node).
can_frame sdoDownloadOk(std::uint8_t node, std::uint16_t index, std::uint8_t sub) noexcept;
can_frame sdoUploadOk(std::uint8_t node, std::uint16_t index, std::uint8_t sub, std::uint32_t value, int size) noexcept;
can_frame sdoAbort(canid_t cob, std::uint16_t index, std::uint8_t sub, std::uint32_t abort_code) noexcept;

enum class SdoKind : std::uint8_t {
  kDownloadRequest,  // client wants to write (expedited)
  kUploadRequest,    // client wants to read
  kDownloadOk,       // server accepted a write
  kUploadOk,         // server answered a read (expedited)
  kAbort,
  kUnsupported,      // segmented/block transfers, reserved specifiers, short frames
};
struct Sdo {
  SdoKind kind = SdoKind::kUnsupported;
  std::uint16_t index = 0;
  std::uint8_t sub = 0;
  std::uint32_t value = 0;  // data, or the abort code
  int size = 0;             // data bytes (expedited), 0 when not given
};
// Parses either direction; the COB-ID tells which the frame was meant as.
Sdo parseSdo(const can_frame& f, bool from_server) noexcept;

// Abort codes used here (CiA 301 table 22) and their text.
inline constexpr std::uint32_t kAbortToggle = 0x05030000, kAbortCommand = 0x05040001,
                               kAbortReadOnly = 0x06010002, kAbortNoObject = 0x06020000,
                               kAbortNotMappable = 0x06040041, kAbortPdoLength = 0x06040042,
                               kAbortLength = 0x06070010, kAbortNoSub = 0x06090011, kAbortRange = 0x06090030,
                               kAbortGeneral = 0x08000000, kAbortState = 0x08000022;
std::string_view sdoAbortText(std::uint32_t code) noexcept;

// PDO mapping entry: index (16) | sub (8) | length in bits (8).
inline constexpr std::uint32_t mapEntry(std::uint16_t index, std::uint8_t sub, std::uint8_t bits) noexcept {
  return (static_cast<std::uint32_t>(index) << 16) | (static_cast<std::uint32_t>(sub) << 8) | bits;
}

}  // namespace hrp2::can::co
