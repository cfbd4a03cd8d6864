// rt/core/alloc_interposer.cpp — malloc family and operator new/delete, counted.
//
// Linked (as an object library, so the linker cannot drop it) into test
// binaries and hrp2-rt. Each entry point notes the call with alloc_guard and
// forwards to glibc's own implementation (__libc_*). Not used with
// ThreadSanitizer or AddressSanitizer, which interpose these themselves
// (their allocator's hooks count there: alloc_sanitizer_hooks.cpp).
#include <cerrno>
#include <cstddef>
#include <cstring>
#include <new>

#include "rt/core/alloc_guard.h"

extern "C" {
void* __libc_malloc(std::size_t);
void* __libc_calloc(std::size_t, std::size_t);
void* __libc_realloc(void*, std::size_t);
void* __libc_memalign(std::size_t, std::size_t);
void __libc_free(void*);
}

namespace ag = hrp2::rt::alloc_guard;

namespace {
struct MarkInterposed {
  MarkInterposed() { ag::markInterposed(); }
} g_mark;
}  // namespace

extern "C" {
void* malloc(std::size_t n) {
  ag::noteAllocation();
  return __libc_malloc(n);
}
void* calloc(std::size_t n, std::size_t size) {
  ag::noteAllocation();
  return __libc_calloc(n, size);
}
void* realloc(void* p, std::size_t n) {
  ag::noteAllocation();
  return __libc_realloc(p, n);
}
void free(void* p) {
  if (p != nullptr) ag::noteFree();
  __libc_free(p);
}
void* memalign(std::size_t align, std::size_t n) {
  ag::noteAllocation();
  return __libc_memalign(align, n);
}
void* aligned_alloc(std::size_t align, std::size_t n) {
  ag::noteAllocation();
  return __libc_memalign(align, n);
}
int posix_memalign(void** out, std::size_t align, std::size_t n) {
  ag::noteAllocation();
  void* p = __libc_memalign(align, n);
  if (p == nullptr) return ENOMEM;
  *out = p;
  return 0;
}
}

// operator new/delete: forward to the counted malloc/free above.
namespace {
void* newImpl(std::size_t n) {
  void* p = malloc(n == 0 ? 1 : n);
  if (p == nullptr) throw std::bad_alloc();
  return p;
}
void* newAligned(std::size_t n, std::align_val_t a) {
  void* p = nullptr;
  if (posix_memalign(&p, static_cast<std::size_t>(a), n == 0 ? 1 : n) != 0) throw std::bad_alloc();
  return p;
}
}  // namespace

void* operator new(std::size_t n) { return newImpl(n); }
void* operator new[](std::size_t n) { return newImpl(n); }
void* operator new(std::size_t n, const std::nothrow_t&) noexcept { return malloc(n == 0 ? 1 : n); }
void* operator new[](std::size_t n, const std::nothrow_t&) noexcept { return malloc(n == 0 ? 1 : n); }
void* operator new(std::size_t n, std::align_val_t a) { return newAligned(n, a); }
void* operator new[](std::size_t n, std::align_val_t a) { return newAligned(n, a); }
void operator delete(void* p) noexcept { free(p); }
void operator delete[](void* p) noexcept { free(p); }
void operator delete(void* p, std::size_t) noexcept { free(p); }
void operator delete[](void* p, std::size_t) noexcept { free(p); }
void operator delete(void* p, std::align_val_t) noexcept { free(p); }
void operator delete[](void* p, std::align_val_t) noexcept { free(p); }
void operator delete(void* p, std::size_t, std::align_val_t) noexcept { free(p); }
void operator delete[](void* p, std::size_t, std::align_val_t) noexcept { free(p); }
