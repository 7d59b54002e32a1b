#pragma once
// Reading an AddressSanitizer report (fuzz_snapshot's report callback; unit-tested in
// replay_test.cpp): which library the fault is in. Plain text processing, no sanitizer needed.
#include <string_view>

namespace naut::fuzz {

/// A sanitizer runtime frame (interceptor, allocator) or a C library one (memcpy and the like,
/// symbolized with glibc's source path `.../sysdeps/...`, or unsymbolized in libc.so): not where
/// the fault is; its caller is. (A corrupted .h5 can make libhdf5 memcpy from a wild pointer: the
/// SEGV's first frame is then glibc's __memcpy_avx512_unaligned_erms.)
inline bool runtime_frame(std::string_view line) {
  for (std::string_view f :
       {" in __interceptor_", " in __asan", " in __sanitizer", " in malloc ", " in calloc ",
        " in realloc ", " in free ", " in operator new", " in operator delete",
        " in posix_memalign ", " in aligned_alloc ", "/sysdeps/", "/libc.so."})
    if (line.find(f) != std::string_view::npos) return true;
  return false;
}

/// True if every stack in an ASan report (the access, and where the memory was allocated or
/// freed) has its first frame outside the sanitizer runtime in libhdf5: the library faulted on
/// memory it owns. A fault on a buffer our reader passed has one of its stacks in our code.
/// Except: in a heap-buffer-overflow report the chunk ASan describes beside the address is only
/// the nearest one; when it is a freed chunk, nobody's buffer was overrun (using a freed buffer
/// would be a heap-use-after-free inside it), so only the access stack counts. (libhdf5 reading
/// far past its own buffer landed next to a stringbuf we had freed: seen 2026-12-25.)
inline bool all_stacks_in_libhdf5(std::string_view report) {
  const bool overflow =
      report.find("ERROR: AddressSanitizer: heap-buffer-overflow") != std::string_view::npos;
  int stacks = 0;
  bool in_stack = false, decided = false;
  while (!report.empty()) {
    const std::size_t eol = report.find('\n');
    const std::string_view line = report.substr(0, eol);
    report = eol == std::string_view::npos ? std::string_view{} : report.substr(eol + 1);
    if (overflow && line.starts_with("freed by thread")) break;  // a neighbour's history
    const std::size_t hash = line.find_first_not_of(' ');
    const bool frame = hash != std::string_view::npos && line.substr(hash).starts_with("#") &&
                       line.find(" 0x") != std::string_view::npos;
    if (!frame) {
      in_stack = decided = false;
      continue;
    }
    if (!in_stack) ++stacks;
    in_stack = true;
    if (decided || runtime_frame(line)) continue;
    if (line.find("libhdf5") == std::string_view::npos) return false;
    decided = true;
  }
  return stacks > 0;
}

}  // namespace naut::fuzz
