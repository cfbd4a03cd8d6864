// offboard/model/mujoco_errors.cpp — the handlers behind mujoco_errors.h.
#include "offboard/model/mujoco_errors.h"

#include <atomic>
#include <csetjmp>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <mutex>

#include <mujoco/mujoco.h>

namespace hrp2::model {
namespace {

constexpr std::size_t kMsg = 512;

struct Guard {
  std::jmp_buf jump;
  char message[kMsg];
};

thread_local Guard* t_guard = nullptr;
thread_local char t_warning[kMsg] = {};
std::atomic<std::uint64_t> g_warnings{0};

void copyMessage(char* dst, std::size_t n, const char* msg) noexcept {
  if (n == 0) return;
  std::strncpy(dst, msg != nullptr ? msg : "", n - 1);
  dst[n - 1] = '\0';
}

extern "C" void onMuJoCoError(const char* msg) {
  if (Guard* g = t_guard; g != nullptr) {
    copyMessage(g->message, sizeof g->message, msg);
    t_guard = nullptr;
    std::longjmp(g->jump, 1);
  }
  std::fprintf(stderr, "MuJoCo error outside a guarded call (a bug): %s\n", msg != nullptr ? msg : "");
  std::abort();
}

extern "C" void onMuJoCoWarning(const char* msg) {
  g_warnings.fetch_add(1, std::memory_order_relaxed);
  copyMessage(t_warning, sizeof t_warning, msg);
}

}  // namespace

void installMuJoCoHandlers() noexcept {
  static std::once_flag once;
  std::call_once(once, [] {
    mju_user_error = onMuJoCoError;
    mju_user_warning = onMuJoCoWarning;
  });
}

bool guarded(void (*fn)(void*), void* arg, char* err, std::size_t n) noexcept {
  installMuJoCoHandlers();
  Guard g;
  g.message[0] = '\0';
  Guard* const outer = t_guard;
  if (setjmp(g.jump) == 0) {
    t_guard = &g;
    fn(arg);
    t_guard = outer;
    return true;
  }
  t_guard = outer;
  if (err != nullptr) copyMessage(err, n, g.message);
  return false;
}

std::uint64_t warningCount() noexcept { return g_warnings.load(std::memory_order_relaxed); }
const char* lastWarningOnThisThread() noexcept { return t_warning; }

}  // namespace hrp2::model
