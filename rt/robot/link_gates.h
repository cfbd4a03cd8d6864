// rt/robot/link_gates.h — what stands between a robot's link and its runtime.
//
// Owns the decorators a robot puts around the policy source and the state
// sink of its link, built once from LinkGateConfig, and their counters:
//   state sink:    publisher -> CadencedSink -> OutageSink -> the link
//   policy source: receiver  <- CadencedSource <- OutageSource <- ImpairedSource <- the link
// The lockstep cadence (lockstep_link.h) exists only on a simulated clock
// with a link that carries both ways and whose policies answer its states
// (a solver), and a lag τ > 0;
// it is the clock's first gate (registered here, before the runtime adds
// its receiver), and carries the impairment's delay in lockstep (the lag of
// each request is τ + d_i, link_impairment.h). The outage decorators exist
// only when windows are given, the impairment only when it is set.
// Without either, source() and sink() are the link's own. The runtime sees
// a PolicySource and a StateSink and knows none of this.
#pragma once

#include <cstdint>
#include <memory>
#include <vector>

#include "policy/link.h"
#include "rt/core/clock.h"
#include "rt/robot/link_impairment.h"
#include "rt/robot/link_outage.h"
#include "rt/robot/lockstep_cadence.h"
#include "rt/robot/lockstep_link.h"

namespace hrp2::rt {

struct LinkGateConfig {
  std::int64_t lockstep_lag_ns = 0;  // τ; 0: no cadence
  std::vector<OutageWindow> outages;  // relative to start(); at most kMaxOutages
  ImpairmentSpec impairment;          // loss and delay of the policies
};

struct LinkGateStatus {
  bool lockstep = false;               // the cadence is on
  std::uint64_t lockstep_requests = 0, lockstep_given_up = 0, lockstep_repeats = 0;
  std::uint64_t outage_policies_lost = 0, outage_states_lost = 0;
  ImpairmentCounters impairment;
};

class LinkGates {
 public:
  // `source`, `sink`: the link's (either may be null). `answers_states`:
  // the link's policies answer the states it carries (a solver).
  LinkGates(Clock& clock, std::int64_t period_ns, policy::PolicySource* source, policy::StateSink* sink,
            bool answers_states, const LinkGateConfig& cfg);
  LinkGates(const LinkGates&) = delete;
  LinkGates& operator=(const LinkGates&) = delete;

  // What the runtime is given.
  policy::PolicySource* source() noexcept { return source_; }
  policy::StateSink* sink() noexcept { return sink_; }
  // What cannot be: a delay on a simulated clock without a cadence to carry
  // it (lockstep without a solver), one error line.
  Status check() const;
  // Anchors the outage windows: the run starts now.
  void start(std::int64_t t0_ns) noexcept;
  LinkGateStatus status() const noexcept;

 private:
  std::unique_ptr<LinkImpairment> impairment_;
  std::unique_ptr<ImpairedSource> impaired_source_;
  bool refused_delay_ = false;
  std::unique_ptr<LockstepCadence> cadence_;
  std::unique_ptr<LinkOutage> outage_;
  std::unique_ptr<OutageSource> outage_source_;
  std::unique_ptr<OutageSink> outage_sink_;
  std::unique_ptr<CadencedSource> cadenced_source_;
  std::unique_ptr<CadencedSink> cadenced_sink_;
  policy::PolicySource* source_;
  policy::StateSink* sink_;
};

}  // namespace hrp2::rt
