// offboard/sysid/record_spec.h — a recording from the backend a --hal spec names.
//
// Owns the step from a backend spec (`sim:scene=hanging,plant=realistic`,
// `model:...`) to a log: the registry of the built-in backends (the model
// backend and drivers/sim), the clock (simulated, lockstep, unless `wall`),
// and either the excitation of `joints` or, with stand_s > 0, standing still
// that long with the ankle force/torque sensors logged (record.h does the
// loop). Used by hrp2-sysid's record, check and flow.
#pragma once

#include <string>
#include <vector>

#include "offboard/sysid/excitation.h"
#include "offboard/sysid/sysid_log.h"

namespace hrp2::sysid {

Expected<SysidLog> recordFromSpec(const std::string& hal_spec, bool wall, const std::vector<int>& joints,
                                  const ExcitationOptions& eo, double period_ms, double stand_s = 0);

}  // namespace hrp2::sysid
