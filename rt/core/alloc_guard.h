// rt/core/alloc_guard.h — counting heap use on the RT thread.
//
// Owns the "RT section" flag and the allocation counters. A thread marks the
// code that must not allocate with RtSection (the RT loop wraps every tick
// in one). When the interposer (rt/core/alloc_interposer.cpp, the object library
// hrp2_alloc_interposer) is linked into a binary, every malloc, calloc,
// realloc, aligned allocation, free and operator new/delete made inside an
// RT section is counted; tests and hrp2-rt assert the counts stay zero.
// Under ThreadSanitizer or AddressSanitizer the sanitizer's malloc/free
// hooks count the same calls instead (rt/core/alloc_sanitizer_hooks.cpp).
// Without either the counters stay zero and interposed() is false, so a
// check can tell "no allocations" from "not measured".
#pragma once

#include <cstdint>

namespace hrp2::rt::alloc_guard {

struct Counts {
  std::uint64_t allocations = 0;  // malloc/calloc/realloc/memalign/new in RT sections
  std::uint64_t frees = 0;        // free/delete in RT sections
};

void enterRtSection() noexcept;
void leaveRtSection() noexcept;
bool inRtSection() noexcept;
Counts counts() noexcept;
bool interposed() noexcept;

// Called by the interposer; not for other code.
void noteAllocation() noexcept;
void noteFree() noexcept;
void markInterposed() noexcept;

class RtSection {
 public:
  RtSection() noexcept { enterRtSection(); }
  ~RtSection() { leaveRtSection(); }
  RtSection(const RtSection&) = delete;
  RtSection& operator=(const RtSection&) = delete;
};

}  // namespace hrp2::rt::alloc_guard
