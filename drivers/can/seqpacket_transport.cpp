// drivers/can/seqpacket_transport.cpp — frames over AF_UNIX SOCK_SEQPACKET.
#include <fcntl.h>
#include <poll.h>
#include <sys/socket.h>
#include <sys/un.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>

#include "drivers/can/can_transport.h"

namespace hrp2::can {
namespace {

Error sysError(std::string_view what, std::string_view name, int err) {
  return makeError("can: " + std::string(name) + ": " + std::string(what) + " failed: " + std::strerror(err));
}

// Returns whether receive stamps are on. They are informational on this
// transport, so a kernel (or qemu-user) without SO_TIMESTAMPNS is no error.
bool prepare(int fd) {
  const int on = 1;
  const bool stamps = ::setsockopt(fd, SOL_SOCKET, SO_TIMESTAMPNS, &on, sizeof on) == 0;
  // A SEQPACKET record of 16 bytes costs about 1 KiB of buffer: leave room
  // for several cycles of a full bus.
  const int buf = 1 << 20;
  (void)::setsockopt(fd, SOL_SOCKET, SO_SNDBUF, &buf, sizeof buf);
  (void)::setsockopt(fd, SOL_SOCKET, SO_RCVBUF, &buf, sizeof buf);
  return stamps;
}

Expected<sockaddr_un> unixAddress(std::string_view path) {
  sockaddr_un a{};
  a.sun_family = AF_UNIX;
  if (path.empty() || path.size() >= sizeof a.sun_path) {
    return makeError("can: unix socket path '" + std::string(path) + "' is empty or too long");
  }
  std::memcpy(a.sun_path, path.data(), path.size());
  return a;
}

}  // namespace

Expected<std::unique_ptr<FrameTransport>> SeqpacketTransport::adopt(int fd, std::string name) {
  const bool stamps = prepare(fd);
  auto t = std::unique_ptr<SeqpacketTransport>(new SeqpacketTransport(fd, std::move(name)));
  t->timestamps_ = stamps;
  return std::unique_ptr<FrameTransport>(std::move(t));
}

Expected<std::pair<std::unique_ptr<FrameTransport>, std::unique_ptr<FrameTransport>>> SeqpacketTransport::pair(
    std::string_view name) {
  int sv[2];
  if (::socketpair(AF_UNIX, SOCK_SEQPACKET | SOCK_NONBLOCK | SOCK_CLOEXEC, 0, sv) < 0) {
    return sysError("socketpair(AF_UNIX, SOCK_SEQPACKET)", name, errno);
  }
  auto a = adopt(sv[0], std::string(name));
  if (!a) {
    ::close(sv[1]);
    return a.error();
  }
  auto b = adopt(sv[1], std::string(name) + "(drives)");
  if (!b) return b.error();
  return std::pair{std::move(a.value()), std::move(b.value())};
}

Expected<std::unique_ptr<FrameTransport>> SeqpacketTransport::connect(std::string_view path) {
  auto addr = unixAddress(path);
  if (!addr) return addr.error();
  const int fd = ::socket(AF_UNIX, SOCK_SEQPACKET | SOCK_CLOEXEC, 0);
  if (fd < 0) return sysError("socket(AF_UNIX)", path, errno);
  if (::connect(fd, reinterpret_cast<const sockaddr*>(&addr.value()), sizeof(sockaddr_un)) < 0) {
    const int err = errno;
    ::close(fd);
    Error e = sysError("connect", path, err);
    if (err == ENOENT || err == ECONNREFUSED) e.message += " (is hrp2-vdrives listening there?)";
    return e;
  }
  if (::fcntl(fd, F_SETFL, ::fcntl(fd, F_GETFL) | O_NONBLOCK) < 0) {
    const int err = errno;
    ::close(fd);
    return sysError("fcntl(O_NONBLOCK)", path, err);
  }
  return adopt(fd, "unix:" + std::string(path));
}

IoResult SeqpacketTransport::send(const can_frame& frame) noexcept { return sendRecord(frame); }

IoResult SeqpacketTransport::receive(can_frame& frame, std::int64_t& stamp_ns) noexcept {
  return receiveRecord(frame, stamp_ns, /*eof_is_closed=*/true);
}

Expected<std::unique_ptr<SeqpacketListener>> SeqpacketListener::listen(std::string_view path) {
  auto addr = unixAddress(path);
  if (!addr) return addr.error();
  const int fd = ::socket(AF_UNIX, SOCK_SEQPACKET | SOCK_CLOEXEC, 0);
  if (fd < 0) return sysError("socket(AF_UNIX)", path, errno);
  ::unlink(std::string(path).c_str());  // a stale socket file from an earlier run
  if (::bind(fd, reinterpret_cast<const sockaddr*>(&addr.value()), sizeof(sockaddr_un)) < 0 || ::listen(fd, 4) < 0) {
    const int err = errno;
    ::close(fd);
    return sysError("bind/listen", path, err);
  }
  return std::unique_ptr<SeqpacketListener>(new SeqpacketListener(fd, std::string(path)));
}

SeqpacketListener::~SeqpacketListener() {
  ::close(fd_);
  ::unlink(path_.c_str());
}

Expected<std::unique_ptr<FrameTransport>> SeqpacketListener::accept(int timeout_ms) {
  pollfd p{fd_, POLLIN, 0};
  const int r = ::poll(&p, 1, timeout_ms);
  if (r == 0) return makeError("can: unix:" + path_ + ": no master connected within " + std::to_string(timeout_ms) + " ms");
  if (r < 0) return sysError("poll", path_, errno);
  const int c = ::accept4(fd_, nullptr, nullptr, SOCK_NONBLOCK | SOCK_CLOEXEC);
  if (c < 0) return sysError("accept", path_, errno);
  return SeqpacketTransport::adopt(c, "unix:" + path_);
}

}  // namespace hrp2::can
