// rt/core/alloc_sanitizer_hooks.cpp — counting heap use under a sanitizer.
//
// ThreadSanitizer and AddressSanitizer interpose the malloc family and
// operator new/delete themselves, so alloc_interposer.cpp cannot be linked
// beside them. Their allocator calls the hooks installed with
// __sanitizer_install_malloc_and_free_hooks on every allocation and free
// instead (operator new included), so the same alloc_guard counts hold in a
// sanitizer build: this object takes the interposer's place in
// hrp2_alloc_interposer there, and interposed() is true once the hooks are in.
#include <cstddef>

#include "rt/core/alloc_guard.h"

// The sanitizers' runtime (GCC ships no header for it; the declaration is
// <sanitizer/allocator_interface.h>'s): the number of hooks installed, 0 on failure.
extern "C" int __sanitizer_install_malloc_and_free_hooks(void (*malloc_hook)(const volatile void*, std::size_t),
                                                         void (*free_hook)(const volatile void*));

namespace ag = hrp2::rt::alloc_guard;

namespace {

void onMalloc(const volatile void*, std::size_t) { ag::noteAllocation(); }
void onFree(const volatile void* p) {
  if (p != nullptr) ag::noteFree();
}

// Before main and any thread the tests start (the hooks are not thread-safe to install).
struct InstallHooks {
  InstallHooks() {
    if (__sanitizer_install_malloc_and_free_hooks(onMalloc, onFree) != 0) ag::markInterposed();
  }
} g_install;

}  // namespace
