// The importer's output is a case nautc accepts: the printed .ntl of the paper forms (and of
// constructs the printer must parenthesize) parses, re-prints identically and passes sema.
#include "import_util.hpp"
#include "parse/parse.hpp"
#include "sema/sema.hpp"

namespace naut::test {
namespace {

const std::filesystem::path paper_dir =
    std::filesystem::path(NAUT_SHARED_DIR) / "reference/paper-cases";
const std::filesystem::path lib_dir = std::filesystem::path(NAUT_SOURCE_DIR) / "lib";

struct Checked {
  ImportResult imported;
  std::string reprinted;  ///< print(parse(print(import)))
  std::string diagnostics;
  bool parsed = false, analyzed = false;
};

/// Imports `xml` (written as `dir/NAME.xml`), prints, parses the print and analyzes it.
Checked check(const TempDir& dir, const std::string& name, const std::string& xml) {
  Checked c;
  auto xml_path = dir.path() / (name + ".xml");
  write_file(xml_path, xml);
  c.imported = run_import(xml, xml_path.string());
  if (!c.imported.ok) {
    c.diagnostics = c.imported.diagnostics;
    return c;
  }
  SourceManager sources;
  auto ntl_path = dir.path() / (name + ".ntl");
  write_file(ntl_path, c.imported.ntl);
  std::uint32_t file = sources.add(ntl_path.string(), c.imported.ntl);
  Diagnostics diags(sources);
  ast::Program program;
  program.modules.push_back(parse_module(file, diags));
  c.parsed = !diags.has_errors();
  c.reprinted = ast::print_module(program.modules[0]);
  if (c.parsed) {
    SemaOptions opts;
    opts.module_dirs = {lib_dir.string()};
    opts.case_dir = dir.path().string();
    c.analyzed = analyze(program, sources, diags, opts);
  }
  c.diagnostics = diags.render();
  return c;
}

/// The modules a printed case `use`s that lib/ does not have yet.
std::vector<std::string> missing_modules(const ast::Module& m) {
  std::vector<std::string> out;
  for (const auto& item : m.items)
    if (auto* u = std::get_if<ast::Use>(&item.node))
      if (!std::filesystem::exists(lib_dir / (u->module.name + ".ntl")))
        out.push_back(u->module.name);
  return out;
}

void check_paper(const std::string& name) {
  TempDir dir;
  write_file(dir.path() / "points.xyz", "1 0 0\n0 1 0\n0 0 1\n");
  write_file(dir.path() / "walls.xyz", "-20 0 0\n20 0 0\n");
  write_file(dir.path() / "people.xyz", "0 5 0\n1 5 0\n");
  Checked c = check(dir, name, read_file(paper_dir / (name + ".xml")));
  ASSERT_TRUE(c.imported.ok) << c.diagnostics;
  auto missing = missing_modules(c.imported.module);
  if (!missing.empty())
    GTEST_SKIP() << name << " uses lib/" << missing.front() << ".ntl, which does not exist yet";
  ASSERT_TRUE(c.parsed) << c.diagnostics << "\n" << c.imported.ntl;
  EXPECT_EQ(c.reprinted, c.imported.ntl);
  EXPECT_TRUE(c.analyzed) << c.diagnostics << "\n" << c.imported.ntl;
  EXPECT_EQ(c.diagnostics.find(": error:"), std::string::npos) << c.diagnostics;
}

TEST(ImportAnalyze, ParticleDamper) {
  check_paper("particle_damper");
}
TEST(ImportAnalyze, CahnHilliardSphere) {
  check_paper("cahn_hilliard_sphere");
}
TEST(ImportAnalyze, Evacuation) {
  check_paper("evacuation");
}

TEST(ImportAnalyze, TranslatedExpressionsParseBackIdentically) {
  Parts p;
  p.constants = "<k value=\"2\"/><M value=\"1;0|0;1\"/>";
  p.fields = "<s value=\"0\"/><u value=\"1|0\"/><w value=\"0|1\"/>";
  p.equations =
      "<a value=\"s=if(xor(lt(s,1),gt(s,2)),1,0)+gt(s,0)*2\" condition=\"not(eq(gid,1))\"/>"
      "<b value=\"s=elem(u+w,1,0)-transpose(u)*M*w+(-s)^2-s^2+2*-s\"/>"
      "<c value=\"u=-(u:w)%k+M*u+e_i\"/>"
      "<d value=\"s=cot(s)+trunc(s)+magnitude(u)+fsum(s)*fmean(s)\"/>";
  TempDir dir;
  Checked c = check(dir, "exprs", build(p));
  ASSERT_TRUE(c.imported.ok) << c.diagnostics;
  ASSERT_TRUE(c.parsed) << c.diagnostics << "\n" << c.imported.ntl;
  EXPECT_EQ(c.reprinted, c.imported.ntl);
  EXPECT_TRUE(c.analyzed) << c.diagnostics << "\n" << c.imported.ntl;
}

/// Every interaction of the mapping table, in a 2-D and a 3-D case, resolves in lib/ and checks.
void check_interactions(int dim) {
  std::string vec = dim == 2 ? "0|0" : "0|0|0";
  std::string mat = dim == 2 ? "1;0|0;1" : "1;0;0|0;1;0|0;0;1";
  std::string cells = dim == 2 ? "-10|-10" : "-10|-10|-10";
  std::string upper = dim == 2 ? "10|10" : "10|10|10";
  Parts p;
  p.constants = "<kk value=\"1000\"/>";
  p.domain = "<minimum value=\"" + cells + "\"/><maximum value=\"" + upper +
             "\"/>"
             "<cell_size value=\"0.1\"/><boundary value=\"" +
             (dim == 2 ? "0|0" : "0|0|0") + "\"/>";
  p.grids = "<grid><gid value=\"0\"/><gpos value=\"" + vec + "\"/><gsize value=\"" +
            (dim == 2 ? "1|1" : "1|1|1") + "\"/><gip_dist value=\"0.5\"/></grid>";
  p.fields = "<s value=\"1\"/><u value=\"" + vec + "\"/><M value=\"" + mat + "\"/><om value=\"" +
             (dim == 2 ? std::string("0") : vec) + "\"/>";
  const std::string k = ",s,s,Wp52220,0.1)";
  p.equations = "<a value=\"s=sph_S(s" + k + "+sph_X(s" + k + "+sph_I(s" + k + "+sph_L0(s" + k +
                "+sph_L1(s,s" + k + "+sph_L2(s" + k + "+sph_D(u" + k + "+sph_D00(u" + k +
                "+sph_D01(u" + k + "+sph_D10(u" + k + "+sph_D11(u" + k +
                "+neighbors(0.1)\"/>"
                "<b value=\"u=sph_G(s" +
                k + "+sph_G00(s" + k + "+sph_G01(s" + k + "+sph_G10(s" + k + "+sph_G11(s" + k +
                "+sph_A(u" + k + "+sph_T(s,s" + k + "+sph_D(M" + k + "+sph_D11(M" + k +
                "\"/>"
                "<c value=\"M=sph_G00(u" +
                k + "+sph_G11(u" + k + "+sph_I(u" + k +
                "\"/>"
                "<d value=\"u=dem_l(u,om,0.01,s,s,s,s)+sfm(u,u,s,s,0.01,s,s,kk,s,s)+nbody(s,1)" +
                (dim == 2 ? std::string("+dvm(s,0.1)") : std::string()) +
                "+md(1,1,0.1)\"/>"
                "<e value=\"om=dem_a(u,om,0.01,s,s,s,s)\"/>";
  TempDir dir;
  Checked c = check(dir, "interactions" + std::to_string(dim), build(p));
  ASSERT_TRUE(c.imported.ok) << c.diagnostics;
  auto missing = missing_modules(c.imported.module);
  if (!missing.empty()) GTEST_SKIP() << "lib/" << missing.front() << ".ntl does not exist yet";
  ASSERT_TRUE(c.parsed) << c.diagnostics << "\n" << c.imported.ntl;
  EXPECT_TRUE(c.analyzed) << c.diagnostics << "\n" << c.imported.ntl;
}

TEST(ImportAnalyze, EveryInteractionResolvesInLib2d) {
  check_interactions(2);
}
TEST(ImportAnalyze, EveryInteractionResolvesInLib3d) {
  check_interactions(3);
}

TEST(ImportAnalyze, SmallCaseOfEveryDeclarationKind) {
  Parts p;
  p.constants = "<h value=\"0.1\"/><g value=\"0|-9.81\"/>";
  p.variables = "<dt value=\"0.01\"/><T value=\"0\"/><print_interval value=\"0.5\"/>";
  p.domain =
      "<minimum value=\"-4|0\"/><maximum value=\"4|8\"/><cell_size value=\"h\"/>"
      "<boundary value=\"periodic|cutoff\"/>";
  p.grids =
      "<grid><gid value=\"1\"/><gpos value=\"-0.2|0\"/><gsize value=\"0.4|0.3\"/>"
      "<goffset value=\"0.01|0.01\"/><gip_dist value=\"0.1|0.1\"/></grid>";
  p.fields = "<v value=\"0|0\"/><q value=\"gid*2\" symmetric=\"false\"/>";
  p.equations =
      "<time value=\"T=T+dt\"/>"
      "<fall value=\"v=euler(v,g,dt)\" condition=\"gt(elem(r,1,0),0.5)\"/>"
      "<move value=\"r=euler(r,v,dt)\"/><pi value=\"print_interval=0.5\"/>";
  p.params =
      "<simulated_time value=\"2\"/><print_interval value=\"0.1\"/>"
      "<output_format value=\"BINARY\"/><confirm_on_exit value=\"0\"/>";
  TempDir dir;
  Checked c = check(dir, "small", build(p));
  ASSERT_TRUE(c.imported.ok) << c.diagnostics;
  ASSERT_TRUE(c.parsed) << c.diagnostics << "\n" << c.imported.ntl;
  EXPECT_EQ(c.reprinted, c.imported.ntl);
  EXPECT_TRUE(c.analyzed) << c.diagnostics << "\n" << c.imported.ntl;
}

}  // namespace
}  // namespace naut::test
