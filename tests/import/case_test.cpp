// One test per construct of the 2017 form: inline XML in, printed .ntl (and report) out.
#include "import/importer.hpp"
#include "import_util.hpp"

namespace naut::test {
namespace {

TEST(ImportCase, WholeSmallCasePrintsExactly) {
  const std::string xml = R"XML(<?xml version="1.0"?>
<simulation>
  <case>
    <workspace>
      <constants>
        <h value="0.5" />
        <g value="0|-9.81" /> <!-- gravity -->
      </constants>
      <variables>
        <dt value="0.01" />
      </variables>
      <particle_system>
        <domain>
          <minimum value="-4|0" />
          <maximum value="4|8" />
          <cell_size value="h" />
          <boundary value="periodic|cutoff" />
        </domain>
        <grid>
          <gid value="1" />
          <gpos value="-1|0" />
          <gsize value="2|1" />
          <gip_dist value="h|h" />
        </grid>
      </particle_system>
      <fields>
        <v value="0|0" />
        <q value="gid*2" symmetric="false" />
      </fields>
    </workspace>
    <equations>
      <fall value="v=euler(v,g,dt)" condition="gt(elem(r,1,0),0.5)" />
      <move value="r=euler(r,v,dt)" />
    </equations>
  </case>
  <parameter_space>
    <simulated_time value="2" />
    <print_interval value="0.1" />
    <output_format value="BINARY" />
  </parameter_space>
</simulation>
)XML";
  ImportResult r = run_import(xml);
  ASSERT_TRUE(r.ok) << r.diagnostics;
  EXPECT_EQ(r.ntl,
            "// Imported from case.xml (Nauticle XML, 2017 form) by nautc import.\n"
            "// Import report:\n"
            "//   line 7: numbers are read in double precision; the original parsed literals in "
            "single precision (stof)\n"
            "//   line 14: <minimum>/<maximum> count cells of <cell_size>; converted to physical "
            "coordinates (min = minimum·cell_size, max = maximum·cell_size)\n"
            "//   line 17: the original (X) wrapped particles leaving the box periodically "
            "through every boundary; .ntl reflects them at symmetric boundaries and removes them "
            "at cut-off ones\n"
            "dimensions 2\n"
            "\n"
            "const h = 0.5\n"
            "\n"
            "// gravity\n"
            "const g = [0, -9.81]\n"
            "\n"
            "var dt = 0.01\n"
            "\n"
            "domain {\n"
            "  cell = h\n"
            "  min = [-4 * h, 0]\n"
            "  max = [4 * h, 8 * h]\n"
            "  boundary = [periodic, cutoff]\n"
            "}\n"
            "\n"
            "particles grid1 = lattice(origin = [-1, 0], size = [2, 1], spacing = h) gid = 1\n"
            "\n"
            "field v : vector = [0, 0]\n"
            "field q : scalar = gid * 2 antisymmetric\n"
            "\n"
            "step {\n"
            "  fall: v = euler(v, g, dt) where r.y > 0.5\n"
            "  move: r = euler(r, v, dt)\n"
            "}\n"
            "\n"
            "run until t >= 2\n"
            "\n"
            "output every 0.1 as vtk_binary\n");
  EXPECT_EQ(r.module.name, "case");
  ASSERT_EQ(r.report.entries.size(), 3u);
  EXPECT_EQ(r.report.entries[1].line, 14u);
}

}  // namespace
}  // namespace naut::test

