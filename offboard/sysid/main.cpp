// offboard/sysid/main.cpp — hrp2-sysid: record, identify, mass, judge, check, flow.
//
//   hrp2-sysid record   --hal=sim:scene=hanging --out log.csv [--joints ..]
//   hrp2-sysid record   --hal=sim:scene=flat --stand 3 --out stand.csv
//   hrp2-sysid identify --log log.csv --out gains.yaml [--truth gains.yaml]
//   hrp2-sysid mass     --log stand.csv --gains gains.yaml --out model.yaml
//   hrp2-sysid judge    --sim ARGS --model model.yaml
//   hrp2-sysid check    [--noise-counts 50] [--scatter 0.25] [--seed 1]
//   hrp2-sysid flow     --sim PLANT_KEYS --out DIR [--threads N] [--force]
//
// `check` is the end-to-end figure: it draws true gains, records the
// excitation from the simulated robot with those gains and encoder noise,
// identifies, prints the identified-vs-true table and a RESULT line.
// `judge` holds an identified model against the simulated plant's truth
// (what only the simulator knows: for judging, never for the solver).
// `flow` is the paper's whole identification on a simulated plant (flow.h).
// Exit status: 0 done, 2 bad input, 1 refused or failed (one line why).
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <random>
#include <sstream>

#include <CLI/CLI.hpp>

#include "offboard/sysid/flow.h"
#include "offboard/sysid/identify.h"
#include "offboard/sysid/judge.h"
#include "offboard/sysid/mass.h"
#include "offboard/sysid/record_spec.h"
#include "offboard/sysid/report.h"
#include "rt/core/clock.h"

namespace hal = hrp2::hal;
namespace model = hrp2::model;
namespace sysid = hrp2::sysid;

namespace {

hrp2::Expected<std::vector<int>> parseJoints(const std::string& text) {
  std::vector<int> out;
  if (text.empty() || text == "all") {
    for (int j = 0; j < hal::kNumJoints; ++j) out.push_back(j);
    return out;
  }
  std::stringstream ss(text);
  for (std::string name; std::getline(ss, name, ',');) {
    const auto j = hal::jointIndex(name);
    if (!j) return hrp2::makeError("unknown joint '" + name + "' in --joints");
    out.push_back(*j);
  }
  return out;
}

int fail(const std::string& message) {
  std::fprintf(stderr, "hrp2-sysid: %s\n", message.c_str());
  return 1;
}

// Bad input exits 2 (a flag, a key, a file's contents), a refusal or a failure 1.
int fail(const hrp2::Error& e) {
  std::fprintf(stderr, "hrp2-sysid: %s\n", e.message.c_str());
  return e.code == hrp2::ErrorCode::kInvalid ? 2 : 1;
}

// This program's file: a gains.yaml older than it is identified again.
std::string flow_program() {
  std::error_code ec;
  const auto self = std::filesystem::read_symlink("/proc/self/exe", ec);
  return ec ? std::string() : self.string();
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"hrp2-sysid: identify the HRP-2 joint servo gains K1, K2 (mu = K1 (u - q) - K2 qdot)"};
  app.require_subcommand(1);

  // Shared options.
  std::string joints_text = "all";
  sysid::ExcitationOptions eo;
  double period_ms = 5.0;
  sysid::IdentifyOptions io;
  std::string prior_file;
  double max_latency_ms = 1e3 * io.max_latency_s;
  bool no_friction = false;

  auto* rec = app.add_subcommand("record", "play the sinusoidal excitation on a robot and write the log (CSV)");
  std::string hal_spec = "sim:scene=hanging";
  std::string out_log;
  bool wall = false;
  rec->add_option("--hal", hal_spec, "backend (sim:scene=hanging,... or a hardware backend)");
  rec->add_option("--out", out_log, "log file to write")->required();
  rec->add_flag("--wall", wall, "run on the wall clock (hardware); default: the simulated clock, lockstep");
  double stand_s = 0;
  rec->add_option("--stand", stand_s, "instead of the excitation: stand still in half-sitting this many seconds, "
                                      "logging the ankle force/torque sensors (for `mass`; --hal=sim:scene=flat,...)");
  for (auto* sc : {rec}) {
    sc->add_option("--joints", joints_text, "joint names, comma separated, or 'all'");
    sc->add_option("--excite-s", eo.excite_s, "seconds of sinusoids per joint");
    sc->add_option("--amplitude", eo.amplitude_rad, "rad, sum of the sinusoids' amplitudes");
    sc->add_option("--peak-velocity", eo.peak_velocity, "rad/s, sum of the sinusoids' peak velocities");
    sc->add_option("--period-ms", period_ms, "control period");
  }

