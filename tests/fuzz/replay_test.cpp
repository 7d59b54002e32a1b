// Replays every input in tests/fuzz/regressions/<target>/ (the crashes, hangs and sanitizer
// reports the fuzzers found, kept after the fix) and a sample of the seed inputs through the same
// entry points the libFuzzer targets use, in the ordinary build. Each must return normally. The
// .h5 files that crash libhdf5 itself (known_crashes/) must be a clean Error of read_snapshot.
#include <gtest/gtest.h>
#include <unistd.h>

#include <cstdint>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <variant>
#include <vector>

#include "asan_report.hpp"
#include "nrt/io.hpp"

extern "C" int naut_fuzz_ntl(const std::uint8_t* data, std::size_t size);
extern "C" int naut_fuzz_xml(const std::uint8_t* data, std::size_t size);
extern "C" int naut_fuzz_points(const std::uint8_t* data, std::size_t size);
extern "C" int naut_fuzz_snapshot(const std::uint8_t* data, std::size_t size);

namespace {

namespace fs = std::filesystem;
using Target = int (*)(const std::uint8_t*, std::size_t);

std::string slurp(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

int replay(const std::string& name, Target fn) {
  int n = 0;
  const fs::path dir = fs::path(NAUT_SOURCE_DIR) / "tests" / "fuzz" / "regressions" / name;
  for (const auto& e : fs::directory_iterator(dir)) {
    if (!e.is_regular_file() || e.path().filename() == "README.md") continue;
    const std::string bytes = slurp(e.path());
    SCOPED_TRACE(e.path().string());
    EXPECT_GE(fn(reinterpret_cast<const std::uint8_t*>(bytes.data()), bytes.size()), -1);
    ++n;
  }
  return n;
}

int feed(Target fn, const std::string& bytes) {
  return fn(reinterpret_cast<const std::uint8_t*>(bytes.data()), bytes.size());
}

TEST(FuzzRegressions, FrontEndInputs) {
  EXPECT_GT(replay("ntl", naut_fuzz_ntl), 0);
}
TEST(FuzzRegressions, XmlInputs) {
  EXPECT_GT(replay("xml", naut_fuzz_xml), 0);
}
TEST(FuzzRegressions, PointFileInputs) {
  EXPECT_GT(replay("points", naut_fuzz_points), 0);
}
TEST(FuzzRegressions, SnapshotInputs) {
  EXPECT_GT(replay("snapshot", naut_fuzz_snapshot), 0);
}

TEST(FuzzRegressions, ExamplesGoThroughTheFrontEnd) {
  int n = 0;
  for (const auto& e : fs::recursive_directory_iterator(fs::path(NAUT_SOURCE_DIR) / "examples")) {
    const auto ext = e.path().extension();
    if (ext == ".ntl") {
      EXPECT_EQ(feed(naut_fuzz_ntl, slurp(e.path())), 0);
      ++n;
    }
    if (ext == ".xml") {
      EXPECT_EQ(feed(naut_fuzz_xml, slurp(e.path())), 0);
      ++n;
    }
  }
  EXPECT_GT(n, 5);
}

// Each known crash (first byte: the fuzz target's selector, then the .h5) read as a restart file
// gives an Error naming the file. libhdf5 crashes on them under ASan's allocator (where they were
// found), and there the child process that checks the file must report the library's crash; with
// the ordinary allocator the same files happen to give clean HDF5 errors.
#if defined(__SANITIZE_ADDRESS__)
constexpr bool asan = true;
#define NAUT_REPLAY_ASAN_BUFFER 1
#elif defined(__has_feature)
#if __has_feature(address_sanitizer)
constexpr bool asan = true;
#define NAUT_REPLAY_ASAN_BUFFER 1
#else
constexpr bool asan = false;
#endif
#ifdef NAUT_REPLAY_ASAN_BUFFER
#include <sanitizer/common_interface_defs.h>
#endif

// fuzz_snapshot's check of a forked child after ~200,000 inputs (2026-12-25): ASan's message
// buffer, which the child inherits, was full of the parent's earlier output, the child's report
// was cut after its first line and counted as ours (regressions/snapshot/
// hdf5-child-report-cut-short.bin was that input). The child now classifies its own log. Fill
// the buffer, then replay inputs whose child reports libhdf5's over-read: still no finding (a
// finding traps).
TEST(FuzzRegressions, ChildReportsSurviveAFullSanitizerBuffer) {
#ifdef NAUT_REPLAY_ASAN_BUFFER
  const std::string filler(90, 'x');
  for (int k = 0; k < 1000; ++k) __sanitizer_report_error_summary(filler.c_str());  // 100 KB
  const fs::path dir = fs::path(NAUT_SOURCE_DIR) / "tests" / "fuzz" / "regressions" / "snapshot";
  for (const char* f : {"hdf5-attr-heap-overread.bin", "hdf5-child-report-cut-short.bin"}) {
    SCOPED_TRACE(f);
    EXPECT_GE(feed(naut_fuzz_snapshot, slurp(dir / f)), -1);
  }
#else
  GTEST_SKIP() << "needs ASan";
#endif
}
#else
constexpr bool asan = false;
#endif

TEST(FuzzKnownCrashes, CorruptHdf5FilesAreCleanErrors) {
  const fs::path dir = fs::path(NAUT_SOURCE_DIR) / "tests" / "fuzz" / "known_crashes";
  const fs::path h5 =
      fs::temp_directory_path() / ("naut-known-crash-" + std::to_string(getpid()) + ".h5");
  const std::string crashed = h5.string() +
                              " is not a readable restart file (the HDF5 library crashed reading "
                              "it: segmentation fault)";
  int n = 0, crashes = 0;
  for (const auto& e : fs::directory_iterator(dir)) {
    if (e.path().extension() != ".bin") continue;
    SCOPED_TRACE(e.path().string());
    const std::string bytes = slurp(e.path());
    ASSERT_GT(bytes.size(), 1u);
    std::ofstream(h5, std::ios::binary) << bytes.substr(1);
    const auto got = nrt::io::read_snapshot(h5.string());
    ASSERT_TRUE(std::holds_alternative<nrt::io::Error>(got));
    const std::string& message = std::get<nrt::io::Error>(got).message;
    EXPECT_EQ(message.rfind(h5.string(), 0), 0u) << message;
    crashes += message == crashed;
    ++n;
  }
  fs::remove(h5);
  EXPECT_EQ(n, 2);
  if (asan) {
    EXPECT_GE(crashes, 1) << "no known crash crashed libhdf5 in the child under ASan";
  }
}

// fuzz_snapshot's child classifies an ASan report by where each stack starts (asan_report.hpp).
// The access and allocation stacks below are the ones CI's finding of 2026-12-14 printed
// (regressions/snapshot/hdf5-attr-heap-overread.bin), shortened.
constexpr const char* overread_in_libhdf5 =
    "==1608==ERROR: AddressSanitizer: heap-buffer-overflow on address 0x616000000eb0\n"
    "READ of size 4 at 0x616000000eb0 thread T0\n"
    "    #0 0x563944d3d3b3 in __interceptor_memcpy (/b/bin/fuzz_snapshot+0xdf3b3)\n"
    "    #1 0x7fd4c2990f18  (/lib/x86_64-linux-gnu/libhdf5_serial.so.103+0x190f18)\n"
    "    #2 0x7fd4c29b4ca4 in H5O__msg_iterate_real (/lib/x86_64-linux-gnu/libhdf5_serial.so.103)\n"
    "    #8 0x563944e01fd4 in nrt::io::read_attributes(long) /w/runtime/src/io_hdf5.cpp:237:3\n"
    "\n"
    "0x616000000eb0 is located 8 bytes to the right of 552-byte region\n"
    "allocated by thread T0 here:\n"
    "    #0 0x563944da5fae in malloc (/b/bin/fuzz_snapshot+0x147fae)\n"
    "    #1 0x7fd4c29233e4  (/lib/x86_64-linux-gnu/libhdf5_serial.so.103+0x1233e4)\n"
    "\n"
    "SUMMARY: AddressSanitizer: heap-buffer-overflow\n";

TEST(FuzzAsanReport, LibraryFaultOnItsOwnMemory) {
  EXPECT_TRUE(naut::fuzz::all_stacks_in_libhdf5(overread_in_libhdf5));
}

TEST(FuzzAsanReport, LibraryWritingOurBufferIsOurs) {
  std::string report = overread_in_libhdf5;
  const std::string alloc =
      "    #1 0x7fd4c29233e4  (/lib/x86_64-linux-gnu/libhdf5_serial.so.103+0x1233e4)";
  report.replace(
      report.find(alloc), alloc.size(),
      "    #1 0x5639 in std::vector<double>::resize(unsigned long) /usr/include/c++/12/bits/"
      "stl_vector.h:1011");
  EXPECT_FALSE(naut::fuzz::all_stacks_in_libhdf5(report));
}

// The SEGV report of regressions/snapshot/hdf5-attr-memcpy-segv.bin (found 2026-12-25): libhdf5
// memcpys from a wild pointer, so the first frame is glibc's memcpy (trimmed).
constexpr const char* segv_in_memcpy =
    "==4363==ERROR: AddressSanitizer: SEGV on unknown address 0x616000010430 (pc 0x7f934eb888a2 "
    "bp 0x7ffc638549e0 sp 0x7ffc63854198 T0)\n"
    "==4363==The signal is caused by a READ memory access.\n"
    "    #0 0x7f934eb888a2 in __memcpy_avx512_unaligned_erms string/../sysdeps/x86_64/multiarch/"
    "memmove-vec-unaligned-erms.S:372\n"
    "    #1 0x5591a2aa72a7 in __interceptor_memcpy (/w/build/ci-asan/bin/fuzz_snapshot+0xc92a7)\n"
    "    #2 0x7f934d0f0f18  (/lib/x86_64-linux-gnu/libhdf5_serial.so.103+0x190f18)\n"
    "    #3 0x7f934d114ca4 in H5O__msg_iterate_real "
    "(/lib/x86_64-linux-gnu/libhdf5_serial.so.103+0x1b4ca4)\n"
    "    #9 0x7f934d37a339 in read_attributes /w/runtime/src/io_hdf5.cpp:200:3\n"
    "AddressSanitizer can not provide additional info.\n";

TEST(FuzzAsanReport, LibraryMemcpyFromAWildPointerIsTheLibrarys) {
  EXPECT_TRUE(naut::fuzz::all_stacks_in_libhdf5(segv_in_memcpy));
  // The same glibc frame called from our code is ours.
  std::string ours = segv_in_memcpy;
  const std::string caller = "    #1 0x5591a2aa72a7 in __interceptor_memcpy";
  ours.insert(ours.find(caller),
              "    #1 0x5639 in nrt::io::read_dataset(long, char const*) /w/runtime/src/"
              "io_hdf5.cpp:120:9\n");
  EXPECT_FALSE(naut::fuzz::all_stacks_in_libhdf5(ours));
}

// regressions/snapshot/hdf5-attr-memcpy-segv-2.bin replayed by this test: libhdf5 reads past its
// own buffer into the redzone beside a chunk this process had freed (trimmed).
constexpr const char* overflow_beside_freed_chunk =
    "==5544==ERROR: AddressSanitizer: heap-buffer-overflow on address 0x616000007da8 at pc 0x5556 "
    "bp 0x7fff sp 0x7fff\n"
    "READ of size 4 at 0x616000007da8 thread T0\n"
    "    #0 0x5556571c6213 in __interceptor_memcpy (/w/bin/test_fuzz_regressions+0x308213)\n"
    "    #1 0x7f50f1590f18  (/lib/x86_64-linux-gnu/libhdf5_serial.so.103+0x190f18)\n"
    "    #8 0x7f50f257a339 in read_attributes /w/runtime/src/io_hdf5.cpp:200:3\n"
    "\n"
    "0x616000007da8 is located 40 bytes to the right of 576-byte region [0x6160000079,0x61600)\n"
    "freed by thread T0 here:\n"
    "    #0 0x55565726a43d in operator delete(void*) (/w/bin/test_fuzz_regressions+0x3ac43d)\n"
    "    #1 0x7f50f4136240 in std::__cxx11::basic_stringbuf<char>::overflow(int) "
    "(/lib/x86_64-linux-gnu/libstdc++.so.6+0x136240)\n"
    "\n"
    "previously allocated by thread T0 here:\n"
    "    #0 0x555657269bdd in operator new(unsigned long) (/w/bin/test_fuzz_regressions+0x3abbdd)\n"
    "    #1 0x55565726d9c4 in allocate /usr/include/c++/12/bits/new_allocator.h:137:27\n";

TEST(FuzzAsanReport, OverflowBesideAFreedChunkIsTheAccessors) {
  EXPECT_TRUE(naut::fuzz::all_stacks_in_libhdf5(overflow_beside_freed_chunk));
  // A use of the freed chunk itself keeps its stacks: ours.
  std::string uaf = overflow_beside_freed_chunk;
  const std::string kind = "heap-buffer-overflow";
  uaf.replace(uaf.find(kind), kind.size(), "heap-use-after-free");
  EXPECT_FALSE(naut::fuzz::all_stacks_in_libhdf5(uaf));
  // A live chunk of ours beside the address stays ours (libhdf5 may have overrun it).
  std::string live = overflow_beside_freed_chunk;
  const std::string freed = "freed by thread T0 here:";
  live.replace(live.find(freed), freed.size(), "allocated by thread T0 here:");
  EXPECT_FALSE(naut::fuzz::all_stacks_in_libhdf5(live));
}

// The child's report of regressions/snapshot/hdf5-attr-memcpy-segv.bin when fuzz_snapshot
// loaded its corpus (trimmed): the wild read landed inside a string libFuzzer had freed.
constexpr const char* use_of_memory_libfuzzer_freed =
    "==9674==ERROR: AddressSanitizer: heap-use-after-free on address 0x616000079430 at pc 0x5562\n"
    "    #0 0x5562c02c7133 in __interceptor_memcpy (/w/bin/fuzz_snapshot+0xc9133)\n"
    "    #1 0x7fd7eed90f18  (/lib/x86_64-linux-gnu/libhdf5_serial.so.103+0x190f18)\n"
    "    #8 0x7fd7efd7a339 in read_attributes /w/runtime/src/io_hdf5.cpp:200:3\n"
    "\n"
    "0x616000079430 is located 432 bytes inside of 513-byte region [0x6160000792,0x6160000794)\n"
    "freed by thread T0 here:\n"
    "    #0 0x5562c036b33d in operator delete(void*) (/w/bin/fuzz_snapshot+0x16d33d)\n"
    "    #1 0x5562c02a7f54 in fuzzer::Sha1ToString[abi:cxx11](unsigned char const*) "
    "(/w/bin/fuzz_snapshot+0xa9f54)\n"
    "\n"
    "previously allocated by thread T0 here:\n"
    "    #0 0x5562c036aadd in operator new(unsigned long) (/w/bin/fuzz_snapshot+0x16cadd)\n"
    "    #1 0x5562c0371d94 in allocate /usr/include/c++/12/bits/new_allocator.h:137:27\n"
    "    #5 0x7fd7f1940244 in std::__cxx11::basic_string<char>::reserve(unsigned long) "
    "(/lib/x86_64-linux-gnu/libstdc++.so.6+0x1)\n";

TEST(FuzzAsanReport, LibraryReadingMemoryOfTheHarnessIsTheLibrarys) {
  EXPECT_TRUE(naut::fuzz::all_stacks_in_libhdf5(use_of_memory_libfuzzer_freed));
  // Memory our reader freed stays a finding.
  std::string ours = use_of_memory_libfuzzer_freed;
  const std::string harness = "fuzzer::Sha1ToString[abi:cxx11](unsigned char const*)";
  ours.replace(ours.find(harness), harness.size(), "nrt::io::read_dataset(long, char const*)");
  EXPECT_FALSE(naut::fuzz::all_stacks_in_libhdf5(ours));
}

// The same wild read landing inside a buffer our reader had freed (a long run of 2026-12-25,
// kept by NAUT_FUZZ_CHILD_REPORT; trimmed): the compact attribute-table build is the library's.
constexpr const char* wild_read_into_memory_we_freed =
    "==19305==ERROR: AddressSanitizer: heap-use-after-free on address 0x61600002b0e0 at pc 0x555d\n"
    "    #0 0x555dfc691133 in __interceptor_memcpy (/w/bin/fuzz_snapshot+0xca133)\n"
    "    #1 0x7f74e4590f18  (/lib/x86_64-linux-gnu/libhdf5_serial.so.103+0x190f18)\n"
    "    #2 0x7f74e45b4ca4 in H5O__msg_iterate_real (/lib/x86_64-linux-gnu/libhdf5_serial.so.103)\n"
    "    #3 0x7f74e4465d2a in H5A__compact_build_table (/lib/x86_64-linux-gnu/libhdf5_serial.so)\n"
    "    #7 0x7f74e445b12e in H5Aiterate2 (/lib/x86_64-linux-gnu/libhdf5_serial.so.103+0x5b12e)\n"
    "    #8 0x7f74e491a339 in read_attributes /w/runtime/src/io_hdf5.cpp:200:3\n"
    "\n"
    "0x61600002b0e0 is located 352 bytes inside of 532-byte region [0x61600002af,0x61600002b1)\n"
    "freed by thread T0 here:\n"
    "    #0 0x555dfc73533d in operator delete(void*) (/w/bin/fuzz_snapshot+0x16e33d)\n"
    "    #11 0x555dfc76f7ef in nrt::io::detail::read_whole_file(std::string const&) "
    "/w/runtime/src/io_read.cpp:40:5\n";

TEST(FuzzAsanReport, TheKnownWildReadIsTheLibrarysWhereverItLands) {
  EXPECT_TRUE(naut::fuzz::all_stacks_in_libhdf5(wild_read_into_memory_we_freed));
  // As the report callback gets it in CI's run of 2026-12-25: after the process's earlier
  // warnings and a leak-suppression summary with a blank line.
  const std::string after_warnings =
      std::string(
          "==28708==WARNING: AddressSanitizer failed to allocate 0x100000220 bytes\n"
          "-----------------------------------------------------\n"
          "Suppressions used:\n"
          "      1         56 libhdf5_serial.so\n"
          "-----------------------------------------------------\n"
          "\n"
          "=================================================================\n") +
      wild_read_into_memory_we_freed;
  EXPECT_TRUE(naut::fuzz::all_stacks_in_libhdf5(after_warnings));
  // Another libhdf5 path into memory our reader freed stays a finding.
  std::string other = wild_read_into_memory_we_freed;
  const std::string build = "H5A__compact_build_table";
  other.replace(other.find(build), build.size(), "H5A__open_common");
  EXPECT_FALSE(naut::fuzz::all_stacks_in_libhdf5(other));
}

TEST(FuzzAsanReport, FaultInOurCodeIsOurs) {
  EXPECT_FALSE(naut::fuzz::all_stacks_in_libhdf5(
      "READ of size 8 at 0x6 thread T0\n"
      "    #0 0x5639 in nrt::io::read_dataset(long, char const*) /w/runtime/src/io_hdf5.cpp:120:9\n"
      "    #1 0x7fd4 in H5Literate2 (/lib/x86_64-linux-gnu/libhdf5_serial.so.103+0x1)\n"));
  EXPECT_FALSE(naut::fuzz::all_stacks_in_libhdf5("no stack at all\n"));
}

}  // namespace
