// Faults while running, on generated cases (tests/runtime covers SIGINT and NaN on hand-written
// ones): SIGTERM, a non-finite field from overflow, dt driven to zero by an equation, a disk that
// fills up (a small tmpfs, or an LD_PRELOAD shim that fails write()), and kill -9 at random times.
#include <gmock/gmock.h>
#include <sys/mount.h>

#include <chrono>
#include <cmath>
#include <cstring>
#include <random>
#include <thread>

#include "rely_util.hpp"

namespace naut::rely {
namespace {

using ::testing::HasSubstr;

class Faults : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = workdir(::testing::UnitTest::GetInstance()->current_test_info()->name());
    exe_ = compile(dir_, "long");
    ASSERT_FALSE(exe_.empty());
  }
  /// Waits until `file` exists (at most ~20 s).
  static bool wait_for(const fs::path& file) {
    for (int k = 0; k < 400 && !fs::exists(file); ++k)
      std::this_thread::sleep_for(std::chrono::milliseconds(50));
    return fs::exists(file);
  }
  /// The last good state: the newest output parses and holds only finite numbers.
  static nrt::io::Snapshot newest(const fs::path& out) {
    const auto files = vtk_outputs(out);
    if (files.empty()) {
      ADD_FAILURE() << "no output in " << out;
      return {};
    }
    auto s = load(files.back());
    for (const auto& f : s.fields)
      for (double x : f.data) EXPECT_TRUE(std::isfinite(x)) << f.name;
    return s;
  }
  fs::path dir_;
  std::string exe_;
};

TEST_F(Faults, SigtermFinishesTheStepWritesTheStateAndExits130) {
  const pid_t pid = spawn(dir_, exe_, {"--quiet", "--out", "o"});
  ASSERT_TRUE(wait_for(dir_ / "o" / "step_000003.vtk"));
  kill(pid, SIGTERM);
  const Result r = finish(dir_, pid);
  EXPECT_EQ(r.code, 130) << r.err;
  EXPECT_THAT(r.err, HasSubstr("interrupted"));
  EXPECT_EQ(check_outputs(dir_ / "o"), "");
  const auto last = newest(dir_ / "o");
  EXPECT_GT(last.step, 30);
  // The state written at the signal is the state after a whole step: restarting from it and
  // running 5 steps equals the state 5 steps later in an uninterrupted run stopped there.
  const std::string from = vtk_outputs(dir_ / "o").back().string();
  ASSERT_EQ(run(dir_, exe_, {"--quiet", "--out", "a", "--restart", from, "--max-steps", "5"}).code,
            0);
  ASSERT_EQ(
      run(dir_, exe_, {"--quiet", "--out", "b", "--max-steps", std::to_string(last.step + 5)}).code,
      0);
  const auto a = load(vtk_outputs(dir_ / "a").back()), b = load(vtk_outputs(dir_ / "b").back());
  EXPECT_EQ(a.step, b.step);
  EXPECT_EQ(a.r, b.r);
}

TEST_F(Faults, OverflowStopsWithExit2NamingEquationFieldAndParticle) {
  const Result r = run(dir_, exe_, {"--quiet", "--out", "o", "--set", "blowup=1e100"});
  EXPECT_EQ(r.code, 2) << r.err;
  EXPECT_THAT(r.err, HasSubstr("long.ntl:25"));  // the `grow` equation
  EXPECT_THAT(r.err, HasSubstr("field 'g'"));
  EXPECT_THAT(r.err, HasSubstr("particle id"));
  EXPECT_THAT(r.err, HasSubstr("the last good state is in o/step_"));
  EXPECT_EQ(check_outputs(dir_ / "o"), "");
  const auto last = newest(dir_ / "o");
  EXPECT_EQ(last.step, 3);  // 1e100^3 is finite, the 4th step overflows
  EXPECT_EQ(last.find_field("g")->data[0], 1e300);
}

/// Every field of `part` is in `whole` with the same bits; r, id, time and step equal too.
void expect_contained(const nrt::io::Snapshot& part, const nrt::io::Snapshot& whole) {
  EXPECT_EQ(part.step, whole.step);
  EXPECT_EQ(part.time, whole.time);
  EXPECT_TRUE(part.r == whole.r) << "positions differ";
  EXPECT_EQ(part.id, whole.id);
  for (const auto& f : part.fields) {
    const nrt::io::Array* g = whole.find_field(f.name);
    ASSERT_NE(g, nullptr) << f.name;
    ASSERT_EQ(f.data.size(), g->data.size()) << f.name;
    EXPECT_EQ(0, std::memcmp(f.data.data(), g->data.data(), f.data.size() * sizeof(double)))
        << f.name << " differs";
  }
}

