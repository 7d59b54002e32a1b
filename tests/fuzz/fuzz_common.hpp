#pragma once
// Shared by the fuzz targets: a big-stack runner (the front end recurses on nested input, and
// ASan frames are large) and a per-process scratch file for the readers that take a path.
#include <pthread.h>
#include <unistd.h>

#include <condition_variable>
#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <functional>
#include <mutex>
#include <string>

namespace naut::fuzz {

/// The calling thread's stack size in bytes (0 if unknown), looked up once per thread.
inline std::size_t this_thread_stack() {
  thread_local const std::size_t size = [] {
    std::size_t bytes = 0;
    pthread_attr_t attr;
    if (pthread_getattr_np(pthread_self(), &attr) != 0) return bytes;
    if (pthread_attr_getstacksize(&attr, &bytes) != 0) bytes = 0;
    pthread_attr_destroy(&attr);
    return bytes;
  }();
  return size;
}

/// Runs `fn` on this thread if its stack has 256 MiB already (scripts/fuzz.sh raises `ulimit -s`:
/// a hand-over to another thread costs a scheduler wake-up per input on a loaded machine), else on
/// a worker thread with a 256 MiB stack, created once and reused (creating a thread with a big
/// stack for every input halves the fuzzing speed), and waits for it.
inline void with_big_stack(const std::function<void()>& fn) {
  if (this_thread_stack() >= (std::size_t{256} << 20)) return fn();
  struct Worker {
    std::mutex m;
    std::condition_variable cv;
    const std::function<void()>* job = nullptr;
    bool done = false, ok = false;
    pthread_t thread{};
    static void* loop(void* arg) {
      auto* w = static_cast<Worker*>(arg);
      for (;;) {
        std::unique_lock lock(w->m);
        w->cv.wait(lock, [&] { return w->job != nullptr; });
        (*w->job)();
        w->job = nullptr;
        w->done = true;
        w->cv.notify_all();
      }
      return nullptr;
    }
    Worker() {
      pthread_attr_t attr;
      pthread_attr_init(&attr);
      pthread_attr_setstacksize(&attr, std::size_t{256} << 20);
      ok = pthread_create(&thread, &attr, loop, this) == 0;
      pthread_attr_destroy(&attr);
      if (ok) pthread_detach(thread);
    }
  };
  static Worker* worker = new Worker;  // never destroyed: the thread outlives main's statics
  if (!worker->ok) {
    fn();
    return;
  }
  std::unique_lock lock(worker->m);
  worker->done = false;
  worker->job = &fn;
  worker->cv.notify_all();
  worker->cv.wait(lock, [&] { return worker->done; });
}

/// A file path unique to this process under $TMPDIR (or /tmp), ending in `suffix`.
inline std::string scratch_path(const std::string& suffix) {
  const char* tmp = std::getenv("TMPDIR");
  return std::string(tmp && *tmp ? tmp : "/tmp") + "/naut-fuzz-" + std::to_string(getpid()) +
         suffix;
}

/// Writes `size` bytes to `path` (truncating); false on failure.
inline bool write_bytes(const std::string& path, const std::uint8_t* data, std::size_t size) {
  std::FILE* f = std::fopen(path.c_str(), "wb");
  if (!f) return false;
  const bool ok = size == 0 || std::fwrite(data, 1, size, f) == size;
  return std::fclose(f) == 0 && ok;
}

}  // namespace naut::fuzz
