// libFuzzer target: the restart-file readers (nrt::io::read_snapshot) for legacy VTK (ASCII and
// binary) and HDF5. The first byte picks the kind (even: .vtk, odd: .h5); the rest is the file.
// read_snapshot reads an .h5 in a forked child first (libhdf5 1.10 itself crashes on some
// corrupted files, tests/fuzz/known_crashes/): a child killed by SIGSEGV/SIGBUS/SIGFPE/SIGILL is
// the library's crash and a clean Error, and so is an ASan report in the child whose every stack
// starts in libhdf5 (on_asan_report); a child that ended another way (an abort: a sanitizer
// report in our code or an assert in our reader, or a non-zero exit) is a finding here. The child's
// stderr is discarded: NAUT_FUZZ_CHILD_REPORT=FILE keeps the report of such a child in FILE, and
// NAUT_FUZZ_H5_DIRECT=1 reads the .h5 in this process (but where a wild read lands depends on
// the heap, so a replay may not fault the same way).
// With NAUT_FUZZ_NO_H5=1 every input is read as .vtk (no fork per input: faster).
// A snapshot that reads must be self-consistent (sizes match n and the dimension).
#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <string>
#include <variant>

#include "asan_report.hpp"
#include "fuzz_common.hpp"
#include "h5_module.hpp"
#include "io_detail.hpp"
#include "nrt/io.hpp"

#if defined(__SANITIZE_ADDRESS__)
#define NAUT_FUZZ_ASAN 1
#elif defined(__has_feature)
#if __has_feature(address_sanitizer)
#define NAUT_FUZZ_ASAN 1
#endif
#endif
#ifdef NAUT_FUZZ_ASAN
#include <pthread.h>  // pthread_atfork
#include <sanitizer/asan_interface.h>
#include <sanitizer/common_interface_defs.h>
#include <signal.h>  // sigprocmask
#include <sys/stat.h>
#include <unistd.h>

#include <csignal>
#include <filesystem>
#include <fstream>
#include <sstream>
#endif

namespace {
bool consistent(const nrt::io::Snapshot& s) {
  if (s.dim < 1 || s.dim > 3) return false;
  if (s.r.size() != s.n * static_cast<std::size_t>(s.dim)) return false;
  if (s.id.size() != s.n || s.gid.size() != s.n) return false;
  for (const auto& f : s.fields)
    if (f.data.size() != s.n * static_cast<std::size_t>(f.dim_components)) return false;
  return true;
}
#ifdef NAUT_FUZZ_ASAN
pid_t harness_pid = 0;

// The report ASan hands the callback is its message buffer, which holds everything the process
// printed since it started (64 KiB, then truncated), and a forked child inherits the parent's:
// after ~200,000 inputs the parent's warnings (allocations libhdf5 asked for and got NULL, see
// __asan_default_options) had filled it, the child's report was cut after its first line and,
// undecided, counted as ours (2026-12-25). So a child writes its sanitizer output to a file of
// its own, child_logs/child.<pid> (set after fork), and on_asan_report classifies that.
std::string child_logs;

void in_forked_child() {
  if (!child_logs.empty()) __sanitizer_set_report_path((child_logs + "/child").c_str());
}

/// The child's own report: its log file when it holds one, else ASan's buffer.
std::string child_report(const char* buffer) {
  const std::string path = child_logs + "/child." + std::to_string(getpid());
  std::ifstream in(path, std::ios::binary);
  std::stringstream text;
  text << in.rdbuf();
  const std::string own = text.str();
  return own.find("ERROR: AddressSanitizer") != std::string::npos ? own : std::string(buffer);
}

/// ASan's report callback. In the forked child that reads an .h5 (read_snapshot), a memory error
/// inside libhdf5 is the library crashing on a corrupted file, which without ASan is at best an
/// unnoticed over-read and at worst a SIGSEGV: end the child with SIGSEGV, which read_snapshot
/// reports as "the HDF5 library crashed reading it". Any other report (in our code, or in this
/// process) stays a finding.
void on_asan_report(const char* report) {
  if (getpid() == harness_pid) return;
  const std::string text = child_report(report);
  if (!naut::fuzz::all_stacks_in_libhdf5(text)) {
    // A finding: the child's stderr is discarded, so keep its report where asked.
    if (const char* keep = std::getenv("NAUT_FUZZ_CHILD_REPORT")) {
      if (std::FILE* f = std::fopen(keep, "w")) {
        std::fputs(text.c_str(), f);
        std::fclose(f);
      }
    }
    return;
  }
  std::signal(SIGSEGV, SIG_DFL);
  // A report of a SEGV comes from ASan's SIGSEGV handler, which runs with SIGSEGV blocked: a
  // raise would stay pending and ASan would abort instead (a finding: seen 2026-12-25).
  sigset_t segv;
  sigemptyset(&segv);
  sigaddset(&segv, SIGSEGV);
  sigprocmask(SIG_UNBLOCK, &segv, nullptr);
  std::raise(SIGSEGV);
}
#endif
}  // namespace

