// parse_module(): lex → pre-scan → parse each statement → AST, on a reused thread with a large
// stack.
#include "parse/parse.hpp"

#include <pthread.h>
#include <unistd.h>

#include <algorithm>
#include <condition_variable>
#include <exception>
#include <filesystem>
#include <functional>
#include <mutex>
#include <new>
#include <unordered_set>

#include "parse/state.hpp"

namespace naut {
namespace {

using parse_detail::DiagKind;
using parse_detail::ParseState;
using parse_detail::PendingDiag;

constexpr std::size_t big_stack = std::size_t{256} << 20;
constexpr std::size_t max_file_size = std::size_t{1} << 30;

// One worker thread with a 256 MiB stack (a second defence against deep recursion), started on
// first use and reused by every later parse: a new thread per call costs more than a small parse,
// most of all under ASan. Callers take turns; a call from the worker itself runs in place.
class BigStackWorker {
 public:
  explicit BigStackWorker(BigStackWorker* parent) : parent_(parent) {
    pthread_attr_t attr;
    if (pthread_attr_init(&attr) != 0) return;
    started_ = pthread_attr_setstacksize(&attr, big_stack) == 0 &&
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

// Runs `job` on this thread if its stack is big already (nautc's front-end thread, a fuzz
// harness's worker: no hand-over to another thread, which costs a scheduler wake-up per parse on
// a loaded machine), else on the big-stack worker, else (no worker) on this thread.
void with_big_stack(const std::function<void()>& job) {
  if (this_thread_stack() >= big_stack) return job();
  BigStackWorker& worker = big_stack_worker();
  if (worker.started() && !worker.is_worker())
    worker.run(job);
  else
    job();
}

void parse_all(ParseState& state, ast::Module& module) {
  try {
    parse_detail::lex(state);
    parse_detail::prescan(state);
    parse_detail::parse_chunks(state, module);
  } catch (const std::bad_alloc&) {
    state.error(~0u, {}, "out of memory while parsing");
  } catch (const std::exception& e) {
    state.error(~0u, {}, std::string("internal compiler error while parsing: ") + e.what());
  } catch (...) {
    state.error(~0u, {}, "internal compiler error while parsing");
  }
}

// True if line `line` starts with a token that could continue an expression (a name, a
// number, a bracket, an operator), not with a keyword that starts a statement of its own.
bool continuation_line(const ParseState& s, std::uint32_t line) {
  auto it =
      std::lower_bound(s.toks.begin(), s.toks.end(), line,
                       [](const parse_detail::Tok& t, std::uint32_t l) { return t.line < l; });
  while (it != s.toks.end() && it->line == line && it->hidden) ++it;
  if (it == s.toks.end() || it->line != line) return false;
  return !parse_detail::starts_statement(it->type);
}

// One diagnostic per statement span (the first reported wins), in source order, without the
// cascade of a line that only continues a dangling one ("x = a +" then "b" on the next line).
void emit(const ParseState& s, std::vector<PendingDiag>& pending, Diagnostics& diags) {
  std::vector<PendingDiag> kept;
  std::unordered_set<std::uint32_t> seen;
  for (auto& d : pending)
    if (d.span == ~0u || seen.insert(d.span).second) kept.push_back(std::move(d));
  std::stable_sort(kept.begin(), kept.end(), [](const PendingDiag& a, const PendingDiag& b) {
    return a.range.line != b.range.line ? a.range.line < b.range.line : a.range.col < b.range.col;
  });
  std::uint32_t dangling_line = 0;  // the line after a dangling diagnostic
  for (auto& d : kept) {
    bool continues = d.range.line == dangling_line && continuation_line(s, d.range.line);
    if (!continues) diags.error(d.range, d.message);
    dangling_line = d.kind == DiagKind::dangling ? d.range.line + 1 : 0;
  }
}

// --- comment side channel (owned by the printer's engineer): every comment token, in order.
bool is_comment(const parse_detail::Tok& t, std::string_view text) {
  return t.hidden && text.size() >= 2 && text[0] == '/' && (text[1] == '/' || text[1] == '*');
}
void collect_comments(const ParseState& s, ast::Module& module) {
  for (std::size_t k = 0; k < s.toks.size(); ++k) {
    const parse_detail::Tok& t = s.toks[k];
    if (!is_comment(t, s.text_of(t))) continue;
    // Trailing: code ends on the comment's first line, or a trailing comment ends there.
    bool trailing = false;
    for (std::size_t j = k; j-- > 0 && s.toks[j].end_line == t.line;) {
      const bool comment = is_comment(s.toks[j], s.text_of(s.toks[j]));
      trailing = comment ? module.comments.back().trailing
                         : s.text_of(s.toks[j]).find('\n') == std::string_view::npos;
      break;
    }
    module.comments.push_back({std::string(s.text_of(t)), s.range(t), trailing});
  }
}

}  // namespace

ast::Module parse_module(std::uint32_t file, Diagnostics& diags, const ParseOptions& opts) {
  ast::Module module;
  module.file = file;
  const SourceManager& sources = diags.sources();
  if (file == 0 || file > sources.size()) {
    diags.error({}, "internal compiler error: parse_module called with an unknown file");
    return module;
  }
  const SourceFile& source = sources.file(file);
  module.name = std::filesystem::path(source.path).stem().string();
  if (source.text.size() >= max_file_size) {
    diags.error_at_file(source.path, "file too large to parse (1 GB or more)");
    return module;
  }
  ParseState state;
  state.file = file;
  state.text = source.text;
  state.opts = opts;
  state.opts.max_depth = std::clamp(state.opts.max_depth, 1, 10000);
  state.opts.max_operators = std::clamp(state.opts.max_operators, 1, 100000);
  with_big_stack([&] { parse_all(state, module); });
  collect_comments(state, module);
  emit(state, state.diags, diags);
  return module;
}

}  // namespace naut
