// offboard/launch/identify.cpp — hrp2-sysid flow as a child, its lines into the log.
#include "offboard/launch/identify.h"

#include <signal.h>

#include <filesystem>

#include "offboard/launch/run_once.h"
#include "offboard/launch/text_file.h"

namespace hrp2::launch {

std::string plantKeys(const scenario::RobotSpec& robot) {
  std::string keys = robot.plant != "nominal" ? "plant=" + robot.plant : "";
  for (const auto& [k, v] : robot.sim) keys += (keys.empty() ? "" : ",") + k + "=" + v;
  return keys;
}

Expected<std::string> identifyPlant(const std::string& plant_keys, const std::string& dir, const Binaries& bin,
                                    std::FILE* log) {
  std::error_code ec;
  std::filesystem::create_directories(dir, ec);
  if (ec) return makeError(dir + ": cannot create (" + ec.message() + ")");
  std::fprintf(log, "identify: the plant '%s' (standing still for the mass, then the hanging excitation) into %s\n",
               plant_keys.empty() ? "nominal" : plant_keys.c_str(), dir.c_str());
  std::fflush(log);
  auto c = ChildProcess::spawn(spawnSpec("hrp2-sysid",
                                         {bin.sysid, "flow", "--sim", plant_keys, "--out", dir, "--threads", "2"},
                                         dir + "/flow.txt", "=stdout"));
  if (!c) return c.error();
  while (!c->wait(0.2)) {
    // A run the user interrupts: the identification stops with it.
    if (interruptFlag().load()) c->signal(SIGTERM);
  }
  std::string last;
  for (const std::string& l : readLines(dir + "/flow.txt")) {
    if (l.rfind("identify", 0) == 0 || l.rfind("RESULT identify", 0) == 0) std::fprintf(log, "%s\n", l.c_str());
    if (!l.empty()) last = l;
  }
  if (c->exitCode() != 0) return makeError("identification of '" + plant_keys + "' failed (" + c->endText() + "): " + last);
  return dir + "/gains.yaml";
}

}  // namespace hrp2::launch
