// libFuzzer target: the XML importer on arbitrary bytes, and the printer on what it accepts.
// Must never crash, hang, leak or trip a sanitizer; a failure must come with an error message.
#include <cstddef>
#include <cstdint>
#include <string>

#include "ast/printer.hpp"
#include "diag/big_stack.hpp"
#include "diag/diagnostics.hpp"
#include "fuzz_common.hpp"
#include "import/import.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  if (size > 64 * 1024) return -1;
  naut::with_big_stack([&] {
    naut::SourceManager sources;
    naut::Diagnostics diags(sources);
    const std::uint32_t file = sources.add(NAUT_FUZZ_CASE_DIR "/fuzz.xml",
                                           std::string(reinterpret_cast<const char*>(data), size));
    naut::ast::Module module;
    naut::ImportReport report;
    const bool ok = naut::import_xml(file, diags, module, report);
    if (ok) (void)naut::ast::print_module(module);
    if (!ok && !diags.has_errors()) __builtin_trap();  // a failure without a message
    (void)diags.render();
  });
  return 0;
}