  auto* idf = app.add_subcommand("identify", "identify K1, K2 from a log and write a gains file");
  std::string in_log, out_gains, truth_file;
  idf->add_option("--log", in_log, "log (CSV: t, u_NAME, q_NAME[, qd_NAME])")->required();
  idf->add_option("--out", out_gains, "model file to write (YAML: the gains, and the prior's mass scale; hrp2-mpc --gains)");
  idf->add_option("--truth", truth_file, "true gains, to print the errors (simulated data)");
  idf->add_option("--joints", joints_text, "joint names to identify (default: every excited joint)");

  auto* mas = app.add_subcommand("mass", "the mass scale (and CoM offset) from a standing-still log; writes the model file");
  std::string stand_log, gains_in, out_model;
  sysid::MassOptions mopt;
  mas->add_option("--log", stand_log, "standing log (CSV with ft_right_ankle_*, ft_left_ankle_*: record --stand)")->required();
  mas->add_option("--gains", gains_in, "identified gains to keep in the model file (default: the HAL's)");
  mas->add_option("--out", out_model, "model file to write: the gains and mass: {scale}");
  mas->add_option("--settle-s", mopt.settle_s, "seconds at the start of the log to skip");

  auto* jdg = app.add_subcommand("judge", "identified model against the simulated plant's true gains and mass");
  std::string judge_sim, judge_model;
  jdg->add_option("--sim", judge_sim, "the plant's --hal=sim keys (plant=realistic,seed=..)")->required();
  jdg->add_option("--model", judge_model, "identified model file")->required();

  auto* chk = app.add_subcommand("check", "end to end on the simulated robot with known gains: the figure");
  double noise_counts = 50, scatter = 0.25;
  unsigned seed = 1;
  chk->add_option("--noise-counts", noise_counts, "encoder noise, std dev in counts");
  chk->add_option("--scatter", scatter, "true gains = HAL estimate x (1 + U(-s, s))");
  chk->add_option("--seed", seed, "random seed");
  chk->add_option("--joints", joints_text, "joint names, comma separated, or 'all'");
  chk->add_option("--excite-s", eo.excite_s, "seconds of sinusoids per joint");

