// End-to-end tests: the real nautc compiles the tiny cases in cases/, the executables run, and
// the numbers they write are checked. All tests share one build cache under the build tree, so
// after the first run every compile is a cache hit.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <sys/stat.h>

#include <chrono>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>

#include "nrt/io.hpp"

namespace {

namespace fs = std::filesystem;
using ::testing::HasSubstr;
using ::testing::Not;

const std::string nautc = NAUTC_PATH;
const std::string cases = E2E_CASES;
const std::string work = E2E_WORK;
const std::string shared_cache = E2E_WORK "/cache";
// Speed matters little here: portable, lightly optimised builds compile fastest.
const std::string fast = " --no-native --opt 1";

struct Result {
  int code = -1;
  std::string out, err;
};

std::string slurp(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

std::string quote(const std::string& s) {
  return "'" + s + "'";
}

/// Runs `cmd` with the shell in `dir`, capturing stdout and stderr.
Result run(const std::string& dir, const std::string& cmd, const std::string& env = "") {
  const std::string out = dir + "/.out", err = dir + "/.err";
  const std::string full =
      "cd " + quote(dir) + " && " + env + " " + cmd + " >" + quote(out) + " 2>" + quote(err);
  const int status = std::system(full.c_str());
  Result r;
  r.code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  r.out = slurp(out);
  r.err = slurp(err);
  return r;
}

class E2E : public ::testing::Test {
 protected:
  void SetUp() override {
    const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
    dir_ = work + "/" + info->name();
    fs::remove_all(dir_);
    fs::create_directories(dir_);
    for (const auto& e : fs::directory_iterator(cases))
      fs::copy(e.path(), dir_ + "/" + e.path().filename().string());
  }

  /// nautc with the shared cache.
  Result nautc_run(const std::string& args, const std::string& cache = shared_cache) {
    return run(dir_, "XDG_CACHE_HOME=" + quote(cache) + " " + quote(nautc) + " " + args);
  }
  /// Compiles cases/NAME.ntl into ./EXE; fails the test on any error.
  void compile(const std::string& name, const std::string& exe, const std::string& flags = "") {
    Result r = nautc_run(name + ".ntl -o " + exe + fast + flags);
    ASSERT_EQ(r.code, 0) << r.err;
  }
  Result exe(const std::string& exe, const std::string& args) {
    return run(dir_, "./" + exe + " --quiet " + args);
  }

  nrt::io::Snapshot read(const std::string& path) {
    auto got = nrt::io::read_snapshot(dir_ + "/" + path);
    if (auto* e = std::get_if<nrt::io::Error>(&got)) ADD_FAILURE() << e->message;
    return std::get_if<nrt::io::Snapshot>(&got) ? std::get<nrt::io::Snapshot>(got)
                                                : nrt::io::Snapshot{};
  }
  /// Every step_*.vtk of an output directory, in order.
  std::vector<std::string> outputs(const std::string& out) {
    std::vector<std::string> v;
    for (const auto& e : fs::directory_iterator(dir_ + "/" + out))
      if (e.path().extension() == ".vtk") v.push_back(out + "/" + e.path().filename().string());
    std::sort(v.begin(), v.end());
    return v;
  }
  nrt::io::Snapshot last(const std::string& out) {
    auto v = outputs(out);
    if (v.empty()) {
      ADD_FAILURE() << "no output in " << out;
      return {};
    }
    return read(v.back());
  }

  std::string dir_;
};

/// Per-particle values of one field by particle id (the runtime sorts particles by cell).
std::map<std::int64_t, std::vector<double>> by_id(const nrt::io::Snapshot& s,
                                                  const std::string& field) {
  std::map<std::int64_t, std::vector<double>> m;
  const nrt::io::Array* a = field == "r" ? nullptr : s.find_field(field);
  const int w = a ? a->dim_components : s.dim;
  const double* data = a ? a->data.data() : s.r.data();
  for (std::size_t k = 0; k < s.n; ++k)
    m[s.id[k]] = std::vector<double>(data + k * w, data + (k + 1) * w);
  return m;
}

double global(const nrt::io::Snapshot& s, const std::string& name) {
  const nrt::io::Global* g = s.find_global(name);
  EXPECT_NE(g, nullptr) << "no global " << name;
  return g ? g->value[0] : NAN;
}

// ------------------------------------------------------------------------- numbers

TEST_F(E2E, FreeFallIsExactForTheIntegrators) {
  compile("free_fall", "fall");
  Result r = exe("fall", "--out out");
  ASSERT_EQ(r.code, 0) << r.err;
  const auto s = last("out");
  ASSERT_EQ(s.step, 100);
  const auto pos = by_id(s, "r"), vel = by_id(s, "v"), rv = by_id(s, "rv"), vv = by_id(s, "vv");
  const double dt = 0.01, g[3] = {0, 0, -9.81};
  for (std::int64_t k = 0; k < 3; ++k) {
    // Replay the generated arithmetic: euler(v, g, dt) = v + g*dt, then r + v*dt.
    double x[3] = {0.5 + k, 0.5, 0.5}, v[3] = {0, 0, double(k)};
    double xv[3] = {0.5 + k, 0.5, 0.5}, w[3] = {0, 0, double(k)};
    for (int n = 0; n < 100; ++n)
      for (int c = 0; c < 3; ++c) {
        xv[c] = xv[c] + w[c] * dt + g[c] * (dt * dt / 2.0);
        w[c] = w[c] + (g[c] + g[c]) * (dt / 2.0);
        v[c] = v[c] + g[c] * dt;
        x[c] = x[c] + v[c] * dt;
      }
    for (int c = 0; c < 3; ++c) {
      EXPECT_EQ(pos.at(k)[c], x[c]) << "particle " << k << " axis " << c;
      EXPECT_EQ(vel.at(k)[c], v[c]);
      EXPECT_EQ(rv.at(k)[c], xv[c]);
      EXPECT_EQ(vv.at(k)[c], w[c]);
    }
    // Verlet is exact for a constant acceleration: r0 + v0 t + g t^2 / 2.
    EXPECT_NEAR(rv.at(k)[2], 0.5 + k * 1.0 - 9.81 / 2, 1e-12);
    EXPECT_NEAR(vv.at(k)[2], k - 9.81, 1e-12);
  }
}

TEST_F(E2E, PeriodicBoundaryWrapsEachAxis) {
  compile("periodic", "periodic");
  Result r = exe("periodic", "--out out");
  ASSERT_EQ(r.code, 0) << r.err;
  const auto pos = by_id(last("out"), "r");
  const double len[3] = {4, 5, 6};
  // particle k started at (0.5 + k, 0.5, 0.5) and moved 6.5 along axis k
  const double start[3][3] = {{0.5, 0.5, 0.5}, {1.5, 0.5, 0.5}, {2.5, 0.5, 0.5}};
  for (int k = 0; k < 3; ++k)
    for (int c = 0; c < 3; ++c) {
      const double want = c == k ? std::fmod(start[k][c] + 6.5, len[c]) : start[k][c];
      EXPECT_NEAR(pos.at(k)[c], want, 1e-9) << "particle " << k << " axis " << c;
      EXPECT_GE(pos.at(k)[c], 0.0);
      EXPECT_LT(pos.at(k)[c], len[c]);
    }
}

TEST_F(E2E, SymmetricWallGivesAMirroredGhost) {
  compile("mirror", "mirror");
  Result r = exe("mirror", "--out out");
  ASSERT_EQ(r.code, 0) << r.err;
  const auto s = last("out");
  ASSERT_EQ(s.n, 1u);
  EXPECT_EQ(s.find_field("count")->data[0], 1.0);  // only its own image is in reach
  EXPECT_DOUBLE_EQ(s.find_field("dist")->data[0], 0.5);
  EXPECT_DOUBLE_EQ(s.find_field("ux")->data[0], -0.3);  // normal component flipped
  EXPECT_DOUBLE_EQ(s.find_field("uy")->data[0], 0.7);
  EXPECT_DOUBLE_EQ(s.find_field("qs")->data[0], -2.0);  // antisymmetric field negated
  EXPECT_DOUBLE_EQ(s.find_field("us")->data[0], -0.3);
  EXPECT_DOUBLE_EQ(s.find_field("us")->data[1], 0.7);
}

TEST_F(E2E, ReductionsAndACondition) {
  compile("reduce", "reduce");
  Result r = exe("reduce", "--out out");
  ASSERT_EQ(r.code, 0) << r.err;
  const auto s = last("out");
  const auto T = by_id(s, "T");
  for (const auto& [id, v] : T) EXPECT_EQ(v[0], id < 4 ? id : id + 2.0) << "id " << id;
  EXPECT_EQ(global(s, "total"), 27.0);
  EXPECT_DOUBLE_EQ(global(s, "average"), 27.0 / 7.0);
  EXPECT_EQ(global(s, "hottest"), 8.0);
  EXPECT_EQ(global(s, "coldest"), 0.0);
  EXPECT_EQ(global(s, "n1"), 3.0);
}

TEST_F(E2E, SetChangesAResultWithoutRebuilding) {
  compile("reduce", "reduce");
  const auto before = fs::last_write_time(dir_ + "/reduce");
  Result r = exe("reduce", "--out out --set heat=3");
  ASSERT_EQ(r.code, 0) << r.err;
  const auto s = last("out");
  EXPECT_EQ(global(s, "heat"), 3.0);
  EXPECT_EQ(global(s, "total"), 39.0);  // the three warm particles gained 3 * 2 s each
  EXPECT_EQ(fs::last_write_time(dir_ + "/reduce"), before);
}

TEST_F(E2E, OutputTimesAreHitExactlyUnderAdaptiveDt) {
  compile("adaptive", "adaptive");
  Result r = exe("adaptive", "--out out");
  ASSERT_EQ(r.code, 0) << r.err;
  const auto files = outputs("out");
  ASSERT_GE(files.size(), 11u);
  // The k-th output is at exactly k/10 (the double nearest k × 0.1, not 0.1 added k times,
  // which drifts to 0.30000000000000004).
  for (std::size_t k = 0; k + 1 < files.size(); ++k)
    EXPECT_EQ(read(files[k]).time, static_cast<double>(k) / 10.0) << files[k];
  const auto s = read(files.back());
  EXPECT_EQ(s.time, 1.0);  // the end time, exactly
  // The user's dt grew by 1.21 every step, untouched by the clipping to output times.
  double dt = 0.013;
  for (int k = 0; k < global(s, "nsteps"); ++k) dt = dt * 1.21;
  EXPECT_EQ(global(s, "dt"), dt);
  EXPECT_NEAR(s.find_field("x")->data[0], 1.0, 1e-12);  // sum of the steps taken
}

TEST_F(E2E, NonFiniteValueStopsWithExitCode2) {
  compile("nan", "nan");
  Result r = exe("nan", "--out out");
  EXPECT_EQ(r.code, 2);
  EXPECT_THAT(r.err, HasSubstr("equation 'probe'"));
  EXPECT_THAT(r.err, HasSubstr("'f'"));
  EXPECT_THAT(r.err, HasSubstr("particle id 2"));
}

// When every particle has left, a max over none is -inf: exit 2, and the message says that no
// particles are left and how many left.
TEST_F(E2E, AMaxOverNoParticlesLeftSaysSo) {
  compile("all_leave", "all_leave");
  const Result r = exe("all_leave", "--out out");
  EXPECT_EQ(r.code, 2);
  EXPECT_THAT(r.err, HasSubstr("made global 'vmax' non-finite (vmax = -inf) at step 15, t = 3.5 "
                               "(no particles are left: 16 left through the cutoff boundaries"));
}

// A radius that the step makes grow past the cell: exit 2 at the pass where it first exceeds the
// cell (the fourth step's: 0.25, 0.5 and 1 are within, 2 is not), naming the pair; the outputs up
// to t = 3, the last good state, are there. Without the growth the run completes.
TEST_F(E2E, ARadiusGrownBeyondTheCellStopsWithExitCode2) {
  compile("growing_radius", "growing_radius");
  const Result still = exe("growing_radius", "--out still");
  EXPECT_EQ(still.code, 0) << still.err;
  for (const auto& [set, pair] : {std::pair{"grow_R", "touching"}, {"grow_h", "neighbours"}}) {
    const std::string out = std::string("out_") + set;
    const Result r = exe("growing_radius", "--out " + out + " --set " + set + "=1");
    EXPECT_EQ(r.code, 2) << r.err;
    EXPECT_THAT(r.err, HasSubstr(std::string(pair) + ": the interaction radius has grown to 2 at "
                                                     "t = 3 (step 4), beyond the cell size 1"));
    const auto files = outputs(out);
    ASSERT_EQ(files.size(), 4u) << set;  // t = 0, 1, 2 and 3
    EXPECT_EQ(read(files.back()).time, 3.0);
  }
}

// ------------------------------------------------------------------------- determinism

/// Every output file of two runs, byte for byte.
void expect_same_outputs(const std::string& dir, const std::string& a, const std::string& b) {
  std::vector<std::string> fa, fb;
  for (const auto& e : fs::directory_iterator(dir + "/" + a)) fa.push_back(e.path().filename());
  for (const auto& e : fs::directory_iterator(dir + "/" + b)) fb.push_back(e.path().filename());
  std::sort(fa.begin(), fa.end());
  std::sort(fb.begin(), fb.end());
  ASSERT_EQ(fa, fb);
  ASSERT_GE(fa.size(), 3u);
  for (const auto& f : fa) {
    if (fs::path(f).extension() != ".vtk") continue;
    EXPECT_TRUE(slurp(dir + "/" + a + "/" + f) == slurp(dir + "/" + b + "/" + f))
        << f << " differs";
  }
}

TEST_F(E2E, OneAndTwoThreadsWriteIdenticalFiles) {
  compile("sph", "sph");
  ASSERT_EQ(exe("sph", "--out one --threads 1").code, 0);
  ASSERT_EQ(exe("sph", "--out two --threads 2").code, 0);
  expect_same_outputs(dir_, "one", "two");
}

TEST_F(E2E, FusedAndUnfusedResultsAreIdentical) {
  compile("sph", "fused");
  compile("sph", "unfused", " --no-fusion");
  ASSERT_EQ(nautc_run("sph.ntl --emit-cpp fused.cpp").code, 0);
  ASSERT_EQ(nautc_run("sph.ntl --no-fusion --emit-cpp unfused.cpp").code, 0);
  auto passes = [](const std::string& s) {
    std::size_t n = 0;
    for (auto p = s.find("nb.stencil_size()"); p != std::string::npos;
         p = s.find("nb.stencil_size()", p + 1))
      ++n;
    return n;
  };
  EXPECT_LT(passes(slurp(dir_ + "/fused.cpp")), passes(slurp(dir_ + "/unfused.cpp")));
  ASSERT_EQ(exe("fused", "--out a --threads 2").code, 0);
  ASSERT_EQ(exe("unfused", "--out b --threads 2").code, 0);
  expect_same_outputs(dir_, "a", "b");
}

TEST_F(E2E, RestartFromStepKEqualsTheUninterruptedRun) {
  compile("sph", "sph");
  ASSERT_EQ(exe("sph", "--out full --threads 2").code, 0);
  const auto full = outputs("full");
  ASSERT_GE(full.size(), 4u);
  Result r = exe("sph", "--out again --threads 2 --restart full/step_000002.vtk");
  ASSERT_EQ(r.code, 0) << r.err;
  const auto a = last("full"), b = last("again");
  EXPECT_EQ(a.step, b.step);
  EXPECT_EQ(a.time, b.time);
  EXPECT_EQ(a.r, b.r);
  EXPECT_EQ(a.id, b.id);
  ASSERT_EQ(a.fields.size(), b.fields.size());
  for (std::size_t k = 0; k < a.fields.size(); ++k) {
    EXPECT_EQ(a.fields[k].name, b.fields[k].name);
    EXPECT_TRUE(a.fields[k].data == b.fields[k].data) << a.fields[k].name << " differs";
  }
  EXPECT_EQ(global(a, "ekin"), global(b, "ekin"));
}

// ------------------------------------------------------------------------- the driver

TEST_F(E2E, SecondBuildIsACacheHit) {
  const std::string cache = dir_ + "/cache";
  const auto t0 = std::chrono::steady_clock::now();
  Result first = nautc_run("periodic.ntl -o a -v" + fast, cache);
  const auto t1 = std::chrono::steady_clock::now();
  Result second = nautc_run("periodic.ntl -o b -v" + fast, cache);
  const auto t2 = std::chrono::steady_clock::now();
  ASSERT_EQ(first.code, 0) << first.err;
  ASSERT_EQ(second.code, 0) << second.err;
  EXPECT_THAT(first.err, HasSubstr("cache miss"));
  EXPECT_THAT(second.err, HasSubstr("nautc: cache hit"));
  EXPECT_THAT(second.err, Not(HasSubstr("compiling")));
  EXPECT_LT(std::chrono::duration<double>(t2 - t1).count(), 1.0);
  EXPECT_EQ(slurp(dir_ + "/a"), slurp(dir_ + "/b"));
  ::testing::Test::RecordProperty("first_build_s",
                                  std::to_string(std::chrono::duration<double>(t1 - t0).count()));
  ::testing::Test::RecordProperty("cache_hit_s",
                                  std::to_string(std::chrono::duration<double>(t2 - t1).count()));
}

// The build prepared the precompiled runtime header (nautc prepare, lib/pch/); a default build
// (-O3 -march=native) puts it on the command line, and GCC really uses it ("! …case.hpp.gch" in
// its -H include trace), rather than silently falling back to the header.
TEST_F(E2E, DefaultBuildsUseThePrecompiledRuntimeHeader) {
  Result built = nautc_run("periodic.ntl -o a -v", dir_ + "/cache");
  ASSERT_EQ(built.code, 0) << built.err;
  EXPECT_THAT(built.err, HasSubstr("nautc: precompiled runtime header: "));
  const std::string marker = "nautc: cache miss: compiling: ";
  const auto at = built.err.find(marker);
  ASSERT_NE(at, std::string::npos) << built.err;
  const std::string cmd =
      built.err.substr(at + marker.size(), built.err.find('\n', at) - at - marker.size());
  const auto out = cmd.find(" -o ");
  ASSERT_NE(out, std::string::npos) << cmd;
  Result trace = run(dir_, cmd.substr(0, out) + " -fsyntax-only -H");
  ASSERT_EQ(trace.code, 0) << trace.out << trace.err;
  EXPECT_THAT(trace.err, HasSubstr("! "));
  EXPECT_THAT(trace.err, HasSubstr("/nrt/case.hpp.gch"));
  EXPECT_THAT(run(dir_, "./a --quiet --out out").code, 0);
}

// libhdf5 (and the ~8 MiB of libraries Debian's links) is not a dependency of a case: libnrt
// loads lib/libnrt_hdf5.so when a run first writes or reads .h5 (runtime/src/h5_module.hpp).
// NRT_HDF5_MODULE names another file: a missing one must only matter to an .h5 run, and there
// give a clear error before anything is written.
TEST_F(E2E, Hdf5IsLoadedOnlyByRunsThatUseIt) {
  ASSERT_EQ(nautc_run("periodic.ntl -o a" + fast, dir_ + "/cache").code, 0);
  Result deps = run(dir_, "ldd ./a");
  ASSERT_EQ(deps.code, 0) << deps.err;
  EXPECT_THAT(deps.out, Not(HasSubstr("hdf5")));
  const std::string missing = "NRT_HDF5_MODULE=" + quote(dir_ + "/no/libnrt_hdf5.so") + " ";
  EXPECT_EQ(run(dir_, missing + "./a --quiet --out vtk --format vtk").code, 0);
  Result h5 = run(dir_, "./a --quiet --out h5 --format hdf5");
  ASSERT_EQ(h5.code, 0) << h5.err;
  EXPECT_TRUE(fs::exists(dir_ + "/h5/periodic.h5"));
  Result bad = run(dir_, missing + "./a --quiet --out bad --format hdf5");
  EXPECT_EQ(bad.code, 1);
  EXPECT_THAT(bad.err, HasSubstr("cannot load the runtime's HDF5 module: "));
  EXPECT_THAT(bad.err, HasSubstr("no/libnrt_hdf5.so"));
  EXPECT_FALSE(fs::exists(dir_ + "/bad/periodic.h5"));
}

TEST_F(E2E, CompilerFailureIsReportedAsAnInternalError) {
  const std::string fake = dir_ + "/fake-cxx";
  std::ofstream(fake) << "#!/bin/sh\n"
                         "if [ \"$1\" = --version ]; then echo 'fake 1.0'; exit 0; fi\n"
                         "echo 'case.cpp:1:1: error: boom from the compiler' >&2\nexit 1\n";
  fs::permissions(fake, fs::perms::owner_all);
  Result r = run(dir_, "XDG_CACHE_HOME=" + quote(dir_ + "/cache") + " CXX=" + quote(fake) + " " +
                           quote(nautc) + " periodic.ntl -o p");
  EXPECT_EQ(r.code, 3);
  EXPECT_THAT(r.err, HasSubstr("nautc: internal compiler error: the generated C++ did not "
                               "compile; log saved to "));
  EXPECT_THAT(r.err, Not(HasSubstr("boom")));
  const std::string log = r.err.substr(r.err.rfind(' ') + 1, r.err.size() - r.err.rfind(' ') - 2);
  EXPECT_THAT(slurp(log), HasSubstr("boom from the compiler"));
  EXPECT_FALSE(fs::exists(dir_ + "/p"));
}

TEST_F(E2E, EmitProjectBuildsWithCMakeAlone) {
  ASSERT_EQ(nautc_run("periodic.ntl --emit-project proj --no-native").code, 0);
  ASSERT_TRUE(fs::exists(dir_ + "/proj/CMakeLists.txt"));
  Result c = run(dir_, "cmake -S proj -B proj/build -G Ninja -DCMAKE_BUILD_TYPE=Release");
  ASSERT_EQ(c.code, 0) << c.out << c.err;
  Result b = run(dir_, "cmake --build proj/build -j 2");
  ASSERT_EQ(b.code, 0) << b.out << b.err;
  Result r = run(dir_, "proj/build/periodic --quiet --out out");
  ASSERT_EQ(r.code, 0) << r.err;
  EXPECT_THAT(r.out, HasSubstr("3 particles, 50 steps"));
  const auto pos = by_id(last("out"), "r");
  EXPECT_NEAR(pos.at(0)[0], 3.0, 1e-9);
}

TEST_F(E2E, CheckReportsAndExitCodes) {
  Result ok = nautc_run("check free_fall.ntl");
  EXPECT_EQ(ok.code, 0) << ok.err;
  std::ofstream(dir_ + "/bad.ntl") << "dimensions 2\nvar dt = 0.1\nstep {\n  q = nope + 1\n}\n";
  Result bad = nautc_run("check bad.ntl");
  EXPECT_EQ(bad.code, 1);
  EXPECT_THAT(bad.err, HasSubstr("bad.ntl:4:"));
  Result missing = nautc_run("check missing.ntl");
  EXPECT_EQ(missing.code, 1);
  EXPECT_EQ(missing.err, "nautc: error: cannot read 'missing.ntl': No such file or directory\n");
  fs::create_directories(dir_ + "/adir.ntl");
  Result isdir = nautc_run("adir.ntl -o x");
  EXPECT_EQ(isdir.code, 1);
  EXPECT_EQ(isdir.err, "nautc: error: cannot read 'adir.ntl': it is a directory\n");
  Result notcompiled = nautc_run("bad.ntl -o bad");
  EXPECT_EQ(notcompiled.code, 1);
  EXPECT_FALSE(fs::exists(dir_ + "/bad"));
  const std::string before = slurp(dir_ + "/free_fall.ntl");
  Result self = nautc_run("free_fall.ntl -o free_fall.ntl");
  EXPECT_EQ(self.code, 1);
  EXPECT_THAT(self.err, HasSubstr("refusing to overwrite"));
  EXPECT_EQ(slurp(dir_ + "/free_fall.ntl"), before);
}

TEST_F(E2E, VersionHelpAndEmitCpp) {
  Result v = nautc_run("--version");
  EXPECT_EQ(v.code, 0);
  EXPECT_THAT(v.out, HasSubstr("nautc "));
  Result h = nautc_run("--help");
  EXPECT_EQ(h.code, 0);
  EXPECT_THAT(h.out, HasSubstr("--emit-project"));
  Result e = nautc_run("free_fall.ntl --emit-cpp ff.cpp --no-line");
  ASSERT_EQ(e.code, 0) << e.err;
  const std::string cpp = slurp(dir_ + "/ff.cpp");
  EXPECT_EQ(cpp.rfind("// generated by nautc from free_fall.ntl", 0), 0u);
  EXPECT_THAT(cpp, Not(HasSubstr("#line")));
  EXPECT_FALSE(fs::exists(dir_ + "/free_fall"));  // --emit-cpp alone builds nothing
}

TEST_F(E2E, ImportErrorWritesNothing) {
  std::ofstream(dir_ + "/broken.xml") << "<simulation><case>\n";
  Result r = nautc_run("import broken.xml -o broken.ntl");
  EXPECT_EQ(r.code, 1);
  EXPECT_FALSE(fs::exists(dir_ + "/broken.ntl"));
  Result m = nautc_run("import nothere.xml -o x.ntl");
  EXPECT_EQ(m.code, 1);
  EXPECT_THAT(m.err, HasSubstr("cannot read 'nothere.xml'"));
}

}  // namespace
