// drivers/can/socketcan_transport.cpp — CAN_RAW sockets on kernel interfaces.
#include <linux/can/error.h>
#include <linux/can/raw.h>
#include <net/if.h>
#include <sys/ioctl.h>
#include <sys/socket.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <vector>

#include "drivers/can/can_transport.h"

namespace hrp2::can {
namespace {

Error sysError(std::string_view iface, const char* what, int err) {
  std::string msg = "can: " + std::string(iface) + ": " + what + " failed: " + std::strerror(err);
  if (err == EAFNOSUPPORT) {
    msg += " (this kernel has no SocketCAN: use can:virtual, or unix:PATH with hrp2-vdrives)";
  } else if (err == ENODEV) {
    msg += " (no such interface: `ip link add dev " + std::string(iface) + " type vcan` for a virtual bus)";
  }
  return makeError(std::move(msg));
}

}  // namespace

Expected<std::unique_ptr<FrameTransport>> SocketCanTransport::open(std::string_view iface,
                                                                   std::span<const CanFilter> filters) {
  if (iface.empty() || iface.size() >= IFNAMSIZ) {
    return makeError("can: interface name '" + std::string(iface) + "' is empty or longer than " +
                     std::to_string(IFNAMSIZ - 1) + " characters");
  }
  const int fd = ::socket(PF_CAN, SOCK_RAW | SOCK_NONBLOCK | SOCK_CLOEXEC, CAN_RAW);
  if (fd < 0) return sysError(iface, "socket(AF_CAN, CAN_RAW)", errno);
  auto fail = [&](const char* what) {
    const int err = errno;
    ::close(fd);
    return sysError(iface, what, err);
  };

  ifreq ifr{};
  std::memcpy(ifr.ifr_name, iface.data(), iface.size());
  if (::ioctl(fd, SIOCGIFINDEX, &ifr) < 0) return fail("SIOCGIFINDEX");

  std::vector<can_filter> f;
  f.reserve(filters.size());
  for (const CanFilter& c : filters) f.push_back(can_filter{c.can_id, c.mask});
  if (!f.empty() &&
      ::setsockopt(fd, SOL_CAN_RAW, CAN_RAW_FILTER, f.data(), static_cast<socklen_t>(f.size() * sizeof(can_filter))) < 0) {
    return fail("setsockopt(CAN_RAW_FILTER)");
  }
  const can_err_mask_t err_mask = CAN_ERR_BUSOFF | CAN_ERR_CRTL | CAN_ERR_RESTARTED | CAN_ERR_TX_TIMEOUT;
  if (::setsockopt(fd, SOL_CAN_RAW, CAN_RAW_ERR_FILTER, &err_mask, sizeof err_mask) < 0) {
    return fail("setsockopt(CAN_RAW_ERR_FILTER)");
  }
  const int on = 1;
  if (::setsockopt(fd, SOL_SOCKET, SO_TIMESTAMPNS, &on, sizeof on) < 0) return fail("setsockopt(SO_TIMESTAMPNS)");
  // Room for a few cycles of every drive's PDOs even if one tick is late.
  const int rcvbuf = 1 << 18;
  (void)::setsockopt(fd, SOL_SOCKET, SO_RCVBUF, &rcvbuf, sizeof rcvbuf);

  sockaddr_can addr{};
  addr.can_family = AF_CAN;
  addr.can_ifindex = ifr.ifr_ifindex;
  if (::bind(fd, reinterpret_cast<sockaddr*>(&addr), sizeof addr) < 0) return fail("bind");
  auto t = std::unique_ptr<SocketCanTransport>(new SocketCanTransport(fd, std::string(iface)));
  t->timestamps_ = true;
  return std::unique_ptr<FrameTransport>(std::move(t));
}

IoResult SocketCanTransport::send(const can_frame& frame) noexcept { return sendRecord(frame); }

IoResult SocketCanTransport::receive(can_frame& frame, std::int64_t& stamp_ns) noexcept {
  // A CAN_RAW socket never reads 0 bytes; a CAN FD record (72 bytes) shows as malformed.
  return receiveRecord(frame, stamp_ns, /*eof_is_closed=*/false);
}

}  // namespace hrp2::can
