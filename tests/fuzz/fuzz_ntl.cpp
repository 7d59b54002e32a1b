// libFuzzer target: the .ntl front end (parse + sema, no lowering or code generation) on arbitrary
// bytes. Must never crash, hang, leak or trip a sanitizer; diagnostics are rendered too.
#include <cstddef>
#include <cstdint>
#include <string>

#include "ast/program.hpp"
#include "diag/big_stack.hpp"
#include "diag/diagnostics.hpp"
#include "fuzz_common.hpp"
#include "parse/parse.hpp"
#include "sema/sema.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  if (size > 64 * 1024) return -1;  // the front end is linear; bigger inputs only slow fuzzing
  naut::with_big_stack([&] {
    naut::SourceManager sources;
    naut::Diagnostics diags(sources);
    const std::uint32_t file = sources.add(NAUT_FUZZ_CASE_DIR "/fuzz.ntl",
                                           std::string(reinterpret_cast<const char*>(data), size));
    naut::ast::Program program;
    program.modules.push_back(naut::parse_module(file, diags));
    if (!diags.has_errors()) {
      naut::SemaOptions so;
      so.case_dir = NAUT_FUZZ_CASE_DIR;
      so.module_dirs.push_back(NAUT_SOURCE_DIR "/lib");
      naut::analyze(program, sources, diags, so);
    }
    const std::string text = diags.render();
    if (diags.has_errors() && text.find("error:") == std::string::npos) __builtin_trap();
  });
  return 0;
}
