// offboard/solver/mujoco_support.cpp — loading test and scene files.
#include "offboard/solver/mujoco_support.h"

#include <unistd.h>

namespace hrp2::mj {

Expected<ModelPtr> loadModel(const std::string& path) {
  installHandlers();
  return model::loadXml(path);  // the model library's lock: one for every mj_loadXML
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
