#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "driver/build.hpp"
#include "driver/commands.hpp"
#include "driver/files.hpp"
#include "driver/frontend.hpp"
#include "driver/process.hpp"
#include "driver/project.hpp"

namespace naut::driver {
namespace {

namespace fs = std::filesystem;
using ::testing::Contains;
using ::testing::HasSubstr;

fs::path scratch(const std::string& name) {
  fs::path p = fs::path(NAUT_BINARY_DIR) / "driver_test" / name;
  fs::remove_all(p);
  fs::create_directories(p);
  return p;
}

TEST(Files, ReadsAFileAndReportsWhyItCannot) {
  const fs::path d = scratch("read");
  std::ofstream(d / "a.ntl") << "dimensions 1\n";
  ReadResult ok = read_text_file((d / "a.ntl").string());
  ASSERT_TRUE(ok.text);
  EXPECT_EQ(*ok.text, "dimensions 1\n");
  ReadResult missing = read_text_file("no/such.ntl");
  EXPECT_FALSE(missing.text);
  EXPECT_EQ(missing.error, "cannot read 'no/such.ntl': No such file or directory");
  ReadResult dir = read_text_file(d.string());
  EXPECT_EQ(dir.error, "cannot read '" + d.string() + "': it is a directory");
}

TEST(Files, AtomicWriteReplacesAndLeavesNoTemporary) {
  const fs::path d = scratch("write");
  const std::string f = (d / "out.txt").string();
  EXPECT_EQ(write_file_atomic(f, "one"), "");
  EXPECT_EQ(write_file_atomic(f, "two"), "");
  EXPECT_EQ(*read_text_file(f).text, "two");
  EXPECT_EQ(list_files(d.string()), std::vector<std::string>{"out.txt"});
  EXPECT_THAT(write_file_atomic((d / "no" / "dir" / "x").string(), "x"), HasSubstr("cannot write"));
}

TEST(Files, DigestSeparatesParts) {
  EXPECT_EQ(digest({"ab", "c"}), digest({"ab", "c"}));
  EXPECT_NE(digest({"ab", "c"}), digest({"a", "bc"}));
  EXPECT_NE(digest({"x"}), digest({"y"}));
  EXPECT_EQ(digest({""}).size(), 32u);
}

TEST(Files, CacheRootFollowsXdg) {
  const char* old = std::getenv("XDG_CACHE_HOME");
  const char* old_home = std::getenv("HOME");
  const std::string saved = old ? old : "", saved_home = old_home ? old_home : "";
  setenv("XDG_CACHE_HOME", "/x/cache", 1);
  EXPECT_EQ(cache_root(), "/x/cache/nauticle");
  unsetenv("XDG_CACHE_HOME");
  setenv("HOME", "/home/u", 1);
  EXPECT_EQ(cache_root(), "/home/u/.cache/nauticle");
  if (old) setenv("XDG_CACHE_HOME", saved.c_str(), 1);
  if (old_home) setenv("HOME", saved_home.c_str(), 1);
}

TEST(Files, LayoutIsRelativeToTheBinary) {
  const Layout l = find_layout();
  EXPECT_FALSE(l.bin_dir.empty());
  const fs::path prefix = fs::path(l.bin_dir).parent_path();
  EXPECT_EQ(l.runtime_dir, (prefix / "share" / "nauticle" / "runtime").string());
  EXPECT_EQ(l.libnrt, (prefix / "lib" / "libnrt.a").string());
}

TEST(Process, CapturesOutputAndExitCode) {
  const fs::path d = scratch("process");
  const std::string log = (d / "log").string();
  RunResult r = run_program({"sh", "-c", "echo out; echo err >&2; exit 7"}, log);
  EXPECT_TRUE(r.started);
  EXPECT_EQ(r.exit_code, 7);
  EXPECT_EQ(*read_text_file(log).text, "out\nerr\n");
  RunResult missing = run_program({"/no/such/compiler"}, log);
  EXPECT_FALSE(missing.started);
  EXPECT_EQ(split_command("  ccache   g++ -x "), (std::vector<std::string>{"ccache", "g++", "-x"}));
}

TEST(Build, FlagsFollowTheOptions) {
  Layout l;
  l.runtime_dir = "/rt";
  BuildOptions o;
  auto f = compile_flags(l, o);
  EXPECT_THAT(f, Contains("-O3"));
  EXPECT_THAT(f, Contains("-march=native"));
  EXPECT_THAT(f, Contains("-fopenmp"));
  EXPECT_THAT(f, Contains("-I/rt"));
  EXPECT_THAT(f, Contains("/usr/include/hdf5/serial"));
  o.native = false;
  o.opt = "1";
  f = compile_flags(l, o);
  EXPECT_THAT(f, Contains("-O1"));
  EXPECT_THAT(f, ::testing::Not(Contains("-march=native")));
  o.debug = true;
  f = compile_flags(l, o);
  EXPECT_THAT(f, Contains("-O0"));  // --debug without --opt
  EXPECT_THAT(f, Contains("-g"));
}

TEST(Build, CompilerFailureIsAnInternalErrorWithALog) {
  const fs::path d = scratch("ice");
  const std::string fake = (d / "cxx").string();
  std::ofstream(fake) << "#!/bin/sh\necho 'raw compiler noise' >&2\nexit 1\n";
  fs::permissions(fake, fs::perms::owner_all);
  setenv("CXX", fake.c_str(), 1);
  setenv("XDG_CACHE_HOME", (d / "cache").c_str(), 1);
  Layout l;
  l.runtime_dir = (d / "rt").string();
  l.libnrt = (d / "libnrt.a").string();
  std::ostringstream err;
  const int code = build_executable("int main() {}", (d / "exe").string(), l, {}, err);
  unsetenv("CXX");
  EXPECT_EQ(code, 3);
  EXPECT_THAT(err.str(), HasSubstr("nautc: internal compiler error: the generated C++ did not "
                                   "compile; log saved to "));
  EXPECT_THAT(err.str(), ::testing::Not(HasSubstr("raw compiler noise")));
  EXPECT_FALSE(fs::exists(d / "exe"));
}

TEST(Project, TargetNamesAreSanitised) {
  EXPECT_EQ(target_name("dam_break_2d"), "dam_break_2d");
  EXPECT_EQ(target_name("my case\"; x"), "my_case___x");
  EXPECT_EQ(target_name(""), "case");
  EXPECT_EQ(target_name("-x"), "case-x");
}

TEST(Project, WritesSourceRuntimeAndCMakeLists) {
  const fs::path d = scratch("project");
  fs::create_directories(d / "rt" / "nrt");
  fs::create_directories(d / "rt" / "src");
  std::ofstream(d / "rt" / "nrt" / "case.hpp") << "// header\n";
  std::ofstream(d / "rt" / "src" / "a.cpp") << "// source\n";
  std::ofstream(d / "rt" / "CMakeLists.txt") << "# runtime\n";
  Layout l;
  l.runtime_dir = (d / "rt").string();
  ProjectOptions o;
  o.case_name = "demo";
  EXPECT_EQ(emit_project((d / "out").string(), "int main() {}\n", l, o), "");
  EXPECT_TRUE(fs::exists(d / "out" / "demo.cpp"));
  EXPECT_TRUE(fs::exists(d / "out" / "runtime" / "nrt" / "case.hpp"));
  EXPECT_TRUE(fs::exists(d / "out" / "runtime" / "src" / "a.cpp"));
  EXPECT_TRUE(fs::exists(d / "out" / "runtime" / "CMakeLists.txt"));
  const std::string top = *read_text_file((d / "out" / "CMakeLists.txt").string()).text;
  EXPECT_THAT(top, HasSubstr("add_subdirectory(runtime)"));
  EXPECT_THAT(top, HasSubstr("add_executable(demo demo.cpp)"));
  EXPECT_THAT(emit_project((d / "out2").string(), "", Layout{}, o), HasSubstr("cannot find"));
}

TEST(FrontEnd, UnreadableCaseIsOneDiagnostic) {
  FrontEnd fe;
  EXPECT_FALSE(run_front_end("/no/such/case.ntl", {}, fe));
  EXPECT_EQ(fe.diags->render(),
            "nautc: error: cannot read '/no/such/case.ntl': No such file or directory\n");
}

TEST(FrontEnd, BigStackThreadRunsTheFunction) {
  int depth = 0;
  std::function<void(int)> recurse = [&](int k) {
    volatile char pad[1024] = {};
    (void)pad;
    depth = k;
    if (k < 20000) recurse(k + 1);  // ~20 MB of stack: more than a default thread has
  };
  run_with_stack([&] { recurse(0); });
  EXPECT_EQ(depth, 20000);
}

TEST(Commands, CheckOfAMissingFileIsExitOne) {
  std::ostringstream err;
  EXPECT_EQ(check_command("/no/such.ntl", err), 1);
  EXPECT_THAT(err.str(), HasSubstr("cannot read '/no/such.ntl'"));
}

// The precompiled header's directory is keyed by everything that makes it valid: the flags, the
// compiler and the runtime headers' contents.
TEST(Build, PrecompiledHeaderDirectoryChangesWithFlagsCompilerAndHeaders) {
  Layout l;
  l.libnrt = "/x/lib/libnrt.a";
  const std::vector<std::string> flags = {"c++", "-O3", "-march=native"};
  const std::string base = pch_dir(l, flags, "g++ 12", "headers v1");
  EXPECT_EQ(base.rfind("/x/lib/pch/", 0), 0u) << base;
  EXPECT_EQ(pch_dir(l, flags, "g++ 12", "headers v1"), base);
  EXPECT_NE(pch_dir(l, {"c++", "-O1", "-march=native"}, "g++ 12", "headers v1"), base);
  EXPECT_NE(pch_dir(l, flags, "g++ 13", "headers v1"), base);
  EXPECT_NE(pch_dir(l, flags, "g++ 12", "headers v2"), base);
}

TEST(Build, EigenIsIncludedOnlyByCasesThatCallEigvals) {
  const std::string plain = "// banner\n#include <cmath>\n#include \"nrt/case.hpp\"\nint x;\n";
  EXPECT_EQ(with_optional_headers(plain), plain);
  const std::string eig =
      "// banner\n#include <cmath>\n#include \"nrt/case.hpp\"\n"
      "V e = nrt::eigvals(A);\n";
  EXPECT_EQ(with_optional_headers(eig),
            "// banner\n#include <cmath>\n#include \"nrt/case.hpp\"\n"
            "#include \"nrt/linalg.hpp\"  // eigvals(): Eigen\nV e = nrt::eigvals(A);\n");
  const std::string has = with_optional_headers(eig);
  EXPECT_EQ(with_optional_headers(has), has);  // never twice
  // The Eigen include path is on every case's command line (it costs nothing unused).
  const auto flags = compile_flags(Layout{}, BuildOptions{});
  EXPECT_THAT(flags, Contains("/usr/include/eigen3"));
}

// A case compiled from another working directory still reads its relative files beside the
// case file: the generated program's source_dir is the case's absolute directory, and a `use`d
// module beside the case is found.
TEST(Commands, RelativeFilesResolveBesideTheCaseFromAnyDirectory) {
  const fs::path d = scratch("cwd");
  fs::create_directories(d / "case");
  fs::create_directories(d / "elsewhere");
  std::ofstream(d / "case" / "pts.xyz") << "0.5 0.5\n";
  std::ofstream(d / "case" / "helper.ntl") << "const two = 2\n";
  std::ofstream(d / "case" / "c.ntl")
      << "dimensions 2\nuse helper\ndomain {\n  cell = 0.5\n  min = [0, 0]\n  max = [1, 1]\n"
         "  boundary = periodic\n}\nparticles p = file(\"pts.xyz\")\nfield m = two\n"
         "step {\n  m = m * 1\n}\nrun for 1 steps\n";
  const fs::path before = fs::current_path();
  fs::current_path(d / "elsewhere");
  CompileArgs a;
  a.input = "../case/c.ntl";
  a.emit_cpp = "gen.cpp";
  std::ostringstream err;
  const int rc = compile_command(a, err);
  fs::current_path(before);
  ASSERT_EQ(rc, 0) << err.str();
  EXPECT_EQ(err.str(), "");
  std::ifstream in(d / "elsewhere" / "gen.cpp");
  std::stringstream src;
  src << in.rdbuf();
  const std::string abs = fs::weakly_canonical(d / "case").string();
  ASSERT_EQ(abs.front(), '/');
  EXPECT_THAT(src.str(), HasSubstr("ci.source_dir = \"" + abs + "\";"));
  EXPECT_THAT(src.str(), HasSubstr("add_points(\"pts.xyz\""));
}

TEST(Build, MpiFlagsUseTheMpiFlavourOnly) {
  Layout l;
  l.runtime_dir = "/rt";
  l.libnrt = "/p/lib/libnrt.a";
  l.mpi_lib_dir = "/p/lib/mpi";
  BuildOptions o;
  o.mpi = true;
  const auto f = compile_flags(l, o);
  EXPECT_THAT(f, Contains("-DNRT_MPI"));
  EXPECT_THAT(f, Contains("-I/rt/mpi"));
  EXPECT_THAT(f, Contains("/usr/include/hdf5/openmpi"));
  EXPECT_THAT(f, ::testing::Not(Contains("/usr/include/hdf5/serial")));
  EXPECT_NE(f, compile_flags(l, {}));  // the cache key differs
  EXPECT_EQ(runtime_archives(l, true),
            (std::vector<std::string>{"/p/lib/mpi/libnrt_mpi.a", "/p/lib/mpi/libnrt.a"}));
  EXPECT_EQ(runtime_archives(l, false), std::vector<std::string>{"/p/lib/libnrt.a"});
}

/// A 3-D case with one `within all` sum whose summand is `term` (reading fields m and v).
std::string all_pairs_case(const std::string& term) {
  return "dimensions 3\ndomain {\n  cell = 1\n  min = [-4, -4, -4]\n  max = [4, 4, 4]\n"
         "  boundary = cutoff\n}\nparticles p = lattice(origin = [0, 0, 0], size = [2, 2, 2], "
         "spacing = 1)\nfield m = 1\nfield v : vector = 0\nfield a : vector = 0\n"
         "pair pull(m, v) : vector within all {\n  sum " +
         term + "\n}\nstep {\n  a = pull(m, v)\n}\nrun for 1 steps\n";
}

std::string emit_with(const fs::path& d, const std::string& text, bool mpi, int& rc,
                      std::string& err_text) {
  std::ofstream(d / "c.ntl") << text;
  CompileArgs a;
  a.input = (d / "c.ntl").string();
  a.emit_cpp = (d / (mpi ? "mpi.cpp" : "serial.cpp")).string();
  a.build.mpi = mpi;
  std::ostringstream err;
  rc = compile_command(a, err);
  err_text = err.str();
  std::ifstream in(a.emit_cpp);
  std::stringstream src;
  src << in.rdbuf();
  return src.str();
}

TEST(Commands, MpiRingPassIsInTheOneGeneratedSource) {
  const fs::path d = scratch("mpi_ring");
  int rc = -1;
  std::string err;
  const std::string text = all_pairs_case("m[i] * m[j] * n_ij / d_ij^2");
  const std::string mpi = emit_with(d, text, true, rc, err);
  ASSERT_EQ(rc, 0) << err;
  EXPECT_EQ(err, "");
  EXPECT_THAT(mpi, HasSubstr("#if NRT_FLAVOUR_MPI"));
  EXPECT_THAT(mpi, HasSubstr("nrt::mpi::ring_pass<3>(s.comm(), P.r.data(), mj.data(), n"));
  EXPECT_THAT(mpi, HasSubstr("mj[i] = P.f_m[i];"));
  EXPECT_THAT(mpi, HasSubstr("b.m[j]"));
  EXPECT_THAT(mpi, HasSubstr("if (!b.own || j != i)"));
  EXPECT_THAT(mpi, HasSubstr("nrt::run_case<Case>(argc, argv)"));
  EXPECT_THAT(mpi, ::testing::Not(HasSubstr("#error")));
  // The same text without --mpi: one source builds either flavour.
  EXPECT_EQ(emit_with(d, text, false, rc, err), mpi);
}

TEST(Commands, MpiRejectsWithinAllBeyondRAndOneScalar) {
  const fs::path d = scratch("mpi_reject");
  int rc = -1;
  std::string err;
  const std::string text = all_pairs_case("m[j] * (v[j] - v[i])");
  (void)emit_with(d, text, true, rc, err);
  EXPECT_EQ(rc, 1);
  EXPECT_THAT(err, HasSubstr("c.ntl:16:7: error: within all is not supported with --mpi yet "
                             "beyond r and one scalar field at j (this sum reads 'v' at j as "
                             "well as 'm')"));
  EXPECT_FALSE(fs::exists(d / "mpi.cpp"));
  // Without --mpi the case compiles, and its MPI flavour would stop at an #error.
  const std::string serial = emit_with(d, text, false, rc, err);
  EXPECT_EQ(rc, 0) << err;
  EXPECT_THAT(serial, HasSubstr("#if NRT_FLAVOUR_MPI\n#error"));
}

TEST(Commands, MpiExecutableNeedsTheMpiRuntime) {
  const fs::path d = scratch("mpi_runtime");
  std::ofstream(d / "c.ntl") << all_pairs_case("m[j] * r_ij");
  setenv("NAUTC_MPI_LIB_DIR", (d / "no_mpi_here").c_str(), 1);
  EXPECT_EQ(find_layout().mpi_lib_dir, (d / "no_mpi_here").string());
  CompileArgs a;
  a.input = (d / "c.ntl").string();
  a.output = (d / "c").string();
  a.build.mpi = true;
  std::ostringstream err;
  const int rc = compile_command(a, err);
  unsetenv("NAUTC_MPI_LIB_DIR");
  EXPECT_EQ(rc, 1);
  EXPECT_THAT(err.str(), HasSubstr("nautc: error: --mpi needs the MPI runtime '" +
                                   (d / "no_mpi_here" / "libnrt_mpi.a").string() + "'"));
  EXPECT_FALSE(fs::exists(d / "c"));
}

}  // namespace
}  // namespace naut::driver
