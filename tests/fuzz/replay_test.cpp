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
#elif defined(__has_feature)
#if __has_feature(address_sanitizer)
constexpr bool asan = true;
#else
constexpr bool asan = false;
#endif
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

TEST(FuzzAsanReport, FaultInOurCodeIsOurs) {
  EXPECT_FALSE(naut::fuzz::all_stacks_in_libhdf5(
      "READ of size 8 at 0x6 thread T0\n"
      "    #0 0x5639 in nrt::io::read_dataset(long, char const*) /w/runtime/src/io_hdf5.cpp:120:9\n"
      "    #1 0x7fd4 in H5Literate2 (/lib/x86_64-linux-gnu/libhdf5_serial.so.103+0x1)\n"));
  EXPECT_FALSE(naut::fuzz::all_stacks_in_libhdf5("no stack at all\n"));
}

}  // namespace
