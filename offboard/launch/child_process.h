// offboard/launch/child_process.h — the launcher's children: started, watched, stopped, reported.
//
// Owns one child process of the launcher (hrp2-sim, hrp2-vdrives, hrp2-rt,
// hrp2-mpc, hrp2-view, hrp2-sysid, an outside tool): started with
// posix_spawn into the run's process group (the first child leads it), its
// stdout and stderr into files, optionally at a lower priority (nice); then
// signalled, polled and reaped, and its end reported as one word ("exit 0",
// "exit 4", "killed by SIGKILL"). A group is stopped the way the robot's
// processes expect: SIGTERM (they print their summaries), and SIGKILL for
// whatever is still there after a grace period. Nothing here knows what the
// children are.
#pragma once

#include <sys/types.h>

#include <string>
#include <vector>

#include "rt/core/error.h"

namespace hrp2::launch {

struct SpawnSpec {
  std::string name;               // for messages ("hrp2-rt")
  std::vector<std::string> argv;  // argv[0]: the executable's path
  std::string stdout_path;        // empty: the launcher's own stdout
  std::string stderr_path;        // empty: the launcher's own stderr; "=stdout": into stdout_path
  int nice = 0;                   // > 0: at a lower priority than the launcher
  pid_t group = 0;                // the process group to join (0: lead a new one)
  std::vector<std::string> env;   // KEY=VALUE added to (or replacing in) the launcher's environment
};

// A child whose stdout goes to `out` and stderr to `err` ("=stdout": the same file).
inline SpawnSpec spawnSpec(std::string name, std::vector<std::string> argv, std::string out, std::string err) {
  SpawnSpec s;
  s.name = std::move(name);
  s.argv = std::move(argv);
  s.stdout_path = std::move(out);
  s.stderr_path = std::move(err);
  return s;
}

class ChildProcess {
 public:
  static Expected<ChildProcess> spawn(const SpawnSpec& spec);

  const std::string& name() const noexcept { return name_; }
  pid_t pid() const noexcept { return pid_; }
  // Sends `sig` to the child (not its group); false once it has been reaped.
  bool signal(int sig) const;
  // Reaps it if it has ended; true when it has.
  bool poll();
  // Waits up to `seconds` (< 0: for good) for it to end; true when it has.
  bool wait(double seconds);
  bool ended() const noexcept { return ended_; }
  // After it ended: the exit code, or -1 when a signal ended it.
  int exitCode() const noexcept;
  int termSignal() const noexcept;
  // "exit 0", "killed by SIGKILL", or "running".
  std::string endText() const;

 private:
  std::string name_;
  pid_t pid_ = -1;
  bool ended_ = false;
  int status_ = 0;
};

// Stops every child still running: `sig` (SIGTERM), then SIGKILL after
// `grace_s` for the ones that did not end, and reaps them all.
void stopAll(std::vector<ChildProcess*> children, int sig, double grace_s);

// "hrp2-rt: exit 0, hrp2-mpc: exit 0 (stopped), ..."
std::string endTexts(const std::vector<const ChildProcess*>& children);

}  // namespace hrp2::launch
