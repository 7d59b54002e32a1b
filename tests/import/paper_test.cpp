// The paper's three XML forms (reference/paper-cases): they import, with the expected report.
#include "import_util.hpp"

namespace naut::test {
namespace {

const std::filesystem::path paper_dir = std::filesystem::path(NAUT_SHARED_DIR) / "reference/paper-cases";

/// Copies the paper form into `dir` with small stand-ins for the point files it reads.
ImportResult import_paper(const TempDir& dir, const std::string& name) {
  write_file(dir.path() / "points.xyz", "1 0 0\n0 1 0\n0 0 1\n");
  write_file(dir.path() / "walls.xyz", "-20 0 0\n20 0 0\n");
  write_file(dir.path() / "people.xyz", "0 5 0\n1 5 0\n");
  auto xml = dir.path() / (name + ".xml");
  write_file(xml, read_file(paper_dir / (name + ".xml")));
  return run_import(read_file(xml), xml.string());
}

TEST(PaperDump, All) {
  for (const char* name : {"particle_damper", "cahn_hilliard_sphere", "evacuation"}) {
    TempDir dir;
    ImportResult r = import_paper(dir, name);
    std::cout << r.diagnostics << r.ntl << "\n-----\n";
    EXPECT_TRUE(r.ok);
  }
}

}  // namespace
}  // namespace naut::test
