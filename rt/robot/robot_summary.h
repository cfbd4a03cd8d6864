// rt/robot/robot_summary.h — the robot's end-of-run numbers, said once.
//
// Owns the list of (key, value) a robot's run ends with: the keys of
// hrp2-rt's RTSUMMARY line (README "Binaries and their flags"; the in-process
// robot puts the same ones, prefixed robot_, in hrp2-mpc's MPCSUMMARY), and
// the human summary written from that same list, so the prose and the line
// cannot disagree. Keys keep their names and meanings once published
// (tests/jitter, tests/hil and the launcher read them). Non-RT.
#pragma once

#include <string>

#include "policy/validate.h"
#include "rt/core/summary_line.h"
#include "rt/robot/robot.h"

namespace hrp2::rt {

// `rate_hz` and `seconds`: the loop's rate and the clock time the run lasted.
SummaryFields robotSummary(const RobotStatus& s, const policy::RejectCounters* rejects, double rate_hz,
                           double seconds);

// The multi-line human summary ("hrp2-rt summary: ..."), from the fields of
// robotSummary(); the HAL fault's detail (prose, not a field) from `s`.
std::string humanSummary(const SummaryFields& f, const RobotStatus& s);

// "none" or "stale=2 non-finite=1": the refusals by reason, from the fields.
std::string rejectsText(const SummaryFields& f);

// "rejected_" + the reason's name with '-' written '_' (rejected_non_finite).
std::string rejectKey(policy::Reject r);

}  // namespace hrp2::rt
