// offboard/launch/solver_clock.cpp — the status reader's thread.
#include "offboard/launch/solver_clock.h"

#include "drivers/dds/observer_link.h"

namespace hrp2::launch {

Expected<std::unique_ptr<SolverClock>> SolverClock::start(unsigned domain) {
  auto opts = dds::parseDdsSpec("dds:domain=" + std::to_string(domain) + ",config=loopback,identity=launcher", "viewer");
  if (!opts) return opts.error();
  auto link = dds::DdsObserverLink::create(*opts);
  if (!link) return makeError("the solver's status topic: " + link.error().message);
  std::unique_ptr<SolverClock> c(new SolverClock());
  c->link_ = std::move(link.value());
  c->thread_ = std::thread([p = c.get()] { p->run(); });
  return c;
}

SolverClock::~SolverClock() {
  stop_.store(true, std::memory_order_release);
  if (link_) link_->wake();
  if (thread_.joinable()) thread_.join();
}

void SolverClock::run() {
  policy::SolverStatusMsg msg;
  while (!stop_.load(std::memory_order_acquire)) {
    link_->wait(50'000'000);
    while (link_->takeSolverStatus(msg)) task_time_.store(msg.task_time_s, std::memory_order_release);
  }
}

}  // namespace hrp2::launch
