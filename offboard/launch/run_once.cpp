// offboard/launch/run_once.cpp — the run's processes, faults and verdict.
#include "offboard/launch/run_once.h"

#include <signal.h>
#include <sys/stat.h>

#include <algorithm>
#include <chrono>
#include <filesystem>
#include <fstream>
#include <memory>
#include <optional>
#include <thread>

#include "offboard/csv/csv_table.h"
#include "offboard/launch/domain_lease.h"
#include "offboard/launch/solver_clock.h"
#include "offboard/launch/text_file.h"
#include "offboard/scenario/scenario_flags.h"

namespace hrp2::launch {

std::atomic<bool>& interruptFlag() {
  static std::atomic<bool> flag{false};
  return flag;
}

namespace {

using Steady = std::chrono::steady_clock;

// The solver's kills and pauses, each once the solver's task time reaches it.
class FaultTimer {
 public:
  FaultTimer(const SolverClock& clock, pid_t solver, std::vector<scenario::Fault> faults)
      : clock_(clock), solver_(solver), faults_(std::move(faults)) {
    thread_ = std::thread([this] { run(); });
  }
  ~FaultTimer() { stop(); }
  void stop() {
    stop_.store(true);
    if (thread_.joinable()) thread_.join();
  }
  // What it did (read after stop()).
  const std::vector<std::string>& log() const { return log_; }

 private:
  bool sleepFor(double s) {
    const auto until = Steady::now() + std::chrono::duration<double>(s);
    while (Steady::now() < until) {
      if (stop_.load()) return false;
      std::this_thread::sleep_for(std::chrono::milliseconds(5));
    }
    return true;
  }
  void run() {
    std::sort(faults_.begin(), faults_.end(), [](const auto& a, const auto& b) { return a.at_s < b.at_s; });
    for (const scenario::Fault& f : faults_) {
      while (clock_.taskTime() < f.at_s) {
        if (!sleepFor(0.01)) return;
      }
      const double t = clock_.taskTime();
      char buf[160];
      if (f.kind == scenario::Fault::Kind::kKillSolver) {
        ::kill(solver_, SIGKILL);
        std::snprintf(buf, sizeof buf, "solver killed (SIGKILL) at task time %.3f s (asked: %g s)", t, f.at_s);
        log_.push_back(buf);
        return;  // nothing more to do to a dead solver
      }
      ::kill(solver_, SIGSTOP);
      std::snprintf(buf, sizeof buf, "solver stopped (SIGSTOP) at task time %.3f s for %g ms (asked: %g s)", t, f.ms, f.at_s);
      log_.push_back(buf);
      const bool whole = sleepFor(f.ms / 1000);
      ::kill(solver_, SIGCONT);
      if (!whole) return;
    }
  }

