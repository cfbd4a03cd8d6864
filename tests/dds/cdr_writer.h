// tests/dds/cdr_writer.h — an independent CDR encoder for the tests.
//
// Writes XCDR1 or XCDR2, either byte order, field by field, so tests can
// build exactly the bytes a conforming (or a hostile) peer would send, and
// check them against what Cyclone's generated serializer produces. The
// policy encoder takes "faults" that bend one field at a time.
#pragma once

#include <bit>
#include <cstdint>
#include <cstring>
#include <vector>

#include "policy/messages.h"
#include "policy/policy.h"

namespace hrp2::dds::testing {

class CdrWriter {
 public:
  CdrWriter(bool xcdr2, bool little) : xcdr2_(xcdr2), swap_(little != (std::endian::native == std::endian::little)) {
    const unsigned id = (xcdr2 ? 0x0006u : 0x0000u) | (little ? 1u : 0u);
    buf_ = {0, static_cast<unsigned char>(id), 0, 0};
  }
  void align(std::size_t a) {
    if (xcdr2_ && a > 4) a = 4;
    while ((buf_.size() - 4) % a != 0) buf_.push_back(0);
  }
  void u8(std::uint8_t x) { buf_.push_back(x); }
  void u32(std::uint32_t x) { put(&x, 4); }
  void i32(std::int32_t x) { put(&x, 4); }
  void u64(std::uint64_t x) { put(&x, 8); }
  void i64(std::int64_t x) { put(&x, 8); }
  void f64(double x) { put(&x, 8); }
  template <class T>
  void array(const T* p, std::size_t n) {
    for (std::size_t i = 0; i < n; ++i) put(&p[i], sizeof(T));
  }
  template <class T>
  void seq(const T* p, std::size_t n, std::uint32_t claimed_len) {
    u32(claimed_len);
    if (n > 0) array(p, n);
  }
  void bytes(const void* p, std::size_t n) {
    const auto* b = static_cast<const unsigned char*>(p);
    buf_.insert(buf_.end(), b, b + n);
  }
  std::vector<unsigned char>& buffer() { return buf_; }

 private:
  void put(const void* p, std::size_t n) {
    align(n);
    unsigned char tmp[8];
    std::memcpy(tmp, p, n);
    if (swap_) {
      for (std::size_t i = 0; i < n / 2; ++i) std::swap(tmp[i], tmp[n - 1 - i]);
    }
    buf_.insert(buf_.end(), tmp, tmp + n);
  }
  bool xcdr2_;
  bool swap_;
  std::vector<unsigned char> buf_;
};

struct PolicyFaults {
  std::uint32_t schema_version = policy::kSchemaVersion;
  int nq = policy::kNq;
  int nu_delta = 0;                  // declared nu off by this
  int n_knots_override = -1;         // declared n_knots, if >= 0
  std::int64_t k_len_override = -1;  // claimed K length, if >= 0 (body as claimed, up to k_body_cap)
  std::size_t k_body_cap = SIZE_MAX;
  std::uint8_t kind = 0xff;          // 0xff: the policy's own
};

inline std::vector<unsigned char> encodePolicy(const policy::Policy& p, bool xcdr2 = false, bool little = true,
                                               const PolicyFaults& f = {}) {
  CdrWriter w(xcdr2, little);
  w.u32(f.schema_version);
  w.u64(p.seq);
  w.i64(p.t_measured_ns);
  w.i64(p.t_apply_ns);
  w.i64(p.n_knots >= 2 ? p.knot_ns[1] - p.knot_ns[0] : 0);
  w.u8(f.kind == 0xff ? static_cast<std::uint8_t>(p.kind) : f.kind);
  w.i32(f.nq);
  w.i32(p.nv);
  w.i32(p.nu + f.nu_delta);
  w.i32(f.n_knots_override >= 0 ? f.n_knots_override : p.n_knots);
  w.seq(p.actuated.data(), p.actuated.size(), static_cast<std::uint32_t>(p.actuated.size()));
  w.seq(p.knot_ns.data(), p.knot_ns.size(), static_cast<std::uint32_t>(p.knot_ns.size()));
  w.seq(p.q.data(), p.q.size(), static_cast<std::uint32_t>(p.q.size()));
  w.seq(p.v.data(), p.v.size(), static_cast<std::uint32_t>(p.v.size()));
  w.seq(p.u.data(), p.u.size(), static_cast<std::uint32_t>(p.u.size()));
  if (f.k_len_override >= 0) {
    const auto claimed = static_cast<std::uint32_t>(f.k_len_override);
    std::vector<double> body(std::min<std::size_t>(claimed, f.k_body_cap), 0.5);
    w.seq(body.data(), body.size(), claimed);
  } else {
    w.seq(p.K.data(), p.K.size(), static_cast<std::uint32_t>(p.K.size()));
  }
  w.f64(p.stats.cost);
  w.f64(p.stats.solve_ms);
  w.f64(p.stats.derivatives_ms);
  w.f64(p.stats.backward_ms);
  w.f64(p.stats.linesearch_ms);
  w.i32(p.stats.iterations);
  w.f64(p.stats.regularization);
  return std::move(w.buffer());
}

inline std::vector<unsigned char> encodeState(const policy::RobotStateMsg& s, std::uint32_t schema = policy::kSchemaVersion,
                                              std::uint8_t mode_override = 0xff) {
  CdrWriter w(false, true);
  w.u32(schema);
  w.u64(s.seq);
  w.i64(s.stamp_ns);
  w.array(s.q.data(), s.q.size());
  w.array(s.v.data(), s.v.size());
  w.u8(s.base_measured ? 1 : 0);
  w.u8(mode_override == 0xff ? static_cast<std::uint8_t>(s.mode) : mode_override);
  w.u64(s.active_policy_seq);
  w.i64(s.active_policy_measured_ns);
  w.u64(s.policies_rejected);
  return std::move(w.buffer());
}

}  // namespace hrp2::dds::testing
