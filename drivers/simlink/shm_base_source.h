// drivers/simlink/shm_base_source.h — `--base=shm[:ARGS]`: the simulated
// robot's IMU (and ground-truth base pose) for a runtime whose joints come
// from elsewhere.
//
// Owns the base-reader end of hrp2-sim's region (one reader at a time,
// claimed apart from the runtime end, which hrp2-vdrives holds when the
// joints go over CAN): each read takes the plant's newest base slot. On the
// robot the same seam would be the chest IMU's driver and a base estimator.
// Keys: name=/hrp2-sim, wait_s=10, stale_ms=250 (the last is WithBaseSource's).
#pragma once

#include <memory>
#include <optional>
#include <string>
#include <string_view>

#include "drivers/simlink/shared_region.h"
#include "hal/base_source.h"

namespace hrp2::simlink {

class ShmBaseSource final : public hal::BaseSource {
 public:
  ShmBaseSource(std::string name, double wait_s) : name_(std::move(name)), wait_s_(wait_s) {}
  std::string_view name() const noexcept override { return "shm"; }
  Status open() override;
  bool read(hal::BaseState& out, std::int64_t& stamp_ns) noexcept override;

 private:
  std::string name_;
  double wait_s_;
  std::optional<SharedRegion> region_;
};

// `--base=SPEC` for hrp2-rt: "none" gives nullptr; "shm[:name=..,wait_s=..,stale_ms=..]"
// wraps `joints` in a hal::WithBaseSource. Anything else is an error naming the choices.
Expected<std::unique_ptr<hal::Backend>> withBaseSource(std::string_view spec, std::unique_ptr<hal::Backend> joints,
                                                        rt::Clock& clock);
std::string baseSourceHelp();

}  // namespace hrp2::simlink
