#pragma once
/// naut::with_big_stack(job): runs `job` where deep recursion cannot overflow the stack (the
/// parser's second defence, and the fuzz harnesses' whole front end).
///
/// Needs: nothing. Guarantees: `job` has run when this returns: on the calling thread if its
/// stack already has big_stack_bytes (nautc's front-end thread, a fuzz harness under a raised
/// `ulimit -s`), else on one worker thread with such a stack, started on first use, reused by every
/// later call (callers take turns; a new thread per call costs more than a small parse, most of all
/// under ASan) and started again in a forked child; else (no thread could be made) on this thread.
#include <cstddef>
#include <functional>

namespace naut {

inline constexpr std::size_t big_stack_bytes = std::size_t{256} << 20;

void with_big_stack(const std::function<void()>& job);

}  // namespace naut
