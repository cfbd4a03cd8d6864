// drivers/can/canopen.cpp — CiA 301 frame building and parsing.
#include "drivers/can/canopen.h"

namespace hrp2::can::co {

std::string_view toString(NmtState s) noexcept {
  switch (s) {
    case NmtState::kBootUp: return "boot-up";
    case NmtState::kStopped: return "stopped";
    case NmtState::kOperational: return "operational";
    case NmtState::kPreOperational: return "pre-operational";
  }
  return "unknown NMT state";
}

can_frame emcy(std::uint8_t node, std::uint16_t code, std::uint8_t error_register) noexcept {
  can_frame f = frame(kEmcy + node, 8);
  putU16(f.data, code);
  f.data[2] = error_register;
  return f;
}

std::string_view emcyClass(std::uint16_t code) noexcept {
  if (code == 0x0000) return "error reset";
  if (code == 0x8611) return "following error";
  if (code == 0x8130) return "life guard or heartbeat error";
  if (code == 0x8140) return "recovered from bus-off";
  if ((code & 0xFF00) == 0x8100) return "communication";
  if ((code & 0xFF00) == 0x7300) return "sensor";
  switch (code >> 12) {
    case 0x1: return "generic";
    case 0x2: return "current";
    case 0x3: return "voltage";
    case 0x4: return "temperature";
    case 0x5: return "device hardware";
    case 0x6: return "device software";
    case 0x7: return "additional modules";
    case 0x8: return "monitoring";
    case 0x9: return "external";
    case 0xF: return "device specific";
    default: return "unknown";
  }
}

namespace {
can_frame sdoFrame(canid_t cob, std::uint8_t cmd, std::uint16_t index, std::uint8_t sub) noexcept {
  can_frame f = frame(cob, 8);
  f.data[0] = cmd;
  putU16(f.data + 1, index);
  f.data[3] = sub;
  return f;
}
// Expedited with size indicated: 0x?3 + (4 - size) << 2.
std::uint8_t expedited(std::uint8_t base, int size) noexcept {
  const int n = size < 1 ? 1 : (size > 4 ? 4 : size);
  return static_cast<std::uint8_t>(base | 0x03 | ((4 - n) << 2));
}
}  // namespace

can_frame sdoDownload(std::uint8_t node, std::uint16_t index, std::uint8_t sub, std::uint32_t value,
                      int size) noexcept {
  can_frame f = sdoFrame(kSdoRx + node, expedited(0x20, size), index, sub);
  putU32(f.data + 4, value);
  return f;
}
can_frame sdoUpload(std::uint8_t node, std::uint16_t index, std::uint8_t sub) noexcept {
  return sdoFrame(kSdoRx + node, 0x40, index, sub);
}
can_frame sdoDownloadOk(std::uint8_t node, std::uint16_t index, std::uint8_t sub) noexcept {
  return sdoFrame(kSdoTx + node, 0x60, index, sub);
}
can_frame sdoUploadOk(std::uint8_t node, std::uint16_t index, std::uint8_t sub, std::uint32_t value, int size) noexcept {
  can_frame f = sdoFrame(kSdoTx + node, expedited(0x40, size), index, sub);
  putU32(f.data + 4, value);
  return f;
}
can_frame sdoAbort(canid_t cob, std::uint16_t index, std::uint8_t sub, std::uint32_t abort_code) noexcept {
  can_frame f = sdoFrame(cob, 0x80, index, sub);
  putU32(f.data + 4, abort_code);
  return f;
}

Sdo parseSdo(const can_frame& f, bool from_server) noexcept {
  Sdo s;
  if (f.len != 8) return s;  // CiA 301 SDO frames are always 8 bytes
  const std::uint8_t cmd = f.data[0];
  s.index = getU16(f.data + 1);
  s.sub = f.data[3];
  const std::uint8_t ccs = cmd >> 5;  // command specifier
  const bool exp = (cmd & 0x02) != 0, sized = (cmd & 0x01) != 0;
  const int n = sized ? 4 - ((cmd >> 2) & 0x03) : 0;
  if (ccs == 4) {  // abort, both directions
    s.kind = SdoKind::kAbort;
    s.value = getU32(f.data + 4);
    return s;
  }
  if (!from_server) {
    if (ccs == 1 && exp) {  // initiate download, expedited
      s.kind = SdoKind::kDownloadRequest;
      s.size = n;
      s.value = getU32(f.data + 4);
      if (n > 0 && n < 4) s.value &= (1u << (8 * n)) - 1;
    } else if (ccs == 2) {  // initiate upload
      s.kind = SdoKind::kUploadRequest;
    }
    return s;
  }
  if (ccs == 3) {
    s.kind = SdoKind::kDownloadOk;
  } else if (ccs == 2 && exp) {
    s.kind = SdoKind::kUploadOk;
    s.size = n;
    s.value = getU32(f.data + 4);
    if (n > 0 && n < 4) s.value &= (1u << (8 * n)) - 1;
  }
  return s;
}

std::string_view sdoAbortText(std::uint32_t code) noexcept {
  switch (code) {
    case kAbortToggle: return "toggle bit not alternated";
    case 0x05040000: return "SDO protocol timed out";
    case kAbortCommand: return "command specifier not valid or unknown";
    case 0x06010000: return "unsupported access to an object";
    case 0x06010001: return "attempt to read a write-only object";
    case kAbortReadOnly: return "attempt to write a read-only object";
    case kAbortNoObject: return "object does not exist in the object dictionary";
    case kAbortNotMappable: return "object cannot be mapped to the PDO";
    case kAbortPdoLength: return "number and length of mapped objects exceed the PDO length";
    case kAbortLength: return "data type does not match, length of service parameter does not match";
    case kAbortNoSub: return "sub-index does not exist";
    case kAbortRange: return "invalid value for parameter";
    case kAbortGeneral: return "general error";
    case kAbortState: return "data cannot be transferred because of the present device state";
    default: return "abort";
  }
}

}  // namespace hrp2::can::co
