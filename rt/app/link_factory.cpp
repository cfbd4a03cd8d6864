// rt/app/link_factory.cpp — the backends and links compiled into hrp2-rt.
#include "rt/app/link_factory.h"

#include "hal/model_backend.h"

namespace hrp2::rt {

void registerBuiltinBackends(hal::Registry& registry) { hal::registerModelBackend(registry); }

bool isLinkSpec(std::string_view) { return false; }
std::string linkSourceHelp() { return ""; }
std::string linkSinkHelp() { return ""; }

Expected<std::unique_ptr<policy::PolicySource>> makeLinkPolicySource(std::string_view spec, Clock&) {
  return makeError("no link transport in this build for '" + std::string(spec) + "'");
}
Expected<std::unique_ptr<policy::StateSink>> makeLinkStateSink(std::string_view spec) {
  return makeError("unknown state sink '" + std::string(spec) + "' (this build has: none)");
}

}  // namespace hrp2::rt
