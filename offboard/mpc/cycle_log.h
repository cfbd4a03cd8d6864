// offboard/mpc/cycle_log.h — what an operator sees of each MPC cycle.
//
// Owns the two views of a CycleReport: a live status line (rewritten in
// place on a terminal, one line per cycle otherwise, at most `rate_hz`
// times a second) with the iteration time split, the cost by term and the
// lag, and a CSV log with one row per cycle of the same quantities (header
// written first; term columns named cost_<term>; a task with a contact
// schedule adds, per limb, what it plans at the cycle's t_apply:
// plan_<limb>_mode (0 free, 1 in contact, 2 swinging; -1 before the
// task started) and the foothold it
// holds or lands on, plan_<limb>_x, _y, _z, _yaw — in the solver's world,
// the robot's estimate). Formatting happens into fixed buffers; a CSV row
// is one fwrite.
#pragma once

#include <cstdio>
#include <string>

#include "offboard/mpc/mpc_loop.h"

namespace hrp2::mpc {

// One line: "cycle 12 t 0.240s reach | solve 41.2 ms (d 30.1 b 8.0 ls 3.1, pred 0.4) | lag 40 ms (τ̄ 40) | cost 12.3: right_hand 8.1 ..."
int formatStatus(const CycleReport& r, const MpcLoop& loop, char* buf, int n);

class CsvCycleLog {
 public:
  static Expected<std::unique_ptr<CsvCycleLog>> open(const std::string& path, const MpcLoop& loop);
  ~CsvCycleLog();
  void write(const CycleReport& r, const MpcLoop& loop);

 private:
  explicit CsvCycleLog(std::FILE* f) : f_(f) {}
  std::FILE* f_;
};

class StatusPrinter final : public CycleObserver {
 public:
  // out: the stream for the status line (stderr); csv: optional.
  StatusPrinter(std::FILE* out, bool live, double rate_hz, CsvCycleLog* csv) : out_(out), live_(live), rate_hz_(rate_hz), csv_(csv) {}
  void onCycle(const CycleReport& r, const MpcLoop& loop) override;
  void finish();

 private:
  std::FILE* out_;
  bool live_;
  double rate_hz_;
  CsvCycleLog* csv_;
  double last_print_s_ = -1e9;
  bool pending_newline_ = false;
};

}  // namespace hrp2::mpc
