// policy/link.h — the transport seams between runtime and solver.
//
// Owns the four interfaces a link implements and the in-process link that
// tests and single-process runs use. The runtime takes policies from a
// PolicySource (its receiver thread blocks in next()) and gives states to a
// StateSink (its publisher thread). The solver takes states from a
// StateSource and targets from a TargetSource, and gives policies to a
// PolicySink. Neither the solver nor the runtime knows which transport is
// behind them (drivers/dds for two processes or machines, InProcessLink
// here, a file replay for demos). None of these are called on the RT thread.
#pragma once

#include <climits>
#include <condition_variable>
#include <cstdint>
#include <mutex>
#include <string_view>

#include "policy/messages.h"
#include "policy/policy.h"
#include "policy/validate.h"

namespace hrp2::policy {

struct SourceEvent {
  // kPeerLost: the transport noticed the solver is gone (liveliness,
  // deadline); the runtime's watchdog holds at once instead of waiting T1.
  // kDropped: a policy was lost on its way to the robot (a decorator's
  // scripted outage or impairment, rt/robot/): nothing reached the runtime,
  // but the source has moved on to its next policy; `out` holds the lost
  // one (its stamps say which state it answered).
  enum class Kind : std::uint8_t { kPolicy, kTimeout, kClosed, kRejected, kPeerLost, kDropped };
  Kind kind = Kind::kTimeout;
  Reject reason = Reject::kNone;  // kRejected: refused by the transport (malformed, unauthorised, schema)
};

class PolicySource {
 public:
  virtual ~PolicySource() = default;
  // Blocks up to timeout_ns for the next policy; fills `out` on kPolicy.
  virtual SourceEvent next(Policy& out, std::int64_t timeout_ns) = 0;
  virtual std::string_view describe() const = 0;
  // Lockstep runs: the clock time at which this source will produce its
  // next policy, so simulated time can be held there until that policy is
  // in the runtime (INT64_MAX: not known, nothing is held).
  virtual std::int64_t nextGenNs() const noexcept { return INT64_MAX; }
  // The peer is known to be gone now, without an event: a decorator that
  // decides it on the runtime's clock (lockstep, rt/robot/lockstep_link.h)
  // says so here. Asked on the RT thread's behalf: lock-free, never blocks.
  virtual bool peerGone() const noexcept { return false; }
};

class StateSink {
 public:
  virtual ~StateSink() = default;
  virtual void publish(const RobotStateMsg& state) = 0;
  // Called by the runtime's publisher thread about once a millisecond,
  // whether or not a state went out: a sink that sends again by itself (the
  // lockstep cadence repeating an unanswered request) does it here.
  virtual void poll() {}
};

class StateSource {
 public:
  virtual ~StateSource() = default;
  // Waits up to timeout_ns for a state newer than `after_seq`; false on timeout/close.
  virtual bool waitNewer(std::uint64_t after_seq, RobotStateMsg& out, std::int64_t timeout_ns) = 0;
};

class PolicySink {
 public:
  virtual ~PolicySink() = default;
  virtual void send(const Policy& policy) = 0;
};

class TargetSource {
 public:
  virtual ~TargetSource() = default;
  // Non-blocking: the newest target message since the last call, if any.
  virtual bool poll(TargetMsg& out) = 0;
};

// One end of a link as the robot holds it (what `hrp2-rt --policy=SPEC` and
// `--state=SPEC` choose): the policy source and the state sink the
// transport offers (null where it offers none), whether its policies answer
// the states it carries (a solver: lockstep runs then hold simulated time
// for each answer, rt/robot/lockstep_cadence.h), and how to wake blocked
// calls at shutdown.
class RobotLink {
 public:
  virtual ~RobotLink() = default;
  virtual PolicySource* policySource() noexcept = 0;
  virtual StateSink* stateSink() noexcept = 0;
  virtual bool answersStates() const noexcept { return false; }
  virtual void close() {}
};

// Everything in one process, for tests and in-process runs: latest-value
// semantics for states and targets (keep-last 1), a one-deep mailbox for
// policies (a newer one replaces an unread older one, as keep-last 1 does).
class InProcessLink final : public PolicySource, public StateSink, public StateSource, public PolicySink,
                            public TargetSource, public RobotLink {
 public:
  PolicySource* policySource() noexcept override { return this; }
  StateSink* stateSink() noexcept override { return this; }
  bool answersStates() const noexcept override { return true; }
  SourceEvent next(Policy& out, std::int64_t timeout_ns) override;
  std::string_view describe() const override { return "in-process"; }
  void publish(const RobotStateMsg& state) override;
  bool waitNewer(std::uint64_t after_seq, RobotStateMsg& out, std::int64_t timeout_ns) override;
  void send(const Policy& policy) override;
  bool poll(TargetMsg& out) override;
  void setTarget(const TargetMsg& t);
  void close() override;  // wakes every waiter; next() then returns kClosed

 private:
  std::mutex m_;
  std::condition_variable cv_;
  Policy policy_;
  bool has_policy_ = false;
  RobotStateMsg state_;
  bool has_state_ = false;
  TargetMsg target_;
  bool has_target_ = false;
  bool closed_ = false;
};

}  // namespace hrp2::policy