  for (auto* sc : {idf, chk}) {
    sc->add_option("--prior", prior_file,
                   "model file: start gains, and the mass scale the replays use (mass's output; default: the HAL's "
                   "estimates, scale 1)");
    sc->add_option("--threads", io.threads, "worker threads");
    sc->add_option("--passes", io.passes, "identification passes");
    sc->add_option("--timestep", io.timestep, "replay physics step, s (the plant's)");
    sc->add_option("--model-dir", io.model_dir, "HRP-2 model folder");
    sc->add_option("--max-latency-ms", max_latency_ms, "command latency searched, 0..ms (0: assume none)");
    sc->add_option("--huber", io.huber_rad, "Huber loss scale of a residual, rad (0: least squares)");
    sc->add_flag("--no-friction", no_friction, "do not fit the joints' dry friction");
  }
  auto* flw = app.add_subcommand("flow", "the paper's identification on a simulated plant: mass standing still, the hanging "
                                        "excitation, K1, K2; writes OUT/gains.yaml and judges it against the plant's truth");
  sysid::FlowOptions fo;
  flw->add_option("--sim", fo.plant_keys, "the plant's --hal=sim keys (plant=realistic,seed=3,..; not scene, log or mode)");
  flw->add_option("--out", fo.out_dir, "output folder: gains.yaml (hrp2-mpc --gains), the logs and reports")->required();
  flw->add_option("--threads", fo.threads, "worker threads");
  flw->add_option("--model-dir", fo.model_dir, "HRP-2 model folder");
  flw->add_flag("--force", fo.force, "identify again even when OUT/gains.yaml was made on these keys by this binary");
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    const int rc = app.exit(e);
    return rc == 0 ? 0 : 2;  // --help: 0; a bad flag: bad input
  }

  io.max_latency_s = 1e-3 * max_latency_ms;
  io.fit_friction = !no_friction;
  auto joints = parseJoints(joints_text);
  if (!joints) return fail(joints.error().message);
  if (!prior_file.empty()) {
    // A model file: its gains are the start point, its mass scale (from
    // `mass`, standing still) the replay model's.
    auto p = model::readModelFile(prior_file);
    if (!p) return fail(p.error().message);
    io.prior = p->gains;
    io.mass_scale = p->mass_scale;
  }

  if (rec->parsed()) {
    auto log = sysid::recordFromSpec(hal_spec, wall, *joints, eo, period_ms, stand_s);
    if (!log) return fail(log.error().message);
    if (auto st = sysid::writeLogCsv(out_log, log.value()); !st) return fail(st.error().message);
    std::printf("recorded %zu rows (%.1f s) to %s\n", log->rows(), log->t.back(), out_log.c_str());
    return 0;
  }

  if (idf->parsed()) {
    auto log = sysid::readLogCsv(in_log);
    if (!log) return fail(log.error().message);
    if (joints_text != "all") io.joints = *joints;
    auto r = sysid::identify(log.value(), io);
    if (!r) return fail(r.error().message);
    model::ServoGains truth;
    bool has_truth = false;
    if (!truth_file.empty()) {
      auto t = model::readGainsFile(truth_file, model::ServoGains::fromHal());
      if (!t) return fail(t.error().message);
      truth = t.value();
      has_truth = true;
    }
    double worst = 0;
    std::fputs(sysid::fitTable(r.value(), has_truth ? &truth : nullptr, &worst).c_str(), stdout);
    if (!out_gains.empty()) {
      // The model the replays used: these gains on the prior's mass.
      const model::IdentifiedModel out{r->gains, io.mass_scale};
      std::string what = "identified by hrp2-sysid from " + in_log;
      if (!prior_file.empty()) what += "\nstart gains and mass scale from " + prior_file;
      if (auto st = model::writeModelFile(out_gains, out, sysid::provenance(what, r.value())); !st) return fail(st.error().message);
      std::printf("wrote %s\n", out_gains.c_str());
    }
    if (has_truth) std::printf("RESULT sysid joints=%zu max_gain_error_pct=%.3f\n", r->fits.size(), worst);
    return 0;
  }

  if (mas->parsed()) {
    auto log = sysid::readLogCsv(stand_log);
    if (!log) return fail(log.error().message);
    mopt.model_dir = io.model_dir;
    auto fit = sysid::identifyMass(log.value(), mopt);
    if (!fit) return fail(fit.error().message);
    model::IdentifiedModel out;
    if (!gains_in.empty()) {
      auto g = model::readModelFile(gains_in);
      if (!g) return fail(g.error().message);
      out.gains = g->gains;
    }
    out.mass_scale = fit->mass_scale;
    const std::string what = sysid::massComment(fit.value(), stand_log);
    std::fputs(sysid::massReport(fit.value(), stand_log).c_str(), stdout);
    if (!out_model.empty()) {
      const std::string comment = what + (gains_in.empty() ? "" : "\ngains from " + gains_in);
      if (auto st = model::writeModelFile(out_model, out, comment); !st) return fail(st.error().message);
      std::printf("wrote %s\n", out_model.c_str());
    }
    std::fputs(sysid::massResult(fit.value()).c_str(), stdout);
    return 0;
  }

  if (jdg->parsed()) {
    // The judge's side: the plant's truth, which the solver never reads.
    auto ident = model::readModelFile(judge_model);
    if (!ident) return fail(ident.error());
    auto j = sysid::judgeModel(judge_sim, ident.value());
    if (!j) return fail(j.error());
    std::fputs((sysid::judgementLine(j.value()) + sysid::judgementResult(j.value())).c_str(), stdout);
    return 0;
  }

  if (flw->parsed()) {
    fo.program = flow_program();
    auto r = sysid::runFlow(fo, stdout);
    if (!r) return fail(r.error());
    return 0;
  }

  // check
  if (!(scatter >= 0 && scatter < 0.9)) return fail("--scatter must be in [0, 0.9)");
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> u(-scatter, scatter);
  model::ServoGains truth = model::ServoGains::fromHal();
  for (auto& g : truth.joint) {
    g.k1 *= 1.0 + u(rng);
    g.k2 *= 1.0 + u(rng);
  }
  const auto truth_path = (std::filesystem::temp_directory_path() / ("hrp2_sysid_truth_" + std::to_string(::getpid()) + ".yaml")).string();
  if (auto st = model::writeGainsFile(truth_path, truth, "hrp2-sysid check: true gains"); !st) return fail(st.error().message);
  char spec[512];
  std::snprintf(spec, sizeof spec, "sim:scene=hanging,noise_counts=%g,seed=%u,gains=%s%s%s", noise_counts, seed,
                truth_path.c_str(), io.model_dir.empty() ? "" : ",model_dir=", io.model_dir.c_str());
  const auto t0 = hrp2::rt::monotonicNowNs();
  auto log = sysid::recordFromSpec(spec, false, *joints, eo, period_ms);
  std::filesystem::remove(truth_path);
  if (!log) return fail(log.error().message);
  const auto t1 = hrp2::rt::monotonicNowNs();
  io.joints = *joints;
  auto r = sysid::identify(log.value(), io);
  if (!r) return fail(r.error().message);
  const auto t2 = hrp2::rt::monotonicNowNs();
  double worst = 0;
  std::fputs(sysid::fitTable(r.value(), &truth, &worst).c_str(), stdout);
  std::printf("recorded %.1f s of excitation in %.1f s, identified in %.1f s (%d threads, %d passes), noise %g counts\n",
              log->t.back(), 1e-9 * static_cast<double>(t1 - t0), 1e-9 * static_cast<double>(t2 - t1), io.threads,
              io.passes, noise_counts);
  std::printf("RESULT sysid joints=%zu max_gain_error_pct=%.3f\n", r->fits.size(), worst);
  return 0;
}
