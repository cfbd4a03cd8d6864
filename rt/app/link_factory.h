// rt/app/link_factory.h — what hrp2-rt links to, chosen at build time.
//
// Owns the table of HAL backends and link-backed policy sources / state
// sinks this build of hrp2-rt has: the built-in `model` backend always; the
// MuJoCo `sim` backend when the offboard half is built; the SocketCAN `can`
// backend when HRP2_WITH_CAN; DDS sources and sinks when HRP2_WITH_DDS.
#pragma once

#include <memory>
#include <string>
#include <string_view>

#include "hal/registry.h"
#include "policy/link.h"
#include "rt/clock.h"
#include "rt/error.h"

namespace hrp2::rt {

void registerBuiltinBackends(hal::Registry& registry);

bool isLinkSpec(std::string_view policy_spec);
std::string linkSourceHelp();
std::string linkSinkHelp();
Expected<std::unique_ptr<policy::PolicySource>> makeLinkPolicySource(std::string_view spec, Clock& clock);
Expected<std::unique_ptr<policy::StateSink>> makeLinkStateSink(std::string_view spec);

}  // namespace hrp2::rt
