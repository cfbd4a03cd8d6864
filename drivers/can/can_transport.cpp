// drivers/can/can_transport.cpp — the record I/O both transports share.
#include "drivers/can/can_transport.h"

#include <poll.h>
#include <sys/socket.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <ctime>

namespace hrp2::can {

IoResult FrameTransport::receiveRecord(can_frame& frame, std::int64_t& stamp_ns, bool eof_is_closed) noexcept {
  // One byte more than a frame, so an oversized record shows as MSG_TRUNC.
  alignas(can_frame) unsigned char buf[sizeof(can_frame) + 1];
  alignas(cmsghdr) unsigned char control[CMSG_SPACE(sizeof(timespec))];
  iovec iov{buf, sizeof buf};
  msghdr msg{};
  msg.msg_iov = &iov;
  msg.msg_iovlen = 1;
  msg.msg_control = control;
  msg.msg_controllen = sizeof control;
  const ssize_t n = ::recvmsg(fd_, &msg, MSG_DONTWAIT);
  if (n < 0) {
    last_errno_ = errno;
    if (errno == EAGAIN || errno == EWOULDBLOCK || errno == EINTR) return IoResult::kWouldBlock;
    return IoResult::kError;
  }
  if (n == 0 && eof_is_closed) return IoResult::kClosed;
  if (static_cast<std::size_t>(n) != sizeof(can_frame) || (msg.msg_flags & MSG_TRUNC) != 0) {
    return IoResult::kMalformed;
  }
  std::memcpy(&frame, buf, sizeof frame);
  if (frame.len > CAN_MAX_DLEN) return IoResult::kMalformed;
  stamp_ns = 0;
  for (cmsghdr* c = CMSG_FIRSTHDR(&msg); c != nullptr; c = CMSG_NXTHDR(&msg, c)) {
    if (c->cmsg_level == SOL_SOCKET && c->cmsg_type == SCM_TIMESTAMPNS) {
      timespec ts{};
      std::memcpy(&ts, CMSG_DATA(c), sizeof ts);
      stamp_ns = static_cast<std::int64_t>(ts.tv_sec) * 1'000'000'000 + ts.tv_nsec;
    }
  }
  return IoResult::kOk;
}

IoResult FrameTransport::sendRecord(const can_frame& frame) noexcept {
  const ssize_t n = ::send(fd_, &frame, sizeof frame, MSG_DONTWAIT | MSG_NOSIGNAL);
  if (n == static_cast<ssize_t>(sizeof frame)) return IoResult::kOk;
  if (n < 0) {
    last_errno_ = errno;
    if (errno == EAGAIN || errno == EWOULDBLOCK || errno == ENOBUFS || errno == EINTR) return IoResult::kWouldBlock;
    if (errno == EPIPE || errno == ECONNRESET) return IoResult::kClosed;
    return IoResult::kError;
  }
  last_errno_ = EIO;  // a short write of a datagram: should not happen
  return IoResult::kError;
}

bool FrameTransport::waitReadable(int timeout_ms) const noexcept {
  pollfd p{fd_, POLLIN, 0};
  const int r = ::poll(&p, 1, timeout_ms);
  return r > 0 && (p.revents & (POLLIN | POLLHUP | POLLERR)) != 0;
}

void FrameTransport::closeFd() noexcept {
  if (fd_ >= 0) ::close(fd_);
  fd_ = -1;
}

const char* errnoName(int err) noexcept {
  const char* n = ::strerrorname_np(err);  // glibc >= 2.32: a static string, no allocation
  return n != nullptr ? n : "E?";
}

}  // namespace hrp2::can