namespace naut::test {
namespace {

using ::testing::Contains;
using ::testing::HasSubstr;
using ::testing::Not;

ImportResult import_parts(const Parts& p) {
  return run_import(build(p));
}

TEST(ImportCase, ConstantsAndVariables) {
  Parts p;
  p.constants = "<a value=\"2\"/><b value=\"a*3|1\"/><m value=\"1;0|0;a\"/>";
  p.variables = "<dt value=\"1e-3\"/><E value=\"a+1\"/>";
  ImportResult r = import_parts(p);
  ASSERT_TRUE(r.ok) << r.diagnostics;
  EXPECT_THAT(lines(r.ntl), Contains("const a = 2"));
  EXPECT_THAT(lines(r.ntl), Contains("const b = [a * 3, 1]"));
  EXPECT_THAT(lines(r.ntl), Contains("const m = [[1, 0], [0, a]]"));
  EXPECT_THAT(lines(r.ntl), Contains("var dt = 1e-3"));
  EXPECT_THAT(lines(r.ntl), Contains("var E = a + 1"));
  EXPECT_THAT(report_lines(r.report), Not(HasSubstr("default `var dt")));
}

TEST(ImportCase, MissingDtIsImpliedAndReported) {
  Parts p;
  p.variables = "<T value=\"0\"/>";
  ImportResult r = import_parts(p);
  ASSERT_TRUE(r.ok) << r.diagnostics;
  EXPECT_THAT(body(r.ntl), Not(HasSubstr("var dt")));
  EXPECT_THAT(report_lines(r.report),
              HasSubstr("6: no `dt` declared: the default `var dt = 0.001` of .ntl applies (as in "
                        "the original)\n"));
}

TEST(ImportCase, ConstantDtBecomesAVar) {
  Parts p;
  p.constants = "<dt value=\"0.5\"/>";
  ImportResult r = import_parts(p);
  ASSERT_TRUE(r.ok) << r.diagnostics;
  EXPECT_THAT(lines(r.ntl), Contains("var dt = 0.5"));
  EXPECT_THAT(report_lines(r.report),
              HasSubstr("5: constant `dt` imported as `var dt`: the time step is a var in .ntl\n"));
}

TEST(ImportCase, DomainCellUnitsBecomePhysical) {
  Parts p;
  p.constants = "<cs value=\"0.1|0.2\"/>";
  p.domain =
      "<minimum value=\"-10|0\"/><maximum value=\"10|2.5\"/><cell_size value=\"cs\"/>"
      "<boundary value=\"0|symmetric\"/>";
  ImportResult r = import_parts(p);
  ASSERT_TRUE(r.ok) << r.diagnostics;
  EXPECT_THAT(r.ntl, HasSubstr("domain {\n  cell = cs\n  min = [-10 * cs.x, 0]\n"
                               "  max = [10 * cs.x, 2.5 * cs.y]\n"
                               "  boundary = [periodic, symmetric]\n}\n"));
  EXPECT_THAT(report_lines(r.report),
              HasSubstr("8: <minimum>/<maximum> count cells of <cell_size>; converted to physical "
                        "coordinates (min = minimum·cell_size, max = maximum·cell_size); some are "
                        "not whole numbers of cells (the original warned)\n"));
}

TEST(ImportCase, DomainVectorLiteralCellAndOneBoundaryForAll) {
  Parts p;
  p.domain =
      "<minimum value=\"-1|-1\"/><maximum value=\"1|1\"/><cell_size value=\"0.1|0.2\"/>"
      "<boundary value=\"cutoff|2\"/>";
  ImportResult r = import_parts(p);
  ASSERT_TRUE(r.ok) << r.diagnostics;
  EXPECT_THAT(r.ntl, HasSubstr("  cell = [0.1, 0.2]\n  min = [-0.1, -0.2]\n  max = [0.1, 0.2]\n"
                               "  boundary = cutoff\n"));
}

TEST(ImportCase, LatticeWithoutOffsetKeepsItsEntries) {
  Parts p;
  p.constants = "<P value=\"1|2\"/>";
  p.grids =
      "<grid><gid value=\"3\"/><gpos value=\"P\"/><gsize value=\"2|1\"/>"
      "<gip_dist value=\"0.5\"/></grid>";
  ImportResult r = import_parts(p);
  ASSERT_TRUE(r.ok) << r.diagnostics;
  EXPECT_THAT(
      lines(r.ntl),
      Contains("particles grid1 = lattice(origin = P, size = [2, 1], spacing = 0.5) gid = 3"));
  EXPECT_THAT(report_lines(r.report), Not(HasSubstr("grid 1")));
}

TEST(ImportCase, LatticeSpacingAdjustedAsTheOriginalDoes) {
  Parts p;  // 1/0.3: 3 cells of 1/3
  p.grids =
      "<grid><gid value=\"0\"/><gpos value=\"0|0\"/><gsize value=\"1|0.6\"/>"
      "<gip_dist value=\"0.3|0.3\"/></grid>";
  ImportResult r = import_parts(p);
  ASSERT_TRUE(r.ok) << r.diagnostics;
  EXPECT_THAT(lines(r.ntl), Contains("particles grid1 = lattice(origin = [0, 0], size = [1, 0.6], "
                                     "spacing = [0.3333333333333333, 0.3]) gid = 0"));
  EXPECT_THAT(report_lines(r.report),
              HasSubstr("9: grid 1 (gid 0): <gip_dist> adjusted so that whole cells fill <gsize> "
                        "(as the original does): 3 × 2 nodes\n"));
}

TEST(ImportCase, LatticeWithOffsetReproducesTheOriginalNodes) {
  // size 10, offset 1, spacing 2: the original puts floor(8/2)+1 = 5 nodes 2 apart from
  // gpos + 1, i.e. the cell centres of a 5-cell lattice of 10: size stays 10.
  // size 9, offset 1, spacing 2: floor(7/2)+1 = 4 nodes, spacing 7/3, from gpos + 7/6.
  Parts p;
  p.grids =
      "<grid><gid value=\"0\"/><gpos value=\"0|0\"/><gsize value=\"10|9\"/>"
      "<goffset value=\"1|1\"/><gip_dist value=\"2|2\"/></grid>";
  ImportResult r = import_parts(p);
  ASSERT_TRUE(r.ok) << r.diagnostics;
  EXPECT_THAT(
      lines(r.ntl),
      Contains("particles grid1 = lattice(origin = [0, 0], size = [10, 4 * 2.3333333333333335], "
               "spacing = [2, 2.3333333333333335]) gid = 0"));
  EXPECT_THAT(report_lines(r.report),
              HasSubstr("9: grid 1 (gid 0): <goffset> `1|1`: the original shrinks each span by "
                        "2·offset and places n+1 nodes from gpos + d/2 (the offset does not shift "
                        "them): 5 × 4 nodes; imported as the lattice with exactly these nodes\n"));
}

TEST(ImportCase, OriginalGridAxisMatchesPmGrid) {
  auto a = xml::original_grid_axis(18 * 0.004, 2 * 0.004, 0.004);  // the particle damper
  ASSERT_TRUE(a);
  EXPECT_EQ(a->nodes, 9);
  EXPECT_DOUBLE_EQ(a->step, 0.008);
  EXPECT_TRUE(a->offset);
  auto b = xml::original_grid_axis(1, 0.3, 0);
  ASSERT_TRUE(b);
  EXPECT_EQ(b->nodes, 3);
  EXPECT_DOUBLE_EQ(b->step, 1.0 / 3);
  EXPECT_FALSE(xml::original_grid_axis(0.2, 0.3, 0));
  EXPECT_FALSE(xml::original_grid_axis(1, 0.3, 0.4));  // span 0.2 < d
}

}  // namespace
}  // namespace naut::test

