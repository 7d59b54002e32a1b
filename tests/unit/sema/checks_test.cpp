// check_structure, check_domain, check_particles, check_run_output, check_radius, check_usage.
#include <gtest/gtest.h>

#include "sema_test_util.hpp"

namespace naut::test {

namespace {
std::string with_domain(int dim, const std::string& domain, const std::string& rest) {
  return "dimensions " + std::to_string(dim) + "\ndomain {\n" + domain + "}\n" + rest;
}
const char* kRest2 =
    "particles fluid = lattice(origin = [0, 0], size = [1, 1], spacing = 0.1)\nrun until t >= 1\n"
    "field c = 1\nstep {\n  c = c\n}\n";
}  // namespace

TEST(Structure, ProgramPointsAtTheCasesStatements) {
  auto a = analyze_text(case_2d("seed 7\nfield c = 1\nstep {\n  c = c\n}\noutput every 0.1\n"));
  ASSERT_TRUE(a->ok) << a->render();
  const auto& p = a->program;
  EXPECT_EQ(p.dimensions, 2);
  ASSERT_TRUE(p.domain && p.step && p.run && p.output && p.seed);
  EXPECT_EQ(p.domain->entries.size(), 4u);
  EXPECT_EQ(p.step->equations.size(), 1u);
  ASSERT_EQ(p.particle_sets.size(), 1u);
  EXPECT_EQ(p.particle_sets[0]->name.name, "fluid");
}

TEST(Structure, MissingStatementsAreReported) {
  auto a = analyze_text("dimensions 3\nfield c = 1\n");
  const auto e = a->errors();
  ASSERT_EQ(e.size(), 4u) << a->render();
  EXPECT_TRUE(has(e, "the case has no 'domain"));
  EXPECT_TRUE(has(e, "the case has no particles"));
  EXPECT_TRUE(has(e, "the case has no 'step"));
  EXPECT_TRUE(has(e, "the case has no 'run'"));
}

TEST(Domain, ValidBoxesPass) {
  auto a = analyze_text(with_domain(
      2, "cell = [0.1, 0.2]\nmin = [0, 0]\nmax = [1, 1]\nboundary = [periodic, symmetric]\n",
      kRest2));
  EXPECT_TRUE(a->ok) << a->render();
  auto one = analyze_text(
      "dimensions 1\ndomain {\ncell = 0.1\nmin = 0\nmax = 1\nboundary = cutoff\n}\n"
      "particles line = lattice(origin = [0], size = 1, spacing = 0.01)\nrun for 3 steps\n"
      "field c = r.x\nstep {\n  c = c\n}\n");
  EXPECT_TRUE(one->ok) << one->render();
}

TEST(Domain, BoxErrors) {
  const std::pair<const char*, const char*> cases[] = {
      {"cell = 0.1\nmin = [0, 0]\nboundary = periodic\n", "the domain has no 'max'"},
      {"cell = 0.1\nmin = [0, 1]\nmax = [1, 1]\nboundary = periodic\n",
       "the domain's max must be above its min along y (1 <= 1)"},
      {"cell = 0.5\nmin = [0, 0]\nmax = [1, 0.4]\nboundary = periodic\n",
       "the domain is smaller than one cell along y (0.4 < 0.5)"},
      {"cell = 0\nmin = [0, 0]\nmax = [1, 1]\nboundary = periodic\n",
       "the cell size must be positive, not 0"},
      {"cell = 0.1\nmin = 0\nmax = [1, 1]\nboundary = periodic\n",
       "the domain's 'min' must be a vector of 2 components in a 2-D case, not a scalar"},
      {"cell = 0.1\nmin = [0, 0]\nmax = [1, 1]\nboundary = periodc\n",
       "unknown boundary 'periodc'; did you mean 'periodic'?"},
      {"cell = 0.1\nmin = [0, 0]\nmax = [1, 1]\nboundary = [cutoff, cutoff, cutoff]\n",
       "the boundary list needs one entry per axis (2), not 3"},
  };
  for (const auto& [domain, message] : cases) {
    auto a = analyze_text(with_domain(2, domain, kRest2));
    ASSERT_EQ(a->errors().size(), 1u) << domain << a->render();
    EXPECT_TRUE(has(a->errors(), message)) << a->errors()[0];
  }
}

TEST(Particles, LatticeChecks) {
  const std::pair<const char*, const char*> cases[] = {
      {"lattice(origin = [0, 0], size = [1, 1])",
       "the lattice of particle set 'x' has no 'spacing'"},
      {"lattice(origin = [0, 0], size = [1, 1], spacing = -0.1)",
       "the lattice spacing must be positive, not -0.1"},
      {"lattice(origin = [0, 0], size = [1, -1], spacing = 0.1)",
       "the lattice size must not be negative (-1)"},
      {"lattice(origin = 0, size = [1, 1], spacing = 0.1)",
       "the lattice's 'origin' must be a vector of 2 components in a 2-D case, not a scalar"},
      {"lattice(origin = [0, 0], size = [1, 1], spacing = [[1, 0], [0, 1]])",
       "the lattice's 'spacing' must be a scalar or a vector"},
      {"file(\"\")", "the file name is empty"},
      {"snapshot(\"\")", "the snapshot name is empty"},
      {"file(\"a.xyz\") gid = 0.5", "a gid must be a non-negative integer, not 0.5"},
  };
  for (const auto& [set, message] : cases) {
    auto a = analyze_text(
        case_2d(std::string("particles x = ") + set + "\nfield c = 1\nstep {\n  c = c\n}\n"));
    ASSERT_EQ(a->errors().size(), 1u) << set << a->render();
    EXPECT_TRUE(has(a->errors(), message)) << a->errors()[0];
  }
}

TEST(Particles, AnEmptyLatticeIsAWarning) {
  auto a = analyze_text(
      case_2d("particles x = lattice(origin = [0, 0], size = [1, 0.05], spacing = 0.1)\n"
              "field c = 1\nstep {\n  c = c\n}\n"));
  EXPECT_TRUE(a->ok) << a->render();
  EXPECT_TRUE(has(a->warnings(), "particle set 'x' is empty"));
}

TEST(RunOutput, Checks) {
  const std::pair<const char*, const char*> cases[] = {
      {"run for 0 steps\n", "the number of steps must be a positive integer, not 0"},
      {"run until t >= -1\n", "the end time must be positive, not -1"},
      {"run until t >= [1, 1]\n", "the end time must be a scalar, not a vector"},
      {"output every 0\n", "the output interval must be positive, not 0"},
      {"output every 0.1 fields c, dt\n", "'dt' is a var, not a field"},
      {"output every 0.1 fields c, cc\n", "unknown field 'cc'; did you mean 'c'?"},
      {"seed 1.5\n", "the seed must be a non-negative integer, not 1.5"},
  };
  for (const auto& [stmt, message] : cases) {
    std::string text =
        "dimensions 2\ndomain {\ncell = 0.1\nmin = [0, 0]\nmax = [1, 1]\nboundary = periodic\n}\n"
        "particles fluid = lattice(origin = [0, 0], size = [1, 1], spacing = 0.1)\n"
        "field c = 1\nstep {\n  c = c\n}\n";
    text += stmt;
    if (std::string(stmt).rfind("run", 0) != 0) text += "run until t >= 1\n";
    auto a = analyze_text(text);
    ASSERT_EQ(a->errors().size(), 1u) << stmt << a->render();
    EXPECT_TRUE(has(a->errors(), message)) << a->errors()[0];
  }
}

TEST(RunOutput, OutputIntervalsMayBeGlobal) {
  auto a = analyze_text(
      case_2d("var interval = 0.1\nfield c = 1\nstep {\n  c = c\n  interval = interval * 2\n}\n"
              "output every interval * dt as hdf5 fields c\n"));
  EXPECT_TRUE(a->ok) << a->render();
  EXPECT_TRUE(a->symbol("c").used);
}

TEST(Radius, ConstantRadiiFitInACell) {
  const char* pair =
      "field R = 0.02\nfield m = 1\n"
      "pair p(R, m) : scalar within R[i] + R[j] {\n  sum m[j]\n}\n";
  auto ok = analyze_text(case_2d(std::string(pair) + "step {\n  m = p(0.05, m) + p(R, m)\n}\n"));
  EXPECT_TRUE(ok->ok) << ok->render();
  auto bad = analyze_text(case_2d(std::string(pair) + "step {\n  m = p(0.06, m)\n}\n"));
  ASSERT_EQ(bad->errors().size(), 1u) << bad->render();
  EXPECT_EQ(bad->errors()[0],
            "the interaction radius of 'p' (0.12) is larger than the cell size (0.1); "
            "neighbours are only searched in adjacent cells");
  EXPECT_EQ(bad->messages(Severity::note), std::vector<std::string>{"'p' is called here"});
}

TEST(Radius, ParamRadiiAreLeftToTheRuntime) {
  auto a = analyze_text(
      case_2d("param h = 1\nfield m = 1\npair p(m) : scalar within h {\n  sum m[j]\n}\n"
              "step {\n  m = p(m)\n}\n"));
  EXPECT_TRUE(a->ok) << a->render();
}

TEST(Usage, UnusedDeclarationsWarn) {
  auto a = analyze_text(
      case_2d("const a = 1\nparam b = 2\nvar c = 3\nvar out = 0\nfield d = 0\nfield e = 1\n"
              "field f = 0\nfn g(x) = x\nstep {\n  f = e\n  out = sum(f)\n}\n"));
  ASSERT_TRUE(a->ok) << a->render();
  EXPECT_EQ(
      a->warnings(),
      (std::vector<std::string>{
          "const 'a' is never used", "param 'b' is never used", "var 'c' is never used",
          "field 'd' is never used (never read or written)", "function 'g' is never called"}));
}

TEST(Usage, AFieldReadButNeverWrittenThatStartsAtZeroWarns) {
  // p and q are read but stay 0; u starts non-zero (a per-particle constant), w per particle,
  // s is written, o is only output (0 in the files, which is not a read).
  auto a = analyze_text(
      case_2d("field p = 0\nfield q : vector = [1 - 1, 0]\nfield u = 2\nfield w = rand(0, 1)\n"
              "field s = 0\nfield o = 0\nstep {\n  s = p + dot(q, q) + u + w\n}\n"
              "output every 1 fields s, o\n"));
  ASSERT_TRUE(a->ok) << a->render();
  const std::string tail =
      "' is read but never written, so it is 0 on every particle all run long (give it an "
      "equation or a non-zero initial value, or use a constant if 0 is meant)";
  EXPECT_EQ(a->warnings(), (std::vector<std::string>{"field 'p" + tail, "field 'q" + tail}));
}

TEST(Usage, AZeroFieldPassedWholeToAPairDoesNotWarn) {
  // om is a library input left at zero on purpose; z is also read in the case's own arithmetic.
  const std::pair<std::string, std::string> lib{
      "lib", "pair spin(om, R) : scalar within cell {\n  sum om[i] + om[j] + R\n}\n"};
  auto a = analyze_text(case_2d("use lib\nfield om = 0\nfield z = 0\nfield s = 0\n"
                                "step {\n  s = lib.spin(om, 0.1) + lib.spin(z * 2, 0.1)\n}\n"),
                        {lib});
  ASSERT_TRUE(a->ok) << a->render();
  ASSERT_EQ(a->warnings().size(), 1u) << a->render();
  EXPECT_EQ(a->warnings()[0].rfind("field 'z' is read but never written", 0), 0u);
}

TEST(Usage, AZeroFieldASnapshotMayLoadDoesNotWarn) {
  auto a = analyze_text(
      "dimensions 2\ndomain {\n  cell = 0.1\n  min = [0, 0]\n  max = [1, 1]\n"
      "  boundary = periodic\n}\nparticles old = snapshot(\"s.vtk\")\nrun until t >= 1\n"
      "field p = 0\nfield s = 0\nstep {\n  s = p\n}\n");
  ASSERT_TRUE(a->ok) << a->render();
  EXPECT_TRUE(a->warnings().empty()) << a->render();
}

TEST(Usage, ModuleSymbolsNeverWarn) {
  auto a = analyze_text(case_2d("use lib\nfield c = 1\nstep {\n  c = c\n}\n"),
                        {{"lib", "const unused = 1\nfn f(x) = x\n"}});
  ASSERT_TRUE(a->ok) << a->render();
  EXPECT_TRUE(a->warnings().empty()) << a->render();
}

}  // namespace naut::test
