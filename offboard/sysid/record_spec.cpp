// offboard/sysid/record_spec.cpp — registry, clock, backend, then record.h's loop.
#include "offboard/sysid/record_spec.h"

#include <cmath>

#include "drivers/sim/sim_backend.h"
#include "hal/model_backend.h"
#include "hal/registry.h"
#include "offboard/sysid/record.h"
#include "rt/core/clock.h"

namespace hrp2::sysid {

Expected<SysidLog> recordFromSpec(const std::string& hal_spec, bool wall, const std::vector<int>& joints,
                                  const ExcitationOptions& eo, double period_ms, double stand_s) {
  hal::Registry reg;
  hal::registerModelBackend(reg);
  sim::registerSimBackend(reg);
  rt::SimClock sim_clock;
  rt::WallClock wall_clock;
  rt::Clock& clock = wall ? static_cast<rt::Clock&>(wall_clock) : sim_clock;
  const auto period_ns = static_cast<std::int64_t>(std::llround(period_ms * 1e6));
  auto backend = reg.create(hal_spec, {&clock, period_ns});
  if (!backend) return backend.error();
  RecordOptions ro;
  ro.period_ns = period_ns;
  if (stand_s > 0) {  // standing still, with the ankle force/torque sensors
    ro.log_ft[0] = ro.log_ft[1] = true;
    return recordStanding(*backend.value(), clock, stand_s, ro);
  }
  auto exc = Excitation::create(joints, eo);
  if (!exc) return exc.error();
  return record(*backend.value(), clock, exc.value(), ro);
}

}  // namespace hrp2::sysid
