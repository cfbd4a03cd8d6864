// rt/runtime/state_publisher.cpp — draining telemetry to the link and the log.
#include "rt/runtime/state_publisher.h"

#include "rt/core/clock.h"
#include "rt/core/index.h"
#include "rt/core/saturating.h"

#include <pthread.h>

#include <cerrno>
#include <cstring>

namespace hrp2::rt {

StatePublisher::StatePublisher(TelemetryRing& ring, policy::StateSink* sink, PublisherConfig cfg, Decorate decorate)
    : ring_(ring), sink_(sink), cfg_(std::move(cfg)), decorate_(std::move(decorate)) {
  if (cfg_.state_every < 1) cfg_.state_every = 1;
}

StatePublisher::~StatePublisher() { stop(); }

Status StatePublisher::start() {
  if (!cfg_.log_path.empty()) {
    log_ = std::fopen(cfg_.log_path.c_str(), "w");
    if (log_ == nullptr) return makeError("cannot write log '" + cfg_.log_path + "': " + std::strerror(errno));
    std::fprintf(log_, "tick,t_s,mode,applied,plan_seq,plan_age_ms,plan_tick,clamped,compute_us");
    for (int j = 0; j < hal::kNumJoints; ++j) std::fprintf(log_, ",q%d", j);
    for (int j = 0; j < hal::kNumJoints; ++j) std::fprintf(log_, ",cmd%d", j);
    std::fprintf(log_, ",base_x,base_y,base_z,base_qw,base_qx,base_qy,base_qz");
    // The estimator's velocities and contacts (its pose is base_x..base_qz).
    std::fprintf(log_, ",base_vx,base_vy,base_vz,base_wx,base_wy,base_wz,contact_r,contact_l\n");
  }
  stop_.store(false);
  thread_ = std::thread([this] {
    pthread_setname_np(pthread_self(), "hrp2-rt-pub");
    while (!stop_.load(std::memory_order_acquire)) {
      drain();
      sleepForNs(kNsPerMs);  // the ring holds ~1 s at 1 kHz
    }
    drain();
  });
  return Status::Ok();
}

void StatePublisher::stop() {
  stop_.store(true, std::memory_order_release);
  if (thread_.joinable()) thread_.join();
  if (log_ != nullptr) {
    std::fclose(log_);
    log_ = nullptr;
  }
}

void StatePublisher::drain() {
  TickRecord r;
  while (ring_.tryPop(r)) {
    if (log_ != nullptr) writeCsv(r);
    if (sink_ == nullptr || r.tick % static_cast<std::uint64_t>(cfg_.state_every) != 0) continue;
    // A state is a new measurement: a tick that read no new frame (the wall
    // clock's plant thread had not stepped since) publishes nothing.
    if (have_sent_ && r.stamp_ns <= last_stamp_ns_) {
      repeated_stamps_.fetch_add(1, std::memory_order_relaxed);
      continue;
    }
    policy::RobotStateMsg m;
    m.seq = r.tick + 1;  // 1-based: 0 means "no state yet"
    m.stamp_ns = r.stamp_ns;
    m.q = r.q;
    m.v = r.v;
    m.base_measured = r.base_measured;
    m.mode = r.mode;
    m.active_policy_seq = r.plan_seq;
    m.active_policy_measured_ns = r.plan_measured_ns;
    if (decorate_) decorate_(m);
    sink_->publish(m);
    published_.fetch_add(1, std::memory_order_relaxed);
    last_stamp_ns_ = m.stamp_ns;
    have_sent_ = true;
  }
  if (sink_ != nullptr) sink_->poll();
}

void StatePublisher::writeCsv(const TickRecord& r) {
  const double age_ms = r.plan_seq != 0 ? static_cast<double>(satSub(r.stamp_ns, r.plan_measured_ns)) * 1e-6 : -1.0;
  std::fprintf(log_, "%llu,%.6f,%s,%s,%llu,%.3f,%d,%u,%.2f", static_cast<unsigned long long>(r.tick),
               static_cast<double>(r.stamp_ns) * 1e-9, policy::toString(r.mode).data(),
               policy::toString(r.applied).data(), static_cast<unsigned long long>(r.plan_seq), age_ms, r.plan_tick,
               r.clamped, static_cast<double>(r.compute_us));
  for (int j = 0; j < hal::kNumJoints; ++j) std::fprintf(log_, ",%.6f", rt::at(r.q, hal::kJointQ0 + j));
  for (int j = 0; j < hal::kNumJoints; ++j) std::fprintf(log_, ",%.6f", rt::at(r.cmd, j));
  for (int i = 0; i < 7; ++i) std::fprintf(log_, ",%.6f", rt::at(r.q, i));
  for (int i = 0; i < 6; ++i) std::fprintf(log_, ",%.6f", rt::at(r.v, i));
  std::fprintf(log_, ",%d,%d\n", r.anchoring[0] ? 1 : 0, r.anchoring[1] ? 1 : 0);
  logged_.fetch_add(1, std::memory_order_relaxed);
}

}  // namespace hrp2::rt
