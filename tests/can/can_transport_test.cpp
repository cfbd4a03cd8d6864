// The frame transports: socketpair and named SEQPACKET sockets, SocketCAN
// opening errors. (The kernel CAN path itself runs in the vcan VM test.)
#include <gtest/gtest.h>
#include <sys/socket.h>
#include <unistd.h>

#include <cstring>
#include <string>

#include "drivers/can/can_transport.h"
#include "drivers/can/canopen.h"
#include "drivers/can/cia402_master.h"

namespace hrp2::can {
namespace {

TEST(SeqpacketTransport, CarriesFramesWithStampsAndNeverBlocks) {
  auto p = SeqpacketTransport::pair("t");
  ASSERT_TRUE(p.ok()) << p.error().message;
  auto& [a, b] = p.value();
  can_frame f{};
  std::int64_t stamp = -1;
  EXPECT_EQ(b->receive(f, stamp), IoResult::kWouldBlock);  // empty: returns at once
  can_frame out = co::sdoDownload(3, 0x6060, 0, 8, 1);
  ASSERT_EQ(a->send(out), IoResult::kOk);
  ASSERT_EQ(a->send(co::sync()), IoResult::kOk);
  EXPECT_TRUE(b->waitReadable(1000));
  ASSERT_EQ(b->receive(f, stamp), IoResult::kOk);
  EXPECT_EQ(f.can_id, out.can_id);
  EXPECT_EQ(f.len, 8);
  EXPECT_EQ(std::memcmp(f.data, out.data, 8), 0);
#if !HRP2_UNDER_QEMU_USER  // qemu-user does not emulate SO_TIMESTAMPNS
  EXPECT_TRUE(b->timestamps());
#endif
  if (b->timestamps()) EXPECT_GT(stamp, 0);  // SO_TIMESTAMPNS
  else EXPECT_EQ(stamp, 0);
  ASSERT_EQ(b->receive(f, stamp), IoResult::kOk);
  EXPECT_EQ(f.can_id, co::kSync);  // order and record boundaries kept
  EXPECT_EQ(f.len, 0);
  EXPECT_EQ(b->receive(f, stamp), IoResult::kWouldBlock);
}

TEST(SeqpacketTransport, BadRecordsAreMalformedAndEofIsClosed) {
  int sv[2];
  ASSERT_EQ(::socketpair(AF_UNIX, SOCK_SEQPACKET, 0, sv), 0);
  auto t = SeqpacketTransport::adopt(sv[0], "raw");
  ASSERT_TRUE(t.ok());
  const char five[5] = {1, 2, 3, 4, 5};
  ASSERT_EQ(::send(sv[1], five, sizeof five, 0), 5);
  unsigned char big[72] = {};
  ASSERT_EQ(::send(sv[1], big, sizeof big, 0), 72);  // a CAN FD sized record
  can_frame bad{};
  bad.len = 12;  // DLC > 8 in a 16-byte record
  ASSERT_EQ(::send(sv[1], &bad, sizeof bad, 0), 16);
  can_frame f{};
  std::int64_t s = 0;
  EXPECT_EQ(t.value()->receive(f, s), IoResult::kMalformed);
  EXPECT_EQ(t.value()->receive(f, s), IoResult::kMalformed);
  EXPECT_EQ(t.value()->receive(f, s), IoResult::kMalformed);
  ::close(sv[1]);
  EXPECT_EQ(t.value()->receive(f, s), IoResult::kClosed);
  EXPECT_EQ(t.value()->send(co::sync()), IoResult::kClosed);
}

TEST(SeqpacketTransport, NamedSocketListenAndConnect) {
  const std::string path = "/tmp/hrp2-can-test-" + std::to_string(::getpid());
  auto l = SeqpacketListener::listen(path);
  ASSERT_TRUE(l.ok()) << l.error().message;
  auto c = SeqpacketTransport::connect(path);
  ASSERT_TRUE(c.ok()) << c.error().message;
  auto s = l.value()->accept(1000);
  ASSERT_TRUE(s.ok()) << s.error().message;
  ASSERT_EQ(c.value()->send(co::heartbeat(9, co::NmtState::kOperational)), IoResult::kOk);
  ASSERT_TRUE(s.value()->waitReadable(1000));
  can_frame f{};
  std::int64_t st = 0;
  ASSERT_EQ(s.value()->receive(f, st), IoResult::kOk);
  EXPECT_EQ(f.can_id, 0x709u);
  auto none = SeqpacketTransport::connect(path + "-nobody");
  ASSERT_FALSE(none.ok());
  EXPECT_NE(none.error().message.find("hrp2-vdrives"), std::string::npos) << none.error().message;
}

TEST(SocketCanTransport, OpeningAMissingInterfaceSaysWhy) {
  auto t = SocketCanTransport::open("hrp2nosuch9", masterReceiveFilters());
  ASSERT_FALSE(t.ok());
  const std::string& m = t.error().message;
  EXPECT_NE(m.find("hrp2nosuch9"), std::string::npos) << m;
  // Either this kernel has no AF_CAN, or the interface does not exist: both named.
  EXPECT_TRUE(m.find("no SocketCAN") != std::string::npos || m.find("no such interface") != std::string::npos) << m;
  auto longname = SocketCanTransport::open("a-name-longer-than-ifnamsiz", {});
  ASSERT_FALSE(longname.ok());
  EXPECT_NE(longname.error().message.find("longer than"), std::string::npos);
}

TEST(Errno, NamesAreStatic) {
  EXPECT_STREQ(errnoName(ENOBUFS), "ENOBUFS");
  EXPECT_STREQ(errnoName(ENETDOWN), "ENETDOWN");
}

}  // namespace
}  // namespace hrp2::can
