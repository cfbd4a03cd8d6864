// tests/solver/solver_bench.cpp — the solver's iteration time on the HRP-2.
//
// The MPC regime of hrp2-mpc: the whole-body reaching task (torque-driven,
// 26 controls, planning copy at 20 ms, Euler), N = 25 knots, and the
// stepping task step_to_reach (the same model and controls at 25 ms,
// N = 32: a 0.8 s horizon, one step), measured from 0.9 s of its task
// time (through its weight shift and its first swing); each measured
// cycle shifts the solution by one knot from the plan's own next state
// (the warm start) and runs one iteration. Per task and thread count (and
// per derivative-skip lever) it reports the median iteration time and its
// split (derivatives / backward pass / line search), the stepping task's
// as a ratio to the reaching one's at the same thread count in the same
// run (what a loaded machine still measures), beside the paper's figures
// (≈ 50 ms = 40 ms derivatives + 10 ms backward pass, 12 cores at 4 GHz,
// 25 DOF), and as ratios to the same run's baselines: the single-thread
// mj_step of the planning model, and the first thread count's iteration.
// Then the cost of one perturbed step of the finite differences beside
// mj_step on the same knots, split by MuJoCo's stage timers, for the
// solver's way (exact constraint solves, fd_dynamics.h) and for
// mjd_transitionFD (fd_step_cost.h); the accuracy of A and B against
// centred differences at a converged constraint solver on states of the
// three experiments, reached by running each task's solver closed loop on
// its planning model (derivative_accuracy.h, closed_loop_states.h: ~10 s);
// and MuJoCo's own `mujoco-derivative` on the same planning model (saved as
// .mjb). Summary lines:
//   RESULT solver-iteration model=hrp2 knots=25 threads=N median_ms=.. derivatives_ms=.. backward_ms=.. linesearch_ms=..
//          backward_work_ms=.. shift_ms=.. task=whole_body_reaching horizon_s=0.50
//          (the backward sweep follows the derivatives: backward_ms is its serial tail, backward_work_ms
//          all of it; shift_ms the warm start, outside median_ms)
//   RESULT solver-iteration model=hrp2 knots=32 threads=N median_ms=.. ... task=step_to_reach horizon_s=0.80
//          ratio_to_reaching=..  (median_ms over the reaching task's at N threads, same run)
//   RESULT solver-iteration-lever model=hrp2 knots=.. threads=N derivative_skip=S median_ms=.. ... task=.. horizon_s=..
//   RESULT mj-step model=hrp2-planning threads=1 median_us=.. steps_per_s=..
//   RESULT fd-step model=hrp2-planning us=.. mj_step_us=.. ratio=.. position_us=.. velocity_us=.. acceleration_us=.. constraint_us=.. own_us=.. steps_per_knot=..
//   RESULT fd-step-mjd model=hrp2-planning us=.. mj_step_us=.. ratio=.. ... (mjd_transitionFD, same run)
//   RESULT derivative-accuracy max_rel_err_A=.. max_rel_err_B=.. mjd_max_rel_err_A=.. mjd_max_rel_err_B=.. states=.. table_contact_states=..
//   RESULT mujoco-derivative model=hrp2-planning forward_ms=.. inverse_ms=..
// Flags (before Google Benchmark's own): --threads=1,2[,16...] --derivative_skip=S (1)
// --lever_skip=S (2; 0: none) --cycles=N (40) --fd_repeats=N (4) --accuracy=0|1 (1).
#include <benchmark/benchmark.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <map>
#include <unistd.h>
#include <string>
#include <tuple>
#include <vector>

#include "closed_loop_states.h"
#include "derivative_accuracy.h"
#include "fd_step_cost.h"
#include "offboard/solver/ilqr.h"
#include "offboard/task/planning_model.h"
#include "offboard/task/task_instance.h"

