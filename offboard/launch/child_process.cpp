// offboard/launch/child_process.cpp — posix_spawn, waitpid, signals.
#include "offboard/launch/child_process.h"

#include <fcntl.h>
#include <signal.h>
#include <spawn.h>
#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <chrono>
#include <cstring>
#include <thread>

extern char** environ;

namespace hrp2::launch {

Expected<ChildProcess> ChildProcess::spawn(const SpawnSpec& s) {
  if (s.argv.empty()) return makeError(s.name + ": nothing to start");
  posix_spawn_file_actions_t fa;
  posix_spawnattr_t attr;
  posix_spawn_file_actions_init(&fa);
  posix_spawnattr_init(&attr);
  const int out_flags = O_WRONLY | O_CREAT | O_TRUNC;  // not O_CLOEXEC: the file becomes fd 1 or 2 itself
  if (!s.stdout_path.empty()) posix_spawn_file_actions_addopen(&fa, STDOUT_FILENO, s.stdout_path.c_str(), out_flags, 0644);
  if (s.stderr_path == "=stdout") {
    posix_spawn_file_actions_adddup2(&fa, STDOUT_FILENO, STDERR_FILENO);
  } else if (!s.stderr_path.empty()) {
    posix_spawn_file_actions_addopen(&fa, STDERR_FILENO, s.stderr_path.c_str(), out_flags, 0644);
  }
  // Its own process group (the run's), default signal dispositions, an
  // empty signal mask: the launcher's handlers and blocked signals are its own.
  sigset_t none, all;
  sigemptyset(&none);
  sigfillset(&all);
  posix_spawnattr_setsigmask(&attr, &none);
  posix_spawnattr_setsigdefault(&attr, &all);
  posix_spawnattr_setpgroup(&attr, s.group);
  posix_spawnattr_setflags(&attr, POSIX_SPAWN_SETPGROUP | POSIX_SPAWN_SETSIGMASK | POSIX_SPAWN_SETSIGDEF);
  std::vector<char*> argv;
  for (const auto& a : s.argv) argv.push_back(const_cast<char*>(a.c_str()));
  argv.push_back(nullptr);
  std::vector<std::string> env_text;
  for (char** e = environ; *e != nullptr; ++e) {
    const std::string kv(*e);
    bool replaced = false;
    for (const auto& add : s.env) replaced = replaced || kv.substr(0, kv.find('=') + 1) == add.substr(0, add.find('=') + 1);
    if (!replaced) env_text.push_back(kv);
  }
  for (const auto& add : s.env) env_text.push_back(add);
  std::vector<char*> envp;
  for (auto& e : env_text) envp.push_back(e.data());
  envp.push_back(nullptr);
  pid_t pid = -1;
  int rc = posix_spawn(&pid, argv[0], &fa, &attr, argv.data(), envp.data());
  if (rc == EPERM && s.group != 0) {  // the group is gone (its members ended): lead a new one
    posix_spawnattr_setpgroup(&attr, 0);
    rc = posix_spawn(&pid, argv[0], &fa, &attr, argv.data(), envp.data());
  }
  posix_spawn_file_actions_destroy(&fa);
  posix_spawnattr_destroy(&attr);
  if (rc != 0) return makeError(s.name + ": cannot start " + s.argv[0] + " (" + std::strerror(rc) + ")");
  if (s.nice > 0) (void)setpriority(PRIO_PROCESS, static_cast<id_t>(pid), s.nice);
  ChildProcess c;
  c.name_ = s.name;
  c.pid_ = pid;
  return c;
}

bool ChildProcess::signal(int sig) const {
  if (ended_ || pid_ <= 0) return false;
  return ::kill(pid_, sig) == 0;
}

bool ChildProcess::poll() {
  if (ended_) return true;
  int st = 0;
  const pid_t r = waitpid(pid_, &st, WNOHANG);
  if (r == pid_) {
    ended_ = true;
    status_ = st;
  } else if (r < 0 && errno == ECHILD) {
    ended_ = true;  // reaped elsewhere: nothing more to know
  }
  return ended_;
}

bool ChildProcess::wait(double seconds) {
  const auto until = std::chrono::steady_clock::now() + std::chrono::duration<double>(seconds);
  while (!poll()) {
    if (seconds >= 0 && std::chrono::steady_clock::now() >= until) return false;
    std::this_thread::sleep_for(std::chrono::milliseconds(10));
  }
  return true;
}

int ChildProcess::exitCode() const noexcept { return ended_ && WIFEXITED(status_) ? WEXITSTATUS(status_) : -1; }
int ChildProcess::termSignal() const noexcept { return ended_ && WIFSIGNALED(status_) ? WTERMSIG(status_) : 0; }

std::string ChildProcess::endText() const {
  if (!ended_) return "running";
  if (WIFEXITED(status_)) return "exit " + std::to_string(WEXITSTATUS(status_));
  if (WIFSIGNALED(status_)) {
    const char* n = sigabbrev_np(WTERMSIG(status_));
    return std::string("killed by SIG") + (n != nullptr ? n : std::to_string(WTERMSIG(status_)).c_str());
  }
  return "ended";
}

void stopAll(std::vector<ChildProcess*> children, int sig, double grace_s) {
  for (ChildProcess* c : children) {
    if (c == nullptr || c->poll()) continue;
    (void)c->signal(SIGCONT);  // a stopped child cannot act on SIGTERM
    (void)c->signal(sig);
  }
  const auto until = std::chrono::steady_clock::now() + std::chrono::duration<double>(grace_s);
  for (ChildProcess* c : children) {
    if (c == nullptr) continue;
    const double left = std::chrono::duration<double>(until - std::chrono::steady_clock::now()).count();
    if (!c->wait(std::max(0.0, left))) {
      (void)c->signal(SIGKILL);
      (void)c->wait(-1);
    }
  }
}

std::string endTexts(const std::vector<const ChildProcess*>& children) {
  std::string out;
  for (const ChildProcess* c : children) {
    if (c == nullptr) continue;
    out += (out.empty() ? "" : ", ") + c->name() + ": " + c->endText();
  }
  return out;
}

}  // namespace hrp2::launch
