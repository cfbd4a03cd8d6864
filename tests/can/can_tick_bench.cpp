// tests/can/can_tick_bench.cpp — hrp2-can-bench: the driver's per-tick cost.
//
// The CiA 402 master with the 30 virtual drives in-process over socketpair
// transports. Each tick times read() + write() only (the drives answer
// between ticks, untimed), on a simulated clock so no sleeping is measured.
// Prints the median and p99.9 of the tick, the frames per cycle on each
// bus, the bus-load table, and as a ratio the tick against the floor of the
// same syscalls done bare (one send or receive per frame, nothing decoded).
//
//   hrp2-can-bench [--ticks N]        (default 20000)
// Ends with RESULT lines:
//   RESULT can-tick drives=30 p50_us=.. p999_us=.. frames_per_cycle=..
//   RESULT can-tick-ratio ...   RESULT can-bus bus=B ...
#include <algorithm>
#include <cstdio>
#include <cstring>
#include <string>
#include <vector>

#include "can_rig.h"
#include "drivers/can/bus_load.h"

namespace {
using namespace hrp2;
using namespace hrp2::can;

double quantileUs(std::vector<std::int64_t> v, double q) {
  std::sort(v.begin(), v.end());
  const auto i = static_cast<std::size_t>(q * static_cast<double>(v.size() - 1));
  return static_cast<double>(v[i]) * 1e-3;
}

// The syscall floor: the same number of frames sent and received with no
// protocol work, over the same kind of transport.
std::vector<std::int64_t> syscallFloor(int ticks, int sends_per_tick, int recvs_per_tick) {
  auto p = SeqpacketTransport::pair("floor");
  auto& [a, b] = p.value();
  std::vector<std::int64_t> out;
  out.reserve(static_cast<std::size_t>(ticks));
  can_frame f = co::frame(0x201, 6), g{};
  std::int64_t stamp = 0;
  for (int t = 0; t < ticks; ++t) {
    for (int i = 0; i < recvs_per_tick; ++i) (void)b->send(f);  // the "drives" answer, untimed
    const std::int64_t t0 = rt::monotonicNowNs();
    for (int i = 0; i < recvs_per_tick; ++i) (void)a->receive(g, stamp);
    (void)a->receive(g, stamp);  // the would-block that ends a drain
    for (int i = 0; i < sends_per_tick; ++i) (void)a->send(f);
    out.push_back(rt::monotonicNowNs() - t0);
    for (int i = 0; i < sends_per_tick; ++i) (void)b->receive(g, stamp);
  }
  return out;
}

}  // namespace