namespace {

using namespace hrp2;
using Clock = std::chrono::steady_clock;

struct Options {
  std::vector<int> threads{1, 2};
  int skip = 1;
  int lever_skip = 2;
  int cycles = 40;
  int fd_repeats = 4;
  bool accuracy = true;
};
Options g_opt;

struct Split {
  std::vector<double> total, deriv, back, ls, shift, back_work;
  int accepted = 0;
};
// The benchmarked tasks: the paper's whole-body reaching, and the stepping task.
struct BenchTask {
  const char* name;
  double t0;  // task time of the first measured knot
};
const BenchTask kTasks[] = {{"whole_body_reaching", 0.0}, {"step_to_reach", 0.9}};
std::map<std::tuple<int, int, int>, Split> g_results;  // (task, threads, skip)
double g_step_us = 0;

double median(std::vector<double> v) {
  if (v.empty()) return 0;
  std::sort(v.begin(), v.end());
  const std::size_t n = v.size();
  return n % 2 ? v[n / 2] : 0.5 * (v[n / 2 - 1] + v[n / 2]);
}

struct Problem {
  task::TaskInstance ti;
  std::vector<double> x0;
};

Problem* loadProblem(const BenchTask& t) {
  auto* pr = new Problem;
  auto ti = task::loadTaskInstance(task::shippedTaskPath(t.name));
  if (!ti) {
    std::fprintf(stderr, "solver_bench: %s\n", ti.error().message.c_str());
    std::exit(2);
  }
  pr->ti = std::move(ti.value());
  pr->x0 = *task::settledHalfSitting(pr->ti.spec.model, pr->ti.spec.dt);
  // Started so that its first knot is at task time t.t0 (the phases then in force).
  if (Status st = task::startTaskInstance(pr->ti, pr->x0.data(), -t.t0); !st) {
    std::fprintf(stderr, "solver_bench: %s\n", st.error().message.c_str());
    std::exit(2);
  }
  return pr;
}

// Task i of kTasks, loaded once.
Problem& problem(int i = 0) {
  static Problem* p[2] = {nullptr, nullptr};
  if (p[i] == nullptr) p[i] = loadProblem(kTasks[i]);
  return *p[i];
}

void BM_SolverIteration(benchmark::State& state) {
  const int threads = static_cast<int>(state.range(0));
  const int skip = static_cast<int>(state.range(1));
  const int ti = static_cast<int>(state.range(2));
  Problem& p = problem(ti);
  solver::IlqrSettings s;
  s.knots = p.ti.spec.knots;
  s.threads = threads;
  s.derivative_skip = skip;
  s.regularization_floor = 0.01;  // as hrp2-mpc
  auto created = solver::Ilqr::create(p.ti.planning.model.get(), p.ti.controls, *p.ti.task, s);
  if (!created) {
    state.SkipWithError(created.error().message.c_str());
    return;
  }
  solver::Ilqr& I = **created;
  if (!I.reset(p.x0.data(), 0.0, p.ti.u_hold.data(), p.ti.initialGains())) {
    state.SkipWithError("reset failed");
    return;
  }
  for (int i = 0; i < 5; ++i) (void)I.iterate();  // the first cycle's warm-up, not measured
  Split& r = g_results[{ti, threads, skip}];
  r = Split{};
  std::vector<double> x1(static_cast<std::size_t>(I.space().nx));
  for (auto _ : state) {
    const solver::Trajectory& tr = I.nominal();
    std::copy(tr.xAt(1), tr.xAt(1) + I.space().nx, x1.begin());
    const double t1 = tr.t0 + tr.dt;  // (task clock: the problem started at -t0)
    const auto t0 = Clock::now();
    const Status sh = I.shift(x1.data(), t1);
    const auto t_shift = Clock::now();
    auto it = I.iterate();
    const auto t_end = Clock::now();
    if (!sh || !it) {
      state.SkipWithError("solver error");
      return;
    }
    const double shift_ms = std::chrono::duration<double, std::milli>(t_shift - t0).count();
    const double iter_ms = std::chrono::duration<double, std::milli>(t_end - t_shift).count();
    state.SetIterationTime(iter_ms * 1e-3);
    r.total.push_back(iter_ms);
    r.deriv.push_back(it->derivatives_ms);
    r.back.push_back(it->backward_ms);
    r.ls.push_back(it->linesearch_ms);
    r.back_work.push_back(it->backward_work_ms);
    r.shift.push_back(shift_ms);
    r.accepted += it->accepted ? 1 : 0;
  }
  state.counters["median_ms"] = median(r.total);
  state.counters["derivatives_ms"] = median(r.deriv);
  state.counters["backward_ms"] = median(r.back);
  state.counters["linesearch_ms"] = median(r.ls);
  state.counters["shift_ms"] = median(r.shift);
  state.counters["accepted"] = r.accepted;
}

void BM_MjStep(benchmark::State& state) {
  Problem& p = problem();
  const mjModel* m = p.ti.planning.model.get();
  auto d = model::makeData(m);
  std::vector<double> samples;
  solver::setState(m, d->get(), p.x0.data());
  p.ti.controls.apply(p.ti.u_hold.data(), (*d)->ctrl);
  for (auto _ : state) {
    solver::setState(m, d->get(), p.x0.data());  // the same standing state every time
    const auto t0 = Clock::now();
    mj_step(m, d->get());
    const double us = std::chrono::duration<double, std::micro>(Clock::now() - t0).count();
    state.SetIterationTime(us * 1e-6);
    samples.push_back(us);
  }
  g_step_us = median(samples);
  state.counters["median_us"] = g_step_us;
}

std::vector<int> parseList(const char* s) {
  std::vector<int> v;
  for (const char* q = s; *q;) {
    char* end = nullptr;
    const long x = std::strtol(q, &end, 10);
    if (end == q || x < 1 || x > 256) {
      std::fprintf(stderr, "solver_bench: --threads=%s: expected a comma-separated list of 1..256\n", s);
      std::exit(2);
    }
    v.push_back(static_cast<int>(x));
    q = *end == ',' ? end + 1 : end;
  }
  return v;
}

void printFdStep(const char* name, const bench::FdStepCost& c) {
  std::printf("RESULT %s model=hrp2-planning us=%.2f mj_step_us=%.2f ratio=%.3f position_us=%.2f velocity_us=%.2f "
              "acceleration_us=%.2f constraint_us=%.2f own_us=%.2f steps_per_knot=%d\n",
              name, c.us, c.mj_step_us, c.ratio(), c.position_us, c.velocity_us, c.acceleration_us, c.constraint_us,
              c.own_us, c.steps_per_knot);
}

// The perturbed step on the whole-body problem's nominal after a warm-up.
void runFdStep() {
  Problem& p = problem();
  const mjModel* m = p.ti.planning.model.get();
  solver::IlqrSettings s;
  s.knots = 25;
  s.threads = 1;
  s.regularization_floor = 0.01;
  auto created = solver::Ilqr::create(m, p.ti.controls, *p.ti.task, s);
  if (!created || !(*created)->reset(p.x0.data(), 0.0, p.ti.u_hold.data(), p.ti.initialGains())) return;
  for (int i = 0; i < 5; ++i) (void)(*created)->iterate();
  const solver::Trajectory& tr = (*created)->nominal();
  solver::FdSettings mjd = s.fd;
  mjd.exact_constraints = false;
  const bench::FdStepCost exact = bench::measureFdStep(m, p.ti.controls, tr, s.fd, g_opt.fd_repeats);
  const bench::FdStepCost old = bench::measureFdStep(m, p.ti.controls, tr, mjd, g_opt.fd_repeats);
  std::printf("\n--- one perturbed step of the finite differences (us, 1 thread, %d knots x %d) ---\n", tr.knots,
              g_opt.fd_repeats);
  std::printf("%-28s %8s %8s %7s %9s %9s %9s %10s %7s\n", "", "per step", "mj_step", "ratio", "position", "velocity",
              "accel.", "constraint", "own");
  for (const auto* c : {&exact, &old})
    std::printf("%-28s %8.2f %8.2f %7.3f %9.2f %9.2f %9.2f %10.2f %7.2f\n",
                c == &exact ? "exact constraints (solver)" : "mjd_transitionFD", c->us, c->mj_step_us, c->ratio(),
                c->position_us, c->velocity_us, c->acceleration_us, c->constraint_us, c->own_us);
  printFdStep("fd-step", exact);
  printFdStep("fd-step-mjd", old);
}

// A, B against the converged centred reference on the three experiments' states.
void runAccuracy() {
  const std::vector<bench::ClosedLoopRun> runs{
      {"upper_body_reaching", 1.0, 0.5}, {"whole_body_reaching", 1.5, 0.5}, {"multi_contact", 3.0, 0.5}};
  double eA = 0, eB = 0, mA = 0, mB = 0;
  int states = 0, table_states = 0;
  std::printf("\n--- derivative accuracy: rel. error against centred differences, converged solver ---\n");
  std::printf("%-22s %6s %5s %12s %12s %12s %12s %6s\n", "task", "t", "knot", "A", "B", "A mjd", "B mjd", "table");
  for (const auto& run : runs) {
    std::unique_ptr<bench::DerivativeAccuracy> acc;
    Status st = bench::runClosedLoop(run, 2, [&](task::TaskInstance& ti, solver::Ilqr& I, double t) {
      const mjModel* m = ti.planning.model.get();
      if (!acc) acc = std::make_unique<bench::DerivativeAccuracy>(m);
      solver::FdSettings prod = I.settings().fd, mjd = prod;
      mjd.exact_constraints = false;
      const solver::Trajectory& tr = I.nominal();
      for (int k : {0, tr.knots / 2, tr.knots - 1}) {
        const bench::DerivativeErrors e = acc->at(ti.controls, tr, k, prod);
        const bench::DerivativeErrors o = acc->at(ti.controls, tr, k, mjd);
        // Hand on the table at this knot?
        mjData* d = I.scratchData();
        solver::setState(m, d, tr.xAt(k));
        mj_fwdPosition(m, d);
        int table = 0;
        for (int c = 0; c < d->ncon; ++c)
          table += (d->contact[c].geom1 == ti.planning.ids.table_geom || d->contact[c].geom2 == ti.planning.ids.table_geom) &&
                   ti.planning.ids.table_geom >= 0;
        table_states += table > 0 ? 1 : 0;
        ++states;
        eA = std::max(eA, e.A);
        eB = std::max(eB, e.B);
        mA = std::max(mA, o.A);
        mB = std::max(mB, o.B);
        std::printf("%-22s %6.2f %5d %12.2e %12.2e %12.2e %12.2e %6d\n", run.task.c_str(), t, k, e.A, e.B, o.A, o.B,
                    table);
      }
    });
    if (!st) std::printf("derivative accuracy: %s: %s\n", run.task.c_str(), st.error().message.c_str());
  }
  std::printf("RESULT derivative-accuracy max_rel_err_A=%.2e max_rel_err_B=%.2e mjd_max_rel_err_A=%.2e "
              "mjd_max_rel_err_B=%.2e states=%d table_contact_states=%d\n",
              eA, eB, mA, mB, states, table_states);
}

void runMujocoDerivative() {
  char path[] = "/tmp/hrp2_planning_XXXXXX.mjb";
  const int fd = mkstemps(path, 4);
  if (fd < 0) return;
  close(fd);
  mj_saveModel(problem().ti.planning.model.get(), path, nullptr, 0);
  const std::string cmd = std::string("mujoco-derivative ") + path + " 1 20 5 2>&1";
  std::FILE* f = popen(cmd.c_str(), "r");
  double fwd = -1, inv = -1;
  if (f != nullptr) {
    char line[256];
    std::printf("\n--- mujoco-derivative on the same planning model (1 thread, 20 iterations) ---\n");
    while (std::fgets(line, sizeof(line), f) != nullptr) {
      std::fputs(line, stdout);
      std::sscanf(line, " forward : %lf", &fwd);
      std::sscanf(line, " inverse : %lf", &inv);
    }
    pclose(f);
  }
  unlink(path);
  if (fwd >= 0)
    std::printf("RESULT mujoco-derivative model=hrp2-planning forward_ms=%.2f inverse_ms=%.2f\n", fwd, inv);
  else
    std::printf("mujoco-derivative not found (libmujoco-samples): skipped\n");
}

void summary() {
  std::printf("\n=== whole-body iLQR iteration on the HRP-2 (nv 36, nu %d, N 25 knots of 20 ms) ===\n",
              problem().ti.controls.nu());
  std::printf("paper: ~50 ms per iteration = ~40 ms derivatives (parallel) + ~10 ms backward pass, ~1 ms per\n"
              "       line-search step; 12 cores at 4 GHz, 25 DOF. Here: %d hardware threads.\n",
              solver::ThreadPool::hardwareThreads());
  std::printf("baseline, same run: single-thread mj_step of the planning model %.1f us (%.0f steps/s)\n", g_step_us,
              g_step_us > 0 ? 1e6 / g_step_us : 0.0);
  std::printf("%-20s %6s %8s %6s %10s %13s %11s %13s %9s %10s %12s\n", "task", "knots", "threads", "skip", "median_ms",
              "derivatives", "backward", "line search", "shift", "x paper", "in mj_steps");
  double base = 0;
  for (const auto& [key, r] : g_results) {
    const auto [ti, threads, skip] = key;
    const double med = median(r.total);
    if (base == 0) base = med;
    std::printf("%-20s %6d %8d %6d %10.1f %13.1f %11.1f %13.1f %9.1f %10.2f %12.0f   (%.2fx the first row; %zu cycles, %d accepted)\n",
                kTasks[ti].name, problem(ti).ti.spec.knots, threads, skip, med, median(r.deriv), median(r.back),
                median(r.ls), median(r.shift), med / 50.0, g_step_us > 0 ? med * 1e3 / g_step_us : 0.0, med / base,
                r.total.size(), r.accepted);
  }
  for (const auto& [key, r] : g_results) {
    const auto [ti, threads, skip] = key;
    const task::TaskSpec& spec = problem(ti).ti.spec;
    const char* name = skip == g_opt.skip ? "solver-iteration" : "solver-iteration-lever";
    std::printf("RESULT %s model=hrp2 knots=%d threads=%d", name, spec.knots, threads);
    if (skip != g_opt.skip) std::printf(" derivative_skip=%d", skip);
    std::printf(" median_ms=%.2f derivatives_ms=%.2f backward_ms=%.2f linesearch_ms=%.2f backward_work_ms=%.2f shift_ms=%.2f"
                " task=%s horizon_s=%.2f",
                median(r.total), median(r.deriv), median(r.back), median(r.ls), median(r.back_work), median(r.shift),
                kTasks[ti].name, spec.knots * spec.dt);
    const auto reaching = g_results.find({0, threads, skip});
    if (ti != 0 && reaching != g_results.end() && median(reaching->second.total) > 0)
      std::printf(" ratio_to_reaching=%.3f", median(r.total) / median(reaching->second.total));
    std::printf("\n");
  }
  if (g_step_us > 0) std::printf("RESULT mj-step model=hrp2-planning threads=1 median_us=%.2f steps_per_s=%.0f\n", g_step_us, 1e6 / g_step_us);
}

}  // namespace

