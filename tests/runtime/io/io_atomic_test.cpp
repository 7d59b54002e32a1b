// Failing writes return an Error, leave no file (and no temporary) behind and keep earlier files.
#include <sys/wait.h>
#include <unistd.h>

#include <fstream>

#include <fmt/format.h>

#include "io_test_util.hpp"

namespace nrt::io::test {
namespace {

std::vector<std::string> listing(const std::string& dir) {
  std::vector<std::string> names;
  for (const auto& entry : std::filesystem::directory_iterator(dir))
    names.push_back(entry.path().filename().string());
  std::sort(names.begin(), names.end());
  return names;
}

TEST(Atomic, MissingDirectoryGivesErrorAndNoFile) {
  TempDir dir;
  const std::string path = dir.file("nodir/step_000000.vtk");
  const auto e = write_vtk(path, make_snapshot(2, 3).view(), false);
  ASSERT_TRUE(e);
  EXPECT_EQ(e->message, "cannot write '" + path + "': No such file or directory");
  EXPECT_TRUE(listing(dir.path()).empty());
}

TEST(Atomic, BlockedTemporaryKeepsTheEarlierFile) {
  TempDir dir;
  const std::string path = dir.file("step.vtk");
  ASSERT_EQ(write_vtk(path, make_snapshot(2, 3, 1).view(), false), std::nullopt);
  const std::string before = read_text(path);
  // A directory where the temporary must go makes the write fail (works even as root).
  const std::string tmp = fmt::format("{}.tmp.{}", path, ::getpid());
  std::filesystem::create_directory(tmp);
  const auto e = write_vtk(path, make_snapshot(2, 3, 2).view(), true);
  ASSERT_TRUE(e);
  EXPECT_EQ(e->message, "cannot write '" + path + "': Is a directory");
  EXPECT_EQ(read_text(path), before);
  std::filesystem::remove(tmp);
  EXPECT_EQ(listing(dir.path()), std::vector<std::string>{"step.vtk"});
}

TEST(Atomic, FailedRenameRemovesTheTemporary) {
  TempDir dir;
  const std::string path = dir.file("case.pvd");
  std::filesystem::create_directories(path + "/occupied");  // a non-empty directory in the way
  const auto e = write_pvd(path, {{0.0, "step_000000.vtk"}});
  ASSERT_TRUE(e);
  EXPECT_EQ(e->message, "cannot write '" + path + "': Is a directory");
  EXPECT_EQ(listing(dir.path()), std::vector<std::string>{"case.pvd"});
}

TEST(Atomic, InvalidSnapshotsAreRefusedBeforeAnyFileExists) {
  TempDir dir;
  const std::string path = dir.file("s.vtk");
  struct Bad {
    void (*spoil)(Snapshot&);
    std::string message;
  };
  const Bad cases[] = {
      {[](Snapshot& s) { s.fields[0].name = "id"; }, "field name 'id' is reserved or used twice"},
      {[](Snapshot& s) { s.fields[1].name = "rho"; }, "field name 'rho' is reserved or used twice"},
      {[](Snapshot& s) { s.fields[0].name = "my field"; }, "invalid field name 'my field'"},
      {[](Snapshot& s) { s.globals[0].name = "time"; },
       "global name 'time' is reserved or used twice"},
      {[](Snapshot& s) { s.globals[0].name = "__x"; },
       "global name '__x' starts with '__' (reserved)"},
      {[](Snapshot& s) { s.state[0].name = "dim"; }, "state name 'dim' is reserved or used twice"},
      {[](Snapshot& s) { s.globals[0].components = 10; },
       "global 'dt' has 10 components (expected 1 to 9)"},
      {[](Snapshot& s) { s.fields[1].dim_components = 3; }, "field 'v' has components 3/3 in 2-D"},
      {[](Snapshot& s) { s.dim = 4; }, "dimension 4 (expected 1, 2 or 3)"},
  };
  for (const Bad& bad : cases) {
    Snapshot s = make_snapshot(2, 3);
    bad.spoil(s);
    for (bool binary : {false, true}) {
      const auto e = write_vtk(path, s.view(), binary);
      ASSERT_TRUE(e) << bad.message;
      EXPECT_EQ(e->message, "cannot write '" + path + "': " + bad.message);
    }
    H5Series series;
    ASSERT_EQ(series.open(dir.file("c.h5")), std::nullopt);
    const auto e = series.append(s.view());
    ASSERT_TRUE(e) << bad.message;
    EXPECT_EQ(e->message, "cannot write '" + dir.file("c.h5") + "': " + bad.message);
  }
  EXPECT_EQ(listing(dir.path()), (std::vector<std::string>{"c.h5", "c.xdmf"}));
}

TEST(Atomic, Hdf5SeriesErrors) {
  TempDir dir;
  H5Series series;
  const auto not_open = series.append(make_snapshot(2, 2).view());
  ASSERT_TRUE(not_open);
  EXPECT_EQ(not_open->message, "cannot append to an HDF5 series that is not open");
  const std::string path = dir.file("nodir/c.h5");
  const auto e = series.open(path);
  ASSERT_TRUE(e);
  EXPECT_EQ(e->message, "cannot write '" + path + "': No such file or directory");
  EXPECT_FALSE(series.is_open());
  write_text(dir.file("text.h5"), "not hdf5");
  const auto keep = series.open(dir.file("text.h5"), true);
  ASSERT_TRUE(keep);
  EXPECT_EQ(keep->message,
            "cannot open '" + dir.file("text.h5") + "' for appending: not a writable HDF5 file");
  EXPECT_EQ(listing(dir.path()), std::vector<std::string>{"text.h5"});
}

TEST(Atomic, XdmfIsRewrittenAfterEveryAppend) {
  TempDir dir;
  H5Series series;
  ASSERT_EQ(series.open(dir.file("c.h5")), std::nullopt);
  EXPECT_EQ(read_text(dir.file("c.xdmf")).find("<Grid Name=\"step_"), std::string::npos);
  for (int k = 0; k < 3; ++k) {
    Snapshot s = make_snapshot(2, 2);
    s.output_index = k;
    ASSERT_EQ(series.append(s.view()), std::nullopt);
    const std::string xml = read_text(dir.file("c.xdmf"));
    EXPECT_NE(xml.find(fmt::format("<Grid Name=\"{}\"", step_name(k))), std::string::npos);
    EXPECT_EQ(xml.find(fmt::format("<Grid Name=\"{}\"", step_name(k + 1))), std::string::npos);
  }
  EXPECT_EQ(listing(dir.path()), (std::vector<std::string>{"c.h5", "c.xdmf"}));
}

TEST(Directories, CreatesNestedAndReportsBlockers) {
  TempDir dir;
  EXPECT_EQ(ensure_directory(dir.file("a/b/c")), std::nullopt);
  EXPECT_TRUE(std::filesystem::is_directory(dir.file("a/b/c")));
  EXPECT_EQ(ensure_directory(dir.file("a/b/c")), std::nullopt);  // exists already
  EXPECT_EQ(ensure_directory(dir.file("a/b/c/")), std::nullopt);
  write_text(dir.file("file"), "x");
  const auto blocked = ensure_directory(dir.file("file/sub"));
  ASSERT_TRUE(blocked);
  EXPECT_EQ(blocked->message,
            "cannot create output directory '" + dir.file("file/sub") + "': Not a directory");
  const auto is_file = ensure_directory(dir.file("file"));
  ASSERT_TRUE(is_file);
  EXPECT_EQ(is_file->message,
            "cannot create output directory '" + dir.file("file") + "': Not a directory");
  if (::geteuid() != 0) {  // permissions do not stop root
    std::filesystem::permissions(
        dir.file("a"), std::filesystem::perms::owner_read | std::filesystem::perms::owner_exec);
    const auto denied = ensure_directory(dir.file("a/new"));
    ASSERT_TRUE(denied);
    EXPECT_EQ(denied->message,
              "cannot create output directory '" + dir.file("a/new") + "': Permission denied");
    std::filesystem::permissions(dir.file("a"), std::filesystem::perms::owner_all);
  }
}

// A killed run can leave NAME.tmp.PID behind; the next run removes it unless PID still runs.
TEST(Atomic, StaleTemporariesOfDeadProcessesAreRemoved) {
  TempDir dir;
  const pid_t child = ::fork();
  if (child == 0) ::_exit(0);
  ASSERT_GT(child, 0);
  ASSERT_EQ(::waitpid(child, nullptr, 0), child);  // now a pid no process has
  const std::string dead = fmt::format("step_000003.vtk.tmp.{}", child);
  const std::string live = fmt::format("step_000004.vtk.tmp.{}", ::getppid());
  for (const std::string& name : {dead, live, std::string("notes.tmp.x"), std::string("a.vtk")})
    std::ofstream(dir.file(name)) << "partial";
  EXPECT_EQ(remove_stale_temporaries(dir.path()), 1);
  const auto names = listing(dir.path());
  EXPECT_EQ(std::count(names.begin(), names.end(), dead), 0);
  EXPECT_EQ(std::count(names.begin(), names.end(), live), 1);
  EXPECT_EQ(names.size(), 3u);
  EXPECT_EQ(remove_stale_temporaries(dir.file("missing")), 0);
}

}  // namespace
}  // namespace nrt::io::test
