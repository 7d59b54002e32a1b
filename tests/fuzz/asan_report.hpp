#pragma once
// Reading an AddressSanitizer report (fuzz_snapshot's report callback; unit-tested in
// replay_test.cpp): which library the fault is in. Plain text processing, no sanitizer needed.
#include <string_view>
#include <vector>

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

/// A C++ standard library frame (std::, the ABI runtime, libstdc++, inlined allocator code):
/// the code that called it decides.
inline bool std_frame(std::string_view line) {
  for (std::string_view f :
       {" in std::", " in __gnu_cxx::", " in __cxxabiv1::", "/libstdc++.so.", "/include/c++/"})
    if (line.find(f) != std::string_view::npos) return true;
  return false;
}

/// Who a stack belongs to, from its innermost frame that is not the sanitizer's, the C
/// library's or the C++ library's: libhdf5, the harness (libFuzzer, gtest, tests/fuzz/), or our
/// code; undecided when no frame is left (a truncated stack).
enum class Owner { undecided, hdf5, harness, ours };

inline Owner frame_owner(std::string_view line) {
  if (runtime_frame(line) || std_frame(line)) return Owner::undecided;
  if (line.find("libhdf5") != std::string_view::npos) return Owner::hdf5;
  for (std::string_view f : {" in fuzzer::", " in testing::", "/tests/fuzz/"})
    if (line.find(f) != std::string_view::npos) return Owner::harness;
  return Owner::ours;
}

/// The owner of each stack of the report, in order (the access first). With `neighbour_only`,
/// the stacks from "freed by thread" on are left out.
inline std::vector<Owner> stack_owners(std::string_view report, bool neighbour_only) {
  std::vector<Owner> owners;
  bool in_stack = false;
  while (!report.empty()) {
    const std::size_t eol = report.find('\n');
    const std::string_view line = report.substr(0, eol);
    report = eol == std::string_view::npos ? std::string_view{} : report.substr(eol + 1);
    if (neighbour_only && line.starts_with("freed by thread")) break;
    const std::size_t hash = line.find_first_not_of(' ');
    const bool frame = hash != std::string_view::npos && line.substr(hash).starts_with("#") &&
                       line.find(" 0x") != std::string_view::npos;
    if (!frame) {
      in_stack = false;
      continue;
    }
    if (!in_stack) owners.push_back(Owner::undecided);
    in_stack = true;
    if (owners.back() == Owner::undecided) owners.back() = frame_owner(line);
  }
  return owners;
}

/// libhdf5 1.10's wild read while it builds an object's compact attribute table
/// (H5A__compact_build_table under H5Aiterate2, on a corrupted attribute message): that code
/// copies from the file's object header and is given no buffer of ours, so wherever the read
/// lands (unmapped, a redzone, memory anyone freed) the fault is the library's. Found by
/// fuzz_snapshot in sessions 5 and 7 (regressions/snapshot/hdf5-attr-*.bin).
inline bool known_wild_read(std::string_view report) {
  // The access stack follows the ERROR line (the text may start with the process's earlier
  // warnings) and ends at the first blank line.
  const std::size_t error = report.find("ERROR: AddressSanitizer");
  if (error == std::string_view::npos) return false;
  report = report.substr(error);
  const std::size_t end = report.find("\n\n");
  const std::string_view access = report.substr(0, end);
  return access.find(" in H5A__compact_build_table ") != std::string_view::npos &&
         access.find(" in H5Aiterate2 ") != std::string_view::npos;
}

/// True if an ASan report is libhdf5 faulting on memory that is not a buffer our reader passed
/// it: the access stack starts (past the sanitizer's and the C and C++ libraries' frames) in
/// libhdf5, and the memory ASan describes was allocated by libhdf5 (every other stack starts
/// there too) or belongs to the harness (one of its stacks starts in libFuzzer, gtest or
/// tests/fuzz/: a wild read of the library's landed there). A fault on a buffer our reader
/// passed has one of its stacks in our code; a stack cut short before deciding counts as ours.
/// In a heap-buffer-overflow report the chunk ASan describes beside the address is only the
/// nearest one; when it is a freed chunk, nobody's buffer was overrun (using a freed buffer
/// would be a heap-use-after-free inside it), so its stacks do not count. (Wild reads of
/// libhdf5 landed in unmapped memory, beside a freed chunk and inside a chunk libFuzzer had
/// freed: seen 2026-12-25.)
inline bool all_stacks_in_libhdf5(std::string_view report) {
  const bool overflow =
      report.find("ERROR: AddressSanitizer: heap-buffer-overflow") != std::string_view::npos;
  const std::vector<Owner> owners = stack_owners(report, overflow);
  if (owners.empty() || owners[0] != Owner::hdf5) return false;
  if (known_wild_read(report)) return true;
  bool all_hdf5 = true;
  for (std::size_t k = 1; k < owners.size(); ++k) {
    if (owners[k] == Owner::harness) return true;
    all_hdf5 = all_hdf5 && owners[k] == Owner::hdf5;
  }
  return all_hdf5;
}

}  // namespace naut::fuzz
