// naut::with_big_stack: one reused worker thread with a 256 MiB stack (big_stack.hpp).
#include "diag/big_stack.hpp"

#include <pthread.h>
#include <unistd.h>

#include <condition_variable>
#include <mutex>

namespace naut {
namespace {

// The worker: callers take turns; a call from the worker itself runs in place.
class BigStackWorker {
 public:
  explicit BigStackWorker(BigStackWorker* parent) : parent_(parent) {
    pthread_attr_t attr;
    if (pthread_attr_init(&attr) != 0) return;
    started_ = pthread_attr_setstacksize(&attr, big_stack_bytes) == 0 &&
               pthread_create(&thread_, &attr, loop, this) == 0;
    pthread_attr_destroy(&attr);
    if (started_) pthread_detach(thread_);
  }
  bool started() const { return started_; }
  bool is_worker() const { return started_ && pthread_equal(pthread_self(), thread_) != 0; }
  // Runs `job` on the worker and waits for it to finish.
  void run(const std::function<void()>& job) {
    std::lock_guard turn(turn_);
    std::unique_lock lock(m_);
    job_ = &job;
    done_ = false;
    cv_.notify_all();
    cv_.wait(lock, [this] { return done_; });
  }

 private:
  static void* loop(void* arg) {
    auto* self = static_cast<BigStackWorker*>(arg);
    std::unique_lock lock(self->m_);
    for (;;) {
      self->cv_.wait(lock, [self] { return self->job_ != nullptr; });
      lock.unlock();
      (*self->job_)();
      lock.lock();
      self->job_ = nullptr;
      self->done_ = true;
      self->cv_.notify_all();
    }
    return nullptr;
  }
  std::mutex turn_;  // one caller at a time
  std::mutex m_;     // guards job_ and done_
  std::condition_variable cv_;
  const std::function<void()>* job_ = nullptr;
  bool done_ = false;
  bool started_ = false;
  pthread_t thread_{};
  // The worker of the parent process, in a forked child (kept reachable for LeakSanitizer).
  [[maybe_unused]] BigStackWorker* parent_;
};

// The process's worker, made again in a forked child (which has no copy of the thread). Never
// destroyed: the detached thread may outlive static destruction.
BigStackWorker& big_stack_worker() {
  static std::mutex m;
  static BigStackWorker* worker = nullptr;
  static pid_t owner = 0;
  std::lock_guard lock(m);
  if (worker == nullptr || owner != getpid()) {
    worker = new BigStackWorker(worker);
    owner = getpid();
  }
  return *worker;
}

// The calling thread's stack size (0 if unknown), looked up once per thread: glibc reads
// /proc/self/maps for the main thread.
std::size_t this_thread_stack() {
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

}  // namespace

void with_big_stack(const std::function<void()>& job) {
  if (this_thread_stack() >= big_stack_bytes) return job();
  BigStackWorker& worker = big_stack_worker();
  if (worker.started() && !worker.is_worker())
    worker.run(job);
  else
    job();
}

}  // namespace naut
