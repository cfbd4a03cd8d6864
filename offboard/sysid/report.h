// offboard/sysid/report.h — what hrp2-sysid says about a fit, as text.
//
// Owns the wording of the identification's reports, shared by the
// subcommands and the flow (flow.h), which writes them to files: the
// per-joint table of an identification (gains, standard errors, friction,
// and against a truth when one is known), the provenance comment a gains
// file carries, and the mass fit's lines. Pure formatting: no I/O.
#pragma once

#include <string>

#include "offboard/model/servo_gains.h"
#include "offboard/sysid/identify.h"
#include "offboard/sysid/mass.h"

namespace hrp2::sysid {

// The table (one row per fit), the refits and the latency line. With a
// truth, its columns and *max_err_pct (the worst gain error, %).
std::string fitTable(const IdentifyResult& r, const model::ServoGains* truth, double* max_err_pct);

// The comment a gains file carries: `what` (where it came from), the
// latency, each joint's standard errors and friction.
std::string provenance(const std::string& what, const IdentifyResult& r);

// The mass fit, as the comment of its model file (two lines: the masses,
// the centre of pressure against the model's CoM).
std::string massComment(const MassFit& fit, const std::string& log_path);
// That comment, then the mass scale line.
std::string massReport(const MassFit& fit, const std::string& log_path);
// RESULT sysid-mass ...
std::string massResult(const MassFit& fit);

}  // namespace hrp2::sysid