// libhdf5 trusts sizes read from the file and mallocs them (0xcc6e96b9cc6e96b9 bytes in
// H5C_protect for regressions/snapshot/hdf5-huge-malloc.bin, 4 GiB for hdf5-4GiB-malloc.bin).
// glibc's malloc returns NULL for the first and libhdf5 reports a clean error; ASan's allocator
// aborts instead unless told to return NULL, and the forked child that reads the .h5 inherits
// libFuzzer's malloc limit (rss_limit_mb), which reports the 4 GiB request as out-of-memory. So
// any malloc above 1 GiB returns NULL here, before libFuzzer's hook sees it. Our own code
// allocates with operator new, which still reports such a size as a finding.
extern "C" const char* __asan_default_options() {
  return "allocator_may_return_null=1:max_allocation_size_mb=1024";
}
// libhdf5 1.10 loses small blocks on some corrupted files (allocated and dropped inside the
// library, e.g. after the NULL above; first seen on 2026-12-13). Our reader closes every id it
// opens.
extern "C" const char* __lsan_default_suppressions() {
  return "leak:libhdf5_serial.so\n";
}
// Without the summary of suppressions used, which every child would print when it exits.
extern "C" const char* __lsan_default_options() {
  return "print_suppressions=0";
}

// The .h5 reader lives in lib/libnrt_hdf5.so, which libnrt loads on first use
// (runtime/src/h5_module.hpp). Loaded here, before fuzzing starts, libFuzzer counts its coverage
// from the first input on.
extern "C" int LLVMFuzzerInitialize(int*, char***) {
  std::string why;
  if (!nrt::io::detail::h5_module(&why)) std::fprintf(stderr, "fuzz_snapshot: %s\n", why.c_str());
  return 0;
}

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  if (size == 0 || size > 512 * 1024) return -1;
#ifdef NAUT_FUZZ_ASAN
  static const bool hooked = [] {
    harness_pid = getpid();
    __asan_set_error_report_callback(on_asan_report);
    child_logs = naut::fuzz::scratch_path(".children");
    ::mkdir(child_logs.c_str(), 0700);
    pthread_atfork(nullptr, nullptr, in_forked_child);
    return true;
  }();
  (void)hooked;
#endif
  static const std::string vtk = naut::fuzz::scratch_path(".vtk");
  static const std::string h5 = naut::fuzz::scratch_path(".h5");
  static const bool no_h5 = std::getenv("NAUT_FUZZ_NO_H5") != nullptr;
  // read_snapshot also dispatches on the HDF5 signature, whatever the extension.
  if (no_h5 && size >= 5 && std::memcmp(data + 1, "\x89HDF", 4) == 0) return -1;
  const std::string& path = data[0] % 2 == 0 || no_h5 ? vtk : h5;
  if (!naut::fuzz::write_bytes(path, data + 1, size - 1)) return 0;
  static const bool direct = std::getenv("NAUT_FUZZ_H5_DIRECT") != nullptr;
  auto got =
      direct && path == h5 ? nrt::io::detail::read_h5(path, "") : nrt::io::read_snapshot(path);
#ifdef NAUT_FUZZ_ASAN
  if (path == h5) {  // the children's logs (warnings, reports classified as libhdf5's)
    std::error_code ec;
    for (const auto& e : std::filesystem::directory_iterator(child_logs, ec))
      std::filesystem::remove(e.path(), ec);
  }
#endif
  if (auto* s = std::get_if<nrt::io::Snapshot>(&got)) {
    if (!consistent(*s)) __builtin_trap();
    return 0;
  }
  // The message starts with our path, so the input cannot forge this prefix (it can, and did,
  // put the words elsewhere in a VTK reader's message).
  static const std::string ours = h5 + " is not a readable restart file (reading it in a child";
  static const std::string ours_vtk =
      vtk + " is not a readable restart file (reading it in a child";
  const std::string& message = std::get<nrt::io::Error>(got).message;
  if (message.empty() || message.starts_with(ours) || message.starts_with(ours_vtk))
    __builtin_trap();
  return 0;
}