int main(int argc, char** argv) {
  std::vector<char*> rest{argv[0]};
  for (int i = 1; i < argc; ++i) {
    if (std::strncmp(argv[i], "--threads=", 10) == 0) {
      g_opt.threads = parseList(argv[i] + 10);
    } else if (std::strncmp(argv[i], "--derivative_skip=", 18) == 0) {
      g_opt.skip = std::max(1, std::atoi(argv[i] + 18));
    } else if (std::strncmp(argv[i], "--lever_skip=", 13) == 0) {
      g_opt.lever_skip = std::max(0, std::atoi(argv[i] + 13));
    } else if (std::strncmp(argv[i], "--cycles=", 9) == 0) {
      g_opt.cycles = std::max(5, std::atoi(argv[i] + 9));
    } else if (std::strncmp(argv[i], "--fd_repeats=", 13) == 0) {
      g_opt.fd_repeats = std::max(1, std::atoi(argv[i] + 13));
    } else if (std::strncmp(argv[i], "--accuracy=", 11) == 0) {
      g_opt.accuracy = std::atoi(argv[i] + 11) != 0;
    } else {
      rest.push_back(argv[i]);
    }
  }
  int n = static_cast<int>(rest.size());
  benchmark::Initialize(&n, rest.data());
  benchmark::RegisterBenchmark("mj_step/planning", BM_MjStep)->UseManualTime()->Iterations(2000)->Unit(benchmark::kMicrosecond);
  // The two tasks alternate per thread count, so both see the same load.
  for (int t : g_opt.threads)
    for (int ti = 0; ti < 2; ++ti) {
      benchmark::RegisterBenchmark((std::string("solver_iteration/") + kTasks[ti].name).c_str(), BM_SolverIteration)
          ->Args({t, g_opt.skip, ti})
          ->UseManualTime()
          ->Iterations(g_opt.cycles)
          ->Unit(benchmark::kMillisecond);
      if (g_opt.lever_skip > 0 && g_opt.lever_skip != g_opt.skip)
        benchmark::RegisterBenchmark((std::string("solver_iteration/") + kTasks[ti].name).c_str(), BM_SolverIteration)
            ->Args({t, g_opt.lever_skip, ti})
            ->UseManualTime()
            ->Iterations(g_opt.cycles)
            ->Unit(benchmark::kMillisecond);
    }
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  summary();
  runFdStep();
  if (g_opt.accuracy) runAccuracy();
  runMujocoDerivative();
  return 0;
}
