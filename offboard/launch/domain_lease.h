// offboard/launch/domain_lease.h — a DDS domain of its own for every run.
//
// Owns the choice of the DDS domain a run's processes meet on, so that runs
// started at the same time (ctest -j, two users, a study beside make run)
// never see each other's traffic: each domain of the launcher's range has a
// lock file, and a run holds an exclusive flock on the first free one for as
// long as it lives. The kernel drops the lock when the launcher ends, however
// it ends, so a crashed run never leaks its domain. Range 174..229 unless
// HRP2_DDS_DOMAINS=LO-HI says otherwise (tests/dds owns 100..159, the view
// tests 170..173, which name theirs with --domain); lock files in $HRP2_DDS_DOMAIN_DIR, default
// /tmp/hrp2-dds-domains.
#pragma once

#include <string>

#include "rt/core/error.h"

namespace hrp2::launch {

class DomainLease {
 public:
  // The first free domain of the range (waits up to `wait_s` for one).
  static Expected<DomainLease> acquire(double wait_s = 60);
  // Exactly `domain` (a test that starts an observer on it first), waiting
  // up to `wait_s` for another run to free it.
  static Expected<DomainLease> acquireExactly(unsigned domain, double wait_s = 60);
  DomainLease(DomainLease&& o) noexcept : domain_(o.domain_), fd_(o.fd_) { o.fd_ = -1; }
  DomainLease& operator=(DomainLease&& o) noexcept;
  DomainLease(const DomainLease&) = delete;
  DomainLease& operator=(const DomainLease&) = delete;
  ~DomainLease();

  unsigned domain() const noexcept { return domain_; }

 private:
  DomainLease(unsigned d, int fd) : domain_(d), fd_(fd) {}
  static Expected<DomainLease> acquireIn(unsigned lo, unsigned hi, double wait_s);
  unsigned domain_ = 0;
  int fd_ = -1;
};

}  // namespace hrp2::launch
