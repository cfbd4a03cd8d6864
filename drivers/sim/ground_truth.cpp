// drivers/sim/ground_truth.cpp — the logger thread: ring -> CSV + summary.
#include "drivers/sim/ground_truth.h"

#include <algorithm>
#include <chrono>
#include <cmath>

namespace hrp2::sim {

namespace {
constexpr const char* kHeader =
    "t,stamp_ns,base_x,base_y,base_z,base_qw,base_qx,base_qy,base_qz,base_vx,base_vy,base_vz,"
    "rsole_fx,rsole_fy,rsole_fz,lsole_fx,lsole_fy,lsole_fz,rhand_contact_n,lhand_contact_n,"
    "rhand_x,rhand_y,rhand_z,lhand_x,lhand_y,lhand_z,rfoot_x,rfoot_y,rfoot_z,lfoot_x,lfoot_y,lfoot_z,"
    "com_x,com_y,com_z,tilt_rad,fell,self_penetration_m\n";

double dist(const std::array<double, 3>& a, const std::array<double, 3>& b) {
  return std::sqrt((a[0] - b[0]) * (a[0] - b[0]) + (a[1] - b[1]) * (a[1] - b[1]) + (a[2] - b[2]) * (a[2] - b[2]));
}
}  // namespace

GroundTruthLog::~GroundTruthLog() { stop(); }

Status GroundTruthLog::start(const std::string& csv_path) {
  if (thread_.joinable()) return makeError("sim: ground-truth log already started");
  if (!csv_path.empty()) {
    csv_ = std::fopen(csv_path.c_str(), "w");
    if (csv_ == nullptr) return makeError("sim: cannot write the ground-truth log " + csv_path);
    std::fputs(kHeader, csv_);
  }
  stop_.store(false);
  thread_ = std::thread([this] { run(); });
  return Status::Ok();
}

void GroundTruthLog::stop() {
  if (thread_.joinable()) {
    stop_.store(true);
    thread_.join();
  }
  if (csv_ != nullptr) {
    std::fclose(csv_);
    csv_ = nullptr;
  }
}

void GroundTruthLog::run() {
  GroundTruth s;
  for (;;) {
    bool any = false;
    while (ring_.tryPop(s)) {
      consume(s);
      any = true;
    }
    {
      std::lock_guard<std::mutex> lock(mutex_);
      summary_.dropped = ring_.dropped();
    }
    drained_.notify_all();
    if (stop_.load()) {
      while (ring_.tryPop(s)) consume(s);
      drained_.notify_all();
      return;
    }
    if (!any) std::this_thread::sleep_for(std::chrono::milliseconds(5));
  }
}

void GroundTruthLog::consume(const GroundTruth& s) {
  if (csv_ != nullptr) {
    std::fprintf(csv_,
                 "%.6f,%lld,%.6f,%.6f,%.6f,%.6f,%.6f,%.6f,%.6f,%.5f,%.5f,%.5f,%.3f,%.3f,%.3f,%.3f,%.3f,%.3f,%.3f,%.3f,"
                 "%.6f,%.6f,%.6f,%.6f,%.6f,%.6f,%.6f,%.6f,%.6f,%.6f,%.6f,%.6f,%.6f,%.6f,%.6f,%.6f,%d,%.6f\n",
                 s.t, static_cast<long long>(s.stamp_ns), s.base_pos[0], s.base_pos[1], s.base_pos[2], s.base_quat[0],
                 s.base_quat[1], s.base_quat[2], s.base_quat[3], s.base_linvel[0], s.base_linvel[1], s.base_linvel[2],
                 s.right_sole_force[0], s.right_sole_force[1], s.right_sole_force[2], s.left_sole_force[0],
                 s.left_sole_force[1], s.left_sole_force[2], s.right_hand_contact_n, s.left_hand_contact_n,
                 s.right_hand_pos[0], s.right_hand_pos[1], s.right_hand_pos[2], s.left_hand_pos[0], s.left_hand_pos[1],
                 s.left_hand_pos[2], s.right_foot_pos[0], s.right_foot_pos[1], s.right_foot_pos[2], s.left_foot_pos[0],
                 s.left_foot_pos[1], s.left_foot_pos[2], s.com[0], s.com[1], s.com[2], s.tilt_rad, s.fell ? 1 : 0,
                 s.self_penetration_m);
  }
  std::lock_guard<std::mutex> lock(mutex_);
  GroundTruthSummary& m = summary_;
  if (m.samples == 0) {
    m.first = s;
    m.first_t = s.t;
  }
  ++m.samples;
  ++consumed_;
  m.last = s;
  m.last_t = s.t;
  m.min_base_z = std::min(m.min_base_z, s.base_pos[2]);
  m.max_base_z = std::max(m.max_base_z, s.base_pos[2]);
  m.max_base_xy_drift = std::max(m.max_base_xy_drift, std::hypot(s.base_pos[0] - m.first.base_pos[0],
                                                                 s.base_pos[1] - m.first.base_pos[1]));
  m.max_tilt_rad = std::max(m.max_tilt_rad, s.tilt_rad);
  m.max_foot_slip = std::max({m.max_foot_slip, dist(s.right_foot_pos, m.first.right_foot_pos),
                              dist(s.left_foot_pos, m.first.left_foot_pos)});
  m.min_total_normal_force = std::min(m.min_total_normal_force, s.right_sole_force[2] + s.left_sole_force[2]);
  m.fell = m.fell || s.fell;
  m.max_self_penetration_m = std::max(m.max_self_penetration_m, s.self_penetration_m);
}

void GroundTruthLog::flush() {
  if (!thread_.joinable()) return;
  const std::uint64_t target = pushed_.load(std::memory_order_acquire);
  std::unique_lock<std::mutex> lock(mutex_);
  drained_.wait_for(lock, std::chrono::seconds(10), [&] { return consumed_ >= target; });
  if (csv_ != nullptr) std::fflush(csv_);
}

GroundTruthSummary GroundTruthLog::summary() const {
  std::lock_guard<std::mutex> lock(mutex_);
  return summary_;
}

}  // namespace hrp2::sim
