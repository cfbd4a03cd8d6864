// drivers/can/can_backend.cpp — `--hal=can:...` to a master over transports.
#include "drivers/can/can_backend.h"

#include <cmath>

#include "drivers/can/cia402_master.h"
#include "drivers/can/vdrives/virtual_bus.h"

namespace hrp2::can {
namespace {

// The in-process drives of `can:virtual`, stopped before the master's ends close.
class VirtualDrivesAttachment final : public Cia402Master::Attachment {
 public:
  std::vector<std::unique_ptr<vdrive::VirtualBus>> buses;
  std::unique_ptr<vdrive::VirtualDriveRunner> runner;
  ~VirtualDrivesAttachment() override {
    if (runner) runner->stop();
  }
};

Expected<int> integer(const hal::BackendArgs& a, std::string_view key, int fallback, int lo, int hi) {
  auto v = a.number(key, fallback, "can");
  if (!v) return v.error();
  if (*v != std::floor(*v) || *v < lo || *v > hi) {
    return makeError("can: " + std::string(key) + " must be an integer in " + std::to_string(lo) + ".." +
                     std::to_string(hi));
  }
  return static_cast<int>(*v);
}

}  // namespace

Expected<std::unique_ptr<hal::Backend>> makeCanBackend(std::string_view args, const hal::BackendContext& ctx) {
  auto parsed = hal::parseArgs(args, "can");
  if (!parsed) return parsed.error();
  const hal::BackendArgs& a = parsed.value();
  static constexpr std::string_view kKeys[] = {"deadline", "heartbeat", "hb_timeout", "sdo_timeout", "boot_timeout",
                                               "state_timeout", "bitrate", "max_load", "following", "tau", "start"};
  for (const auto& [k, v] : a.named) {
    bool known = false;
    for (std::string_view key : kKeys) known = known || key == k;
    if (!known) {
      return makeError("can: unknown argument '" + k +
                       "' (deadline, heartbeat, hb_timeout, sdo_timeout, boot_timeout, state_timeout, bitrate, "
                       "max_load, following, tau, start)");
    }
  }
  if (a.positional.empty()) {
    return makeError("can: name the buses: can:IFACE[,IFACE...] (one per bus id), can:unix:PATH,..., or can:virtual");
  }
  if (ctx.clock == nullptr) return makeError("can: no clock given");
  const bool is_virtual = a.positional.size() == 1 && a.positional[0] == "virtual";
  bool any_socketcan = false;
  for (const std::string& p : a.positional) {
    if (p == "virtual" && !is_virtual) return makeError("can: 'virtual' stands alone (it provides every bus)");
    if (p.rfind("unix:", 0) != 0 && p != "virtual") any_socketcan = true;
  }
  if ((a.named.count("tau") != 0 || a.named.count("start") != 0) && !is_virtual) {
    return makeError("can: tau= and start= configure the virtual drives of can:virtual");
  }

  MasterOptions o;
  o.period_ns = ctx.control_period_ns;
  {
    auto v = integer(a, "deadline", o.deadline_cycles, 1, 1000);
    if (!v) return v.error();
    o.deadline_cycles = *v;
    v = integer(a, "heartbeat", o.heartbeat_ms, 0, 65535);
    if (!v) return v.error();
    o.heartbeat_ms = *v;
    v = integer(a, "hb_timeout", o.heartbeat_ms > 0 ? std::max(o.heartbeat_timeout_ms, o.heartbeat_ms * 5 / 2) : 1,
                1, 600000);
    if (!v) return v.error();
    o.heartbeat_timeout_ms = *v;
    v = integer(a, "sdo_timeout", o.sdo_timeout_ms, 1, 600000);
    if (!v) return v.error();
    o.sdo_timeout_ms = *v;
    v = integer(a, "boot_timeout", o.boot_timeout_ms, 1, 600000);
    if (!v) return v.error();
    o.boot_timeout_ms = *v;
    v = integer(a, "state_timeout", o.state_timeout_ms, 1, 600000);
    if (!v) return v.error();
    o.state_timeout_ms = *v;
    auto br = a.number("bitrate", any_socketcan ? 1e6 : 0.0, "can");
    if (!br) return br.error();
    if (*br < 0) return makeError("can: bitrate must be >= 0");
    o.bitrate = *br;
    auto ml = a.number("max_load", o.max_load, "can");
    if (!ml) return ml.error();
    if (!(*ml > 0)) return makeError("can: max_load must be > 0");
    o.max_load = *ml;
    auto fw = a.number("following", o.following_window_rad, "can");
    if (!fw) return fw.error();
    if (!(*fw >= 0 && *fw <= 6.3)) return makeError("can: following must be in [0, 6.3] rad (0: the drives' own)");
    o.following_window_rad = *fw;
  }

  std::vector<std::unique_ptr<FrameTransport>> buses;
  std::unique_ptr<VirtualDrivesAttachment> att;
  if (is_virtual) {
    auto layout = layoutFromDescription();
    if (!layout) return layout.error();
    vdrive::VirtualBusOptions vo;
    auto tau = a.number("tau", vo.tau_s, "can");
    if (!tau) return tau.error();
    if (!(*tau > 0)) return makeError("can: tau must be positive");
    vo.tau_s = *tau;
    if (auto it = a.named.find("start"); it != a.named.end()) {
      if (it->second == "zero") vo.start_zero = true;
      else if (it->second != "half-sitting") return makeError("can: start must be half-sitting or zero");
    }
    att = std::make_unique<VirtualDrivesAttachment>();
    std::vector<vdrive::VirtualBus*> raw;
    for (int b = 0; b < layout->num_buses; ++b) {
      auto p = SeqpacketTransport::pair("virtual" + std::to_string(b));
      if (!p) return p.error();
      buses.push_back(std::move(p->first));
      att->buses.push_back(std::make_unique<vdrive::VirtualBus>(b, std::move(p->second), *layout, vo));
      raw.push_back(att->buses.back().get());
    }
    for (auto& b : att->buses) b->powerOn(ctx.clock->nowNs());
    att->runner = std::make_unique<vdrive::VirtualDriveRunner>(raw, *ctx.clock);
    if (Status st = att->runner->start(); !st) return st.error();
  } else {
    const std::vector<CanFilter> filters = masterReceiveFilters();
    for (const std::string& p : a.positional) {
      auto t = p.rfind("unix:", 0) == 0 ? SeqpacketTransport::connect(std::string_view(p).substr(5))
                                        : SocketCanTransport::open(p, filters);
      if (!t) return t.error();
      buses.push_back(std::move(t.value()));
    }
  }
  auto m = Cia402Master::create(std::move(buses), *ctx.clock, o);
  if (!m) return m.error();
  if (att) m.value()->attach(std::move(att));
  return std::unique_ptr<hal::Backend>(std::move(m.value()));
}

void registerCanBackend(hal::Registry& registry) {
  registry.add("can",
               "CiA 402 joint drives over CANopen: can:IFACE,... (SocketCAN, one per bus) | can:unix:PATH,... "
               "(hrp2-vdrives) | can:virtual; options deadline=N,heartbeat=MS,hb_timeout=MS,bitrate=BPS,following=RAD,...",
               makeCanBackend);
}

}  // namespace hrp2::can
