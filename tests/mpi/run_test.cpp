// The MPI executable's contract (nrt::mpi::run, runtime/mpi/nrt/mpi/driver.hpp) on the hand case
// tests/mpi/mpi_hand_case.cpp, run under mpiexec with 1, 2 and 4 ranks as child processes; the
// outputs are read back with the serial nrt::io readers. This test itself is not an MPI process.
//
// Tolerance: 0. Owned particles are sorted by (cell, id) and halo cells are filled in their source
// cell's order, so every pair sum adds the same terms in the same order on any rank count, and
// the global sums are exact (runtime/mpi/README.md, "Determinism"): every rank count gives the
// same bits, which this test demands.
#include <gtest/gtest.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>
#include <string>
#include <thread>
#include <variant>
#include <vector>

#include "nrt/io.hpp"

namespace {

namespace fs = std::filesystem;
const std::string work = std::string(NAUT_BINARY_DIR) + "/tests/mpi/run_test";

struct Outcome {
  int rc = -1;
  std::string out, err;
};

std::string slurp(const std::string& path) {
  std::ifstream in(path);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

std::string command(int np, const std::string& args) {
  return std::string(MPIEXEC) + " -n " + std::to_string(np) + " " + MPI_HAND_CASE + " " + args;
}

/// Runs the case in `work` on np ranks and waits for it.
Outcome run_case(int np, const std::string& name, const std::string& args) {
  fs::create_directories(work);
  const std::string log = work + "/" + name;
  const std::string cmd = "cd " + work + " && " + command(np, "--out " + name + " " + args) +
                          " > " + log + ".stdout 2> " + log + ".stderr";
  const int status = std::system(cmd.c_str());
  Outcome r;
  r.rc = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  r.out = slurp(log + ".stdout");
  r.err = slurp(log + ".stderr");
  return r;
}

int count(const std::string& text, const std::string& what) {
  int k = 0;
  for (auto at = text.find(what); at != std::string::npos; at = text.find(what, at + 1)) ++k;
  return k;
}

nrt::io::Snapshot read(const std::string& spec) {
  auto got = nrt::io::read_snapshot(work + "/" + spec);
  if (auto* e = std::get_if<nrt::io::Error>(&got)) ADD_FAILURE() << e->message;
  return std::holds_alternative<nrt::io::Snapshot>(got) ? std::get<nrt::io::Snapshot>(got)
                                                        : nrt::io::Snapshot{};
}

/// Every per-particle value of a snapshot by particle id (r, gid, then the fields by name: the
/// formats list them in different orders).
std::map<std::int64_t, std::vector<double>> by_id(const nrt::io::Snapshot& s) {
  std::vector<const nrt::io::Array*> fields;
  for (const auto& f : s.fields) fields.push_back(&f);
  std::sort(fields.begin(), fields.end(), [](auto* a, auto* b) { return a->name < b->name; });
  std::map<std::int64_t, std::vector<double>> m;
  for (std::size_t i = 0; i < s.n; ++i) {
    std::vector<double>& row = m[s.id[i]];
    row.assign(s.r.begin() + static_cast<std::ptrdiff_t>(i * s.dim),
               s.r.begin() + static_cast<std::ptrdiff_t>((i + 1) * s.dim));
    row.push_back(s.gid[i]);
    for (const auto* f : fields)
      for (int c = 0; c < f->dim_components; ++c) row.push_back(f->data[i * f->dim_components + c]);
  }
  return m;
}

/// The particles of several snapshots (VTK pieces) by id.
std::map<std::int64_t, std::vector<double>> by_id(const std::vector<nrt::io::Snapshot>& pieces) {
  std::map<std::int64_t, std::vector<double>> all;
  for (const auto& p : pieces) all.merge(by_id(p));
  return all;
}

/// Same time, step and globals, and the same values for every particle id.
void expect_same_state(const nrt::io::Snapshot& a, const nrt::io::Snapshot& b,
                       const std::string& what) {
  EXPECT_EQ(a.time, b.time) << what;
  EXPECT_EQ(a.step, b.step) << what;
  EXPECT_EQ(a.n, b.n) << what;
  ASSERT_EQ(a.globals.size(), b.globals.size()) << what;
  for (std::size_t g = 0; g < a.globals.size(); ++g)
    EXPECT_EQ(a.globals[g].value, b.globals[g].value) << what << ": global " << a.globals[g].name;
  EXPECT_TRUE(by_id(a) == by_id(b)) << what << ": particle values differ";
}

constexpr int outputs = 6;  // t = 0, 0.002, ..., 0.01
constexpr const char* h5 = "/mpi_hand_case.h5";

std::string group(const std::string& dir, int k) {
  return dir + h5 + ":" + nrt::io::step_name(k);
}

class MpiRun : public testing::Test {
 protected:
  static void SetUpTestSuite() {
    fs::remove_all(work);  // no file of an earlier run can pass for one of this run
    for (int np : {1, 2, 4}) base()[np] = run_case(np, "np" + std::to_string(np), "--quiet");
  }
  static std::map<int, Outcome>& base() {
    static std::map<int, Outcome> runs;
    return runs;
  }
};

TEST_F(MpiRun, OneTwoAndFourRanksWriteTheSameBits) {
  for (int np : {1, 2, 4}) {
    const Outcome& r = base()[np];
    ASSERT_EQ(r.rc, 0) << "np " << np << ": " << r.err;
    EXPECT_EQ(count(r.out, "148 particles, 143 steps, 0.01 s simulated"), 1) << r.out;
    EXPECT_EQ(r.err, "") << "np " << np << ": --quiet prints nothing";
  }
  for (int k = 0; k < outputs; ++k) {
    const nrt::io::Snapshot one = read(group("np1", k));
    EXPECT_EQ(one.n, 148u);
    for (int np : {2, 4})
      expect_same_state(read(group("np" + std::to_string(np), k)), one,
                        "np " + std::to_string(np) + " vs 1, output " + std::to_string(k));
  }
}

TEST_F(MpiRun, TheSerialRuntimeGivesTheSameScheduleAndValuesToRounding) {
  // The same case built for nrt::run (tests/mpi/CMakeLists.txt undoes the codegen diff).
  fs::create_directories(work);
  const std::string cmd = "cd " + work + " && " + SERIAL_TWIN +
                          " --out serial --quiet > serial.stdout 2> serial.stderr";
  const int status = std::system(cmd.c_str());
  ASSERT_EQ(WIFEXITED(status) ? WEXITSTATUS(status) : -1, 0) << slurp(work + "/serial.stderr");
  EXPECT_EQ(slurp(work + "/serial.stdout").substr(0, 40),
            base()[1].out.substr(0, 40));  // "148 particles, 143 steps, 0.01 s simulated"
  // Not bit-equal: inside a cell the serial list keeps the particles' history order, the MPI one
  // sorts by id, and nrt::reduce_sum adds in chunks: pair sums and E round differently in the
  // last bits (measured: 3e-14 in a ~ 1e2 after 143 steps). Tolerance 1e-12 relative.
  double worst = 0.0;
  for (int k = 0; k < outputs; ++k) {
    const nrt::io::Snapshot ser = read(group("serial", k)), mpi = read(group("np2", k));
    EXPECT_EQ(ser.time, mpi.time) << "output " << k;
    EXPECT_EQ(ser.step, mpi.step) << "output " << k;
    const auto a = by_id(ser), b = by_id(mpi);
    ASSERT_EQ(a.size(), b.size());
    for (const auto& [id, row] : a)
      for (std::size_t q = 0; q < row.size(); ++q)
        worst = std::max(worst, std::abs(row[q] - b.at(id)[q]) / std::max(1.0, std::abs(row[q])));
  }
  EXPECT_LT(worst, 1e-12) << "max relative |serial - MPI|";
  std::printf("serial vs 2 ranks: max relative difference %.3g\n", worst);
}

TEST_F(MpiRun, TheSameRankCountTwiceGivesIdenticalFiles) {
  ASSERT_EQ(run_case(2, "np2_again", "--quiet").rc, 0);
  for (int k = 0; k < outputs; ++k) {
    const nrt::io::Snapshot a = read(group("np2", k)), b = read(group("np2_again", k));
    EXPECT_EQ(a.r, b.r) << "output " << k;  // same rows in the same order
    EXPECT_EQ(a.id, b.id) << "output " << k;
    ASSERT_EQ(a.fields.size(), b.fields.size());
    for (std::size_t f = 0; f < a.fields.size(); ++f) EXPECT_EQ(a.fields[f].data, b.fields[f].data);
  }
}

TEST_F(MpiRun, RestartFromHdf5OnAnotherRankCountContinuesTheRun) {
  const Outcome r = run_case(4, "restart4", "--quiet --restart np2/mpi_hand_case.h5:step_000002");
  ASSERT_EQ(r.rc, 0) << r.err;
  EXPECT_EQ(count(r.out, "148 particles, 87 steps, 0.006 s simulated"), 1) << r.out;
  for (int k = 3; k < outputs; ++k)
    expect_same_state(read(group("restart4", k)), read(group("np1", k)),
                      "restart on 4 ranks from 2, output " + std::to_string(k));
}

TEST_F(MpiRun, RestartInPlaceKeepsTheEarlierGroupsAndReplacesTheLaterOnes) {
  // A run stopped by --max-steps (its last state is an extra output), continued in its folder.
  ASSERT_EQ(run_case(2, "inplace", "--quiet --max-steps 60").rc, 0);
  const Outcome r = run_case(4, "inplace", "--quiet --restart inplace/mpi_hand_case.h5");
  ASSERT_EQ(r.rc, 0) << r.err;
  expect_same_state(read(group("inplace", outputs)), read(group("np1", outputs - 1)), "in place");
  const std::string xdmf = slurp(work + "/inplace/mpi_hand_case.xdmf");
  EXPECT_EQ(count(xdmf, "<Grid Name=\"step_"), outputs + 1) << xdmf;
  // A complete run restarted in place from output 2: outputs 3.. are written again.
  ASSERT_EQ(run_case(4, "redo", "--quiet").rc, 0);
  const Outcome again = run_case(2, "redo", "--quiet --restart redo/mpi_hand_case.h5:step_000002");
  ASSERT_EQ(again.rc, 0) << again.err;
  EXPECT_EQ(count(slurp(work + "/redo/mpi_hand_case.xdmf"), "<Grid Name=\"step_"), outputs);
  for (int k = 0; k < outputs; ++k)
    expect_same_state(read(group("redo", k)), read(group("np1", k)), "redo " + std::to_string(k));
}

TEST_F(MpiRun, VtkPiecesPerRankWithACollectionFile) {
  const Outcome r = run_case(2, "vtk2", "--quiet --format vtk");
  ASSERT_EQ(r.rc, 0) << r.err;
  for (int k = 0; k < outputs; ++k) {
    std::vector<nrt::io::Snapshot> pieces;
    for (int p = 0; p < 2; ++p) {
      pieces.push_back(
          read("vtk2/" + nrt::io::step_name(k) + ".p000" + std::to_string(p) + ".vtk"));
      EXPECT_EQ(pieces.back().time, read(group("np1", k)).time);
    }
    EXPECT_TRUE(by_id(pieces) == by_id(read(group("np1", k)))) << "output " << k;
  }
  const std::string pvd = slurp(work + "/vtk2/mpi_hand_case.pvd");
  EXPECT_EQ(count(pvd, "<DataSet "), 2 * outputs);
  EXPECT_EQ(count(pvd, "part=\"1\" file=\"step_000005.p0001.vtk\""), 1) << pvd;
  const std::string check = std::string("/usr/bin/python3 ") + CHECK_PVD + " " + work +
                            "/vtk2/mpi_hand_case.pvd 148 2 > " + work + "/check_pvd.log 2>&1";
  const int status = std::system(check.c_str());
  const int rc = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  if (rc == 77 || rc == 127) {
    std::printf("python3 with vtk not available: the collection was checked by our reader only\n");
  } else {
    EXPECT_EQ(rc, 0) << slurp(work + "/check_pvd.log");
  }
  // Restart from the pieces of the 2-rank run on 1 rank.
  const Outcome back =
      run_case(1, "from_vtk1", "--quiet --format hdf5 --restart vtk2/step_000003.vtk");
  ASSERT_EQ(back.rc, 0) << back.err;
  expect_same_state(read(group("from_vtk1", 5)), read(group("np1", 5)), "restart from VTK pieces");
}

TEST_F(MpiRun, RestartFromOneSerialVtkFileOnMoreRanksThanParticles) {
  // A serial snapshot of two particles (the first two of the 1-rank run's output 3).
  const nrt::io::Snapshot whole = read(group("np1", 3));
  nrt::io::SnapshotView two = whole.view();
  two.n = 2;
  fs::create_directories(work);
  ASSERT_FALSE(nrt::io::write_vtk(work + "/two.vtk", two, false).has_value());
  const Outcome r = run_case(4, "two4", "--quiet --format vtk --max-steps 5 --restart two.vtk");
  ASSERT_EQ(r.rc, 0) << r.err;
  EXPECT_EQ(count(r.out, "2 particles, 5 steps"), 1) << r.out;
  std::vector<nrt::io::Snapshot> pieces;
  int empty = 0;
  for (int p = 0; p < 4; ++p) {  // output 4: the end of this run (--max-steps)
    pieces.push_back(read("two4/step_000004.p000" + std::to_string(p) + ".vtk"));
    empty += pieces.back().n == 0 ? 1 : 0;
  }
  EXPECT_GE(empty, 2) << "ranks without particles write empty pieces";
  const auto ids = by_id(pieces);
  ASSERT_EQ(ids.size(), 2u);
  EXPECT_EQ(ids.begin()->first, whole.id[0]);
  EXPECT_EQ(ids.rbegin()->first, whole.id[1]);
}

TEST_F(MpiRun, NanOnOneRankStopsEveryRankWritesTheLastGoodStateExits2) {
  const Outcome r = run_case(2, "nan2", "--quiet --set nan_at=0.005");
  EXPECT_EQ(r.rc, 2) << r.err;
  EXPECT_EQ(count(r.err, "mpi_hand_case: error: rank "), 1) << r.err;
  EXPECT_EQ(count(r.err, "made field 'probe' non-finite for particle id 3"), 1) << r.err;
  EXPECT_EQ(count(r.err, "the last good state is in nan2/mpi_hand_case.h5:step_000003"), 1)
      << r.err;
  const nrt::io::Snapshot last = read("nan2/mpi_hand_case.h5");
  EXPECT_EQ(last.output_index, 3);
  EXPECT_EQ(last.n, 148u);
  EXPECT_LT(last.time, 0.005 + 1e-4);  // the state at the start of the failing step
  EXPECT_GE(last.time, 0.005 - 1e-4);
  EXPECT_EQ(count(r.err, "at step " + std::to_string(last.step) + ","), 1) << r.err;
  for (const auto& f : last.fields)
    for (double x : f.data) ASSERT_TRUE(std::isfinite(x)) << f.name;
  EXPECT_EQ(count(r.out, "148 particles, " + std::to_string(last.step) + " steps"), 1) << r.out;
  // The backup + replay on every rank gives exactly the state a run stopped there has.
  const Outcome stop =
      run_case(1, "stop1", "--quiet --set nan_at=0.005 --max-steps " + std::to_string(last.step));
  ASSERT_EQ(stop.rc, 0) << stop.err;
  expect_same_state(read("stop1/mpi_hand_case.h5"), last, "the last good state vs --max-steps");
}

TEST_F(MpiRun, TheMessageNamesTheRankThatOwnsTheParticle) {
  const Outcome r = run_case(4, "nan4", "--quiet --format vtk --set nan_at=0.005 --set nan_id=147");
  EXPECT_EQ(r.rc, 2) << r.err;
  int owner = -1;  // the piece of the last good state that holds particle 147
  for (int p = 0; p < 4; ++p)
    for (std::int64_t id : read("nan4/step_000003.p000" + std::to_string(p) + ".vtk").id)
      if (id == 147) owner = p;
  ASSERT_GT(owner, 0) << "the case should put particle 147 on a rank other than 0";
  EXPECT_EQ(count(r.err, "error: rank "), 1) << r.err;
  EXPECT_EQ(count(r.err, "mpi_hand_case: error: rank " + std::to_string(owner) +
                             ": equation 'probe' (mpi_hand_case.ntl:28) made field 'probe' "
                             "non-finite for particle id 147"),
            1)
      << r.err;
}

TEST_F(MpiRun, ABadRestartFileIsOneMessageAndExit1) {
  const Outcome r = run_case(2, "bad", "--quiet --restart no_such_file.h5");
  EXPECT_EQ(r.rc, 1);
  EXPECT_EQ(count(r.err, "mpi_hand_case: error: --restart: "), 1) << r.err;
  EXPECT_EQ(count(r.err, "no_such_file.h5"), 1) << r.err;
  const Outcome flags = run_case(2, "flags", "--bogus");
  EXPECT_EQ(flags.rc, 1);
  EXPECT_EQ(count(flags.err, "error: unknown option '--bogus'"), 1) << flags.err;
  EXPECT_EQ(count(flags.err, "usage: "), 1) << flags.err;
}

/// The pids whose parent is `parent` (mpiexec starts the local ranks as its children).
std::vector<pid_t> children(pid_t parent) {
  std::vector<pid_t> kids;
  for (const auto& e : fs::directory_iterator("/proc")) {
    const std::string name = e.path().filename();
    if (name.find_first_not_of("0123456789") != std::string::npos) continue;
    std::istringstream stat(slurp(e.path().string() + "/stat"));
    std::string pid, comm, state;
    pid_t ppid = 0;
    stat >> pid >> comm >> state >> ppid;
    if (ppid == parent && comm.find("mpi_hand_case") != std::string::npos)
      kids.push_back(static_cast<pid_t>(std::stol(pid)));
  }
  return kids;
}

TEST_F(MpiRun, SigtermToOneRankStopsEveryRankAfterTheStepWritesExits130) {
  const std::string dir = work + "/sig2";
  fs::remove_all(dir);
  const std::string cmd = "cd " + work + " && exec " +
                          command(2, "--out sig2 --end-time 1000 --quiet") + " > sig2.stdout 2> " +
                          "sig2.stderr";
  const pid_t pid = fork();
  if (pid == 0) {
    execl("/bin/sh", "sh", "-c", cmd.c_str(), static_cast<char*>(nullptr));
    _exit(127);
  }
  ASSERT_GT(pid, 0);
  using namespace std::chrono;
  const auto t0 = steady_clock::now();
  while (slurp(dir + "/mpi_hand_case.xdmf").find("step_000001") == std::string::npos &&
         steady_clock::now() - t0 < seconds(30))
    std::this_thread::sleep_for(milliseconds(50));
  std::vector<pid_t> ranks = children(pid);
  ASSERT_EQ(ranks.size(), 2u);
  std::sort(ranks.begin(), ranks.end());
  kill(ranks.back(), SIGTERM);  // one rank only
  int status = 0;
  while (waitpid(pid, &status, WNOHANG) == 0) {
    if (steady_clock::now() - t0 > seconds(60)) {
      kill(pid, SIGKILL);
      waitpid(pid, &status, 0);
      FAIL() << "the run did not stop";
    }
    std::this_thread::sleep_for(milliseconds(50));
  }
  EXPECT_EQ(WIFEXITED(status) ? WEXITSTATUS(status) : -1, 130);
  const std::string err = slurp(work + "/sig2.stderr"), out = slurp(work + "/sig2.stdout");
  EXPECT_EQ(count(err, "mpi_hand_case: interrupted by signal 15 at step "), 1) << err;
  const nrt::io::Snapshot last = read("sig2/mpi_hand_case.h5");
  EXPECT_EQ(last.n, 148u);
  EXPECT_GE(last.output_index, 2);
  EXPECT_EQ(count(err, "at step " + std::to_string(last.step) + ", t = "), 1) << err;
  EXPECT_EQ(count(out, "148 particles, " + std::to_string(last.step) + " steps"), 1) << out;
}

}  // namespace
