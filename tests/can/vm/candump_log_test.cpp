// The candump-log checker of the vcan VM test, on a log recorded from the
// master's side of an in-process run (a tap transport writes candump -L
// lines): the run passes every check, and each kind of broken log fails
// the check meant for it.
#include <gtest/gtest.h>

#include <linux/can/error.h>

#include <algorithm>
#include <functional>
#include <string>

#include "../can_rig.h"
#include "tests/can/vm/candump_log.h"

namespace hrp2::can {
namespace {
using logcheck::Record;

// Records every frame the master sends or receives, stamped with sim time.
class Tap final : public FrameTransport {
 public:
  Tap(std::unique_ptr<FrameTransport> inner, std::string iface, std::function<std::int64_t()> now, std::string& log)
      : FrameTransport(inner->fd(), std::move(iface)), inner_(std::move(inner)), now_(std::move(now)), log_(log) {}
  IoResult send(const can_frame& f) noexcept override {
    const IoResult r = inner_->send(f);
    if (r == IoResult::kOk) note(f);
    return r;
  }
  IoResult receive(can_frame& f, std::int64_t& stamp) noexcept override {
    const IoResult r = inner_->receive(f, stamp);
    if (r == IoResult::kOk) note(f);
    return r;
  }

 private:
  void note(const can_frame& f) {
    const bool err = (f.can_id & CAN_ERR_FLAG) != 0;
    const std::uint32_t id = err ? f.can_id & (CAN_ERR_FLAG | CAN_ERR_MASK) : f.can_id & CAN_SFF_MASK;
    log_ += logcheck::format(static_cast<double>(now_()) * 1e-9, name(), id, err, f.data, f.len);
  }
  std::unique_ptr<FrameTransport> inner_;
  std::function<std::int64_t()> now_;
  std::string& log_;
};

const int kRarm3 = *hal::jointIndex("RARM_JOINT3");

class CandumpLogCheck : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    // One run shared by the tests: start-up, 100 cycles, EMCY on
    // RARM_JOINT3, hold, recovery, 100 cycles, bus-off on bus 4.
    test::Rig* rig_ptr = nullptr;  // set once constructed; frames flow only after that
    auto wrap = [&](std::unique_ptr<FrameTransport> t, int b) -> std::unique_ptr<FrameTransport> {
      return std::make_unique<Tap>(std::move(t), "vcan" + std::to_string(b),
                                   [&rig_ptr] { return rig_ptr->clock().nowNs(); }, log_);
    };
    test::Rig rig(test::rigOptions(), {}, wrap);
    rig_ptr = &rig;
    rig.bringUp();
    hal::JointCommand cmd;
    cmd.q = hal::halfSittingJoints();
    auto tick = [&] {
      rig.clock().sleepUntil(rig.clock().nowNs() + rig.options().period_ns);
      hal::SensorFrame f;
      (void)rig.master().read(f);
      (void)rig.master().write(cmd);
      rig.stepDrives();
    };
    for (int i = 0; i < 100; ++i) tick();
    rig.busOf(kRarm3).inject(kRarm3, vdrive::InjectedFault::kEmergency, 0x2310);
    rig.stepDrives();
    for (int i = 0; i < 20; ++i) tick();
    ASSERT_EQ(rig.master().fault().cause, hal::FaultCause::kEmergency);
    ASSERT_TRUE(rig.recover().ok());
    ASSERT_TRUE(rig.activate().ok());
    for (int i = 0; i < 100; ++i) tick();
    rig.bus(4).inject(-1, vdrive::InjectedFault::kBusOff);
    rig.stepDrives();
    for (int i = 0; i < 10; ++i) tick();
    ASSERT_EQ(rig.master().fault().cause, hal::FaultCause::kBusOff);
  }

  static std::vector<logcheck::BusSpec> buses() {
    auto L = layoutFromDescription();
    std::vector<logcheck::BusSpec> out;
    for (int b = 0; b < L->num_buses; ++b) {
      logcheck::BusSpec s{"vcan" + std::to_string(b), {}};
      for (int k = 0; k < L->count[static_cast<std::size_t>(b)]; ++k) {
        s.nodes.push_back(L->drive[static_cast<std::size_t>(L->joints[static_cast<std::size_t>(b)][static_cast<std::size_t>(k)])].node);
      }
      out.push_back(s);
    }
    return out;
  }
  static logcheck::Expectations expect() {
    logcheck::Expectations e;
    e.period_s = 0.005;
    e.emcy = true;
    e.emcy_bus = 3;
    e.emcy_node = 4;
    e.emcy_code = 0x2310;
    e.bus_off_bus = 4;
    return e;
  }
  // Names of the checks that failed.
  static std::vector<std::string> failures(const std::vector<Record>& log, const logcheck::Expectations& e = expect()) {
    std::vector<std::string> f;
    for (const auto& c : logcheck::check(log, buses(), e)) {
      if (!c.passed) f.push_back(c.name + " (" + c.detail + ")");
    }
    return f;
  }
  static bool failed(const std::vector<std::string>& f, const std::string& name) {
    return std::any_of(f.begin(), f.end(), [&](const std::string& s) { return s.rfind(name, 0) == 0; });
  }

  static std::string log_;
};
std::string CandumpLogCheck::log_;

