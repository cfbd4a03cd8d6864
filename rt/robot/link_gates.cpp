// rt/robot/link_gates.cpp — the decorators around a robot's link, assembled.
#include "rt/robot/link_gates.h"

namespace hrp2::rt {

LinkGates::LinkGates(Clock& clock, std::int64_t period_ns, policy::PolicySource* source, policy::StateSink* sink,
                     bool answers_states, const LinkGateConfig& cfg)
    : source_(source), sink_(sink) {
  if (cfg.impairment.active()) impairment_ = std::make_unique<LinkImpairment>(cfg.impairment);
  if (clock.simulated() && source != nullptr && sink != nullptr && answers_states && cfg.lockstep_lag_ns > 0) {
    cadence_ = std::make_unique<LockstepCadence>(cfg.lockstep_lag_ns, period_ns, clock.nowNs(), LockstepCadence::kGiveUpRealNs,
                                                 impairment_.get());
    (void)clock.addGate(cadence_.get());  // before the runtime's receiver: asked first
  }
  if (impairment_ && source_ != nullptr) {
    // On the wall clock the decorator holds each policy for its delay; in
    // lockstep the cadence carries it (and without a cadence it cannot be).
    refused_delay_ = clock.simulated() && !cadence_ && cfg.impairment.delays();
    impaired_source_ = std::make_unique<ImpairedSource>(*source_, *impairment_, clock, !clock.simulated());
    source_ = impaired_source_.get();
  }
  if (!cfg.outages.empty()) {
    outage_ = std::make_unique<LinkOutage>();
    for (const OutageWindow& w : cfg.outages) (void)outage_->add(w);  // beyond kMaxOutages: refused by robotConfig()
    if (source_ != nullptr) {
      outage_source_ = std::make_unique<OutageSource>(*source_, *outage_, clock, cadence_.get());
      source_ = outage_source_.get();
    }
    if (sink_ != nullptr) {
      outage_sink_ = std::make_unique<OutageSink>(*sink_, *outage_, cadence_.get());
      sink_ = outage_sink_.get();
    }
  }
  if (cadence_) {
    cadenced_source_ = std::make_unique<CadencedSource>(*source_, *cadence_, clock, period_ns);
    source_ = cadenced_source_.get();
    cadenced_sink_ = std::make_unique<CadencedSink>(*sink_, *cadence_);
    sink_ = cadenced_sink_.get();
  }
}

Status LinkGates::check() const {
  if (refused_delay_) {
    return makeError(ErrorCode::kInvalid,
                     "--link-impairment: delay_ms/jitter_ms in lockstep need a solver link (its lockstep cadence "
                     "carries the delay); this link has none: loss_pct only");
  }
  return Status::Ok();
}

void LinkGates::start(std::int64_t t0_ns) noexcept {
  if (outage_) outage_->start(t0_ns);
}

LinkGateStatus LinkGates::status() const noexcept {
  LinkGateStatus s;
  if (cadence_) {
    s.lockstep = true;
    s.lockstep_requests = cadence_->requests();
    s.lockstep_given_up = cadence_->givenUp();
    s.lockstep_repeats = cadenced_sink_->repeats();
  }
  if (outage_) {
    s.outage_policies_lost = outage_->policiesLost();
    s.outage_states_lost = outage_->statesLost();
  }
  if (impaired_source_) s.impairment = impaired_source_->counters();
  return s;
}

}  // namespace hrp2::rt
