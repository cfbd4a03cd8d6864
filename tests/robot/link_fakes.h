// Stand-ins for a robot's link in the decorator tests: a policy source that
// yields the events it is given, a state sink that keeps what reaches it.
#pragma once

#include <climits>
#include <cstdint>
#include <deque>
#include <string_view>
#include <vector>

#include "policy/link.h"
#include "policy/wave_policy.h"

namespace hrp2::rt::testing {

// Yields the events it is given in order, each with a wave policy measured
// at the step's time; a timeout when there are none.
class ScriptedSource final : public policy::PolicySource {
 public:
  struct Step {
    policy::SourceEvent::Kind kind;
    std::int64_t measured_ns;
  };
  std::deque<Step> steps;
  std::int64_t next_gen_ns = INT64_MAX;
  bool peer_gone = false;

  policy::SourceEvent next(policy::Policy& out, std::int64_t) override {
    if (steps.empty()) return {policy::SourceEvent::Kind::kTimeout, policy::Reject::kNone};
    const Step s = steps.front();
    steps.pop_front();
    policy::makeWavePolicy({}, s.measured_ns, 0, ++seq_, out);
    out.t_measured_ns = s.measured_ns;
    return {s.kind, policy::Reject::kNone};
  }
  std::string_view describe() const override { return "scripted"; }
  std::int64_t nextGenNs() const noexcept override { return next_gen_ns; }
  bool peerGone() const noexcept override { return peer_gone; }

 private:
  std::uint64_t seq_ = 0;
};

// Keeps the stamps of the states published to it and counts its polls.
class CountingSink final : public policy::StateSink {
 public:
  void publish(const policy::RobotStateMsg& s) override { stamps.push_back(s.stamp_ns); }
  void poll() override { ++polls; }
  std::vector<std::int64_t> stamps;
  int polls = 0;
};

}  // namespace hrp2::rt::testing
