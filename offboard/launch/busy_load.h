// offboard/launch/busy_load.h — busy loops beside a run: the solver's machine not idle.
//
// Owns the competing load of `hrp2-launch run --busy N`: N threads of this
// process spin at the launcher's own priority for as long as the object
// lives, each wanting a whole core, as a user's compile or browser would
// (issue 20: 19 of 20 runs must still pass with one busy loop on one of the
// two cores). Nothing is pinned: the scheduler shares the cores among the
// run's processes and the loops as it would on a user's machine.
#pragma once

#include <atomic>
#include <thread>
#include <vector>

namespace hrp2::launch {

class BusyLoad {
 public:
  explicit BusyLoad(int threads) {
    for (int i = 0; i < threads; ++i)
      loops_.emplace_back([this] {
        volatile unsigned long spins = 0;
        while (!stop_.load(std::memory_order_relaxed)) spins = spins + 1;
      });
  }
  ~BusyLoad() {
    stop_.store(true);
    for (auto& t : loops_) t.join();
  }
  BusyLoad(const BusyLoad&) = delete;
  BusyLoad& operator=(const BusyLoad&) = delete;

 private:
  std::atomic<bool> stop_{false};
  std::vector<std::thread> loops_;
};

}  // namespace hrp2::launch
