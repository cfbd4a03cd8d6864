// drivers/dds/policy_codec.h — Policy <-> its wire form.
//
// Owns the conversions of the largest message. Sending: a view of a
// policy::Policy as the generated type whose sequences alias the Policy's
// arrays (no copy; Cyclone serializes straight from them). Receiving: a
// decoder from the serialized bytes straight into a preallocated
// policy::Policy, allocation-free within its reserved capacity, refusing with
// a reason: kWrongSchema (schema_version, read first, whatever the layout
// behind it), kMalformed (bad encoding header, truncated, unknown control
// kind), kWrongSize (dimensions or sequence lengths that disagree with each
// other, exceed the IDL bounds or the Policy's capacity). Numbers, times and
// limits are policy::validate's job. `out` is written only on success.
#pragma once

#include <cstddef>

#include "drivers/dds/wire_types.h"
#include "policy/policy.h"
#include "policy/validate.h"

namespace hrp2::dds {

// Fills `w` so that it describes `p`; valid while `p` is alive and unresized.
void policyWireView(const policy::Policy& p, wire::Policy& w) noexcept;

policy::Reject decodePolicy(const unsigned char* data, std::size_t size, policy::Policy& out) noexcept;

}  // namespace hrp2::dds
