// hal/model_backend.h — the built-in `model` backend: no hardware, no MuJoCo.
//
// Owns a first-order servo model per joint, dq/dt = (u - q) / tau with the
// joint's velocity limit, integrated on the runtime clock (wall or
// simulated) whenever the runtime reads, and encoders quantized to the
// description's counts. It has no base: the base slot is reported absent, so
// the runtime takes base state from the policy. It lets hrp2-rt, the jitter
// checks and the cross-compiled tests run anywhere.
//
// ARGS: tau=SECONDS (default 0.02), noise=COUNTS (uniform encoder noise,
// default 0), start=half-sitting|zero (default half-sitting).
#pragma once

#include <memory>
#include <string_view>

#include "hal/registry.h"

namespace hrp2::hal {

Expected<std::unique_ptr<Backend>> makeModelBackend(std::string_view args, const BackendContext& ctx);
void registerModelBackend(Registry& registry);

}  // namespace hrp2::hal
