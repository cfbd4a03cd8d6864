// offboard/mpc/cycle_log.cpp — status line and CSV rows.
#include "offboard/mpc/cycle_log.h"

#include <chrono>

namespace hrp2::mpc {

int formatStatus(const CycleReport& r, const MpcLoop& loop, char* buf, int n) {
  int w = std::snprintf(buf, static_cast<std::size_t>(n),
                        "cycle %llu t %.2fs %s | solve %.1f ms (d %.1f b %.1f ls %.1f, pred %.1f) it %d/%d a %.2g lam %.1e"
                        " | lag %s%.0f ms (tau %.0f ms)",
                        static_cast<unsigned long long>(r.cycle), r.task_time, r.phase_name, r.solve_ms,
                        r.derivatives_ms, r.backward_ms, r.linesearch_ms, r.predict_ms, r.accepted, r.iterations,
                        r.alpha, r.lambda, r.lag_sample_s < 0 ? "~" : "",
                        (r.lag_sample_s < 0 ? loop.lag().lastSample() : r.lag_sample_s) * 1e3, r.tau_s * 1e3);
  if (w < 0 || w >= n) return n - 1;
  w += std::snprintf(buf + w, static_cast<std::size_t>(n - w), " | cost %.3g:", r.cost);
  const task::Task& t = loop.task();
  for (int i = 0; i < t.numTerms() && w < n - 1; ++i) {
    const std::string_view name = t.termName(i);
    w += std::snprintf(buf + w, static_cast<std::size_t>(n - w), " %.*s %.3g", static_cast<int>(name.size()), name.data(),
                       r.term_cost[i]);
  }
  if (r.limit_excess_rad > 0 && w < n - 1) {
    w += std::snprintf(buf + w, static_cast<std::size_t>(n - w), " | q* past a joint range by %.3f rad, moved in",
                       r.limit_excess_rad);
  }
  if (!r.error.empty() && w < n - 1) w += std::snprintf(buf + w, static_cast<std::size_t>(n - w), " | ERROR %s", r.error.c_str());
  return w < n ? w : n - 1;
}

Expected<std::unique_ptr<CsvCycleLog>> CsvCycleLog::open(const std::string& path, const MpcLoop& loop) {
  std::FILE* f = std::fopen(path.c_str(), "w");
  if (f == nullptr) return makeError("cannot open the cycle log " + path + " for writing");
  std::fprintf(f,
               "cycle,seq,t_measured_s,t_apply_s,task_time_s,phase,iterations,accepted,warm,alpha,lambda,"
               "solve_ms,shift_ms,derivatives_ms,backward_ms,linesearch_ms,predict_ms,cycle_ms,tau_ms,lag_sample_ms,cost");
  const task::Task& t = loop.task();
  for (int i = 0; i < t.numTerms(); ++i) {
    const std::string_view name = t.termName(i);
    std::fprintf(f, ",cost_%.*s", static_cast<int>(name.size()), name.data());
  }
  for (const auto& limb : t.spec().contacts)
    for (const char* k : {"mode", "x", "y", "z", "yaw"}) std::fprintf(f, ",plan_%s_%s", limb.name.c_str(), k);
  std::fprintf(f, ",update_gain,limit_excess_rad,error\n");
  return std::unique_ptr<CsvCycleLog>(new CsvCycleLog(f));
}

CsvCycleLog::~CsvCycleLog() { std::fclose(f_); }

void CsvCycleLog::write(const CycleReport& r, const MpcLoop& loop) {
  char buf[4096];
  int w = std::snprintf(buf, sizeof(buf), "%llu,%llu,%.6f,%.6f,%.6f,%s,%d,%d,%d,%.4g,%.4g,%.3f,%.3f,%.3f,%.3f,%.3f,%.3f,%.3f,%.3f,%.3f,%.6g",
                        static_cast<unsigned long long>(r.cycle), static_cast<unsigned long long>(r.seq),
                        static_cast<double>(r.t_measured_ns) * 1e-9, static_cast<double>(r.t_apply_ns) * 1e-9,
                        r.task_time, r.phase_name, r.iterations, r.accepted, r.warm ? 1 : 0, r.alpha, r.lambda,
                        r.solve_ms, r.shift_ms, r.derivatives_ms, r.backward_ms, r.linesearch_ms, r.predict_ms,
                        r.cycle_ms, r.tau_s * 1e3, r.lag_sample_s < 0 ? -1.0 : r.lag_sample_s * 1e3, r.cost);
  for (int i = 0; i < loop.task().numTerms() && w > 0 && w < static_cast<int>(sizeof(buf)) - 32; ++i)
    w += std::snprintf(buf + w, sizeof(buf) - static_cast<std::size_t>(w), ",%.6g", r.term_cost[i]);
  const task::Task& t = loop.task();
  const double t_apply = r.task_time + static_cast<double>(r.t_apply_ns - r.t_measured_ns) * 1e-9;  // on the knot grid
  const bool resolved = !t.contactSchedule().limbs.empty();  // at the task's start (the first cycle)
  for (int l = 0; l < static_cast<int>(t.spec().contacts.size()) && w > 0 && w < static_cast<int>(sizeof(buf)) - 80; ++l) {
    if (!resolved) {
      w += std::snprintf(buf + w, sizeof(buf) - static_cast<std::size_t>(w), ",-1,nan,nan,nan,nan");
      continue;
    }
    const cost::LimbPlan& lp = t.limbPlan(l, t_apply);
    w += std::snprintf(buf + w, sizeof(buf) - static_cast<std::size_t>(w), ",%d,%.5f,%.5f,%.5f,%.5f", static_cast<int>(lp.mode),
                       lp.to.p[0], lp.to.p[1], lp.to.p[2], task::heading(lp.to));
  }
  if (w > 0 && w < static_cast<int>(sizeof(buf)) - 2) {
    // The error text without commas or newlines.
    w += std::snprintf(buf + w, sizeof(buf) - static_cast<std::size_t>(w), ",%.4f,%.4f,", r.update_gain, r.limit_excess_rad);
    for (char c : r.error) {
      if (w >= static_cast<int>(sizeof(buf)) - 2) break;
      buf[w++] = (c == ',' || c == '\n') ? ';' : c;
    }
    buf[w++] = '\n';
    std::fwrite(buf, 1, static_cast<std::size_t>(w), f_);
  }
}

void StatusPrinter::onCycle(const CycleReport& r, const MpcLoop& loop) {
  if (csv_ != nullptr) csv_->write(r, loop);
  const double now = std::chrono::duration<double>(std::chrono::steady_clock::now().time_since_epoch()).count();
  if (out_ == nullptr || (now - last_print_s_ < 1.0 / rate_hz_ && r.error.empty())) return;
  last_print_s_ = now;
  char buf[1024];
  formatStatus(r, loop, buf, sizeof(buf));
  if (live_) {
    std::fprintf(out_, "\r\033[K%s", buf);
    pending_newline_ = true;
  } else {
    std::fprintf(out_, "%s\n", buf);
  }
  std::fflush(out_);
}

void StatusPrinter::finish() {
  if (pending_newline_ && out_ != nullptr) std::fprintf(out_, "\n");
  pending_newline_ = false;
}

}  // namespace hrp2::mpc
