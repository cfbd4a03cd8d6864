// offboard/solver/mujoco_support.h — owning MuJoCo handles and its errors.
//
// Owns the project's use of MuJoCo's global state from the solver side:
// RAII handles for mjModel/mjData, serialised model loading (mj_loadXML
// keeps global parser state), and error/warning handlers that record
// instead of exiting. MuJoCo's default error handler calls exit(); the
// handler installed here records the message and throws MujocoError, which
// unwinds through libmujoco (built with unwind tables on Debian) to the
// nearest guard (guarded(), the solver's entry points), where it becomes an
// Error value. Warnings are counted and the last one kept; they never print.
#pragma once

#include <cstdint>
#include <cstdio>
#include <exception>
#include <memory>
#include <string>

#include <mujoco/mujoco.h>

#include "rt/error.h"

namespace hrp2::mj {

struct ModelDeleter {
  void operator()(mjModel* m) const noexcept { mj_deleteModel(m); }
};
struct DataDeleter {
  void operator()(mjData* d) const noexcept { mj_deleteData(d); }
};
using ModelPtr = std::unique_ptr<mjModel, ModelDeleter>;
using DataPtr = std::unique_ptr<mjData, DataDeleter>;

// What the error handler throws. what() is MuJoCo's message.
class MujocoError final : public std::exception {
 public:
  explicit MujocoError(const char* msg);
  const char* what() const noexcept override { return msg_; }

 private:
  char msg_[512];
};

// Installs the recording handlers (idempotent, thread-safe). Every entry
// point below calls it; call it yourself before using MuJoCo directly.
void installHandlers();

// Loads an MJCF/URDF file; the message names the file and MuJoCo's reason.
Expected<ModelPtr> loadModel(const std::string& path);
// Same, from an XML string (written to a temporary file: 2.2.2 has no VFS
// loader for strings that resolves relative includes).
Expected<ModelPtr> loadModelFromString(const std::string& xml);
Expected<DataPtr> makeData(const mjModel* m);

// Warnings raised through mju_warning since start (all threads).
std::uint64_t warningCount() noexcept;
std::string lastWarning();

// A MuJoCo error message, fixed size (no allocation on the error path).
struct ErrorText {
  char text[512] = {0};
  bool set() const noexcept { return text[0] != 0; }
};

// Runs fn() (which must keep no objects with non-trivial destructors
// alive across MuJoCo calls: a guard may leave it by longjmp); returns
// false with MuJoCo's message in err on an engine error. Allocation-free.
template <class F>
bool guardedCall(F& fn, ErrorText& err) noexcept {
  try {
    fn();
    return true;
  } catch (const MujocoError& e) {
    std::snprintf(err.text, sizeof(err.text), "%s", e.what());
    return false;
  }
}

// Runs fn(); a MuJoCo error inside becomes an Error naming `what`.
template <class F>
Status guarded(const char* what, F&& fn) {
  ErrorText err;
  if (guardedCall(fn, err)) return Status::Ok();
  return makeError(std::string(what) + ": MuJoCo error: " + err.text);
}

}  // namespace hrp2::mj
