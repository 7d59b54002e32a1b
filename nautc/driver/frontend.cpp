#include "driver/frontend.hpp"

#include <pthread.h>

#include "driver/files.hpp"
#include "lower/lower.hpp"
#ifdef NAUT_HAVE_PARSE
#include "parse/parse.hpp"
#endif
#ifdef NAUT_HAVE_SEMA
#include "sema/sema.hpp"
#endif

namespace naut::driver {

namespace {
void* trampoline(void* arg) {
  (*static_cast<const std::function<void()>*>(arg))();
  return nullptr;
}

bool analyse(const std::string& path, const FrontEndOptions& opts, FrontEnd& fe) {
#if defined(NAUT_HAVE_PARSE) && defined(NAUT_HAVE_SEMA)
  fe.program.modules.push_back(parse_module(fe.file, *fe.diags));
  if (fe.program.modules.back().name.empty()) fe.program.modules.back().name = file_stem(path);
  if (fe.diags->has_errors()) return false;
  SemaOptions so;
  so.case_dir = parent_dir(path);
  if (!opts.lib_dir.empty()) so.module_dirs.push_back(opts.lib_dir);
  return analyze(fe.program, fe.sources, *fe.diags, so) && !fe.diags->has_errors();
#else
  (void)path;
  (void)opts;
  fe.diags->error_at_file("", "this nautc was built without its parser and checker");
  return false;
#endif
}
}  // namespace

void run_with_stack(const std::function<void()>& fn, std::size_t stack_bytes) {
  pthread_attr_t attr;
  pthread_attr_init(&attr);
  pthread_attr_setstacksize(&attr, stack_bytes);
  pthread_t thread;
  if (pthread_create(&thread, &attr, trampoline, const_cast<std::function<void()>*>(&fn)) != 0) {
    pthread_attr_destroy(&attr);
    fn();  // no thread: run on this one
    return;
  }
  pthread_attr_destroy(&attr);
  pthread_join(thread, nullptr);
}

bool run_front_end(const std::string& path, const FrontEndOptions& opts, FrontEnd& fe) {
  fe.diags = std::make_unique<Diagnostics>(fe.sources);
  ReadResult rr = read_text_file(path);
  if (!rr.text) {
    fe.diags->error_at_file("", rr.error);
    return false;
  }
  fe.file = fe.sources.add(path, std::move(*rr.text));
  bool ok = false;
  run_with_stack([&] {
    ok = analyse(path, opts, fe);
    if (ok && opts.lower) {
      LowerOptions lo;
      lo.fusion = opts.fusion;
      fe.loops = lower_program(fe.program, *fe.diags, lo);
      ok = !fe.diags->has_errors();
    }
  });
  return ok;
}

}  // namespace naut::driver
