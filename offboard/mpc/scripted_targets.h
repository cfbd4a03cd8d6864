// offboard/mpc/scripted_targets.h — targets moved on a schedule (hrp2-mpc --target).
//
// Owns a TargetSource fed from the command line instead of an operator's
// 3D mouse: "NAME=x,y,z" (from the start) or "T:NAME=x,y,z" (from task time
// T s). It learns the task time as a CycleObserver of the MPC loop, so a
// target scheduled at T is applied on the first cycle after T.
#pragma once

#include <array>
#include <string>
#include <vector>

#include "offboard/mpc/mpc_loop.h"
#include "policy/link.h"

namespace hrp2::mpc {

class ScriptedTargets final : public policy::TargetSource, public CycleObserver {
 public:
  // Parses one --target value; the message names the value and what is wrong.
  Status add(const std::string& spec);
  bool poll(policy::TargetMsg& out) override;
  void onCycle(const CycleReport& r, const MpcLoop& loop) override;
  std::size_t size() const noexcept { return entries_.size(); }

 private:
  struct Entry {
    double t = 0;
    std::string name;
    std::array<double, 3> pos{};
    bool sent = false;
  };
  std::vector<Entry> entries_;
  double now_ = 0;
  std::uint64_t seq_ = 0;
};

}  // namespace hrp2::mpc
