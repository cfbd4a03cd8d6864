// offboard/launch/domain_lease.cpp — flock on one lock file per domain.
#include "offboard/launch/domain_lease.h"

#include <fcntl.h>
#include <sys/file.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <thread>

namespace hrp2::launch {
namespace {

struct Range {
  unsigned lo = 174, hi = 229;
};

Expected<Range> range() {
  Range r;
  const char* env = std::getenv("HRP2_DDS_DOMAINS");
  if (env == nullptr || *env == '\0') return r;
  unsigned lo = 0, hi = 0;
  char tail = 0;
  if (std::sscanf(env, "%u-%u%c", &lo, &hi, &tail) != 2 || lo > hi || hi > 232) {
    return makeError(std::string("HRP2_DDS_DOMAINS='") + env + "': expected LO-HI within 0-232");
  }
  return Range{lo, hi};
}

}  // namespace

Expected<DomainLease> DomainLease::acquire(double wait_s) {
  auto r = range();
  if (!r) return r.error();
  return acquireIn(r->lo, r->hi, wait_s);
}

Expected<DomainLease> DomainLease::acquireExactly(unsigned domain, double wait_s) {
  if (domain > 232) return makeError("DDS domain " + std::to_string(domain) + ": valid ids are 0-232");
  return acquireIn(domain, domain, wait_s);
}

Expected<DomainLease> DomainLease::acquireIn(unsigned lo, unsigned hi, double wait_s) {
  const char* env = std::getenv("HRP2_DDS_DOMAIN_DIR");
  const std::string dir = env != nullptr && *env != '\0' ? env : "/tmp/hrp2-dds-domains";
  if (::mkdir(dir.c_str(), 01777) != 0 && errno != EEXIST) {
    return makeError("DDS domains: cannot create " + dir + " (" + std::strerror(errno) + ")");
  }
  (void)::chmod(dir.c_str(), 01777);  // every user's runs share the range (mkdir honours the umask)
  const auto until = std::chrono::steady_clock::now() + std::chrono::duration<double>(wait_s);
  for (;;) {
    for (unsigned d = lo; d <= hi; ++d) {
      const std::string path = dir + "/domain-" + std::to_string(d) + ".lock";
      const int fd = ::open(path.c_str(), O_RDWR | O_CREAT | O_CLOEXEC, 0666);
      if (fd < 0) continue;  // another user's file we may not open: not ours to take
      if (::flock(fd, LOCK_EX | LOCK_NB) == 0) return DomainLease(d, fd);
      ::close(fd);
    }
    if (std::chrono::steady_clock::now() >= until) {
      return makeError("DDS domains " + std::to_string(lo) + "-" + std::to_string(hi) +
                       ": every one is in use by another run (lock files in " + dir + ")");
    }
    std::this_thread::sleep_for(std::chrono::milliseconds(200));
  }
}

DomainLease& DomainLease::operator=(DomainLease&& o) noexcept {
  if (this != &o) {
    if (fd_ >= 0) ::close(fd_);
    domain_ = o.domain_;
    fd_ = o.fd_;
    o.fd_ = -1;
  }
  return *this;
}

DomainLease::~DomainLease() {
  if (fd_ >= 0) ::close(fd_);
}

}  // namespace hrp2::launch
