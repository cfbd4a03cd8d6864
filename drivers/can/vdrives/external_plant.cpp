// drivers/can/vdrives/external_plant.cpp — virtual drives on a simulated robot.
#include "drivers/can/vdrives/external_plant.h"

#include <cstdio>

#include "drivers/simlink/shm_backend.h"
#include "rt/core/index.h"

namespace hrp2::can::vdrive {

namespace {
constexpr std::uint16_t kEmcySensorFault = 0x7300;
}

Expected<std::unique_ptr<ExternalPlant>> ExternalPlant::create(std::unique_ptr<hal::Backend> backend) {
  if (backend == nullptr || backend->state() != hal::Lifecycle::kInactive) {
    return makeError("vdrives: the plant's backend must be configured and inactive");
  }
  if (Status st = backend->activate(); !st) return st.error();
  auto p = std::unique_ptr<ExternalPlant>(new ExternalPlant(std::move(backend)));
  // The first frame: where the robot is before any drive talks.
  if (p->backend_->read(p->frame_) != hal::IoStatus::kOk) {
    return makeError(std::string("vdrives: the plant faulted at start: ") + p->backend_->fault().detail);
  }
  return p;
}

Expected<std::unique_ptr<ExternalPlant>> ExternalPlant::fromSpec(std::string_view spec, rt::Clock& clock) {
  const auto args = simlink::shmSpecArgs(spec);
  if (!args) return makeError("--plant '" + std::string(spec) + "': want model or shm[:name=/hrp2-sim,wait_s=..,stale_ms=..]");
  auto b = simlink::makeShmBackend(*args, hal::BackendContext{&clock, 1'000'000});
  if (!b) return b.error();
  if (Status st = b.value()->configure(); !st) return st.error();
  return create(std::move(b.value()));
}

void ExternalPlant::attach(const std::vector<VirtualBus*>& buses) {
  buses_ = buses;
  for (VirtualBus* b : buses_) {
    for (VirtualDrive& d : b->drives()) {
      d.setExternalJoint(true);
      d.setMeasured(rt::at(frame_.joints.counts, d.joint()), 0);
      // Where the plant's servo holds the joint (it sits below, under load);
      // a plant that does not say keeps the drive's power-on position.
      if (frame_.joints.has_target) d.holdAt(hal::radToCounts(d.joint(), rt::at(frame_.joints.target, d.joint())));
    }
  }
}

void ExternalPlant::sense() noexcept {
  if (faulted_) return;
  if (backend_->read(frame_) != hal::IoStatus::kOk) {
    faultAllDrives();
    return;
  }
  ++frames_;
  for (VirtualBus* b : buses_) {
    for (VirtualDrive& d : b->drives()) {
      const int j = d.joint();
      d.setMeasured(rt::at(frame_.joints.counts, j), hal::radToCounts(j, rt::at(frame_.joints.qd, j)));  // rad/s -> counts/s
    }
  }
}

void ExternalPlant::command() noexcept {
  if (faulted_) return;
  for (VirtualBus* b : buses_) {
    for (const VirtualDrive& d : b->drives()) {
      const int j = d.joint();
      rt::at(cmd_.q, j) = hal::countsToRad(j, d.commandedCounts());
      rt::at(cmd_.qd, j) = 0.0;
    }
  }
  if (backend_->write(cmd_) != hal::IoStatus::kOk) faultAllDrives();
}

// The plant is gone or fell: every drive reports a sensor fault (once).
void ExternalPlant::faultAllDrives() noexcept {
  faulted_ = true;
  std::fprintf(stderr, "hrp2-vdrives: the plant faulted (%s: %s); every drive goes to Fault with EMCY 0x%04x\n",
               std::string(hal::toString(backend_->fault().cause)).c_str(), backend_->fault().detail,
               kEmcySensorFault);
  for (VirtualBus* b : buses_) {
    for (const VirtualDrive& d : b->drives()) b->inject(d.joint(), InjectedFault::kEmergency, kEmcySensorFault);
  }
}

}  // namespace hrp2::can::vdrive
