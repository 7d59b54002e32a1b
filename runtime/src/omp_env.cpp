// The OpenMP spin count of every case executable, chosen before libgomp reads its environment.
//
// libgomp's threads spin for a while (GOMP_SPINCOUNT, 300k iterations by default) at every
// barrier before they sleep. When the other core is busy (a compiler, another run), a spinning
// waiter competes with the thread it waits for, and a 2-thread run becomes several times slower
// than a 1-thread one (10k settling bed, 200 steps, 2 threads, load 10: 11.6 s wall with the
// default, 1.7 s with GOMP_SPINCOUNT=1000). libgomp reads its variables in its own constructor,
// before main, and glibc resets the environment after an executable's .preinit_array runs, so
// the only way to choose them for the process itself is to execute it again with them set.
#include <unistd.h>

#include <cstdlib>
#include <cstring>

#include "nrt/driver.hpp"

namespace nrt {

const char* const default_spin_count = "1000";

namespace {

/// Valgrind does not follow exec by default: the second image would run outside the tool.
bool under_valgrind() {
  const char* p = std::getenv("LD_PRELOAD");
  return p != nullptr && (std::strstr(p, "vgpreload") != nullptr);
}

}  // namespace

void choose_spin_count(char** argv) {
  if (std::getenv("OMP_WAIT_POLICY") != nullptr || std::getenv("GOMP_SPINCOUNT") != nullptr ||
      under_valgrind())
    return;
  // The file's own path, not /proc/self/exe: the process name (ps, top, /proc/PID/comm) is the
  // last part of the path executed, and must stay the case's name.
  char self[4096];
  const ssize_t len = readlink("/proc/self/exe", self, sizeof self - 1);
  if (len <= 0) return;
  self[len] = '\0';
  if (setenv("GOMP_SPINCOUNT", default_spin_count, 0) != 0) return;
  execv(self, argv);
  unsetenv("GOMP_SPINCOUNT");  // exec failed (no /proc, a replaced file): run as we are
}

}  // namespace nrt
