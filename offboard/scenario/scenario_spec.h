// offboard/scenario/scenario_spec.h — one experiment, described in one file.
//
// Owns the in-memory form of a scenario file (offboard/task/scenarios/,
// format in offboard/scenario/README.md): the task it runs (its targets and
// phases are read from the task, never copied), the robot (plant preset and
// keys, the solver's model, the path to the plant: in hrp2-rt, hrp2-sim over
// shared memory, or hrp2-vdrives over CAN), the clock and the policy lag,
// how long it runs, the target schedule the solver is sent, the faults at
// task times (a killed or paused solver, link outages and impairments,
// pushes) and the criteria the run is judged by. A scenario may extend
// another one and change some of its keys. Every entry keeps the file and
// line it came from. Parsing checks syntax, types, ranges and unknown keys;
// nothing here starts a process (offboard/launch does) or needs MuJoCo.
#pragma once

#include <array>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "offboard/judge/verdict.h"
#include "offboard/task/source_ref.h"
#include "rt/core/error.h"

namespace hrp2::scenario {

using task::SourceRef;
using KeyValues = std::vector<std::pair<std::string, std::string>>;  // in file order, later keys win

enum class Clock { kLockstep, kWallclock };
enum class RobotPath {
  kSim,  // the MuJoCo plant inside hrp2-rt (--hal=sim): lockstep or wall clock
  kShm,  // hrp2-sim in its own process, hrp2-rt --hal=shm (wall clock)
  kCan,  // hrp2-sim <-> hrp2-vdrives (30 CiA 402 drives) <-> CAN <-> hrp2-rt --hal=can (wall clock)
};
std::string_view toString(Clock c);
std::string_view toString(RobotPath p);

struct RobotSpec {
  std::string plant = "nominal";  // drivers/sim preset: nominal | realistic
  KeyValues sim;                  // more plant keys (drivers/sim), after the preset's
  RobotPath path = RobotPath::kSim;
  // The solver's model: "nominal" (the HAL's estimates), "identify" (identify
  // the plant first, the paper's way: hrp2-sysid flow), or a file hrp2-sysid
  // wrote (relative paths are relative to the scenario file).
  std::string model = "nominal";
  SourceRef where;
};

// A point of the target schedule: from task time t the target `name` is at p.
struct TargetPoint {
  double t = 0;
  std::string name;
  std::array<double, 3> p{};
};

// One entry of a scenario's target list: a point, or points on a circle in
// the y-z plane from its lowest-y point, counter-clockwise, every `step`
// seconds from `from` to `to` (negative: that many seconds before the
// run's end), one turn per `period` seconds.
struct TargetItem {
  bool circle = false;
  TargetPoint point;                   // a point; the circle's name
  double from = 0, to = 0, step = 0.1, period = 6, radius = 0;
  std::array<double, 3> centre{};
  SourceRef where;
};

struct Fault {
  enum class Kind {
    kKillSolver,      // SIGKILL hrp2-mpc once its task time reaches `at`
    kPauseSolver,     // SIGSTOP hrp2-mpc at `at` for `ms` of real time, then SIGCONT (wall clock)
    kLinkOutage,      // no policy reaches the robot for `ms` from runtime time `at` (hrp2-rt --link-outage)
    kPush,            // a force on the waist from plant time `at` for `duration_s` (the plant's push= key)
    kLinkImpairment,  // every policy: lost with loss_pct, else delayed delay_ms +- jitter_ms (hrp2-rt)
  };
  Kind kind = Kind::kKillSolver;
  double at_s = 0;
  double ms = 0;
  std::array<double, 3> force_n{};
  double duration_s = 0;
  double loss_pct = 0, delay_ms = 0, jitter_ms = 0;
  SourceRef where;
};
std::string_view toString(Fault::Kind k);

struct ScenarioSpec {
  std::string name;         // the RESULT lines' name=
  std::string file;         // the file it was read from (the last of an extends chain)
  std::string description;
  std::string task;         // path of the task file
  double duration_s = 8;    // robot (runtime clock) seconds
  std::string tracking = "feedback";  // feedback | feedforward | reference
  Clock clock = Clock::kLockstep;
  double lag_ms = 40;                 // lockstep: the policy lag tau (8 control cycles)
  std::optional<double> tau_ms;       // the solver's expected lag; default lag_ms (wall clock: estimated online from it)
  RobotSpec robot;
  KeyValues solver;                   // hrp2-mpc settings (scenario_flags.h: their flags)
  KeyValues runtime;                  // hrp2-rt settings
  // The target schedule: sent to the solver as --target T:NAME=x,y,z when
  // `send_targets`, and judged; with `targets_from_task` the task's own
  // phase targets (judged, never sent: the task moves them itself).
  std::vector<TargetItem> targets;
  bool send_targets = true;
  bool targets_from_task = false;
  std::vector<Fault> faults;
  judge::Criteria criteria;
  judge::EvalOptions eval;            // holds, moving segments, unreachable holds
  std::optional<judge::JointRange> switch_jumps;
  SourceRef where;
};

// Reads a scenario file (and the ones it extends). `path` may also be the
// name of a shipped scenario (offboard/task/scenarios/NAME.yaml).
Expected<ScenarioSpec> parseScenarioFile(const std::string& path);
// `source` names the text in messages; `base` is what the text extends
// (defaults when null); a relative `extends:` or task path in the text is
// relative to `source`'s directory.
Expected<ScenarioSpec> parseScenarioText(const std::string& yaml, const std::string& source,
                                         const ScenarioSpec* base = nullptr);
std::string shippedScenarioPath(const std::string& name);
// One fault in a scenario's form, as YAML text (e.g. a command line's
// "{push: {at: 3, force: [160, 0, 0], duration: 0.2}}"); `source` names it in errors.
Expected<Fault> parseFaultText(const std::string& yaml, const std::string& source);

// The schedule a run of `s` judges (and sends, with send_targets): the
// scenario's points and circles (circle points rounded to 0.1 mm and their
// times to 10 ms, the form the solver's --target takes them in), then, with
// targets_from_task, the targets of the task's phases at the phases' start
// times; sorted by time (stable). An Error when a phase before one with
// targets ends on a condition (its start time is not known in advance).
Expected<std::vector<TargetPoint>> targetSchedule(const ScenarioSpec& s);

}  // namespace hrp2::scenario
