// The paper's three XML forms (reference/paper-cases): they import as printed, with the
// expected report (the errata corrected, each with its XML line).
#include "import_util.hpp"

namespace naut::test {
namespace {

using ::testing::Contains;
using ::testing::ElementsAre;

const std::filesystem::path paper_dir =
    std::filesystem::path(NAUT_SHARED_DIR) / "reference/paper-cases";

/// Copies the paper form into `dir` with small stand-ins for the point files it reads (the
/// paper does not give them).
ImportResult import_paper(const TempDir& dir, const std::string& name) {
  write_file(dir.path() / "points.xyz", "1 0 0\n0 1 0\n0 0 1\n");
  write_file(dir.path() / "walls.xyz", "-20 0 0\n20 0 0\n");
  write_file(dir.path() / "people.xyz", "0 5 0\n1 5 0\n");
  auto xml = dir.path() / (name + ".xml");
  std::string text = read_file(paper_dir / (name + ".xml"));
  EXPECT_FALSE(text.empty()) << "cannot read " << (paper_dir / (name + ".xml"));
  write_file(xml, text);
  return run_import(text, xml.string());
}

const char* const stof_note =
    "numbers are read in double precision; the original parsed literals in single precision "
    "(stof)";
const char* const cells_note =
    "<minimum>/<maximum> count cells of <cell_size>; converted to physical coordinates (min = "
    "minimum·cell_size, max = maximum·cell_size)";
const char* const rand_note =
    "rand: .ntl's rand is reproducible (seeded, keyed by particle, call site and step); the "
    "original drew rand()%10000/1e4 from an unseeded generator";
const char* const confirm_note =
    "<confirm_on_exit> ignored: a .ntl executable never waits for Enter";

TEST(ImportPaper, ParticleDamper) {
  TempDir dir;
  ImportResult r = import_paper(dir, "particle_damper");
  ASSERT_TRUE(r.ok) << r.diagnostics;
  EXPECT_EQ(
      report_lines(r.report),
      std::string("6: ") + stof_note + "\n28: " + cells_note +
          "\n30: the original (X) wrapped particles leaving the box periodically through "
          "every boundary; .ntl reflects them at symmetric boundaries and removes them at "
          "cut-off ones\n"
          "36: grid 1 (gid 0): <goffset> `R|R|R`: the original shrinks each span by 2·offset "
          "and places n+1 nodes from gpos + d/2 (the offset does not shift them): 9 × 9 × 7 "
          "nodes; imported as the lattice with exactly these nodes\n"
          "42: " +
          rand_note +
          "\n"
          "47: variable `T` counts time (`T=T+dt`): kept as an ordinary var; .ntl has the "
          "built-in time `t`\n"
          "48: dem_l/dem_a: the original multiplied the friction by −F_n even when the normal "
          "force turned attractive (reversing friction); lib/dem.ntl clips it at zero\n"
          "59: " +
          confirm_note + "\n");
  EXPECT_EQ(body(r.ntl),
            "dimensions 3\n"
            "\n"
            "use dem\n"
            "\n"
            "const L = 0.1\n"
            "const csize = 0.01\n"
            "const R = 0.004\n"
            "const mass = 7850 * 4 / 3 * R ^ 3 * pi\n"
            "const E = 2.06e6\n"
            "const nu = 0.33\n"
            "const M = 20\n"
            "const freq = 10\n"
            "const gamma = 10 * 2 * pi\n"
            "const S = gamma ^ 2 * M\n"
            "const g = [0, 0, -9.81]\n"
            "\n"
            "var T = 0\n"
            "var dt = 5e-4\n"
            "var A = 0\n"
            "var V = 0\n"
            "var Z = -0.05\n"
            "\n"
            "domain {\n"
            "  cell = csize\n"
            "  min = [-5 * csize, -5 * csize, -5 * csize]\n"
            "  max = [5 * csize, 5 * csize, 5 * csize]\n"
            "  boundary = symmetric\n"
            "}\n"
            "\n"
            "// Spheres initial positions\n"
            "particles grid1 = lattice(origin = [-9 * R, -9 * R, -L / 2], size = [18 * R, 18 * R, "
            "14 * R], spacing = 2 * R) gid = 0\n"
            "\n"
            "field a : vector = [0, 0, 0]\n"
            "field v : vector = [rand(-0.2, 0.2), rand(-0.2, 0.2), rand(-0.2, 0.2)]\n"
            "field om : vector = [0, 0, 0]\n"
            "\n"
            "step {\n"
            "  time: T = T + dt\n"
            "  eq: a = dem.l(v, om, R, mass, E, nu, 0.1) / mass\n"
            "  tank_acceleration: A = (-dot(sum(a) * mass, e_z) - S * Z) / M\n"
            "  iv: v = euler(v, a + g - A * e_z, dt)\n"
            "  ia: r = euler(r, v, dt)\n"
            "  tank_velocity: V = euler(V, A, dt)\n"
            "  tank_position: Z = euler(Z, V, dt)\n"
            "}\n"
            "\n"
            "run until t >= 1\n"
            "\n"
            "output every 10 * dt as vtk\n");
}

TEST(ImportPaper, CahnHilliardSphere) {
  TempDir dir;
  ImportResult r = import_paper(dir, "cahn_hilliard_sphere");
  ASSERT_TRUE(r.ok) << r.diagnostics;
  EXPECT_EQ(report_lines(r.report),
            std::string("7: ") + stof_note + "\n22: " + rand_note + "\n29: " + cells_note +
                "\n40: variable `Time` counts time (`Time=Time+dt`): kept as an ordinary var; "
                ".ntl has the built-in time `t`\n"
                "50: the workspace variable `print_interval` (line 19) overrides <print_interval> "
                "`0.001` (as in the original): imported as `output every print_interval`\n"
                "51: " +
                confirm_note + "\n");
  auto l = lines(r.ntl);
  EXPECT_THAT(l, Contains("use sph"));
  EXPECT_THAT(l, Contains("  min = [-15 * csize, -15 * csize, -15 * csize]"));
  EXPECT_THAT(l, Contains("  boundary = periodic"));
  EXPECT_THAT(l, Contains("particles points = file(\"points.xyz\") gid = 0"));
  EXPECT_THAT(l, Contains("field c : scalar = rand(-1, 1)"));
  EXPECT_THAT(l, Contains("  chemical_potential: mu = c ^ 3 - c - gamma * sph.L0(c, mass, rho0, "
                          "Wp32220, csize)"));
  EXPECT_THAT(l, Contains("  new_dt: dt = CFL * min(1 / max(c_dot), dt_g)"));
  EXPECT_THAT(l, Contains("  print: print_interval = exp(Time / 45)"));
  EXPECT_THAT(l, Contains("run until t >= 150"));
  EXPECT_THAT(l, Contains("output every print_interval as vtk_binary"));
}

TEST(ImportPaper, EvacuationWithItsThreeErrataCorrected) {
  TempDir dir;
  ImportResult r = import_paper(dir, "evacuation");
  ASSERT_TRUE(r.ok) << r.diagnostics;
  EXPECT_EQ(report_lines(r.report),
            std::string("22: ") + stof_note + "\n31: " + cells_note + "\n48: " + rand_note +
                "\n52: field `R`: `if(eq(gid,2),R_w*0.002*m+0.15)` has two arguments (the original "
                "cannot run it); imported as `if(eq(gid,2),R_w,0.002*m+0.15)` (the paper's "
                "erratum)\n"
                "60: variable `T` counts time (`T=T+dt`): kept as an ordinary var; .ntl has the "
                "built-in time `t`\n"
                "71: equation `wp_9` has no condition, unlike the 11 other `wp_N` equations that "
                "set `p0` where `eq(gid,1)`; imported with that condition (the paper's erratum)\n"
                "72: equation name `wp-10` renamed `wp_10`: `wp-10` is not a valid .ntl name\n"
                "73: equation name `wp-11` renamed `wp_11`: `wp-11` is not a valid .ntl name\n"
                "74: equation name `wp-12` renamed `wp_12`: `wp-12` is not a valid .ntl name\n"
                "75: equation `acceleration`: `v=sfm(...)` overwrote `v` with the acceleration sfm "
                "returns, while `a`, which the next integration `v=euler(v,a,dt)` reads, was never "
                "set; imported as `a = sfm.sfm(...)` (the paper's erratum)\n"
                "83: " +
                confirm_note + "\n");
  auto l = lines(r.ntl);
  EXPECT_THAT(l, Contains("dimensions 2"));
  EXPECT_THAT(l, Contains("  min = [-40 * c_s, -40 * c_s]"));
  EXPECT_THAT(l, Contains("particles walls = file(\"walls.xyz\") gid = 2"));
  EXPECT_THAT(l, Contains("particles people = file(\"people.xyz\") gid = 1"));
  EXPECT_THAT(l, Contains("field R : scalar = if(gid == 2, R_w, 0.002 * m + 0.15)"));
  EXPECT_THAT(l, Contains("field v0 : scalar = if(gid == 1, rand(2, 4), 0)"));
  EXPECT_THAT(l, Contains("field x : scalar = r.x"));
  EXPECT_THAT(l, Contains("  wp_9: p0 = if(x > 0 and x < 9 and (y > 8 and y < 10), d9, p0) where "
                          "gid == 1"));
  EXPECT_THAT(l, Contains("  wp_10: p0 = if(x < -9 and y < 10, d10, p0) where gid == 1"));
  EXPECT_THAT(l, Contains("  acceleration: a = sfm.sfm(v, p0, v0, m, R, A, B, k, c, tau) where "
                          "gid == 1"));
  EXPECT_THAT(l, Contains("  velocity: v = euler(v, a, dt) where gid == 1"));
  EXPECT_THAT(l, Contains("output every 0.1 as vtk"));
  // every equation of the form is kept, in order
  std::vector<std::string> labels;
  for (const auto& line : l)
    if (line.starts_with("  ") && line.find(": ") != std::string::npos &&
        line.find(" = ") != std::string::npos && line.find("=") > line.find(": "))
      labels.push_back(line.substr(2, line.find(':') - 2));
  EXPECT_THAT(labels, ElementsAre("time", "pos_x", "pos_y", "wp_1", "wp_2", "wp_3", "wp_4", "wp_5",
                                  "wp_6", "wp_7", "wp_8", "wp_9", "wp_10", "wp_11", "wp_12",
                                  "acceleration", "velocity", "position"));
}

}  // namespace
}  // namespace naut::test