TEST_F(CandumpLogCheck, TheDriversOwnRunPassesEveryCheck) {
  int bad = -1;
  const auto log = logcheck::parse(log_, &bad);
  EXPECT_EQ(bad, 0);
  ASSERT_GT(log.size(), 5000u);
  const auto f = failures(log);
  EXPECT_TRUE(f.empty()) << ::testing::PrintToString(f);
  // Parsing keeps what candump prints.
  const auto err = std::find_if(log.begin(), log.end(), [](const Record& r) { return r.extended; });
  ASSERT_NE(err, log.end());
  EXPECT_EQ(err->id, 0x20000040u);  // CAN_ERR_FLAG | CAN_ERR_BUSOFF
  EXPECT_EQ(err->iface, "vcan4");
}

TEST_F(CandumpLogCheck, MissingTpdosFailTheCycleCheck) {
  auto log = logcheck::parse(log_);
  int n = 0;
  log.erase(std::remove_if(log.begin(), log.end(),
                           [&](const Record& r) { return r.iface == "vcan1" && r.id == 0x282 && (n++ % 3) == 0; }),
            log.end());
  const auto f = failures(log);
  EXPECT_TRUE(failed(f, "vcan1: tpdo1-and-tpdo2-from-every-node-for-each-sync")) << ::testing::PrintToString(f);
  EXPECT_TRUE(failed(f, "vcan1: tpdos-before-the-next-sync")) << ::testing::PrintToString(f);
  EXPECT_FALSE(failed(f, "vcan0: tpdo"));
}

TEST_F(CandumpLogCheck, LateAnswersFailOnlyTheTimingCheck) {
  // The TPDOs of vcan2 held back every other period and delivered two
  // periods' worth at once (a starved drive process): every SYNC is still
  // answered, in order, but half the periods see no answer. (A constant lag
  // cannot be seen in a log: TPDOs carry no SYNC counter.)
  auto log = logcheck::parse(log_);
  std::vector<Record> out, held;
  int syncs = 0;
  for (const Record& r : log) {
    const bool tpdo = r.iface == "vcan2" && ((r.id & 0x780) == 0x180 || (r.id & 0x780) == 0x280);
    if (tpdo && syncs % 2 == 1) {
      held.push_back(r);
      continue;
    }
    if (tpdo && !held.empty()) {
      out.insert(out.end(), held.begin(), held.end());
      held.clear();
    }
    out.push_back(r);
    if (r.iface == "vcan2" && r.id == 0x080 && r.len == 0) ++syncs;
  }
  const auto f = failures(out);
  EXPECT_TRUE(failed(f, "vcan2: tpdos-before-the-next-sync")) << ::testing::PrintToString(f);
  EXPECT_FALSE(failed(f, "vcan2: tpdo1-and-tpdo2-from-every-node-for-each-sync")) << ::testing::PrintToString(f);
}

TEST_F(CandumpLogCheck, WrongPeriodOrderOrMissingFramesFailTheirChecks) {
  auto slow = logcheck::parse(log_);
  for (Record& r : slow) r.t *= 3;  // SYNC every 15 ms against a 5 ms period
  EXPECT_TRUE(failed(failures(slow), "vcan2: sync-at-the-period"));

  auto nostart = logcheck::parse(log_);
  nostart.erase(std::remove_if(nostart.begin(), nostart.end(),
                               [](const Record& r) { return r.iface == "vcan0" && r.id == 0 && r.data[0] == 0x01; }),
                nostart.end());
  EXPECT_TRUE(failed(failures(nostart), "vcan0: nmt-start"));

  auto noshutdown = logcheck::parse(log_);
  noshutdown.erase(std::remove_if(noshutdown.begin(), noshutdown.end(),
                                  [](const Record& r) {
                                    return r.iface == "vcan3" && r.id == 0x203 && r.data[0] == 0x06 && r.data[1] == 0;
                                  }),
                   noshutdown.end());
  EXPECT_TRUE(failed(failures(noshutdown), "vcan3: controlwords"));

  auto nomode = logcheck::parse(log_);
  nomode.erase(std::remove_if(nomode.begin(), nomode.end(),
                              [](const Record& r) { return r.iface == "vcan2" && r.id == 0x601 && r.data[1] == 0x60 && r.data[2] == 0x60; }),
               nomode.end());
  EXPECT_TRUE(failed(failures(nomode), "vcan2: sdo-csp-and-pdo-mapping"));

  logcheck::Expectations other = expect();
  other.emcy_code = 0x4310;
  EXPECT_TRUE(failed(failures(logcheck::parse(log_), other), "vcan3: emcy-from-the-faulted-drive"));
  other = expect();
  other.bus_off_bus = 2;
  EXPECT_TRUE(failed(failures(logcheck::parse(log_), other), "vcan2: bus-off-error-frame"));
}

TEST(CandumpLogParse, ReadsCandumpLines) {
  int bad = 0;
  const auto r = logcheck::parse(
      "(1797061497.412518) vcan0 123#DEADBEEF\n(1.5) vcan3 080#\n(2.0) vcan4 20000040#0000000000000000\n"
      "not a frame\n(3.0) can0 7FF#R\n",
      &bad);
  ASSERT_EQ(r.size(), 4u);
  EXPECT_EQ(bad, 1);
  EXPECT_EQ(r[0].id, 0x123u);
  EXPECT_EQ(r[0].len, 4);
  EXPECT_EQ(r[0].data[3], 0xEF);
  EXPECT_NEAR(r[0].t, 1797061497.412518, 1e-6);
  EXPECT_EQ(r[1].len, 0);
  EXPECT_TRUE(r[2].extended);
  EXPECT_TRUE(r[3].rtr);
}

}  // namespace
}  // namespace hrp2::can
