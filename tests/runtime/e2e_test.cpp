// End-to-end tests of the case executable contract (shared/design/executable.md), run on the
// hand-written cases in the generated shape: numbers, files, exit codes, restart, threads, signals.
#include <gtest/gtest.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <cmath>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <map>
#include <regex>
#include <sstream>
#include <string>
#include <thread>
#include <variant>
#include <vector>

#include "nrt/domain.hpp"
#include "nrt/driver.hpp"
#include "nrt/io.hpp"

namespace {

namespace fs = std::filesystem;

struct Result {
  int code = -1;
  std::string out, err;
};

std::string slurp(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

/// A fresh working directory for one test.
fs::path workdir(const std::string& name) {
  const fs::path d = fs::path(NAUT_BINARY_DIR) / "tests" / "runtime" / "e2e_work" / name;
  fs::remove_all(d);
  fs::create_directories(d);
  return d;
}

pid_t spawn(const fs::path& dir, const std::string& exe, const std::vector<std::string>& args) {
  const pid_t pid = fork();
  if (pid == 0) {
    if (chdir(dir.c_str()) != 0) _exit(99);
    setenv("OMP_WAIT_POLICY", "PASSIVE", 0);  // the test machine is shared: no spinning threads
    FILE* o = freopen("stdout.txt", "w", stdout);
    FILE* e = freopen("stderr.txt", "w", stderr);
    if (!o || !e) _exit(98);
    std::vector<char*> argv;
    argv.push_back(const_cast<char*>(exe.c_str()));
    for (const auto& a : args) argv.push_back(const_cast<char*>(a.c_str()));
    argv.push_back(nullptr);
    execv(exe.c_str(), argv.data());
    _exit(97);
  }
  return pid;
}

Result finish(const fs::path& dir, pid_t pid) {
  int status = 0;
  waitpid(pid, &status, 0);
  Result r;
  r.code = WIFEXITED(status) ? WEXITSTATUS(status) : 128 + WTERMSIG(status);
  r.out = slurp(dir / "stdout.txt");
  r.err = slurp(dir / "stderr.txt");
  return r;
}

Result run(const fs::path& dir, const std::string& exe, const std::vector<std::string>& args) {
  return finish(dir, spawn(dir, exe, args));
}

nrt::io::Snapshot load(const fs::path& p) {
  auto got = nrt::io::read_snapshot(p.string());
  if (auto* e = std::get_if<nrt::io::Error>(&got)) {
    ADD_FAILURE() << e->message;
    return {};
  }
  return std::get<nrt::io::Snapshot>(got);
}

double global(const nrt::io::Snapshot& s, const char* name) {
  const nrt::io::Global* g = s.find_global(name);
  EXPECT_NE(g, nullptr) << name;
  return g ? g->value[0] : NAN;
}

/// Index of each id in a snapshot.
std::map<std::int64_t, std::size_t> by_id(const nrt::io::Snapshot& s) {
  std::map<std::int64_t, std::size_t> m;
  for (std::size_t k = 0; k < s.n; ++k) m[s.id[k]] = k;
  return m;
}

/// Two snapshots hold the same state, to the bit.
void expect_same_state(const nrt::io::Snapshot& a, const nrt::io::Snapshot& b) {
  EXPECT_EQ(a.time, b.time);
  EXPECT_EQ(a.step, b.step);
  ASSERT_EQ(a.n, b.n);
  EXPECT_EQ(a.r, b.r);
  EXPECT_EQ(a.id, b.id);
  EXPECT_EQ(a.gid, b.gid);
  ASSERT_EQ(a.fields.size(), b.fields.size());
  for (const auto& f : a.fields) {  // by name: readers may order fields differently
    const nrt::io::Array* g = b.find_field(f.name);
    ASSERT_NE(g, nullptr) << f.name;
    ASSERT_EQ(f.data.size(), g->data.size()) << f.name;
    EXPECT_EQ(0, std::memcmp(f.data.data(), g->data.data(), f.data.size() * sizeof(double)))
        << f.name;
  }
  ASSERT_EQ(a.globals.size(), b.globals.size());
  for (const auto& x : a.globals) {
    const nrt::io::Global* y = b.find_global(x.name);
    ASSERT_NE(y, nullptr) << x.name;
    EXPECT_EQ(x.value, y->value) << x.name;
  }
}

const std::string hand_case = HAND_CASE, hand_case_par = HAND_CASE_PAR, freefall = HAND_FREEFALL,
                  ghosts = HAND_GHOSTS;

// ---- free fall, periodic wrap, cutoff removal
// ----------------------------------------------------

TEST(E2E, FreeFallIsExactForTheIntegratorAndWraps) {
  const fs::path d = workdir("freefall");
  const Result r = run(d, freefall, {"--quiet"});
  ASSERT_EQ(r.code, 0) << r.err;
  const auto s = load(d / "hand_freefall_out" / "step_000004.vtk");
  EXPECT_EQ(s.time, 1.0);
  EXPECT_EQ(s.step, 64);
  ASSERT_EQ(s.n, 16u);  // the lower lattice fell through the cutoff floor
  EXPECT_EQ(s.find_state("removed")->value[0], 16.0);
  nrt::Domain<3> dom;
  dom.min = nrt::Vec<3>{{0, 0, -4}};
  dom.max = nrt::Vec<3>{{1, 1, 4}};
  dom.boundary[0] = dom.boundary[1] = nrt::Boundary::periodic;
  dom.boundary[2] = nrt::Boundary::cutoff;
  for (std::size_t k = 0; k < s.n; ++k) {
    const std::int64_t id = s.id[k];
    ASSERT_LT(id, 16);
    // The same recurrence in doubles: semi-implicit Euler, then the periodic wrap.
    nrt::Vec<3> x{{0.125 + 0.25 * (id % 4), 0.125 + 0.25 * (id / 4 % 4), 2.125}};
    const double dt = 1.0 / 64;
    nrt::Vec<3> v{{0.3, -0.7, 0.0}};
    const nrt::Vec<3> x0 = x;
    for (int step = 0; step < 64; ++step) {
      v = v + nrt::Vec<3>{{0.0, 0.0, -9.81}} * dt;
      x = x + v * dt;
      nrt::confine(dom, x);
    }
    for (int a = 0; a < 3; ++a) EXPECT_EQ(s.r[3 * k + a], x[a]) << "id " << id << " axis " << a;
    // And the closed forms: z = z0 - g dt^2 N(N+1)/2, x and y wrapped into [0, 1).
    EXPECT_NEAR(s.r[3 * k + 2], 2.125 - 9.81 * dt * dt * 64 * 65 / 2, 1e-12);
    EXPECT_NEAR(s.r[3 * k + 0], std::fmod(x0[0] + 0.3, 1.0), 1e-12);
    EXPECT_NEAR(s.r[3 * k + 1], std::fmod(x0[1] - 0.7 + 1.0, 1.0), 1e-12);
    EXPECT_GE(s.r[3 * k + 1], 0.0);
  }
  // Output times hit exactly: 0, 0.25, 0.5, 0.75, 1.
  for (int k = 0; k <= 4; ++k)
    EXPECT_EQ(load(d / "hand_freefall_out" / nrt::io::step_name(k, ".vtk")).time, 0.25 * k);
  const std::regex summary(
      R"(^16 particles, 64 steps, 1 s simulated in [0-9.e+-]+ s wall: [0-9.]+e[0-9]+ particle-steps/s\n$)");
  EXPECT_TRUE(std::regex_match(r.out, summary)) << r.out;
}

TEST(E2E, SetChangesAResultAndRejectsBadValues) {
  const fs::path d = workdir("set");
  ASSERT_EQ(run(d, freefall, {"--quiet", "--set", "vx=0.5", "--out", "a"}).code, 0);
  const auto s = load(d / "a" / "step_000004.vtk");
  EXPECT_EQ(global(s, "vx"), 0.5);
  for (std::size_t k = 0; k < s.n; ++k)
    EXPECT_NEAR(s.r[3 * k], std::fmod(0.125 + 0.25 * (s.id[k] % 4) + 0.5, 1.0), 1e-12);
  Result bad = run(d, freefall, {"--set", "nope=1"});
  EXPECT_EQ(bad.code, 1);
  EXPECT_NE(bad.err.find("nope"), std::string::npos) << bad.err;
  bad = run(d, freefall, {"--set", "vx=fast"});
  EXPECT_EQ(bad.code, 1);
  EXPECT_NE(bad.err.find("not a number"), std::string::npos) << bad.err;
}

// ---- ghosts ----------------------------------------------------------------------------------

TEST(E2E, MirroredAndPeriodicGhostsInAPairSum) {
  const fs::path d = workdir("ghosts");
  ASSERT_EQ(run(d, ghosts, {"--quiet"}).code, 0);
  const auto s = load(d / "hand_ghosts_out" / "step_000001.vtk");
  ASSERT_EQ(s.n, 5u);
  auto idx = by_id(s);
  auto f = [&](const char* name) { return s.find_field(name); };
  auto val = [&](const char* name, std::int64_t id, int c) {
    const auto* a = f(name);
    return a->data[idx[id] * a->dim_components + c];
  };
  EXPECT_EQ(s.gid[0], 3);
  // id 0 at (0.5, 0.05): only its mirror across y = 0: v (1, 2) -> (1, -2), w -> -w, A -> F A F.
  EXPECT_EQ(val("cnt", 0, 0), 1.0);
  EXPECT_EQ(val("vs", 0, 0), 1.0);
  EXPECT_EQ(val("vs", 0, 1), -2.0);
  EXPECT_EQ(val("ws", 0, 0), -1.0);
  EXPECT_NEAR(val("rs", 0, 1), -0.1, 1e-15);
  EXPECT_EQ(val("As", 0, 1), -2.0);
  EXPECT_EQ(val("As", 0, 2), -3.0);
  EXPECT_EQ(val("As", 0, 3), 4.0);
  // ids 1 and 2 see each other through the periodic x faces, unchanged.
  EXPECT_EQ(val("cnt", 1, 0), 1.0);
  EXPECT_EQ(val("vs", 1, 0), 5.0);
  EXPECT_EQ(val("vs", 1, 1), 6.0);
  EXPECT_EQ(val("ws", 1, 0), 3.0);
  EXPECT_NEAR(val("rs", 1, 0), -0.1, 1e-15);
  EXPECT_EQ(val("vs", 2, 0), 3.0);
  EXPECT_NEAR(val("rs", 2, 0), 0.1, 1e-15);
  EXPECT_EQ(val("As", 2, 0), 2.0);
  // id 3 near the top mirror: its own image at distance 0.06.
  EXPECT_EQ(val("cnt", 3, 0), 1.0);
  EXPECT_EQ(val("vs", 3, 1), -8.0);
  EXPECT_EQ(val("ws", 3, 0), -4.0);
  EXPECT_NEAR(val("rs", 3, 1), 0.06, 1e-15);
  EXPECT_EQ(val("cnt", 4, 0), 0.0);
}

// ---- the DEM-like case: reductions, conditions, adaptive dt, restart, threads
// --------------------

TEST(E2E, ReductionConditionAndOutputTimesUnderAdaptiveDt) {
  const fs::path d = workdir("dem");
  const Result r = run(d, hand_case, {"--quiet"});
  ASSERT_EQ(r.code, 0) << r.err;
  const fs::path out = d / "hand_case_out";
  const auto s0 = load(out / "step_000000.vtk");
  const auto s = load(out / "step_000005.vtk");
  ASSERT_EQ(s.n, 37u);
  // Reductions recomputed from the written fields.
  const auto* v = s.find_field("v");
  double e = 0, vmax = 0;
  for (std::size_t k = 0; k < s.n; ++k) {
    const double vx = v->data[2 * k], vy = v->data[2 * k + 1];
    e += 0.5 * 1e-3 * (vx * vx + vy * vy);
    vmax = std::max(vmax, std::sqrt(vx * vx + vy * vy));
  }
  EXPECT_NEAR(global(s, "E"), e, 1e-15 + 1e-12 * e);
  EXPECT_EQ(global(s, "vmax"), vmax);
  EXPECT_EQ(global(s, "n_moving"), 27.0);
  EXPECT_GT(global(s, "E"), 0.0);
  // The condition: gid 5 (the floor) never moves; the grains do.
  auto i0 = by_id(s0), i1 = by_id(s);
  int moved = 0;
  for (auto [id, k] : i1) {
    const bool same = s.r[2 * k] == s0.r[2 * i0[id]] && s.r[2 * k + 1] == s0.r[2 * i0[id] + 1];
    if (s.gid[k] == 5) {
      EXPECT_TRUE(same) << "id " << id;
    }
    moved += !same;
  }
  EXPECT_EQ(moved, 27);
  // Output times hit exactly (t_k = t_{k-1} + 0.01) while the user's dt stays the adaptive one.
  double t = 0;
  for (int k = 0; k <= 5; ++k) {
    const auto sk = load(out / nrt::io::step_name(k, ".vtk"));
    EXPECT_EQ(sk.time, k == 5 ? 0.05 : t) << k;
    if (k > 0) {
      const double want = std::min(1e-4, 0.02 * 0.01 / std::max(global(sk, "vmax"), 1e-12));
      EXPECT_EQ(global(sk, "dt"), want);
    }
    t = t + 0.01;
  }
  const std::string pvd = slurp(out / "hand_case.pvd");
  EXPECT_NE(pvd.find("timestep=\"0.03\""), std::string::npos) << pvd;
  EXPECT_NE(pvd.find("file=\"step_000005.vtk\""), std::string::npos) << pvd;
  // --set changes the result.
  ASSERT_EQ(run(d, hand_case, {"--quiet", "--set", "k=80", "--out", "k80"}).code, 0);
  EXPECT_NE(global(load(d / "k80" / "step_000005.vtk"), "E"), global(s, "E"));
}

TEST(E2E, RestartEqualsTheUninterruptedRunBitForBit) {
  const fs::path d = workdir("restart");
  ASSERT_EQ(run(d, hand_case, {"--quiet", "--out", "full"}).code, 0);
  const auto full = load(d / "full" / "step_000005.vtk");
  // Stop after 237 steps (not an output time), then continue from that state.
  ASSERT_EQ(run(d, hand_case, {"--quiet", "--out", "part", "--max-steps", "237"}).code, 0);
  const auto part = load(d / "part" / "step_000003.vtk");
  EXPECT_EQ(part.step, 237);
  const Result r =
      run(d, hand_case, {"--quiet", "--out", "part", "--restart", "part/step_000003.vtk"});
  ASSERT_EQ(r.code, 0) << r.err;
  expect_same_state(load(d / "part" / "step_000006.vtk"), full);
  EXPECT_NE(r.out.find(std::to_string(full.step - 237) + " steps"), std::string::npos) << r.out;
  const std::string pvd = slurp(d / "part" / "hand_case.pvd");
  EXPECT_NE(pvd.find("step_000002.vtk"), std::string::npos) << pvd;
  EXPECT_NE(pvd.find("step_000006.vtk"), std::string::npos) << pvd;
  // From a regular output of the full run, in binary VTK and HDF5 too.
  ASSERT_EQ(
      run(d, hand_case, {"--quiet", "--out", "again", "--restart", "full/step_000002.vtk"}).code,
      0);
  expect_same_state(load(d / "again" / "step_000005.vtk"), full);
  ASSERT_EQ(run(d, hand_case, {"--quiet", "--out", "bin", "--format", "vtk-binary"}).code, 0);
  ASSERT_EQ(
      run(d, hand_case, {"--quiet", "--out", "bin2", "--restart", "bin/step_000004.vtk"}).code, 0);
  expect_same_state(load(d / "bin2" / "step_000005.vtk"), full);
  ASSERT_EQ(run(d, hand_case, {"--quiet", "--out", "h5", "--format", "hdf5"}).code, 0);
  ASSERT_EQ(run(d, hand_case,
                {"--quiet", "--out", "h5", "--format", "hdf5", "--restart",
                 "h5/hand_case.h5:step_000001"})
                .code,
            0);
  expect_same_state(load(d / "h5" / "hand_case.h5"), full);
}

TEST(E2E, OneAndTwoThreadsGiveIdenticalFiles) {
  const fs::path d = workdir("threads");
  ASSERT_EQ(run(d, hand_case_par, {"--quiet", "--threads", "1", "--out", "t1"}).code, 0);
  ASSERT_EQ(run(d, hand_case_par, {"--quiet", "--threads", "2", "--out", "t2"}).code, 0);
  for (int k = 0; k <= 5; ++k) {
    const std::string name = nrt::io::step_name(k, ".vtk");
    EXPECT_EQ(slurp(d / "t1" / name), slurp(d / "t2" / name)) << name;
  }
  // The thread-forced build computes the same numbers as the default one.
  ASSERT_EQ(run(d, hand_case, {"--quiet", "--out", "serial"}).code, 0);
  EXPECT_EQ(slurp(d / "t2" / "step_000005.vtk"), slurp(d / "serial" / "step_000005.vtk"));
}

// ---- failures, signals, arguments
// ----------------------------------------------------------------

TEST(E2E, NanExitsTwoNamingEquationFieldParticleAndWritesTheLastGoodState) {
  const fs::path d = workdir("nan");
  const Result r = run(d, hand_case, {"--quiet", "--set", "nan_at=0.025"});
  EXPECT_EQ(r.code, 2) << r.err;
  EXPECT_NE(r.err.find("equation 'probe'"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("field 'probe'"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("particle id 3"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("step_000003.vtk"), std::string::npos) << r.err;
  const auto last = load(d / "hand_case_out" / "step_000003.vtk");
  EXPECT_GE(last.time, 0.025);  // the state at the start of the failing step
  EXPECT_LT(last.time, 0.025 + 1.01e-4);
  for (const auto& f : last.fields)
    for (double x : f.data) ASSERT_TRUE(std::isfinite(x)) << f.name;
  // The replayed state equals a run stopped at that step.
  ASSERT_EQ(
      run(d, hand_case, {"--quiet", "--out", "stop", "--max-steps", std::to_string(last.step)})
          .code,
      0);
  auto stopped = load(d / "stop" / "step_000003.vtk");
  const auto* nan_at = stopped.find_global("nan_at");
  ASSERT_NE(nan_at, nullptr);
  for (auto& g : stopped.globals)
    if (g.name == "nan_at") g.value[0] = 0.025;
  expect_same_state(last, stopped);
}

TEST(E2E, SigintFinishesTheStepWritesTheStateAndExits130) {
  const fs::path d = workdir("sigint");
  const pid_t pid = spawn(d, hand_case, {"--quiet", "--end-time", "1000"});
  // Once the run is under way (its first output exists), interrupt it.
  for (int k = 0; k < 200 && !fs::exists(d / "hand_case_out" / "step_000000.vtk"); ++k)
    std::this_thread::sleep_for(std::chrono::milliseconds(50));
  std::this_thread::sleep_for(std::chrono::milliseconds(300));
  kill(pid, SIGINT);
  const Result r = finish(d, pid);
  EXPECT_EQ(r.code, 130) << r.err;
  EXPECT_NE(r.err.find("interrupted"), std::string::npos) << r.err;
  EXPECT_NE(r.out.find("particles,"), std::string::npos) << r.out;  // the summary still comes
  std::vector<fs::path> files;
  for (auto& e : fs::directory_iterator(d / "hand_case_out"))
    if (e.path().extension() == ".vtk") files.push_back(e.path());
  std::sort(files.begin(), files.end());
  ASSERT_FALSE(files.empty());
  const auto last = load(files.back());
  EXPECT_GT(last.step, 0);
  EXPECT_LT(last.time, 1000.0);
  // and it restarts.
  EXPECT_EQ(
      run(d, hand_case, {"--quiet", "--restart", files.back().string(), "--max-steps", "3"}).code,
      0);
}

TEST(E2E, UnwritableOutputAndBadFlagsExitOne) {
  const fs::path d = workdir("flags");
  std::ofstream(d / "blocker") << "x";
  Result r = run(d, hand_case, {"--out", "blocker/sub"});
  EXPECT_EQ(r.code, 1);
  EXPECT_NE(r.err.find("blocker/sub"), std::string::npos) << r.err;
  r = run(d, hand_case, {"--bogus"});
  EXPECT_EQ(r.code, 1);
  EXPECT_NE(r.err.find("unknown option '--bogus'"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("usage:"), std::string::npos) << r.err;
  for (auto args : std::vector<std::vector<std::string>>{{"--threads", "0"},
                                                         {"--format", "png"},
                                                         {"--end-time"},
                                                         {"--max-steps", "-3"},
                                                         {"stray"},
                                                         {"--restart", "missing.vtk"}}) {
    r = run(d, hand_case, args);
    EXPECT_EQ(r.code, 1) << args[0];
    EXPECT_NE(r.err.find("error:"), std::string::npos) << r.err;
  }
  r = run(d, hand_case, {"--help"});
  EXPECT_EQ(r.code, 0);
  EXPECT_NE(r.out.find("usage:"), std::string::npos);
  EXPECT_NE(r.out.find("k=50"), std::string::npos) << r.out;
  // --format none writes nothing but still runs and summarises; --end-time shortens the run.
  r = run(d, hand_case, {"--format", "none", "--end-time", "0.01", "--out", "none"});
  EXPECT_EQ(r.code, 0);
  EXPECT_FALSE(fs::exists(d / "none"));
  EXPECT_NE(r.out.find("0.01 s simulated"), std::string::npos) << r.out;
}

// libgomp reads its environment before main: the executable's .preinit_array entry sets a short
// spin (runtime/src/omp_env.cpp) unless the user chose a wait policy or a spin count.
TEST(E2E, ShortOpenMpSpinUnlessTheUserChoseOne) {
  const fs::path d = workdir("spin");
  const auto show = [&](const std::string& env) {
    const std::string cmd = "env -u OMP_WAIT_POLICY -u GOMP_SPINCOUNT OMP_DISPLAY_ENV=verbose " +
                            env + " '" + hand_case + "' --help > '" + (d / "env.txt").string() +
                            "' 2>&1";
    EXPECT_EQ(std::system(cmd.c_str()), 0) << cmd;
    return slurp(d / "env.txt");
  };
  std::string out = show("");
  EXPECT_NE(out.find(std::string("GOMP_SPINCOUNT = '") + nrt::default_spin_count + "'"),
            std::string::npos)
      << out;
  out = show("OMP_WAIT_POLICY=active");
  EXPECT_NE(out.find("OMP_WAIT_POLICY = 'ACTIVE'"), std::string::npos) << out;
  EXPECT_EQ(out.find(std::string("GOMP_SPINCOUNT = '") + nrt::default_spin_count + "'"),
            std::string::npos)
      << out;
  out = show("GOMP_SPINCOUNT=12345");
  EXPECT_NE(out.find("GOMP_SPINCOUNT = '12345'"), std::string::npos) << out;

  // The executed-again process keeps the case's name (ps, top, /proc/PID/comm).
  const pid_t pid = fork();
  if (pid == 0) {
    unsetenv("OMP_WAIT_POLICY");
    unsetenv("GOMP_SPINCOUNT");
    if (!freopen("/dev/null", "w", stdout) || !freopen("/dev/null", "w", stderr)) _exit(98);
    execl(hand_case.c_str(), hand_case.c_str(), "--end-time", "1e6", "--format", "none", "--quiet",
          static_cast<char*>(nullptr));
    _exit(97);
  }
  ASSERT_GT(pid, 0);
  const std::string proc = "/proc/" + std::to_string(pid);
  const auto t0 = std::chrono::steady_clock::now();
  while (slurp(proc + "/environ").find("GOMP_SPINCOUNT=") == std::string::npos &&
         std::chrono::steady_clock::now() - t0 < std::chrono::seconds(10))
    std::this_thread::sleep_for(std::chrono::milliseconds(5));
  const bool again = slurp(proc + "/environ").find("GOMP_SPINCOUNT=") != std::string::npos;
  const std::string comm = slurp(proc + "/comm");
  kill(pid, SIGKILL);
  waitpid(pid, nullptr, 0);
  EXPECT_TRUE(again) << "the executable did not run again with GOMP_SPINCOUNT set";
  EXPECT_EQ(comm, fs::path(hand_case).filename().string().substr(0, 15) + "\n");
}

}  // namespace
