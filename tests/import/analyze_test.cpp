// The paper forms, imported and printed, go through the .ntl parser and sema without errors.
#include "import_util.hpp"
#include "parse/parse.hpp"
#include "sema/sema.hpp"

namespace naut::test {
namespace {

const std::filesystem::path paper_dir =
    std::filesystem::path(NAUT_SHARED_DIR) / "reference/paper-cases";
const std::filesystem::path lib_dir = std::filesystem::path(NAUT_SOURCE_DIR) / "lib";

struct Analyzed {
  std::string ntl, diagnostics;
  bool ok = false;
};

Analyzed import_and_analyze(const std::string& name) {
  TempDir dir;
  write_file(dir.path() / "points.xyz", "1 0 0\n0 1 0\n0 0 1\n");
  write_file(dir.path() / "walls.xyz", "-20 0 0\n20 0 0\n");
  write_file(dir.path() / "people.xyz", "0 5 0\n1 5 0\n");
  auto xml = dir.path() / (name + ".xml");
  write_file(xml, read_file(paper_dir / (name + ".xml")));
  ImportResult imp = run_import(read_file(xml), xml.string());
  Analyzed a;
  a.ntl = imp.ntl;
  if (!imp.ok) {
    a.diagnostics = imp.diagnostics;
    return a;
  }
  SourceManager sources;
  auto ntl_path = dir.path() / (name + ".ntl");
  write_file(ntl_path, imp.ntl);
  std::uint32_t file = sources.add(ntl_path.string(), imp.ntl);
  Diagnostics diags(sources);
  ast::Program program;
  program.modules.push_back(parse_module(file, diags));
  if (!diags.has_errors()) {
    SemaOptions opts;
    opts.module_dirs = {lib_dir.string()};
    opts.case_dir = dir.path().string();
    a.ok = analyze(program, sources, diags, opts);
  }
  a.diagnostics = diags.render();
  return a;
}

TEST(AnalyzeDump, All) {
  for (const char* name : {"particle_damper", "cahn_hilliard_sphere", "evacuation"}) {
    Analyzed a = import_and_analyze(name);
    std::cout << name << ":\n" << a.diagnostics << "\n";
    EXPECT_TRUE(a.ok);
  }
}

}  // namespace
}  // namespace naut::test
