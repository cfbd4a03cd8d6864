// rt/runtime/state_publisher.h — the publisher thread: telemetry out of the RT path.
//
// Owns the non-RT thread that drains the RT thread's TelemetryRing, turns
// each TickRecord into a RobotStateMsg for the link's StateSink (every
// `state_every`-th tick), and writes every record as a CSV line when a log
// file is given. It is the only consumer of the ring. A state is a new
// measurement: one whose stamp is not after the last one sent (a tick that
// read a frame the plant had not renewed) is not sent, only counted. What
// stands between it and the link (the lockstep cadence with a solver,
// scripted outages: rt/robot/) decorates the sink, which it polls about
// once a millisecond (StateSink::poll).
#pragma once

#include <atomic>
#include <cstdint>
#include <cstdio>
#include <functional>
#include <string>
#include <thread>

#include "policy/link.h"
#include "rt/core/error.h"
#include "rt/runtime/telemetry.h"

namespace hrp2::rt {

struct PublisherConfig {
  int state_every = 1;     // hand one state per this many ticks to the sink
  std::string log_path;    // CSV of every tick; empty: none
};

class StatePublisher {
 public:
  // `extra` (optional) fills per-message fields the ring does not carry.
  using Decorate = std::function<void(policy::RobotStateMsg&)>;

  StatePublisher(TelemetryRing& ring, policy::StateSink* sink, PublisherConfig cfg, Decorate decorate = {});
  ~StatePublisher();
  StatePublisher(const StatePublisher&) = delete;
  StatePublisher& operator=(const StatePublisher&) = delete;

  Status start();  // opens the log; fails with a clear message if it cannot
  void stop();     // drains what is left, closes the log

  // States handed to the sink (what a decorator of it then sends is its own count).
  std::uint64_t published() const noexcept { return published_.load(std::memory_order_relaxed); }
  std::uint64_t logged() const noexcept { return logged_.load(std::memory_order_relaxed); }
  // States not sent because their stamp was not newer than the last one's.
  std::uint64_t repeatedStamps() const noexcept { return repeated_stamps_.load(std::memory_order_relaxed); }

 private:
  void drain();
  void writeCsv(const TickRecord& r);

  TelemetryRing& ring_;
  policy::StateSink* sink_;
  PublisherConfig cfg_;
  Decorate decorate_;
  std::FILE* log_ = nullptr;
  std::atomic<bool> stop_{false};
  std::thread thread_;
  std::atomic<std::uint64_t> published_{0}, logged_{0};
  std::int64_t last_stamp_ns_ = 0;   // of the last state handed to the sink
  bool have_sent_ = false;
  std::atomic<std::uint64_t> repeated_stamps_{0};
};

}  // namespace hrp2::rt