  const SolverClock& clock_;
  pid_t solver_;
  std::vector<scenario::Fault> faults_;
  std::atomic<bool> stop_{false};
  std::vector<std::string> log_;
  std::thread thread_;
};

// What both sides saw when a run failed (for a machine nobody can log into):
// the solver's first cycles and errors, the robot's summary. Shown, not read.
void explainFailure(std::FILE* log, const std::string& out) {
  std::fprintf(log, "  --- for the failure: hrp2-mpc's first cycles (%s/mpc.txt)\n", out.c_str());
  int shown = 0;
  for (const auto& l : readLines(out + "/mpc.txt")) {
    if (l.rfind("cycle", 0) == 0 && shown++ < 4) std::fprintf(log, "  %s\n", l.substr(0, 400).c_str());
  }
  shown = 0;
  for (const auto& l : readLines(out + "/mpc.txt")) {
    const bool says = l.find("rror") != std::string::npos || l.find("efuse") != std::string::npos ||
                      l.find("eject") != std::string::npos || l.find("lost") != std::string::npos;
    if (says && shown++ < 5) std::fprintf(log, "  %s\n", l.substr(0, 300).c_str());
  }
  std::fprintf(log, "  --- hrp2-rt's summary (%s/rt.txt)\n", out.c_str());
  shown = 0;
  for (const auto& l : readLines(out + "/rt.txt")) {
    if (l.rfind("RTSUMMARY", 0) != 0 && shown++ < 12) std::fprintf(log, "  %s\n", l.c_str());
  }
}

void writeTargets(const std::string& path, const std::vector<scenario::TargetPoint>& targets) {
  std::ofstream f(path);
  f << "t,name,x,y,z\n";
  for (const auto& t : targets) {
    f << scenario::formatNumber(t.t) << "," << t.name << "," << scenario::formatNumber(t.p[0]) << ","
      << scenario::formatNumber(t.p[1]) << "," << scenario::formatNumber(t.p[2]) << "\n";
  }
}

}  // namespace

Expected<RunOutcome> judgeRunDir(const Plan& plan, const std::string& out, bool report_only, std::FILE* log,
                                 const std::string& ends) {
  RunOutcome o;
  o.ends = ends;
  auto summary = rt::SummaryLine::find(readText(out + "/rt.txt"), "RTSUMMARY");
  if (!summary) return makeError(out + "/rt.txt: " + summary.error().message + (ends.empty() ? "" : " (" + ends + ")"));
  o.rt_summary = *summary;
  auto gt = csv::CsvTable::read(out + "/gt.csv");
  if (!gt) return gt.error();
  auto mpc_log = csv::CsvTable::read(out + "/mpc.csv");
  if (!mpc_log) return mpc_log.error();
  auto rt_log = csv::CsvTable::read(out + "/rt.csv");
  if (!rt_log) return rt_log.error();
  judge::RunLogs logs;
  logs.ground_truth = &gt.value();
  logs.mpc = &mpc_log.value();
  logs.rt = &rt_log.value();
  for (const auto& t : plan.targets) logs.targets.push_back(judge::TargetPoint{t.t, t.name, t.p});
  auto overruns = o.rt_summary.integer("overruns");
  if (!overruns) return makeError(out + "/rt.txt: " + overruns.error().message);
  auto v = judge::judgeRun(logs, static_cast<long>(*overruns), plan.judge);
  if (!v) return makeError(out + ": " + v.error().message);
  o.verdict = std::move(v.value());
  if (plan.impairment) {
    // Loss and delay alike: did the run pass, and what did the watchdog do about the link?
    std::int64_t trips = 0;
    for (const char* k : {"trips_stale", "trips_exhausted", "trips_peer_lost", "trips_fault"}) {
      auto n = o.rt_summary.integer(k);
      if (!n) return makeError(out + "/rt.txt: " + n.error().message);
      trips += *n;
    }
    char buf[256];
    std::snprintf(buf, sizeof buf,
                  "RESULT link-impairment loss_pct=%s delay_ms=%s jitter_ms=%s pass=%d hand_error_cm=%.2f lag_p50_ms=%.1f trips=%lld",
                  scenario::formatNumber(plan.impairment->loss_pct).c_str(), scenario::formatNumber(plan.impairment->delay_ms).c_str(),
                  scenario::formatNumber(plan.impairment->jitter_ms).c_str(), o.verdict.pass ? 1 : 0,
                  o.verdict.metrics.hand_error_cm, o.verdict.metrics.lag_p50_ms, static_cast<long long>(trips));
    o.verdict.results.push_back(buf);
  }
  std::fputs(o.verdict.report.c_str(), log);
  if (!ends.empty()) std::fprintf(log, "  processes: %s\n", ends.c_str());
  for (const auto& r : o.verdict.results) std::fprintf(log, "%s\n", r.c_str());
  if (!o.verdict.pass && !report_only) explainFailure(log, out);
  std::fflush(log);
  return o;
}

Expected<RunOutcome> runOnce(const RunRequest& req, const Binaries& bin, std::FILE* log, const RunHooks& hooks) {
  const std::string& out = req.out_dir;
  std::error_code ec;
  std::filesystem::create_directories(out, ec);
  if (ec) return makeError(out + ": cannot create the run's folder (" + ec.message() + ")");
  // This run's logs only: the judge must never read a previous run's.
  for (const char* f : {"mpc.csv", "rt.csv", "gt.csv", "rt.txt", "mpc.txt", "fault.txt"}) std::filesystem::remove(out + "/" + f, ec);

  auto lease = req.domain ? DomainLease::acquireExactly(*req.domain) : DomainLease::acquire();
  if (!lease) return lease.error();
  auto plan = planRun(req, lease->domain(), bin);
  if (!plan) return plan.error();
  writeTargets(out + "/targets.csv", plan->targets);
  if (hooks.on_plan) hooks.on_plan(lease->domain(), *plan);
  {
    std::ofstream cmds(out + "/commands.txt");
    for (const auto& s : plan->before_robot) cmds << commandText(s.argv) << "\n";
    cmds << commandText(plan->robot.argv) << "\n";
  }

  // Start: the solver and the plant's processes, then the robot's runtime.
  std::vector<std::unique_ptr<ChildProcess>> children;
  pid_t group = 0;
  auto start = [&](SpawnSpec s) -> Expected<ChildProcess*> {
    s.group = group;
    auto c = ChildProcess::spawn(s);
    if (!c) return c.error();
    children.push_back(std::make_unique<ChildProcess>(std::move(c.value())));
    if (group == 0) group = children.back()->pid();
    return children.back().get();
  };
  auto all = [&] {
    std::vector<ChildProcess*> v;
    for (auto& c : children) v.push_back(c.get());
    return v;
  };
  auto fail = [&](const std::string& what) -> Error {
    stopAll(all(), SIGTERM, 5);
    return makeError(what);
  };
  ChildProcess* mpc = nullptr;
  for (const SpawnSpec& s : plan->before_robot) {
    auto c = start(s);
    if (!c) return fail(c.error().message);
    if (s.name == plan->mpc_name) mpc = *c;
  }
  if (!plan->wait_for_path.empty()) {
    struct stat st{};
    for (int i = 0; i < 300 && ::stat(plan->wait_for_path.c_str(), &st) != 0; ++i) {
      std::this_thread::sleep_for(std::chrono::milliseconds(100));
      for (auto& c : children) {
        if (c->poll()) return fail(c->name() + " ended before the robot started (" + c->endText() + ")");
      }
    }
  }
  std::unique_ptr<SolverClock> clock;
  std::unique_ptr<FaultTimer> faults;
  if (!plan->solver_faults.empty()) {
    auto sc = SolverClock::start(lease->domain());
    if (!sc) return fail(sc.error().message);
    clock = std::move(sc.value());
    faults = std::make_unique<FaultTimer>(*clock, mpc->pid(), plan->solver_faults);
  }
  auto rt = start(plan->robot);
  if (!rt) return fail(rt.error().message);
  ChildProcess* robot = *rt;

  // Observers beside the robot, each in a group of its own.
  std::vector<ChildProcess*> observers;
  if (hooks.observers) {
    for (SpawnSpec v : hooks.observers(lease->domain())) {
      v.group = 0;
      auto c = ChildProcess::spawn(v);
      if (!c) {
        std::fprintf(log, "  %s\n", c.error().message.c_str());
        continue;
      }
      children.push_back(std::make_unique<ChildProcess>(std::move(c.value())));
      observers.push_back(children.back().get());
    }
  }

  // Wait for the robot's runtime to end (its --duration), or an interrupt.
  RunOutcome o;
  const auto t_robot = Steady::now();
  bool checked = !hooks.on_observers_checked;
  while (!robot->poll()) {
    if (interruptFlag().load() && !o.interrupted) {
      o.interrupted = true;
      robot->signal(SIGINT);  // it stops with its summary
    }
    if (!checked && std::chrono::duration<double>(Steady::now() - t_robot).count() >= hooks.check_after_s) {
      checked = true;
      std::vector<const ChildProcess*> seen;
      for (ChildProcess* c : observers) {
        c->poll();
        seen.push_back(c);
      }
      hooks.on_observers_checked(seen);
    }
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
  }
  if (faults) {
    faults->stop();
    o.fault_log = faults->log();
  }
  clock.reset();
  stopAll(observers, SIGTERM, 5);
  stopAll(all(), SIGTERM, 10);
  std::vector<const ChildProcess*> ended;
  for (auto& c : children) ended.push_back(c.get());
  o.ends = endTexts(ended);
  if (!o.fault_log.empty()) {
    std::ofstream f(out + "/fault.txt");
    for (const auto& l : o.fault_log) f << l << "\n";
  }

  // Exit 4: the run ended in a HAL fault (the plant fell): judged like any run.
  const int rt_rc = robot->exitCode();
  if (rt_rc != 0 && rt_rc != 4) {
    std::string tail;
    const auto err = readLines(out + "/rt.err");
    for (std::size_t i = err.size() > 3 ? err.size() - 3 : 0; i < err.size(); ++i) tail += "\n  " + err[i];
    return makeError("hrp2-rt " + robot->endText() + " (" + o.ends + ")" + tail);
  }
  if (rt_rc == 4) {
    for (const auto& l : readLines(out + "/rt.txt"))
      if (l.find("HAL fault") != std::string::npos) std::fprintf(log, "  hrp2-rt: %s\n", l.c_str() + l.find_first_not_of(' '));
  }
  for (const auto& l : o.fault_log) std::fprintf(log, "  %s\n", l.c_str());
  auto judged = judgeRunDir(*plan, out, req.report_only, log, o.ends);
  if (!judged) return judged.error();
  o.verdict = std::move(judged->verdict);
  o.rt_summary = std::move(judged->rt_summary);
  return o;
}

}  // namespace hrp2::launch