int main(int argc, char** argv) {
  int ticks = 20000;
  for (int i = 1; i < argc; ++i) {
    if (std::strcmp(argv[i], "--ticks") == 0 && i + 1 < argc) ticks = std::max(100, std::atoi(argv[++i]));
  }
  test::Rig rig;
  if (Status st = rig.configure(); !st) {
    std::fprintf(stderr, "hrp2-can-bench: %s\n", st.error().message.c_str());
    return 1;
  }
  if (Status st = rig.activate(); !st) {
    std::fprintf(stderr, "hrp2-can-bench: %s\n", st.error().message.c_str());
    return 1;
  }
  Cia402Master& m = rig.master();
  hal::JointCommand cmd;
  cmd.q = hal::halfSittingJoints();
  hal::SensorFrame frame;
  auto tick = [&](int i) {
    for (int j = 0; j < hal::kNumJoints; ++j) {  // a small motion so every target changes
      cmd.q[static_cast<std::size_t>(j)] = hal::halfSittingJoints()[static_cast<std::size_t>(j)] + 0.02 * ((i / 50) % 2);
    }
    rig.clock().sleepUntil(rig.clock().nowNs() + rig.options().period_ns);
    const std::int64_t t0 = rt::monotonicNowNs();
    (void)m.read(frame);
    (void)m.write(cmd);
    const std::int64_t dt = rt::monotonicNowNs() - t0;
    rig.stepDrives();
    return dt;
  };
  for (int i = 0; i < 200; ++i) tick(i);
  const MasterCounters c0 = m.counters();
  std::vector<std::int64_t> dts;
  dts.reserve(static_cast<std::size_t>(ticks));
  for (int i = 0; i < ticks; ++i) dts.push_back(tick(i));
  const MasterCounters c1 = m.counters();
  if (m.state() != hal::Lifecycle::kActive) {
    std::fprintf(stderr, "hrp2-can-bench: the backend faulted: %s\n", m.fault().detail);
    return 1;
  }

  const BusLayout& L = rig.layout();
  std::printf("hrp2-can-bench: %d ticks, 30 drives on %d buses, socketpair transport, in-process virtual drives\n",
              ticks, L.num_buses);
  double total_fpc = 0;
  std::vector<double> fpc(static_cast<std::size_t>(L.num_buses));
  for (int b = 0; b < L.num_buses; ++b) {
    const double f = static_cast<double>((c1.bus[b].frames_tx - c0.bus[b].frames_tx) +
                                         (c1.bus[b].frames_rx - c0.bus[b].frames_rx)) / ticks;
    fpc[static_cast<std::size_t>(b)] = f;
    total_fpc += f;
    std::printf("  bus %d (%s, %d drives): %.2f frames/cycle (cyclic %d + heartbeats)\n", b, busLabel(L, b).c_str(),
                L.count[static_cast<std::size_t>(b)], f, busTraffic(L.count[static_cast<std::size_t>(b)], 0.1).frames_per_cycle);
  }
  const double p50 = quantileUs(dts, 0.5), p999 = quantileUs(dts, 0.999), pmax = quantileUs(dts, 1.0);
  int sends = 0, recvs = 0;
  for (int b = 0; b < L.num_buses; ++b) {
    sends += L.count[static_cast<std::size_t>(b)] + 1;
    recvs += 2 * L.count[static_cast<std::size_t>(b)];
  }
  const auto floor = syscallFloor(ticks, sends, recvs);
  const double f50 = quantileUs(floor, 0.5);
  std::printf("  tick (read + write): p50 %.1f us, p99.9 %.1f us, max %.1f us\n", p50, p999, pmax);
  std::printf("  syscall floor (%d sends + %d receives, nothing decoded): p50 %.1f us\n", sends, recvs + 1, f50);
  std::printf("  late replies %llu, malformed %llu, unexpected %llu\n",
              static_cast<unsigned long long>(c1.late_replies - c0.late_replies),
              static_cast<unsigned long long>(c1.malformed - c0.malformed),
              static_cast<unsigned long long>(c1.unexpected - c0.unexpected));
  const double rates[] = {200.0, 1000.0};
  std::printf("\nBus load at 1 Mbit/s (heartbeat 100 ms; worst = worst-case bit stuffing):\n%s\n",
              busLoadTable(L, 1e6, 0.1, rates, 2).c_str());

  std::printf("RESULT can-tick drives=30 p50_us=%.1f p999_us=%.1f frames_per_cycle=%.1f\n", p50, p999, total_fpc);
  std::printf("RESULT can-tick-ratio driver_over_syscall_floor=%.2f p50_pct_of_5ms=%.2f p999_pct_of_1ms=%.2f\n",
              p50 / f50, 100 * p50 / 5000.0, 100 * p999 / 1000.0);
  for (int b = 0; b < L.num_buses; ++b) {
    const BusTraffic t = busTraffic(L.count[static_cast<std::size_t>(b)], 0.1);
    std::printf("RESULT can-bus bus=%d limb=%s drives=%d frames_per_cycle=%.2f load_200hz_worst_pct=%.1f "
                "load_1khz_worst_pct=%.1f max_rate_80pct_hz=%.0f\n",
                b, busLabel(L, b).c_str(), t.drives, fpc[static_cast<std::size_t>(b)], 100 * t.load(200, 1e6, true),
                100 * t.load(1000, 1e6, true), t.maxRateHz(1e6, 0.8));
  }
  return 0;
}
