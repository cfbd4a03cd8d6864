// offboard/launch/solver_clock.h — the solver's task time, as it tells observers.
//
// Owns the launcher's one reader of the link: an observer participant on
// the run's DDS domain (drivers/dds/observer_link.h: best-effort, matched by
// every writer, waited on by none) that follows the solver's status topic
// (rt/hrp2/solver_status) and keeps the newest task time. Faults are timed
// by it: a kill or a pause "at task time T" happens once the solver says
// its task clock reached T, whatever the machine's load and however late
// the solver started. One thread; taskTime() from any thread.
#pragma once

#include <atomic>
#include <memory>
#include <thread>

#include "rt/core/error.h"

namespace hrp2::dds {
class DdsObserverLink;
}

namespace hrp2::launch {

class SolverClock {
 public:
  // Joins `domain` with the loopback configuration (the launcher's runs).
  static Expected<std::unique_ptr<SolverClock>> start(unsigned domain);
  ~SolverClock();
  SolverClock(const SolverClock&) = delete;
  SolverClock& operator=(const SolverClock&) = delete;

  // The newest task time the solver reported, s; < 0 before its first status.
  double taskTime() const noexcept { return task_time_.load(std::memory_order_acquire); }

 private:
  SolverClock() = default;
  void run();

  std::unique_ptr<dds::DdsObserverLink> link_;
  std::atomic<double> task_time_{-1.0};
  std::atomic<bool> stop_{false};
  std::thread thread_;
};

}  // namespace hrp2::launch
