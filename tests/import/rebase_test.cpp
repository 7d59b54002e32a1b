// Point-file names of an imported case are rebased to the folder of the .ntl written.
#include "import/rebase.hpp"

#include "import_util.hpp"

namespace naut::test {
namespace {

ast::ParticlesDecl set_with_path(const std::string& path) {
  ast::ParticlesDecl p;
  p.name = ast::Ident{"walls", {}};
  p.source = ast::SetSource::file;
  p.path = path;
  p.path_range.line = 12;
  return p;
}

ast::Module module_with(const std::string& path) {
  ast::Module m;
  ast::Item first;
  first.node = ast::Dimensions{};
  first.comments = {" Imported from x.xml", " Import report:", "   line 3: something"};
  m.items.push_back(std::move(first));
  ast::Item set;
  set.node = set_with_path(path);
  m.items.push_back(std::move(set));
  return m;
}

const std::string& path_of(const ast::Module& m) {
  return std::get<ast::ParticlesDecl>(m.items[1].node).path;
}

TEST(ImportRebase, PathFollowsTheOutputFolder) {
  ast::Module m = module_with("walls.xyz");
  ImportReport rep;
  rebase_file_names(m, "/a/b/case.xml", "/a/out/case.ntl", rep);
  EXPECT_EQ(path_of(m), "../b/walls.xyz");
  ASSERT_EQ(rep.entries.size(), 1u);
  EXPECT_EQ(rep.entries[0].line, 12u);
  EXPECT_THAT(rep.entries[0].text, ::testing::HasSubstr("`../b/walls.xyz`"));
  EXPECT_THAT(m.items[0].comments.back(), ::testing::HasSubstr("line 12: file `walls.xyz`"));
}

TEST(ImportRebase, SameFolderAndAbsolutePathsAreKept) {
  for (const std::string& path : {std::string("walls.xyz"), std::string("/data/walls.xyz")}) {
    ast::Module m = module_with(path);
    ImportReport rep;
    rebase_file_names(m, "/a/b/case.xml", path[0] == '/' ? "/x/y.ntl" : "/a/b/other.ntl", rep);
    EXPECT_EQ(path_of(m), path);
    EXPECT_TRUE(rep.entries.empty());
  }
}

TEST(ImportRebase, SubfolderOfTheXml) {
  ast::Module m = module_with("points/walls.xyz");
  ImportReport rep;
  rebase_file_names(m, "/a/b/case.xml", "/a/b/sub/case.ntl", rep);
  EXPECT_EQ(path_of(m), "../points/walls.xyz");
}

}  // namespace
}  // namespace naut::test