namespace naut::test {
namespace {

using ::testing::Contains;
using ::testing::HasSubstr;
using ::testing::Not;

TEST(ImportCase, PointFileRelativeToTheXml) {
  TempDir dir;
  std::filesystem::create_directory(dir.path() / "data");
  write_file(dir.path() / "data/walls.xyz", "# x y z\n0 0 0\n1 2 0\n\n");
  Parts p;
  p.grids =
      "<grid><gid value=\"2\"/><file value=\"data/walls.xyz\"/><gpos value=\"0|0\"/></grid>"
      "<grid><gid value=\"1\"/><file value=\" data/walls.xyz \"/></grid>";
  ImportResult r = run_import(build(p), (dir.path() / "case.xml").string());
  ASSERT_TRUE(r.ok) << r.diagnostics;
  EXPECT_THAT(lines(r.ntl), Contains("particles walls = file(\"data/walls.xyz\") gid = 2"));
  EXPECT_THAT(lines(r.ntl), Contains("particles walls_2 = file(\"data/walls.xyz\") gid = 1"));
  EXPECT_THAT(report_lines(r.report),
              HasSubstr("9: <grid> with <file>: <gpos>/<gsize>/<goffset>/<gip_dist> ignored (as in "
                        "the original)\n"));
}

TEST(ImportCase, FieldsShapesAndSymmetry) {
  Parts p;
  p.fields =
      "<a value=\"0|0\"/><b value=\"gid\" symmetric=\"true\"/>"
      "<c value=\"1;0|0;1\" symmetric=\"false\"/><d value=\"a\"/><e value=\"elem(r,0,0)\"/>";
  ImportResult r = import_parts(p);
  ASSERT_TRUE(r.ok) << r.diagnostics;
  EXPECT_THAT(body(r.ntl), HasSubstr("field a : vector = [0, 0]\n"
                                     "field b : scalar = gid\n"
                                     "field c : matrix = [[1, 0], [0, 1]] antisymmetric\n"
                                     "field d : vector = a\n"
                                     "field e : scalar = r.x\n"));
}

TEST(ImportCase, EquationsConditionsAndNames) {
  Parts p;
  p.fields = "<s value=\"0\"/>";
  p.equations =
      "<one value=\"s=1\" condition=\"1\"/><two value=\" s = s+1 \" condition=\"gid\"/>"
      "<wp-3 value=\"s=2\" condition=\"eq(gid,1)\"/><two value=\"s=9\"/>"
      "<step value=\"s=3\"/>";
  ImportResult r = import_parts(p);
  ASSERT_TRUE(r.ok) << r.diagnostics;
  EXPECT_THAT(body(r.ntl), HasSubstr("step {\n"
                                     "  one: s = 1\n"
                                     "  two: s = s + 1 where gid != 0\n"
                                     "  wp_3: s = 2 where gid == 1\n"
                                     "  step_: s = 3\n"
                                     "}\n"));
  EXPECT_EQ(report_lines(r.report).find("14: equation name `wp-3` renamed `wp_3`: `wp-3` is not "
                                        "a valid .ntl name\n") != std::string::npos,
            true)
      << report_lines(r.report);
  EXPECT_THAT(report_lines(r.report),
              HasSubstr("14: equation `two` is given again: dropped, the first stays (as in the "
                        "original)\n"));
  EXPECT_THAT(report_lines(r.report),
              HasSubstr("14: equation name `step` renamed `step_`: `step` is a keyword in .ntl\n"));
}

TEST(ImportCase, TimeVariableIsKeptAndReported) {
  Parts p;
  p.variables = "<T value=\"0\"/><dt value=\"0.1\"/>";
  p.equations = "<time value=\"T=T+dt\"/>";
  ImportResult r = import_parts(p);
  ASSERT_TRUE(r.ok) << r.diagnostics;
  EXPECT_THAT(lines(r.ntl), Contains("  time: T = T + dt"));
  EXPECT_THAT(report_lines(r.report),
              HasSubstr("14: variable `T` counts time (`T=T+dt`): kept as an ordinary var; .ntl "
                        "has the built-in time `t`\n"));
}

TEST(ImportCase, ParameterSpace) {
  Parts p;
  p.constants = "<T_end value=\"3\"/>";
  p.params =
      "<simulated_time value=\"T_end*2\"/><print_interval value=\"T_end/10\"/>"
      "<confirm_on_exit value=\"true\"/><file_start value=\"5\"/>";
  ImportResult r = import_parts(p);
  ASSERT_TRUE(r.ok) << r.diagnostics;
  EXPECT_THAT(body(r.ntl),
              HasSubstr("run until t >= T_end * 2\n\noutput every T_end / 10 as vtk\n"));
  std::string rep = report_lines(r.report);
  EXPECT_THAT(rep, HasSubstr("16: no <output_format>: writing ASCII VTK (`as vtk`)\n"));
  EXPECT_THAT(rep, HasSubstr("16: <file_start> 5 ignored: .ntl output numbering always starts at "
                             "0\n"));
  EXPECT_THAT(rep, HasSubstr("16: <confirm_on_exit> ignored: a .ntl executable never waits for "
                             "Enter\n"));
}

TEST(ImportCase, PrintIntervalVariableOverridesTheParameter) {
  Parts p;
  p.variables = "<print_interval value=\"0.5\"/>";
  p.equations = "<grow value=\"print_interval=print_interval*2\"/>";
  ImportResult r = import_parts(p);
  ASSERT_TRUE(r.ok) << r.diagnostics;
  EXPECT_THAT(lines(r.ntl), Contains("output every print_interval as vtk"));
  EXPECT_THAT(lines(r.ntl), Contains("  grow: print_interval = print_interval * 2"));
  EXPECT_THAT(report_lines(r.report),
              HasSubstr("16: the workspace variable `print_interval` (line 6) overrides "
                        "<print_interval> `0.1` (as in the original): imported as `output every "
                        "print_interval`\n"));
}

TEST(ImportCase, HotStartBecomesASnapshot) {
  TempDir dir;
  write_file(dir.path() / "ic.vtk", "# vtk DataFile Version 4.0\n");
  Parts p;
  p.before_case = "<initial_condition><file value=\"ic.vtk\"/></initial_condition>";
  ImportResult r = run_import(build(p), (dir.path() / "hot.xml").string());
  ASSERT_TRUE(r.ok) << r.diagnostics;
  EXPECT_THAT(lines(r.ntl), Contains("particles state = snapshot(\"ic.vtk\")"));
  EXPECT_THAT(r.ntl, Not(HasSubstr("lattice")));
  EXPECT_THAT(report_lines(r.report),
              HasSubstr("1: <initial_condition>: hot start from `ic.vtk`: the original rebuilt the "
                        "whole case from that file and ignored <case>; imported as `particles "
                        "state = snapshot(\"ic.vtk\")` with the declarations and equations of "
                        "<case> (its <grid>s ignored); the snapshot must be an output of a .ntl "
                        "case\n"));
}

TEST(ImportCase, CommentsTravelWithTheirEntries) {
  const std::string xml =
      "<simulation><case><workspace><constants>\n"
      "<!-- lengths\n     in metres -->\n"
      "<L value=\"1\"/> <!-- the box -->\n"
      "<W value=\"2\"/>\n"
      "</constants><particle_system><domain><minimum value=\"-1|-1\"/><maximum value=\"1|1\"/>"
      "<cell_size value=\"0.1\"/><boundary value=\"0|0\"/></domain>"
      "<grid><gid value=\"0\"/><file value=\"p.xyz\"/></grid></particle_system></workspace>"
      "<equations/></case><parameter_space><simulated_time value=\"1\"/>"
      "<print_interval value=\"1\"/><output_format value=\"0\"/></parameter_space></simulation>";
  TempDir dir;
  write_file(dir.path() / "p.xyz", "0 0\n");
  ImportResult r = run_import(xml, (dir.path() / "c.xml").string());
  ASSERT_TRUE(r.ok) << r.diagnostics;
  EXPECT_THAT(body(r.ntl), HasSubstr("\n// lengths\n// in metres\n// the box\nconst L = 1\n"
                                     "const W = 2\n"));
}

TEST(ImportCase, ReportBlockIsTheFirstItemsComment) {
  ImportResult r = import_parts(Parts{});
  ASSERT_TRUE(r.ok) << r.diagnostics;
  ASSERT_FALSE(r.module.items.empty());
  const auto& c = r.module.items.front().comments;
  ASSERT_EQ(c.size(), 2 + r.report.entries.size());
  EXPECT_EQ(c[0], "Imported from case.xml (Nauticle XML, 2017 form) by nautc import.");
  EXPECT_EQ(c[1], "Import report:");
  EXPECT_EQ(c[2],
            "  line " + std::to_string(r.report.entries[0].line) + ": " + r.report.entries[0].text);
  EXPECT_TRUE(std::holds_alternative<ast::Dimensions>(r.module.items.front().node));
}

TEST(ImportCase, BugsOfTheOriginalAreReported) {
  Parts p;
  p.fields = "<s value=\"0\"/><u value=\"0|0\"/>";
  p.equations =
      "<a value=\"s=if(gte(s,1),fmax(s)+fmin(s),0)\"/>"
      "<b value=\"s=sph_L1(s,s,1,1,We21020,0.1)\"/>"
      "<c value=\"u=sph_G(s,1,1,Wp22220,0.1)+sph_A(u,1,1,Wp22220,0.1)\"/>"
      "<d value=\"s=sph_X(s,1,1,Wp22220,0.1)\"/>";
  ImportResult r = import_parts(p);
  ASSERT_TRUE(r.ok) << r.diagnostics;
  std::string rep = report_lines(r.report);
  EXPECT_THAT(rep, HasSubstr("14: the original (X) evaluated `lte`/`gte` as strict `lt`/`gt` (a "
                             "bug); imported as `<=`/`>=`\n"));
  EXPECT_THAT(rep, HasSubstr("14: equation `a`: the original (X) shared one value among all "
                             "reductions (fsum, fmean, fmax, fmin) of an expression (a bug); .ntl "
                             "computes each\n"));
  EXPECT_THAT(rep, HasSubstr("14: the original (X) took sph_L1's kernel index from its density "
                             "argument (a bug); .ntl uses the kernel argument\n"));
  EXPECT_THAT(rep, HasSubstr("14: the original's (X) Gaussian kernels (`We21020`) were not "
                             "normalised; .ntl's are (values differ by a constant factor)\n"));
  EXPECT_THAT(rep, HasSubstr("14: equation `d`: the original wrote `s` in place while its "
                             "interaction still read it (order-dependent); .ntl reads the state "
                             "before the equation\n"));
  EXPECT_THAT(lines(r.ntl), Contains("  c: u = sph.G(s, 1, 1, Wp22220, 0.1) + sph.A(u, 1, 1, "
                                     "Wp22220, 0.1)"));
}

TEST(ImportCase, MoreBugsOfTheOriginalAreReported) {
  Parts p;
  p.domain =
      "<minimum value=\"-10|-10\"/><maximum value=\"10|10\"/><cell_size value=\"0.1\"/>"
      "<boundary value=\"symmetric|symmetric\"/>";
  p.fields = "<u value=\"0|0\" symmetric=\"false\"/><w value=\"1|1\"/>";
  p.equations = "<e value=\"u=u%w\"/>";
  ImportResult r = import_parts(p);
  ASSERT_TRUE(r.ok) << r.diagnostics;
  std::string rep = report_lines(r.report);
  EXPECT_THAT(rep, HasSubstr("11: field `u` (symmetric=\"false\"): in corner cells mirrored twice "
                             "the original flipped its sign once (a bug); .ntl flips it once per "
                             "mirror\n"));
  EXPECT_THAT(rep, HasSubstr("14: `%` (element-wise division) had no precedence in the original "
                             "and broke inside brackets; imported with the precedence of `/`, as "
                             "`ediv` (or `/` by a scalar)\n"));
  // r is not written: no note about particles leaving through the boundary
  EXPECT_THAT(rep, Not(HasSubstr("wrapped particles")));
}

}  // namespace
}  // namespace naut::test
