// nrt::Chunks (nrt/parallel.hpp), the pair passes' schedule: every chunk exactly once, on any
// thread count; each thread starts with its own static block; a late thread's block is done by
// the others.
#include <gtest/gtest.h>
#include <omp.h>

#include <atomic>
#include <chrono>
#include <thread>
#include <vector>

#include "nrt/parallel.hpp"

// libomp keeps the descriptors of the threads of a team larger than any before it (3 and 5
// threads here, 1,440 bytes each) until the library unloads, which is after LeakSanitizer's check
// at exit (the ASan tree reported them): libomp's, not a leak of ours.
extern "C" const char* __lsan_default_suppressions() {
  return "leak:libomp.so\n";
}

namespace {

/// How often each index of [0, n) was visited by `threads` threads (0: outside a region).
std::vector<int> visits(int n, int threads, int chunk) {
  std::vector<std::atomic<int>> seen(n);
  nrt::Chunks chunks(n, chunk);
  auto body = [&](int b, int e) {
    EXPECT_LT(b, e);
    EXPECT_LE(e - b, chunk);
    for (int i = b; i < e; ++i) seen[i].fetch_add(1);
  };
  if (threads == 0) {
    chunks.run(body);
  } else {
#pragma omp parallel num_threads(threads)
    chunks.run(body);
  }
  std::vector<int> out(n);
  for (int i = 0; i < n; ++i) out[i] = seen[i].load();
  return out;
}

TEST(Chunks, EveryIndexExactlyOnce) {
  for (int threads : {0, 1, 2, 3, 5})
    for (int n : {0, 1, 31, 32, 33, 100, 1000, 4097})
      for (int chunk : {1, 32, 5000}) {
        const std::vector<int> v = visits(n, threads, chunk);
        for (int i = 0; i < n; ++i)
          ASSERT_EQ(v[i], 1) << "i " << i << ", n " << n << ", threads " << threads << ", chunk "
                             << chunk;
      }
}

TEST(Chunks, OutsideARegionTheChunksComeInOrder) {
  nrt::Chunks chunks(100, 32);
  std::vector<int> starts;
  chunks.run([&](int b, int e) {
    starts.push_back(b);
    EXPECT_EQ(e, std::min(b + 32, 100));
  });
  EXPECT_EQ(starts, (std::vector<int>{0, 32, 64, 96}));
}

TEST(Chunks, EachThreadStartsWithItsStaticBlock) {
  // libgomp's schedule(static) split of 101 over 2: [0, 51) and [51, 101). The first call of
  // each thread waits until both made one, so neither can have taken the other's first chunk.
  nrt::Chunks chunks(101, 10);
  std::atomic<int> arrived{0};
  int first[2] = {-1, -1};
#pragma omp parallel num_threads(2)
  {
    bool mine = true;
    chunks.run([&](int b, int) {
      if (!mine) return;
      mine = false;
      first[omp_get_thread_num()] = b;
      arrived.fetch_add(1);
      while (arrived.load() < omp_get_num_threads()) std::this_thread::yield();
    });
  }
  if (arrived.load() < 2) GTEST_SKIP() << "OpenMP gave one thread";
  EXPECT_EQ(first[0], 0);
  EXPECT_EQ(first[1], 51);
}

TEST(Chunks, ALateThreadsBlockIsDoneByTheOthers) {
  nrt::Chunks chunks(1000, 8);
  std::vector<int> by(1000, -1);
  std::atomic<bool> done0{false};
#pragma omp parallel num_threads(2)
  {
    const int me = omp_get_thread_num();
    if (me == 1)  // a busy core: starts only after thread 0 has run out of chunks
      while (!done0.load()) std::this_thread::sleep_for(std::chrono::milliseconds(1));
    chunks.run([&](int b, int e) {
      for (int i = b; i < e; ++i) by[i] = me;
    });
    if (me == 0) done0.store(true);
  }
  if (omp_get_max_threads() < 2) GTEST_SKIP() << "OpenMP gave one thread";
  for (int i = 0; i < 1000; ++i) ASSERT_EQ(by[i], 0) << i;  // thread 1 found nothing left
}

}  // namespace
