// offboard/solver/mujoco_support.cpp — loading test and scene files.
#include "offboard/solver/mujoco_support.h"

#include <unistd.h>

#include <mutex>

namespace hrp2::mj {
namespace {
std::mutex g_load_mutex;  // mj_loadXML is not reentrant
}  // namespace

Expected<ModelPtr> loadModel(const std::string& path) {
  installHandlers();
  char err[1024] = {0};
  mjModel* m = nullptr;
  struct Args {
    const char* path;
    char* err;
    mjModel** out;
  } args{path.c_str(), err, &m};
  char guard_err[512] = {0};
  bool ok = false;
  {
    std::lock_guard lock(g_load_mutex);
    ok = model::guarded(
        [](void* p) {
          auto* a = static_cast<Args*>(p);
          *a->out = mj_loadXML(a->path, nullptr, a->err, 1024);
        },
        &args, guard_err, sizeof(guard_err));
  }
  if (!ok) return makeError("model " + path + ": MuJoCo error: " + guard_err);
  if (m == nullptr) return makeError("model " + path + ": " + (err[0] != 0 ? err : "cannot load"));
  return ModelPtr(m);
}

Expected<ModelPtr> loadModelFromString(const std::string& xml) {
  char name[] = "/tmp/hrp2_model_XXXXXX.xml";
  const int fd = mkstemps(name, 4);
  if (fd < 0) return makeError("cannot create a temporary model file");
  const auto n = write(fd, xml.data(), xml.size());
  close(fd);
  if (n < 0 || static_cast<std::size_t>(n) != xml.size()) {
    unlink(name);
    return makeError("cannot write a temporary model file");
  }
  auto m = loadModel(name);
  unlink(name);
  return m;
}

}  // namespace hrp2::mj
