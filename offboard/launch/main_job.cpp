// offboard/launch/main_job.cpp — make run's run, its live view and its report.
#include "offboard/launch/main_job.h"

#include <unistd.h>

#include <algorithm>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <thread>

#include "offboard/csv/csv_table.h"
#include "offboard/launch/identify.h"
#include "offboard/launch/run_once.h"
#include "offboard/launch/text_file.h"
#include "offboard/scenario/scenario_flags.h"

namespace hrp2::launch {

void addMainJobOptions(CLI::App& cmd, MainJobArgs& a) {
  cmd.add_option("--seconds", a.seconds, "how long the robot runs (the target circles until 4 s before the end)")
      ->capture_default_str()->check(CLI::Range(9.0, 3600.0));
  cmd.add_option("--plant", a.plant, "the simulated robot: realistic | nominal")->capture_default_str()
      ->check(CLI::IsMember({"realistic", "nominal"}));
  cmd.add_option("--model", a.model,
                 "the solver's model: a file hrp2-sysid wrote (default: the scenario's, identified on the realistic "
                 "robot), identify (the plant now, minutes), nominal");
  cmd.add_option("--pause", a.pause, "T:MS: stop the solver (SIGSTOP) T s into the task for MS ms, then continue it");
  cmd.add_option("--view", a.view, "1: the live view when there is a display; 0: none")->capture_default_str();
  cmd.add_option("--view-max-fps", a.view_max_fps, "the live view's frame cap")->capture_default_str()->check(CLI::Range(1.0, 240.0));
  cmd.add_option("--view-nice", a.view_nice, "the live view's niceness (0-19)")->capture_default_str()->check(CLI::Range(0, 19));
  cmd.add_option("--out", a.out, "logs, figures and the video")->capture_default_str();
  cmd.add_option("--scenario", a.scenario, "the scenario (a whole-body reaching one)")->capture_default_str();
}

namespace {

// An outside tool (gnuplot, hrp2-render and ffmpeg through tests/pictures' wrappers), waited for.
int runTool(const SpawnSpec& s) {
  auto c = ChildProcess::spawn(s);
  if (!c) return -1;
  c->wait(-1);
  return c->exitCode();
}

std::string firstLine(const std::string& path) {
  const auto l = readLines(path);
  return l.empty() ? "no output" : l.front();
}

std::string lastLine(const std::string& path) {
  const auto l = readLines(path);
  return l.empty() ? "no output" : l.back();
}

double medianSolveMs(const std::string& mpc_csv) {
  auto t = csv::CsvTable::read(mpc_csv);
  if (!t) return 0;
  auto c = t->column("solve_ms");
  if (!c) return 0;
  std::vector<double> v;
  for (std::size_t r = 1; r < t->rows(); ++r) v.push_back(t->at(r, *c));  // after the warm-up cycle
  if (v.empty()) return 0;
  std::sort(v.begin(), v.end());
  return v[(v.size() + 1) / 2 - 1];
}

// The targets on the runtime's clock (the video's), from the task-time schedule.
void targetsOnRobotClock(const std::string& out) {
  auto mpc = csv::CsvTable::read(out + "/mpc.csv");
  auto tg = csv::CsvTable::read(out + "/targets.csv");
  if (!mpc || !tg || mpc->rows() == 0) return;
  auto cm = mpc->column("t_measured_s"), ct = mpc->column("task_time_s");
  auto t = tg->column("t"), n = tg->column("name"), x = tg->column("x"), y = tg->column("y"), z = tg->column("z");
  if (!cm || !ct || !t || !n || !x || !y || !z) return;
  const double origin = mpc->at(mpc->rows() - 1, *cm) - mpc->at(mpc->rows() - 1, *ct);
  std::ofstream f(out + "/targets_rt_clock.csv");
  f << "t,name,x,y,z\n";
  char buf[160];
  for (std::size_t r = 0; r < tg->rows(); ++r) {
    std::snprintf(buf, sizeof buf, "%.3f,%s,%s,%s,%s\n", tg->at(r, *t) + origin, std::string(tg->text(r, *n)).c_str(),
                  std::string(tg->text(r, *x)).c_str(), std::string(tg->text(r, *y)).c_str(), std::string(tg->text(r, *z)).c_str());
    f << buf;
  }
}

}  // namespace

int runMainJob(const MainJobArgs& a, const Binaries& bin) {
  std::FILE* log = stdout;
  auto spec = scenario::parseScenarioFile(a.scenario);
  if (!spec) {
    std::fprintf(stderr, "hrp2-launch: %s\n", spec.error().message.c_str());
    return 2;
  }
  RunRequest req;
  req.spec = *spec;
  scenario::ScenarioSpec& s = req.spec;
  s.duration_s = a.seconds;
  s.robot.plant = a.plant;
  if (!a.model.empty()) s.robot.model = a.model;
  if (a.plant == "nominal" && a.model.empty()) s.robot.model = "nominal";  // the shipped model is the realistic robot's
  if (!a.pause.empty()) {
    const auto colon = a.pause.find(':');
    const auto t = csv::parseNumber(a.pause.substr(0, colon == std::string::npos ? 0 : colon));
    const auto ms = colon == std::string::npos ? std::nullopt : csv::parseNumber(a.pause.substr(colon + 1));
    if (!t || !ms || *t < 0 || *ms <= 0) {
      std::fprintf(stderr, "hrp2-launch: --pause '%s': expected T:MS (task seconds, milliseconds)\n", a.pause.c_str());
      return 2;
    }
    scenario::Fault f;
    f.kind = scenario::Fault::Kind::kPauseSolver;
    f.at_s = *t;
    f.ms = *ms;
    s.faults.push_back(f);
    s.criteria.outage = judge::OutageCriteria{};
  }
  req.out_dir = a.out;
  req.report_only = true;
  req.run_line = true;
  req.mpc_status = "live";
  req.status_every_s = 5;
  req.state_timeout_s = 5;
  if (s.robot.model == "identify") {
    std::fprintf(log, "make run: identifying the %s robot (standing still for the mass, then the hanging excitation) ...\n",
                 a.plant.c_str());
    auto g = identifyPlant(plantKeys(s.robot), a.out + "/identify", bin, log);
    if (!g) {
      std::fprintf(log, "make run: identification failed: %s\n", g.error().message.c_str());
      return 1;
    }
    req.gains_file = *g;
    req.identified = true;
  } else if (s.robot.model != "nominal") {
    req.gains_file = s.robot.model;
    std::string made_on;
    for (const auto& l : readLines(req.gains_file))
      if (l.rfind("# identified on: ", 0) == 0 && made_on.empty()) made_on = l.substr(17);
    std::fprintf(log, "make run: the solver plans on %s (%s)\n", req.gains_file.c_str(), made_on.c_str());
  }
  s.robot.model = "nominal";  // resolved into req.gains_file
  const std::string model_tag = req.gains_file.empty() ? "nominal" : "identified";
  req.spec.name = "main_job";

  RunHooks hooks;
  const unsigned cores = std::thread::hardware_concurrency();
  std::string link_text;
  hooks.on_plan = [&](unsigned domain, const Plan&) {
    link_text = "dds:domain=" + std::to_string(domain) + ",config=loopback";
    std::fprintf(log, "make run: whole-body reaching with balance, %g s on the wall clock, %u cores, %s robot, solver on the %s "
                 "model, base from the onboard estimator.\n", s.duration_s, cores, a.plant.c_str(), model_tag.c_str());
    std::fprintf(log, "  hrp2-sim (MuJoCo, 1 kHz) <-> shm <-> hrp2-rt (200 Hz) <-> DDS domain %u <-> hrp2-mpc (iLQR, 25 knots of 20 ms)\n", domain);
    std::fprintf(log, "  move the target by hand: %s --link=%s interactive\n", bin.target.c_str(), link_text.c_str());
    if (!bin.view.empty()) std::fprintf(log, "  watch it live from a terminal with a display: %s --link=%s\n", bin.view.c_str(), link_text.c_str());
    std::fprintf(log, "  logs and pictures: %s\n", a.out.c_str());
    if (!a.pause.empty()) std::fprintf(log, "  the solver will be stopped %s (task time s:ms; SIGSTOP, then SIGCONT)\n", a.pause.c_str());
    std::fflush(log);
  };
  const char* display = std::getenv("DISPLAY");
  std::string view_note;
  if (a.view == 0) view_note = "off (VIEW=0)";
  else if (display == nullptr || *display == '\0') view_note = "no display here (DISPLAY is not set)";
  else if (bin.view.empty()) view_note = "hrp2-view is not in this build";
  std::filesystem::remove(a.out + "/view.txt");
  if (view_note.empty()) {
    // The live view yields: a lower priority and a frame cap, so it never
    // takes the solver's or the robot's time (llvmpipe draws on their cores).
    hooks.observers = [&](unsigned domain) {
      SpawnSpec v = spawnSpec("hrp2-view",
                              {bin.view, "--link=dds:domain=" + std::to_string(domain) + ",config=loopback", "--max-fps",
                               scenario::formatNumber(a.view_max_fps)},
                              a.out + "/view.txt", "=stdout");
      v.nice = a.view_nice;
      v.env = {"LP_NUM_THREADS=1"};  // Mesa's software GL draws on one core, not on every one
      return std::vector<SpawnSpec>{v};
    };
    hooks.on_observers_checked = [&](const std::vector<const ChildProcess*>& v) {
      const bool up = !v.empty() && !v.front()->ended();
      std::fprintf(log, "  live view: %s\n",
                   up ? ("hrp2-view on " + std::string(display) +
                         " (drag the red sphere to move the target; during the circle the schedule moves it on)").c_str()
                      : ("no window on " + std::string(display) + " (" + lastLine(a.out + "/view.txt") + ")").c_str());
      std::fflush(log);
    };
  } else {
    std::fprintf(log, "  live view: %s\n", view_note.c_str());
  }

  std::FILE* quiet = std::tmpfile();  // the judge's report is shown below, after the processes' summaries
  auto o = runOnce(req, bin, quiet != nullptr ? quiet : log, hooks);
  if (quiet != nullptr) std::fclose(quiet);
  std::fprintf(log, "\n");
  if (!o) {
    std::fprintf(log, "make run: %s\n", o.error().message.c_str());
    return 1;
  }
  // The processes' own summaries, as they wrote them for people.
  for (const auto& l : readLines(a.out + "/sim.txt")) {
    if (l.rfind("SIMSUMMARY ", 0) == 0) continue;  // for programs
    std::fprintf(log, "%s\n", l.rfind("hrp2-sim summary: ", 0) == 0 ? ("simulated robot: " + l.substr(18)).c_str() : l.c_str());
  }
  std::string mpc_last;
  for (const auto& l : readLines(a.out + "/mpc.txt"))
    if (l.rfind("hrp2-mpc:", 0) == 0) mpc_last = l;
  if (!mpc_last.empty()) std::fprintf(log, "%s\n", mpc_last.c_str());
  bool in_summary = false;
  for (const auto& l : readLines(a.out + "/rt.txt")) {
    if (l.rfind("hrp2-rt summary", 0) == 0) in_summary = true;
    if (l.rfind("RTSUMMARY", 0) == 0) break;
    if (in_summary) std::fprintf(log, "%s\n", l.c_str());
  }
  std::fputs(o->verdict.report.c_str(), log);

  // Whether the solver kept up on this machine, from the summaries' numbers.
  const rt::SummaryLine& rt = o->rt_summary;
  auto n = [&](const char* k) {
    auto v = rt.number(k);
    return v ? *v : 0.0;
  };
  std::fprintf(log, "solver: median iteration %.1f ms on %u cores; policy lag p50 %.1f ms (the paper: ~120 ms, 50 ms per "
               "iteration on 12 cores)\n", medianSolveMs(a.out + "/mpc.csv"), cores, o->verdict.metrics.lag_p50_ms);
  bool behind = false;
  if (o->verdict.metrics.lag_p50_ms > 150) {
    std::fprintf(log, "  the solver fell behind: the lag is longer than the paper's\n");
    behind = true;
  }
  const double trips = n("trips_stale") + n("trips_exhausted") + n("trips_peer_lost");
  if (trips > 0) {
    std::fprintf(log, "  the solver fell behind: the watchdog tripped (stale/exhausted/peer-lost = %.0f/%.0f/%.0f)\n",
                 n("trips_stale"), n("trips_exhausted"), n("trips_peer_lost"));
    behind = true;
  }
  if (n("rejected") > 0) {
    std::string why;
    const rt::SummaryLine by_reason = rt.withPrefix("rejected_");
    for (const auto& [k, v] : by_reason.items())
      if (v != "0") why += (why.empty() ? "" : " ") + k + "=" + v;
    std::fprintf(log, "  some policies were refused by the robot: %s\n", why.c_str());
    behind = true;
  }
  if (!behind) std::fprintf(log, "  the solver kept up: no watchdog trip, no refused policy\n");
  if (n("resumes") > 0) {
    std::fprintf(log, "  after a trip the runtime resumed by itself %.0f time(s) (hrp2-rt summary: automatic resumes)\n", n("resumes"));
  }

  // Figures and the video: outside tools, through tests/pictures' wrappers.
  const std::string pics = bin.source_dir + "/tests/pictures";
  const int fig = runTool(spawnSpec("figures", {"/bin/bash", pics + "/figures.sh", a.out + "/rt.csv", a.out + "/mpc.csv",
                                                a.out + "/figures", "--title", "make run: whole-body reaching"},
                                    "/dev/null", a.out + "/figures.err"));
  std::fprintf(log, "%s\n", fig == 0 ? ("figures: " + a.out + "/figures/").c_str()
                                     : ("figures: failed (" + firstLine(a.out + "/figures.err") + ")").c_str());
  targetsOnRobotClock(a.out);
  SpawnSpec render = spawnSpec("render", {"/bin/bash", pics + "/render.sh", "--log", a.out + "/rt.csv", "--out", a.out + "/frames",
                                          "--targets", a.out + "/targets_rt_clock.csv", "--fps", "10", "--video", a.out + "/run.mp4"},
                               "/dev/null", a.out + "/render.err");
  render.env = {"HRP2_RENDER=" + bin.render};
  const int vid = runTool(render);
  std::fprintf(log, "%s\n", vid == 0 ? ("video: " + a.out + "/run.mp4 (frames in " + a.out + "/frames/)").c_str()
                                     : ("video: not rendered (" + lastLine(a.out + "/render.err") + ")").c_str());
  for (const auto& l : readLines(a.out + "/view.txt"))
    if (l.rfind("RESULT view ", 0) == 0) std::fprintf(log, "live view: %s\n", l.substr(12).c_str());
  for (const auto& r : o->verdict.results)
    if (r.rfind("RESULT run", 0) == 0 || r.rfind("RESULT recovery", 0) == 0) std::fprintf(log, "%s\n", r.c_str());
  return o->interrupted ? 130 : 0;
}

}  // namespace hrp2::launch
