// offboard/model/mujoco_errors.h — MuJoCo's errors and warnings as values.
//
// Owns the process-wide MuJoCo handlers (mju_user_error, mju_user_warning).
// MuJoCo's default error handler prints and exits; ours never exits on a
// guarded call: guarded() runs a function, and when MuJoCo reports an error
// inside it (stack overflow, bad allocation, an engine assertion) it leaves
// the function at once (longjmp out of MuJoCo's C engine) and returns the
// message. The mjData involved is then in an unknown state: callers must
// discard or reset it. Warnings are counted and the last one kept in a
// fixed buffer (no allocation, no printing: warnings also happen on the
// simulated robot's RT path). An error outside any guard is a programming
// error: it is printed once and the process aborts.
//
// Only offboard/model and the code built on it install these; nothing else
// may set mju_user_error / mju_user_warning.
#pragma once

#include <cstddef>
#include <cstdint>

namespace hrp2::model {

// Idempotent, thread-safe.
void installMuJoCoHandlers() noexcept;

// Runs fn(arg) guarded. Returns true on success; on a MuJoCo error, false
// with the message copied into err (NUL-terminated, truncated to n).
// Allocation-free. fn must be plain C-like code (no objects with
// destructors live across the MuJoCo call).
bool guarded(void (*fn)(void*), void* arg, char* err, std::size_t n) noexcept;

// Number of MuJoCo warnings since start, and the text of the latest one
// reported on this thread (empty if none).
std::uint64_t warningCount() noexcept;
const char* lastWarningOnThisThread() noexcept;

}  // namespace hrp2::model
