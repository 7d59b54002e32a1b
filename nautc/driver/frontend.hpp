#pragma once
/// The front end as the driver runs it: read the case, parse, analyse, lower.
///
/// Needs: a path to a `.ntl` file and the scheme library directory.
/// Guarantees: runs on a thread with a large stack (deeply nested input cannot overflow it);
/// an unreadable case gives one diagnostic `nautc: error: cannot read 'x.ntl': …`; every
/// diagnostic goes to `diags`; returns true only when there are no errors.
#include <functional>
#include <memory>
#include <string>

#include "ast/program.hpp"
#include "diag/diagnostics.hpp"
#include "lower/ir.hpp"

namespace naut::driver {

struct FrontEndOptions {
  std::string lib_dir;  ///< `use` modules not found beside the case come from here
  bool fusion = true;
  bool lower = true;  ///< false: stop after sema (`nautc check`)
};

struct FrontEnd {
  SourceManager sources;
  std::unique_ptr<Diagnostics> diags;
  ast::Program program;
  lower::LoopProgram loops;
  std::uint32_t file = 0;
};

bool run_front_end(const std::string& path, const FrontEndOptions& opts, FrontEnd& fe);

/// Runs `fn` on a new thread with a `stack_bytes` stack and waits for it.
void run_with_stack(const std::function<void()>& fn, std::size_t stack_bytes = 512u << 20);

}  // namespace naut::driver
