// offboard/solver/mujoco_support.cpp — handles, loading, error recording.
#include "offboard/solver/mujoco_support.h"

#include <unistd.h>

#include <atomic>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <mutex>

namespace hrp2::mj {
namespace {

std::mutex g_load_mutex;     // mj_loadXML is not reentrant
std::mutex g_warning_mutex;  // guards g_last_warning
std::string g_last_warning;
std::atomic<std::uint64_t> g_warnings{0};

void onError(const char* msg) { throw MujocoError(msg); }

void onWarning(const char* msg) {
  g_warnings.fetch_add(1, std::memory_order_relaxed);
  std::lock_guard lock(g_warning_mutex);
  g_last_warning.assign(msg);
}

}  // namespace

MujocoError::MujocoError(const char* msg) {
  std::snprintf(msg_, sizeof(msg_), "%s", msg != nullptr ? msg : "(no message)");
}

void installHandlers() {
  static std::once_flag once;
  std::call_once(once, [] {
    mju_user_error = onError;
    mju_user_warning = onWarning;
  });
}

std::uint64_t warningCount() noexcept { return g_warnings.load(std::memory_order_relaxed); }

std::string lastWarning() {
  std::lock_guard lock(g_warning_mutex);
  return g_last_warning;
}

Expected<ModelPtr> loadModel(const std::string& path) {
  installHandlers();
  char err[1024] = {0};
  mjModel* m = nullptr;
  try {
    std::lock_guard lock(g_load_mutex);
    m = mj_loadXML(path.c_str(), nullptr, err, sizeof(err));
  } catch (const MujocoError& e) {
    return makeError("model " + path + ": MuJoCo error: " + e.what());
  }
  if (m == nullptr) return makeError("model " + path + ": " + (err[0] != 0 ? err : "cannot load"));
  return ModelPtr(m);
}

Expected<ModelPtr> loadModelFromString(const std::string& xml) {
  char name[] = "/tmp/hrp2_model_XXXXXX.xml";
  const int fd = mkstemps(name, 4);
  if (fd < 0) return makeError("cannot create a temporary model file");
  const auto n = static_cast<std::size_t>(write(fd, xml.data(), xml.size()));
  close(fd);
  if (n != xml.size()) {
    unlink(name);
    return makeError("cannot write a temporary model file");
  }
  auto m = loadModel(name);
  unlink(name);
  return m;
}

Expected<DataPtr> makeData(const mjModel* m) {
  installHandlers();
  try {
    mjData* d = mj_makeData(m);
    if (d == nullptr) return makeError("mj_makeData failed (out of memory?)");
    return DataPtr(d);
  } catch (const MujocoError& e) {
    return makeError(std::string("mj_makeData: MuJoCo error: ") + e.what());
  }
}

}  // namespace hrp2::mj
