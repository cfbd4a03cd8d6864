// offboard/launch/view_impact.cpp — pairs of runs without and with the live view.
#include "offboard/launch/view_impact.h"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>

#include "offboard/launch/run_once.h"
#include "offboard/launch/text_file.h"
#include "offboard/scenario/scenario_flags.h"

namespace hrp2::launch {

void addViewImpactOptions(CLI::App& cmd, ViewImpactArgs& a) {
  cmd.add_option("--pairs", a.pairs, "runs without and with the viewer, alternated")->capture_default_str()->check(CLI::Range(1, 100));
  cmd.add_option("--seconds", a.seconds, "each run's length")->capture_default_str()->check(CLI::Range(3.0, 600.0));
  cmd.add_option("--max-fps", a.max_fps, "the viewer's frame cap")->capture_default_str()->check(CLI::Range(1.0, 240.0));
  cmd.add_option("--nice", a.nice, "the viewer's niceness (0: as the robot and the solver)")->capture_default_str()->check(CLI::Range(0, 19));
  cmd.add_option("--width", a.width, "the viewer's window")->capture_default_str();
  cmd.add_option("--height", a.height, "the viewer's window")->capture_default_str();
  cmd.add_option("--out", a.out, "the runs' folder")->capture_default_str();
}

namespace {

double median(std::vector<double> v) {
  if (v.empty()) return 0;
  std::sort(v.begin(), v.end());
  return v[(v.size() + 1) / 2 - 1];
}

std::string ratio(double a, double b) { return a > 0 ? scenario::formatNumber(std::round(b / a * 100) / 100) : "nan"; }

}  // namespace

int runViewImpact(const ViewImpactArgs& a, const Binaries& bin) {
  if (bin.view.empty()) {
    std::fprintf(stderr, "hrp2-launch: this build has no hrp2-view\n");
    return 2;
  }
  auto spec = scenario::parseScenarioFile("whole_body");
  if (!spec) {
    std::fprintf(stderr, "hrp2-launch: %s\n", spec.error().message.c_str());
    return 2;
  }
  std::error_code ec;
  std::filesystem::create_directories(a.out, ec);
  struct Side {
    std::vector<double> wake50, wake99, lag50, lag99;
  } without, with;
  std::vector<double> fps;
  std::string gl = "none";
  for (int i = 1; i <= 2 * a.pairs && !interruptFlag().load(); ++i) {
    const bool watched = i % 2 == 0;
    RunRequest req;
    req.spec = *spec;
    req.spec.clock = scenario::Clock::kWallclock;
    req.spec.robot.path = scenario::RobotPath::kShm;
    req.spec.duration_s = a.seconds;
    req.report_only = true;
    req.out_dir = a.out + "/" + (watched ? "with" : "without") + std::to_string((i + 1) / 2);
    RunHooks hooks;
    if (watched) {
      hooks.observers = [&](unsigned domain) {
        SpawnSpec v = spawnSpec("hrp2-view",
                                {bin.view, "--link=dds:domain=" + std::to_string(domain) + ",config=loopback", "--width",
                                 std::to_string(a.width), "--height", std::to_string(a.height), "--max-fps",
                                 scenario::formatNumber(a.max_fps)},
                                req.out_dir + "/view.txt", "=stdout");
        v.nice = a.nice;
        v.env = {"LP_NUM_THREADS=1"};  // Mesa's software GL draws on one core, not on every one
        return std::vector<SpawnSpec>{v};
      };
    }
    std::FILE* log = std::fopen((req.out_dir + ".txt").c_str(), "w");
    auto o = runOnce(req, bin, log != nullptr ? log : stdout, hooks);
    if (log != nullptr) std::fclose(log);
    if (!o) {
      std::fprintf(stderr, "hrp2-launch: view-impact: %s\n", o.error().message.c_str());
      return 1;
    }
    Side& side = watched ? with : without;
    auto w50 = o->rt_summary.number("wake_p50_us"), w99 = o->rt_summary.number("wake_p99_us");
    side.wake50.push_back(w50 ? *w50 : 0);
    side.wake99.push_back(w99 ? *w99 : 0);
    side.lag50.push_back(o->verdict.metrics.lag_p50_ms);
    side.lag99.push_back(o->verdict.metrics.lag_p99_ms);
    std::string view_line;
    if (watched) {
      auto v = rt::SummaryLine::find(readText(req.out_dir + "/view.txt"), "RESULT view");
      if (v) {
        auto f = v->number("fps");
        if (f) fps.push_back(*f);
        auto g = v->text("gl");
        if (g) gl = *g;
        view_line = ", viewer " + scenario::formatNumber(f ? *f : 0) + " fps";
      } else {
        view_line = ", viewer: " + v.error().message;
      }
    }
    std::fprintf(stderr, "  %s viewer: wake p50/p99 %.0f/%.0f us, lag p50 %.1f ms p99 %.1f ms%s\n", watched ? "with" : "without",
                 side.wake50.back(), side.wake99.back(), side.lag50.back(), side.lag99.back(), view_line.c_str());
  }
  const double wa50 = median(without.wake50), wb50 = median(with.wake50), wa99 = median(without.wake99), wb99 = median(with.wake99);
  const double la50 = median(without.lag50), lb50 = median(with.lag50), la99 = median(without.lag99), lb99 = median(with.lag99);
  std::printf("RESULT view fps=%s max_fps=%s nice=%d width=%d height=%d gl=%s pairs=%d\n", scenario::formatNumber(median(fps)).c_str(),
              scenario::formatNumber(a.max_fps).c_str(), a.nice, a.width, a.height, gl.c_str(), a.pairs);
  std::printf("RESULT view-impact wake_p50_us=%.0f/%.0f wake_p99_us=%.0f/%.0f lag_p50_ms=%.1f/%.1f lag_p99_ms=%.1f/%.1f "
              "ratio_wake_p99=%s ratio_lag_p50=%s ratio_lag_p99=%s pairs=%d seconds=%s\n",
              wa50, wb50, wa99, wb99, la50, lb50, la99, lb99, ratio(wa99, wb99).c_str(), ratio(la50, lb50).c_str(),
              ratio(la99, lb99).c_str(), a.pairs, scenario::formatNumber(a.seconds).c_str());
  return interruptFlag().load() ? 130 : 0;
}

}  // namespace hrp2::launch
