// rt/app/hrp2_rt_main.cpp — hrp2-rt, the onboard binary.
//
// Parses flags (the robot's own through rt/robot/runtime_options.h, shared
// with hrp2-mpc's in-process robot), builds the clock, the HAL backend (with
// --sensors, its IMU and force/torque sensors from a source beside it), the
// policy source and the state sink they name, runs the robot (rt/robot/robot.h:
// the link's time gates and the Runtime), prints a status line once a second
// from this (non-RT) thread, and on SIGINT/SIGTERM or --duration stops and
// prints a summary. SIGUSR1 re-arms the watchdog. Exit codes: 0 done,
// 2 bad flags, 3 a backend or source failed to start, 4 ended in HAL fault.
#include <CLI/CLI.hpp>

#include <csignal>
#include <cstdio>
#include <ctime>
#include <memory>
#include <string>

#include "drivers/simlink/shm_sensor_source.h"
#include "hal/registry.h"
#include "hal/sensor_source.h"
#include "rt/app/builtins.h"
#include "rt/app/status_line.h"
#include "rt/robot/robot.h"
#include "rt/robot/runtime_options.h"

namespace {

int fail(int code, const std::string& line) {
  std::fprintf(stderr, "hrp2-rt: %s\n", line.c_str());
  return code;
}

// A bad flag or spec exits 2, something that could not start 3.
int fail(const hrp2::Error& e, const std::string& prefix = "") {
  return fail(e.code == hrp2::ErrorCode::kInvalid ? 2 : 3, prefix + e.message);
}

}  // namespace

