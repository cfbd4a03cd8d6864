// offboard/launch/run_matrix.cpp — the product of the axes, run by run, and the pass rates.
#include "offboard/launch/run_matrix.h"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <filesystem>
#include <map>

#include "offboard/csv/csv_table.h"
#include "offboard/launch/identify.h"
#include "offboard/scenario/scenario_flags.h"

namespace hrp2::launch {

using scenario::formatNumber;
using scenario::ScenarioSpec;

Expected<std::vector<double>> parseNumberList(const std::string& text) {
  std::vector<double> out;
  const auto bad = [&] { return makeError("'" + text + "': expected N, N,N,... or FIRST:LAST:STEP"); };
  if (text.find(':') != std::string::npos) {
    const auto a = text.find(':'), b = text.find(':', a + 1);
    if (b == std::string::npos) return bad();
    const auto lo = csv::parseNumber(text.substr(0, a)), hi = csv::parseNumber(text.substr(a + 1, b - a - 1)),
               step = csv::parseNumber(text.substr(b + 1));
    if (!lo || !hi || !step || !(*step > 0) || *hi < *lo) return bad();
    const long n = std::lround(std::floor((*hi - *lo) / *step + 1e-9));
    if (n > 10000) return bad();
    for (long i = 0; i <= n; ++i) out.push_back(*lo + static_cast<double>(i) * *step);
    return out;
  }
  for (const auto& part : csv::splitLine(text)) {
    const auto v = csv::parseNumber(part);
    if (!v) return bad();
    out.push_back(*v);
  }
  if (out.empty()) return bad();
  return out;
}

namespace {

template <class T>
std::vector<std::optional<T>> axis(const std::vector<T>& v) {
  std::vector<std::optional<T>> out;
  for (const auto& x : v) out.emplace_back(x);
  if (out.empty()) out.emplace_back(std::nullopt);  // the scenario's own
  return out;
}

std::string shippedModel() { return std::string(HRP2_SOURCE_DIR) + "/offboard/model/identified/realistic.yaml"; }

// The robot the shipped identified model was identified on: the realistic
// preset, its default draw.
bool isShippedRealistic(const scenario::RobotSpec& r) {
  if (r.plant != "realistic") return false;
  for (const auto& [k, v] : r.sim)
    if (!(k == "seed" && v == "1")) return false;
  return true;
}

std::string slug(const std::string& keys) {
  std::string s;
  for (char c : keys) s += std::isalnum(static_cast<unsigned char>(c)) || c == '.' || c == '-' ? c : '_';
  return s.empty() ? "nominal" : s;
}

// One point of the axes' product (empty: the scenario's own value).
struct Combo {
  std::optional<std::string> clock, robot, plant, model;
  std::optional<double> lag;
  std::optional<long> seed;
  int repeat = 1;
};

std::vector<Combo> product(const Axes& ax) {
  std::vector<Combo> out;
  for (const auto& clock : axis(ax.clocks))
    for (const auto& robot : axis(ax.robots))
      for (const auto& plant : axis(ax.plants))
        for (const auto& model : axis(ax.models))
          for (const auto& lag : axis(ax.lags_ms))
            for (const auto& seed : axis(ax.seeds))
              for (int k = 1; k <= ax.repeat; ++k) out.push_back(Combo{clock, robot, plant, model, lag, seed, k});
  return out;
}

// The scenario `base` at `c`, with the axes' other settings: the request
// (the model still a name: nominal, identify or a file) and its folder name.
Expected<RunRequest> applyCombo(const ScenarioSpec& base, const Combo& c, const Axes& ax, std::string& model, std::string& dir) {
  RunRequest req;
  ScenarioSpec& s = req.spec;
  s = base;
  dir = s.name;
  if (c.clock) {
    if (*c.clock != "lockstep" && *c.clock != "wallclock") return makeError("--clock '" + *c.clock + "': lockstep or wallclock");
    s.clock = *c.clock == "lockstep" ? scenario::Clock::kLockstep : scenario::Clock::kWallclock;
  }
  dir += "_" + std::string(toString(s.clock));
  if (c.robot) {
    if (*c.robot == "sim") s.robot.path = scenario::RobotPath::kSim;
    else if (*c.robot == "shm") s.robot.path = scenario::RobotPath::kShm;
    else if (*c.robot == "can") s.robot.path = scenario::RobotPath::kCan;
    else return makeError("--robot '" + *c.robot + "': sim, shm or can");
  }
  if (s.robot.path != scenario::RobotPath::kSim) dir += "_" + std::string(toString(s.robot.path));
  if (c.plant) {
    if (*c.plant != "nominal" && *c.plant != "realistic") return makeError("--plant '" + *c.plant + "': nominal or realistic");
    s.robot.plant = *c.plant;
  }
  for (const auto& [key, v] : ax.sim) scenario::setKey(s.robot.sim, key, v);
  if (c.seed) {
    scenario::setKey(s.robot.sim, "seed", std::to_string(*c.seed));
    req.extra_tags.emplace_back("seed", std::to_string(*c.seed));
  }
  if (s.robot.plant != "nominal") dir += "_" + s.robot.plant;
  if (c.seed) dir += "_seed" + std::to_string(*c.seed);
  if (c.lag) {
    s.lag_ms = *c.lag;
    req.extra_tags.emplace_back("lag_ms", formatNumber(*c.lag));
    dir += "_lag" + formatNumber(*c.lag);
  }
  if (ax.tau_ms) {
    s.tau_ms = *ax.tau_ms;
    req.extra_tags.emplace_back("tau_ms", formatNumber(*ax.tau_ms));
  }
  if (ax.duration_s) s.duration_s = *ax.duration_s;
  if (ax.tracking) s.tracking = *ax.tracking;
  for (const auto& [key, v] : ax.solver) scenario::setKey(s.solver, key, v);
  for (const auto& [key, v] : ax.runtime) scenario::setKey(s.runtime, key, v);
  for (const auto& f : ax.faults) s.faults.push_back(f);
  model = c.model.value_or("scenario");
  if (model == "scenario") model = s.robot.model;
  if (model == "auto") {
    model = s.robot.plant == "nominal" && s.robot.sim.empty() ? "nominal" : isShippedRealistic(s.robot) ? shippedModel() : "identify";
  }
  if (c.model && *c.model != "scenario") {
    dir += "_model-" + (model == "nominal" || model == "identify" ? model : slug(std::filesystem::path(model).stem().string()));
  }
  if (ax.repeat > 1) {
    req.extra_tags.emplace_back("run", std::to_string(c.repeat));
    dir += "_r" + std::to_string(c.repeat);
  }
  req.domain = ax.domain;
  req.link_opts = ax.link_opts;
  return req;
}

}  // namespace

Expected<std::vector<MatrixRun>> expandAxes(const Axes& ax, const MatrixOptions& opt, const Binaries& bin,
                                            std::FILE* log) {
  if (ax.scenarios.empty()) return makeError("no scenario given");
  if (ax.repeat < 1) return makeError("--repeat must be at least 1");
  const std::vector<Combo> combos = product(ax);
  const bool single = ax.scenarios.size() * combos.size() == 1;
  const std::string id_root = opt.identify_root.empty() ? opt.out_root + "/identify" : opt.identify_root;
  std::map<std::string, std::string> identified;  // plant keys -> gains file (identified once per matrix)
  std::vector<MatrixRun> runs;
  for (const auto& name : ax.scenarios) {
    auto base = scenario::parseScenarioFile(name);
    if (!base) return base.error();
    for (const Combo& c : combos) {
      std::string model, dir;
      auto req = applyCombo(*base, c, ax, model, dir);
      if (!req) return req.error();
      // A product of axes may pair the lockstep clock with a plant in its own process: not a run.
      if (req->spec.clock == scenario::Clock::kLockstep && req->spec.robot.path != scenario::RobotPath::kSim && c.clock && c.robot) {
        std::fprintf(log, "(skipped %s: robot %s runs on the wall clock only)\n", dir.c_str(), c.robot->c_str());
        continue;
      }
      if (model == "identify") {
        const std::string keys = plantKeys(req->spec.robot);
        auto it = identified.find(keys);
        if (it == identified.end()) {
          std::string gains = id_root + "/" + slug(keys) + "/gains.yaml";
          if (!opt.dry_run) {
            auto g = identifyPlant(keys, id_root + "/" + slug(keys), bin, log);
            if (!g) return g.error();
            gains = *g;
          }
          it = identified.emplace(keys, gains).first;
        }
        req->gains_file = it->second;
        req->identified = true;
      } else if (model != "nominal") {
        req->gains_file = model;
      }
      req->out_dir = single ? opt.out_root : opt.out_root + "/" + dir;
      req->report_only = opt.report_only;
      runs.push_back(MatrixRun{std::move(req.value()), std::nullopt, ""});
    }
  }
  return runs;
}

std::vector<std::string> passRates(const std::vector<MatrixRun>& runs) {
  struct Group {
    std::string key;
    int runs = 0, passed = 0;
    double hand = 0, feet = 0, drift = 0;
    bool drift_known = false;
  };
  std::vector<Group> groups;
  for (const MatrixRun& r : runs) {
    const auto& s = r.request.spec;
    std::string key = "scenario=" + s.name + " mode=" + std::string(toString(s.clock)) + " plant=" + s.robot.plant +
                      " robot=" + std::string(toString(s.robot.path)) +
                      " model=" + (r.request.gains_file.empty() ? "nominal" : "identified");
    for (const auto& [k, v] : r.request.extra_tags)
      if (k != "seed" && k != "run") key += " " + k + "=" + v;
    auto g = std::find_if(groups.begin(), groups.end(), [&](const Group& x) { return x.key == key; });
    if (g == groups.end()) {
      groups.push_back(Group{key});
      g = groups.end() - 1;
    }
    ++g->runs;
    if (!r.outcome) continue;  // did not run: counted, not passed
    const judge::Verdict& v = r.outcome->verdict;
    if (v.pass) ++g->passed;
    g->hand = std::max(g->hand, v.metrics.hand_error_cm);
    g->feet = std::max(g->feet, v.metrics.foot_slip_cm);
    if (v.estimator) {
      g->drift = std::max(g->drift, v.estimator->pos_drift_cm);
      g->drift_known = true;
    }
  }
  std::vector<std::string> out;
  for (const Group& g : groups) {
    if (g.runs < 2) continue;
    char buf[512], drift[32] = "-";
    if (g.drift_known) std::snprintf(drift, sizeof drift, "%.2f", g.drift);
    std::snprintf(buf, sizeof buf, "RESULT pass-rate %s runs=%d passed=%d worst_hand_cm=%.2f worst_feet_cm=%.2f worst_drift_cm=%s",
                  g.key.c_str(), g.runs, g.passed, g.hand, g.feet, drift);
    out.push_back(buf);
  }
  return out;
}

int runMatrix(std::vector<MatrixRun>& runs, const MatrixOptions& opt, const Binaries& bin, std::FILE* log) {
  int failed = 0;
  std::size_t i = 0;
  for (MatrixRun& r : runs) {
    ++i;
    const auto& s = r.request.spec;
    if (interruptFlag().load()) {
      r.error = "not run (interrupted)";
      ++failed;
      continue;
    }
    std::fprintf(log, "=== [%zu/%zu] %s (%s, robot %s, plant %s, model %s) -> %s\n", i, runs.size(), s.name.c_str(),
                 std::string(toString(s.clock)).c_str(), std::string(toString(s.robot.path)).c_str(), s.robot.plant.c_str(),
                 r.request.gains_file.empty() ? "nominal" : r.request.gains_file.c_str(), r.request.out_dir.c_str());
    std::fflush(log);
    if (opt.dry_run) {
      auto plan = planRun(r.request, 0, bin);
      if (!plan) {
        std::fprintf(log, "  %s\n", plan.error().message.c_str());
        ++failed;
        continue;
      }
      for (const auto& c : plan->before_robot) std::fprintf(log, "  %s\n", commandText(c.argv).c_str());
      std::fprintf(log, "  %s\n", commandText(plan->robot.argv).c_str());
      continue;
    }
    auto o = runOnce(r.request, bin, log);
    if (!o) {
      r.error = o.error().message;
      std::fprintf(log, "  did not run: %s\n", r.error.c_str());
      ++failed;
      continue;
    }
    r.outcome = std::move(o.value());
    if (!r.outcome->verdict.pass) ++failed;
    if (opt.figures) {
      const std::string& d = r.request.out_dir;
      auto c = ChildProcess::spawn(spawnSpec("figures",
                                             {"/bin/bash", bin.source_dir + "/tests/pictures/figures.sh", d + "/rt.csv", d + "/mpc.csv",
                                              d + "/figures", "--title",
                                              s.name + " (" + std::string(toString(s.clock)) + ", " + std::string(toString(s.robot.path)) +
                                                  ", " + s.robot.plant + ")"},
                                             "/dev/null", d + "/figures.err"));
      if (!c || (c->wait(-1), c->exitCode() != 0)) std::fprintf(log, "  (figures failed: %s/figures.err)\n", d.c_str());
    }
  }
  if (opt.dry_run) return failed;
  if (runs.size() > 1) {
    std::fprintf(log, "\nsummary (%zu runs):\n", runs.size());
    for (const MatrixRun& r : runs) {
      if (!r.outcome) {
        std::fprintf(log, "RESULT scenario name=%s mode=%s failed_to_run=1\n", r.request.spec.name.c_str(),
                     std::string(toString(r.request.spec.clock)).c_str());
        continue;
      }
      for (const auto& line : r.outcome->verdict.results) std::fprintf(log, "%s\n", line.c_str());
    }
    for (const auto& line : passRates(runs)) std::fprintf(log, "%s\n", line.c_str());
  }
  std::fflush(log);
  return opt.report_only ? static_cast<int>(std::count_if(runs.begin(), runs.end(), [](const MatrixRun& r) { return !r.outcome; }))
                         : failed;
}

}  // namespace hrp2::launch
