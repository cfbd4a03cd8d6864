// The allocation counting itself, in every build that links it (the plain
// build's interposer, a sanitizer build's malloc/free hooks): what a thread
// allocates or frees inside an RT section is counted, outside it is not, and
// the other threads' heap use is never counted.
#include <gtest/gtest.h>

#include <atomic>
#include <cstdlib>
#include <thread>
#include <vector>

#include "rt/core/alloc_guard.h"

namespace {

namespace ag = hrp2::rt::alloc_guard;

// Opaque to the optimiser, which may otherwise elide an allocation and its free.
[[gnu::noipa]] void* allocate(std::size_t n) { return ::operator new(n); }
[[gnu::noipa]] void release(void* p) { ::operator delete(p); }
[[gnu::noipa]] void* cAllocate(std::size_t n) { return std::malloc(n); }
[[gnu::noipa]] void cRelease(void* p) { std::free(p); }

TEST(AllocGuard, CountsWhatAnRtSectionAllocatesAndFreesAndNothingElse) {
  ASSERT_TRUE(ag::interposed()) << "the allocation counting is not linked: nothing would be measured";
  const ag::Counts before = ag::counts();
  void* outside = allocate(64);
  release(outside);
  EXPECT_EQ(ag::counts().allocations, before.allocations);
  {
    ag::RtSection rt;
    void* p = allocate(128);
    void* q = cAllocate(32);
    cRelease(q);
    release(p);
  }
  const ag::Counts after = ag::counts();
  EXPECT_EQ(after.allocations - before.allocations, 2u);
  EXPECT_EQ(after.frees - before.frees, 2u);
  // Another thread's heap use while this one is in a section: not counted.
  std::atomic<int> step{0};
  std::thread other([&] {
    while (step.load() != 1) std::this_thread::yield();
    std::vector<int> v(1000, 1);
    step.store(v.size() == 1000 ? 2 : 3);
  });
  const ag::Counts mid = ag::counts();
  {
    ag::RtSection rt;
    step.store(1);
    while (step.load() == 1) std::this_thread::yield();
  }
  other.join();
  EXPECT_EQ(step.load(), 2);
  EXPECT_EQ(ag::counts().allocations, mid.allocations);
  EXPECT_EQ(ag::counts().frees, mid.frees);
  EXPECT_FALSE(ag::inRtSection());
}

}  // namespace