int main(int argc, char** argv) {
  using namespace hrp2;
  CLI::App app{"hrp2-rt: the HRP-2 robot-side runtime (RT joint loop executing MPC policies)"};
  std::string hal_spec = "model", policy_spec = "none", state_spec = "none", sensors_spec = "none";
  double status_every = 1.0;
  bool quiet = false;
  rt::RuntimeOptions opts;  // the robot's settings (rt/robot/runtime_options.h)

  hal::Registry registry;
  rt::registerBuiltinBackends(registry);
  hal::SensorSourceRegistry sensor_sources;
  simlink::registerShmSensorSource(sensor_sources);
  rt::LinkRegistry links;
  rt::registerLinks(links);

  app.add_option("--hal", hal_spec, "HAL backend NAME[:ARGS]; this build has:\n" + registry.help())->capture_default_str();
  app.add_option("--sensors", sensors_spec,
                 "IMU and force/torque sensors from beside the HAL's joints (CAN carries none): none, or NAME[:ARGS]; "
                 "this build has:\n" + sensor_sources.help())
      ->capture_default_str();
  app.add_option("--policy", policy_spec, "where policies come from, NAME[:ARGS]; this build has:\n" + links.help())
      ->capture_default_str();
  app.add_option("--state", state_spec,
                 "where robot states go: none, or a link that carries them (with --policy of the same link, "
                 "plain NAME shares its connection)")
      ->capture_default_str();
  rt::bindRuntimeOptions(app, opts, rt::RobotFlags::kAll);
  app.add_option("--status-every", status_every, "status line period in s (0: none)")->check(CLI::NonNegativeNumber);
  app.add_flag("-q,--quiet", quiet, "no status lines, summary only");
  try {
    app.parse(argc, argv);
  } catch (const CLI::CallForHelp& e) {
    return app.exit(e);
  } catch (const CLI::ParseError& e) {
    return fail(2, e.what());
  }
  auto cfg = rt::robotConfig(opts);
  if (!cfg) return fail(cfg.error());

  // Signals go to this thread only: block them before any thread starts.
  sigset_t sigs;
  sigemptyset(&sigs);
  sigaddset(&sigs, SIGINT);
  sigaddset(&sigs, SIGTERM);
  sigaddset(&sigs, SIGUSR1);
  pthread_sigmask(SIG_BLOCK, &sigs, nullptr);

  std::unique_ptr<rt::Clock> clock;
  if (cfg->lockstep) clock = std::make_unique<rt::SimClock>(0);
  else clock = std::make_unique<rt::WallClock>();

  hal::BackendContext ctx{clock.get(), cfg->runtime.loop.period_ns};
  auto joints = registry.create(hal_spec, ctx);
  if (!joints) return fail(joints.error(), "HAL: ");
  auto backend = hal::withSensorSource(sensor_sources, sensors_spec, std::move(joints.value()), *clock);
  if (!backend) return fail(2, backend.error().message);

  // The links: policies from --policy; states to --state, which shares the
  // policy link's connection when it names the same link without arguments.
  const rt::LinkContext lctx{clock.get()};
  auto policy_link = links.create(policy_spec, lctx);
  if (!policy_link) return fail(policy_link.error(), "--policy: ");
  std::unique_ptr<policy::RobotLink> state_link;
  policy::StateSink* sink = nullptr;
  const std::string_view policy_name = rt::splitSpec(policy_spec).first;
  if (state_spec == policy_name && (*policy_link)->stateSink() != nullptr) {
    sink = (*policy_link)->stateSink();
  } else if (state_spec != "none") {
    auto made = links.create(state_spec, lctx);
    if (!made) return fail(made.error(), "--state: ");
    state_link = std::move(made.value());
    sink = state_link->stateSink();
    if (sink == nullptr) return fail(2, "--state: '" + state_spec + "' carries no robot states (none, or a solver link)");
  }
  auto closeLinks = [&] {
    (*policy_link)->close();
    if (state_link) state_link->close();
  };

  // Lockstep with a solver: the link's gates hold simulated time for each answer.
  rt::Robot robot(*clock, *backend.value(), (*policy_link)->policySource(), sink, (*policy_link)->answersStates(), *cfg);
  if (Status st = robot.check(); !st) return fail(2, st.error().message);
  if (Status st = robot.start(); !st) return fail(3, st.error().message);
  for (const auto& w : robot.runtime().loop().setupReport().warnings) std::fprintf(stderr, "hrp2-rt: warning: %s\n", w.c_str());
  const double duration = opts.duration_s, rate = opts.rate_hz;
  if (!quiet) {
    std::fprintf(stderr, "hrp2-rt: running %s at %.0f Hz, HAL %s, policy %s, mode %s, clock %s%s\n",
                 duration > 0 ? (std::to_string(duration) + " s").c_str() : "until SIGINT", rate, hal_spec.c_str(),
                 policy_spec.c_str(), opts.tracking.c_str(), opts.clock.c_str(),
                 opts.log_path.empty() ? "" : (", log " + opts.log_path).c_str());
  }

  const std::int64_t t_begin = clock->nowNs();
  const std::int64_t real_begin = rt::monotonicNowNs();
  const std::int64_t end_ns = duration > 0 ? t_begin + static_cast<std::int64_t>(duration * 1e9) : INT64_MAX;
  std::int64_t next_status = real_begin + static_cast<std::int64_t>(status_every * 1e9);
  bool stop = false;
  while (!stop) {
    timespec wait{0, 50'000'000};
    siginfo_t si{};
    const int sig = sigtimedwait(&sigs, &si, &wait);
    if (sig == SIGINT || sig == SIGTERM) stop = true;
    if (sig == SIGUSR1) {
      robot.requestRearm();
      if (!quiet) std::fprintf(stderr, "hrp2-rt: re-arm requested\n");
    }
    if (!robot.running() || clock->nowNs() >= end_ns) stop = true;
    const std::int64_t real_now = rt::monotonicNowNs();
    if (!quiet && status_every > 0 && real_now >= next_status) {
      std::fprintf(stderr, "%s\n", rt::statusLine(robot.status(), robot.rejects()).c_str());
      next_status += static_cast<std::int64_t>(status_every * 1e9);
    }
  }
  closeLinks();
  robot.stop();
  const rt::RobotStatus s = robot.status();
  const double seconds = static_cast<double>(clock->nowNs() - t_begin) * 1e-9;
  std::printf("%s", rt::exitSummary(s, robot.rejects(), rate, seconds).c_str());
  std::fflush(stdout);
  return s.runtime.mode == policy::RuntimeMode::kFault ? 4 : 0;
}
