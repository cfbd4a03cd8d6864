// rt/app/status_line.h — the text hrp2-rt prints about its runtime.
//
// Owns formatting of the once-a-second status line and the exit summary
// from a RobotStatus. Called from hrp2-rt's main thread, never the RT one.
#pragma once

#include <string>

#include "policy/validate.h"
#include "rt/robot/robot.h"

namespace hrp2::rt {

std::string statusLine(const RobotStatus& s, const policy::RejectCounters* rejects);
std::string rejectsText(const policy::RejectCounters* rejects);  // "none" or "stale=2 non-finite=1"
// The human summary, then the machine-readable "RTSUMMARY key=value ..." line
// (rt/robot/robot_summary.h: both from one list of fields).
std::string exitSummary(const RobotStatus& s, const policy::RejectCounters* rejects, double rate_hz,
                        double seconds);

}  // namespace hrp2::rt
