// drivers/sim/app/hrp2_sim_main.cpp — hrp2-sim, the simulated HRP-2 as its
// own process.
//
// Plays the robot's hardware for a hrp2-rt started with --hal=shm: creates
// the shared-memory region (drivers/simlink/shared_region.h), runs the
// MuJoCo plant's physics thread on the wall clock (the sim backend's wall
// mode, serving the region instead of an in-process runtime), writes the
// ground truth, and from this main thread: acknowledges the runtime's reset
// requests, reports when a runtime attaches or leaves, prints a status line,
// and on SIGINT/SIGTERM or --duration stops and prints a summary, ending in
// the machine-readable SIMSUMMARY line (README "Binaries and their flags"). Lockstep
// runs keep the plant inside hrp2-rt (--hal=sim), where a run is
// deterministic. Exit codes: 0 done, 2 bad flags, 3 could not start.
#include <CLI/CLI.hpp>

#include <cmath>
#include <csignal>
#include <cstdio>
#include <memory>
#include <numbers>
#include <string>

#include "drivers/sim/sim_backend.h"
#include "drivers/simlink/shared_region.h"
#include "rt/core/clock.h"
#include "rt/core/summary_line.h"

namespace {

volatile std::sig_atomic_t g_stop = 0;
void onSignal(int) { g_stop = 1; }

int fail(int code, const std::string& line) {
  std::fprintf(stderr, "hrp2-sim: %s\n", line.c_str());
  return code;
}

}  // namespace

int main(int argc, char** argv) {
  using namespace hrp2;
  CLI::App app{"hrp2-sim: the simulated HRP-2 (MuJoCo) in its own process, for hrp2-rt --hal=shm"};
  std::string shm_name = simlink::kDefaultRegionName, sim_args;
  double period_ms = 5.0, duration = 0.0, status_every = 0.0;
  app.add_option("--shm", shm_name, "shared-memory name; hrp2-rt --hal=shm:name=NAME")->capture_default_str();
  app.add_option("--sim", sim_args, std::string("plant settings, as for --hal=sim: ") + std::string(sim::simArgsHelp()));
  app.add_option("--period-ms", period_ms, "ground-truth sample period (the runtime's control period)")
      ->check(CLI::Range(1.0, 100.0))
      ->capture_default_str();
  app.add_option("--duration", duration, "stop after S seconds (0: on SIGINT/SIGTERM)")->check(CLI::Range(0.0, 1e6));
  app.add_option("--status-every", status_every, "print a status line every S seconds (0: none)")
      ->check(CLI::Range(0.0, 3600.0));
  CLI11_PARSE(app, argc, argv);

  auto cfg = sim::parseSimConfig(sim_args);
  if (!cfg) return fail(2, cfg.error().message);
  if (cfg->mode == sim::Mode::kLockstep) {
    return fail(2, "mode=lockstep: hrp2-sim runs on the wall clock; lockstep keeps the plant in hrp2-rt (--hal=sim)");
  }
  cfg->mode = sim::Mode::kWall;
  if (cfg->rate_hz * period_ms * 1e-3 < 1.0 - 1e-9) return fail(2, "the physics rate is slower than --period-ms");

  std::signal(SIGINT, onSignal);
  std::signal(SIGTERM, onSignal);

  // The region outlives the backend: its physics thread writes into it.
  auto region = simlink::SharedRegion::create(shm_name);
  if (!region) return fail(3, region.error().message);
  simlink::RegionLayout& layout = region->layout();
  rt::WallClock clock;
  const hal::BackendContext ctx{&clock, static_cast<std::int64_t>(period_ms * 1e6)};
  auto backend = std::make_unique<sim::SimBackend>(cfg.value(), ctx, layout.exchange);
  if (Status st = backend->configure(); !st) return fail(3, st.error().message);
  layout.ready.store(1, std::memory_order_release);
  std::fprintf(stderr, "hrp2-sim: plant running at %.0f Hz on the wall clock; waiting for hrp2-rt --hal=shm:name=%s\n",
               cfg->rate_hz, shm_name.c_str());

  const std::int64_t t0 = clock.nowNs();
  std::int64_t next_status = t0 + static_cast<std::int64_t>(status_every * 1e9);
  std::int32_t client = 0;
  std::uint32_t resets = 0;
  while (g_stop == 0 && (duration <= 0.0 || clock.nowNs() - t0 < static_cast<std::int64_t>(duration * 1e9))) {
    rt::sleepForNs(10 * rt::kNsPerMs);
    layout.physics_overruns.store(backend->physicsOverruns(), std::memory_order_relaxed);
    if (const std::int32_t c = layout.client_pid.load(std::memory_order_acquire); c != client) {
      if (c != 0) std::fprintf(stderr, "hrp2-sim: hrp2-rt pid %d attached\n", c);
      else std::fprintf(stderr, "hrp2-sim: hrp2-rt pid %d left\n", client);
      client = c;
    }
    if (const std::uint32_t want = layout.reset_requests.load(std::memory_order_acquire); want != resets) {
      if (Status st = backend->resetPlant(); !st) return fail(3, "reset: " + st.error().message);
      resets = want;
      layout.resets_done.store(want, std::memory_order_release);
      std::fprintf(stderr, "hrp2-sim: robot reset to half-sitting (request %u)\n", want);
    }
    if (status_every > 0.0 && clock.nowNs() >= next_status) {
      next_status += static_cast<std::int64_t>(status_every * 1e9);
      const sim::GroundTruth g = backend->latestGroundTruth();
      std::fprintf(stderr, "hrp2-sim: t=%.1f s steps %llu overruns %llu base z %.3f m%s\n", g.t,
                   static_cast<unsigned long long>(backend->physicsSteps()),
                   static_cast<unsigned long long>(backend->physicsOverruns()), g.base_pos[2], g.fell ? " FELL" : "");
    }
  }
  const sim::GroundTruthSummary s = backend->groundTruthSummary();
  const unsigned long long steps = backend->physicsSteps(), overruns = backend->physicsOverruns();
  backend.reset();  // stops the physics thread before the region goes
  const sim::SimConfig::Push& push = cfg->push;
  rt::SummaryFields f;
  f.add("seconds", s.last_t, 3);  // plant time
  f.add("steps", steps);
  f.add("late_steps", overruns);  // late by more than a step
  f.add("fell", s.fell);
  f.add("min_base_z_m", s.samples > 0 ? s.min_base_z : 0.0, 3);
  f.add("max_tilt_deg", s.max_tilt_rad * 180.0 / std::numbers::pi, 2);
  f.add("max_foot_slip_cm", s.max_foot_slip * 100.0, 2);
  f.add("max_base_drift_cm", s.max_base_xy_drift * 100.0, 2);
  f.add("samples", s.samples);
  f.add("dropped", s.dropped);
  f.add("push_n", push.active() ? std::hypot(push.force_n[0], push.force_n[1], push.force_n[2]) : 0.0, 1);
  f.add("push_applied", push.active() && s.last_t >= push.t_s + push.duration_s);
  f.add("resets", resets);
  std::printf("%s", f.expand("hrp2-sim summary: {seconds} s of plant time, {steps} physics steps, {late_steps} late by more "
                             "than a step, fell {fell}, min base z {min_base_z_m} m, max foot slip {max_foot_slip_cm} cm, "
                             "ground-truth samples {samples} (dropped {dropped})\n")
                        .c_str());
  std::printf("%s\n", f.line("SIMSUMMARY").c_str());
  return 0;
}
