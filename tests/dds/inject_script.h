// tests/dds/inject_script.h — the messages the injector publishes, in order,
// and what the robot must make of each: a good policy, then replayed,
// malformed, oversized, wrong-size, wrong-version, non-finite and stale ones
// (each refused with its reason while the good one stays active), then a
// newer good one that replaces it. Each step's bytes are built when it is
// sent (`t0_ns`: when the script started), so knot times are in the future.
#pragma once

#include <cmath>
#include <functional>
#include <vector>

#include "policy/validate.h"
#include "tests/dds/cdr_writer.h"
#include "tests/policy/policy_fixtures.h"

namespace hrp2::dds::testing {

struct InjectStep {
  const char* name;
  std::function<std::vector<unsigned char>(std::int64_t t0_ns, std::int64_t now_ns)> bytes;
  policy::Reject expect;           // kNone: accepted
  std::uint64_t active_after;      // the active policy's seq once handled
  std::int64_t not_before_ns = 0;  // send no earlier than t0 + this
};

// The receiver's limits in the test (policy::validate's defaults: 1 s max age).
inline constexpr std::int64_t kInjectMaxAgeNs = 1'000'000'000;

inline std::vector<InjectStep> injectScript() {
  using policy::Reject;
  using policy::testing::makeWavePolicy;
  std::vector<InjectStep> s;
  s.push_back({"good", [](std::int64_t t0, std::int64_t) { return encodePolicy(makeWavePolicy(t0, 10, 1)); },
               Reject::kNone, 10});
  s.push_back({"replayed-older", [](std::int64_t t0, std::int64_t) { return encodePolicy(makeWavePolicy(t0 - 1000, 9, 1)); },
               Reject::kOutOfOrder, 10});
  s.push_back({"truncated",
               [](std::int64_t, std::int64_t now) {
                 auto b = encodePolicy(makeWavePolicy(now, 11));
                 b.resize(b.size() / 2);
                 return b;
               },
               Reject::kMalformed, 10});
  s.push_back({"bad-encapsulation",
               [](std::int64_t, std::int64_t now) {
                 auto b = encodePolicy(makeWavePolicy(now, 12));
                 b[1] = 0x0b;  // PL_CDR2_LE: not how a final type is sent
                 return b;
               },
               Reject::kMalformed, 10});
  s.push_back({"oversized-K",
               [](std::int64_t, std::int64_t now) {
                 return encodePolicy(makeWavePolicy(now, 13), false, true, PolicyFaults{.k_len_override = 64 * 30 * 72 + 1000});
               },
               Reject::kWrongSize, 10});
  s.push_back({"wrong-size-nu",
               [](std::int64_t, std::int64_t now) {
                 return encodePolicy(makeWavePolicy(now, 14), false, true, PolicyFaults{.nu_delta = -1});
               },
               Reject::kWrongSize, 10});
  s.push_back({"wrong-version",
               [](std::int64_t, std::int64_t now) {
                 return encodePolicy(makeWavePolicy(now, 15), false, true, PolicyFaults{.schema_version = 2});
               },
               Reject::kWrongSchema, 10});
  s.push_back({"non-finite",
               [](std::int64_t, std::int64_t now) {
                 policy::Policy p = makeWavePolicy(now, 16);
                 p.u[3] = std::nan("");
                 return encodePolicy(p);
               },
               Reject::kNonFinite, 10});
  // Newer than the active one, but computed from a measurement older than
  // the receiver's max age: sent once t0 is that old.
  s.push_back({"stale",
               [](std::int64_t t0, std::int64_t now) {
                 policy::Policy p = makeWavePolicy(now, 17);
                 p.t_measured_ns = t0;
                 return encodePolicy(p);
               },
               Reject::kStale, 10, kInjectMaxAgeNs + 200'000'000});
  s.push_back({"newer-good", [](std::int64_t, std::int64_t now) { return encodePolicy(makeWavePolicy(now, 20, 2)); },
               Reject::kNone, 20});
  return s;
}

}  // namespace hrp2::dds::testing