TEST_F(Faults, TheLastGoodStateLeavesOutTransientFieldsAndRestartsExactly) {
  // long.ntl's `n = near()` is assigned by every step before anything reads it (transient):
  // the backup does not hold it, so the file written at the failure leaves it out; every true
  // state field is the state before the failing step, bit for bit.
  const Result r = run(dir_, exe_, {"--quiet", "--out", "o", "--set", "blowup=1e100"});
  EXPECT_EQ(r.code, 2) << r.err;
  EXPECT_THAT(r.err, HasSubstr("(without n, not state"));
  ASSERT_EQ(
      run(dir_, exe_, {"--quiet", "--out", "w", "--set", "blowup=1e100", "--max-steps", "3"}).code,
      0);
  const auto fault = newest(dir_ / "o"), whole = newest(dir_ / "w");
  ASSERT_EQ(fault.step, 3);
  EXPECT_EQ(fault.find_field("n"), nullptr);
  ASSERT_NE(whole.find_field("n"), nullptr);
  EXPECT_EQ(fault.fields.size() + 1, whole.fields.size());
  expect_contained(fault, whole);
  // Restarting from the file without n equals restarting from the complete one, n included.
  const std::string from_fault = vtk_outputs(dir_ / "o").back().string();
  const std::string from_whole = vtk_outputs(dir_ / "w").back().string();
  for (const auto& [out, from] : {std::pair{"ra", from_fault}, std::pair{"rb", from_whole}})
    ASSERT_EQ(
        run(dir_, exe_,
            {"--quiet", "--out", out, "--restart", from, "--set", "blowup=1", "--max-steps", "12"})
            .code,
        0);
  const auto a = newest(dir_ / "ra"), b = newest(dir_ / "rb");
  EXPECT_EQ(a.step, 15);
  ASSERT_NE(a.find_field("n"), nullptr);
  EXPECT_EQ(a.fields.size(), b.fields.size());
  expect_contained(a, b);
}

TEST_F(Faults, DtDrivenToZeroStopsWithExit2AndTheLastGoodState) {
  // dt: 0.001 (step 0), 0.0006 (step 1), then -0.0002 from the `shrinking` equation in step 2.
  const Result r = run(dir_, exe_, {"--quiet", "--out", "o", "--set", "shrink=0.0004"});
  EXPECT_EQ(r.code, 2) << r.err;
  EXPECT_THAT(r.err, HasSubstr("equation 'shrinking' (long.ntl:28) set dt = -0.0001999"));
  EXPECT_THAT(r.err, HasSubstr("at step 2"));
  EXPECT_THAT(r.err, HasSubstr("must be positive"));
  EXPECT_THAT(r.err, HasSubstr("the last good state is in o/step_"));
  EXPECT_EQ(check_outputs(dir_ / "o"), "");
  const auto last = newest(dir_ / "o");
  EXPECT_EQ(last.step, 2);     // the state before the failing step
  double dt = 0.001, t = 0.0;  // the run's own arithmetic
  t = t + dt;
  dt = dt - 0.0004;
  t = t + dt;
  EXPECT_EQ(last.time, t);
}

/// A run into `out` that fills the disk: a clear error naming the file and the cause, exit 1,
/// every file left behind complete.
void expect_clean_disk_full(const Result& r, const fs::path& out, int min_outputs) {
  EXPECT_EQ(r.code, 1) << r.err;
  EXPECT_THAT(r.err, HasSubstr("No space left on device")) << r.err;
  EXPECT_THAT(r.err, HasSubstr("cannot write '"));
  EXPECT_EQ(check_outputs(out), "");
  EXPECT_GE(static_cast<int>(vtk_outputs(out).size()), min_outputs);
}

TEST_F(Faults, DiskFullOnASmallTmpfsKeepsEarlierOutputIntact) {
  fs::create_directories(dir_ / "small");
  if (mount("tmpfs", (dir_ / "small").c_str(), "tmpfs", 0, "size=256k") != 0)
    GTEST_SKIP() << "cannot mount a tmpfs here (" << std::strerror(errno)
                 << "); the LD_PRELOAD test covers disk-full";
  const Result r = run(dir_, exe_, {"--quiet", "--out", "small/o"});
  expect_clean_disk_full(r, dir_ / "small" / "o", 2);
  umount((dir_ / "small").c_str());
}

TEST_F(Faults, WriteFailingWithEnospcKeepsEarlierOutputIntact) {
  const Result r = run(dir_, exe_, {"--quiet", "--out", "o"},
                       {"LD_PRELOAD=" RELY_SHIM, "NAUT_SHIM_BYTES=200000"});
  expect_clean_disk_full(r, dir_ / "o", 2);
}

TEST_F(Faults, KillNineAtRandomTimesNeverLeavesATruncatedFile) {
  std::mt19937 rng(12345);
  std::uniform_int_distribution<int> ms(50, 900);
  const char* formats[] = {"vtk", "vtk-binary", "hdf5"};
  for (int k = 0; k < 6; ++k) {
    const std::string out = "k" + std::to_string(k), format = formats[k % 3];
    const pid_t pid = spawn(dir_, exe_, {"--quiet", "--out", out, "--format", format});
    ASSERT_TRUE(wait_for(dir_ / out / (format == "hdf5" ? "long.xdmf" : "step_000000.vtk")));
    std::this_thread::sleep_for(std::chrono::milliseconds(ms(rng)));
    kill(pid, SIGKILL);
    EXPECT_EQ(finish(dir_, pid).code, 128 + SIGKILL);
    SCOPED_TRACE(out + " (" + format + ")");
    // A kill leaves at most the temporary of the file being written: readers never see it,
    // and every other file is complete.
    for (const auto& f : files_in(dir_ / out))
      if (f.filename().string().find(".tmp.") != std::string::npos) fs::remove(f);
    EXPECT_EQ(check_outputs(dir_ / out), "");
    if (format != "hdf5") {
      EXPECT_GE(vtk_outputs(dir_ / out).size(), 1u);
    }
  }
}

}  // namespace
}  // namespace naut::rely
