// tests/dds/security_test.cpp — DDS Security (libddsc0debian's plugins):
// with a PKI made at test time by drivers/dds/security/make_test_pki.sh,
// an authorised solver's policies reach the robot's PolicySource; an
// outsider (untrusted CA), a forger (trusted identity, self-signed
// permissions) and an intruder (trusted identity, no permission to publish
// policies) all try to publish policies, and none of theirs arrives.
#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>
#include <set>

#include "drivers/dds/dds_link.h"
#include "tests/dds/dds_test_util.h"
#include "tests/dds/test_domains.h"

namespace hrp2::dds {
namespace {

using policy::SourceEvent;

const std::string kPeer = HRP2_DDS_PEER;

std::string makePki() {
  const std::string dir = std::string(HRP2_DDS_TEST_WORKDIR) + "/pki-" + std::to_string(getpid());
  std::filesystem::remove_all(dir);
  const std::string cmd = "bash '" + std::string(HRP2_DDS_SECURITY_DIR) + "/make_test_pki.sh' '" + dir + "' > '" + dir +
                          ".log' 2>&1";
  if (std::system(cmd.c_str()) != 0) return {};
  return dir;
}

TEST(DdsSecurity, OnlyTheAuthorisedSolversPoliciesReachTheRobot) {
  const std::string pki = makePki();
  ASSERT_FALSE(pki.empty()) << "make_test_pki.sh failed";
  const unsigned dom = testing::domain::kSecurity;
  DdsOptions o = testing::loopback(dom);
  o.identity = "robot";
  o.security = securityFilesIn(pki, "robot");
  auto link = makeDdsRobotLink(o);
  ASSERT_TRUE(link.ok()) << link.error().message;
  DdsRobotLink& robot = **link;
  EXPECT_NE(robot.describe().find("secure"), std::string_view::npos);

  const std::string d = std::to_string(dom);
  // Everyone but the solver uses seq numbers from 9000 up.
  // The rogues only make a policy writer and publish with it.
  const pid_t outsider =
      testing::spawn(kPeer, {"rogue", d, "9000", "--security", pki + "/outsider", "--identity", "outsider"});
  const pid_t forger = testing::spawn(kPeer, {"rogue", d, "9300", "--security", pki + "/forger", "--identity", "forger"});
  const pid_t intruder = testing::spawn(kPeer, {"rogue", d, "9600", "--security", pki, "--identity", "intruder"});
  const pid_t solver = testing::spawn(kPeer, {"solver", d, "1000", "forever", "20", "--security", pki,
                                              "--identity", "solver"});
  ASSERT_GT(outsider, 0);
  ASSERT_GT(forger, 0);
  ASSERT_GT(intruder, 0);
  ASSERT_GT(solver, 0);

  // The intruder's own access control refuses its policy topic/writer: exit 3.
  EXPECT_EQ(testing::waitExit(intruder, testing::kDiscovery), 3);

  policy::Policy p;
  int from_solver = 0;
  std::set<std::uint64_t> foreign;
  const auto end = std::chrono::steady_clock::now() + 2 * testing::kDiscovery;
  // Receive for a while after the solver is heard, so the rogues have had
  // every chance (their handshakes run in parallel with the solver's).
  auto heard_at = std::chrono::steady_clock::time_point::max();
  while (std::chrono::steady_clock::now() < end) {
    if (from_solver >= 10 && std::chrono::steady_clock::now() > heard_at + std::chrono::seconds(3)) break;
    const SourceEvent e = robot.next(p, 100'000'000);
    if (e.kind != SourceEvent::Kind::kPolicy) continue;
    if (p.seq >= 9000) {
      foreign.insert(p.seq);
    } else if (p.seq >= 1000) {
      if (from_solver++ == 0) heard_at = std::chrono::steady_clock::now();
    }
  }
  // The outsider and the forger were up and publishing all along (their own
  // access control let them); the robot's side refused them.
  int status = 0;
  EXPECT_EQ(waitpid(outsider, &status, WNOHANG), 0) << "outsider exited early";
  EXPECT_EQ(waitpid(forger, &status, WNOHANG), 0) << "forger exited early";
  testing::killNow(solver);
  testing::killNow(forger);
  testing::killNow(outsider);
  EXPECT_GE(from_solver, 10);
  EXPECT_TRUE(foreign.empty()) << "a policy from an unauthorised participant arrived, seq " << *foreign.begin();
  EXPECT_EQ(robot.rejects().total(), 0u);
  std::filesystem::remove_all(pki);
}

TEST(DdsSecurity, MissingCredentialsAreAClearError) {
  DdsOptions o = testing::loopback(testing::domain::kSecurity);
  o.security = securityFilesIn("/nonexistent", "robot");
  auto link = makeDdsRobotLink(o);
  ASSERT_FALSE(link.ok());
  EXPECT_NE(link.error().message.find("missing credential file"), std::string::npos) << link.error().message;
}

}  // namespace
}  // namespace hrp2::dds
