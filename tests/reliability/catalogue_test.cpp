// The bad-input catalogue: malformed .ntl cases, XML cases, point files, restart files and
// executable arguments. Every row must give exit code 1, a located message that names the
// mistake (FILE:LINE:COL for source files, FILE:LINE or the byte offset for data files, the
// option for arguments) and leave no output file behind. One test per kind of input, each
// walking its table (the executable is compiled once, from cases/probe.ntl).
#include <gmock/gmock.h>

#include <algorithm>
#include <cstdio>
#include <cstdlib>

#include "rely_util.hpp"

namespace naut::rely {
namespace {

using ::testing::HasSubstr;

struct Row {
  const char* name;
  std::string input;  ///< the file's text, or the arguments joined by '\x1f'
  std::string where;  ///< the location the message must start with or contain
  std::string what;   ///< a phrase of the message
};

std::string base_ntl() {
  return slurp(fs::path(RELY_CASES) / "probe.ntl");
}

/// The base case with `from` replaced by `to` (the test fails if `from` is missing).
std::string edit(const std::string& from, const std::string& to) {
  std::string s = base_ntl();
  const auto at = s.find(from);
  EXPECT_NE(at, std::string::npos) << from;
  if (at != std::string::npos) s.replace(at, from.size(), to);
  return s;
}

std::vector<std::string> names_in(const fs::path& dir) {
  std::vector<std::string> v;
  for (const auto& e : fs::directory_iterator(dir))
    if (e.path().filename().string()[0] != '.') v.push_back(e.path().filename().string());
  std::sort(v.begin(), v.end());
  return v;
}

/// Exit 1, the location and the phrase in stderr, and the directory unchanged but for `input`.
void expect_rejected(const Row& row, const Result& r, const fs::path& dir,
                     const std::vector<std::string>& before) {
  SCOPED_TRACE(row.name);
  if (std::getenv("RELY_SHOW")) {  // the first error line, for docs/reliability.md
    const auto at = r.err.find("error:"), from = r.err.rfind('\n', at);
    const auto line = r.err.substr(from == std::string::npos ? 0 : from + 1);
    std::printf("%-28s %s\n", row.name, line.substr(0, line.find('\n')).c_str());
  }
  EXPECT_EQ(r.code, 1) << r.err;
  EXPECT_THAT(r.err, HasSubstr(row.where));
  EXPECT_THAT(r.err, HasSubstr(row.what));
  EXPECT_THAT(r.err, HasSubstr("error:"));
  EXPECT_EQ(names_in(dir), before) << "a file was left behind";
}

// --------------------------------------------------------------------------------- .ntl

TEST(BadInput, NtlCasesAreRejectedWithALocatedMessage) {
  const fs::path d = workdir("bad_ntl");
  write(d / "pts.xyz", "0.5 0.5\n");
  const std::string pair = "pair count() : scalar within 2 { sum 1 }\n";
  const std::vector<Row> rows = {
      {"cell 0", edit("cell = 1", "cell = 0"), "bad.ntl:6:10:", "cell size must be positive"},
      {"negative cell", edit("cell = 1", "cell = -2"), "bad.ntl:6:10:", "must be positive"},
      {"4 dimensions", edit("dimensions 2", "dimensions 4"),
       "bad.ntl:1:12:", "dimensions must be 1, 2 or 3"},
      {"0 dimensions", edit("dimensions 2", "dimensions 0"),
       "bad.ntl:1:12:", "dimensions must be 1, 2 or 3"},
      {"misspelt keyword", edit("step {", "stepp {"), "bad.ntl:18:1:", "unexpected 'stepp'"},
      {"unknown name", edit("r + v * dt", "r + w * dt"), "bad.ntl:20:11:", "'w'"},
      {"vector into scalar", edit("s = s * k", "s = v"), "bad.ntl:19:", "vector"},
      {"field twice", edit("field s = 1\n", "field s = 1\nfield v = 1\n"), "bad.ntl:17:7:", "'v'"},
      {"unterminated string", edit("file(\"pts.xyz\")", "file(\"pts.xyz)"),
       "bad.ntl:13:20:", "unterminated string"},
      {"run for 0 steps", edit("run for 10 steps", "run for 0 steps"), "bad.ntl:23:", "positive"},
      {"output every 0", edit("output every 0.02", "output every 0"), "bad.ntl:24:", "positive"},
      {"output every -1", edit("output every 0.02", "output every -1"), "bad.ntl:24:", "positive"},
      {"spacing 0", edit("spacing = 1", "spacing = 0"),
       "bad.ntl:12:67:", "spacing must be positive"},
      {"radius beyond the cell", edit("s = s * k", "s = count()") + pair,
       "bad.ntl:25:30:", "larger than the cell size"},
      {"0/0 constant", base_ntl() + "const zq = 0 / 0\n", "bad.ntl:25:", "zq"},
      {"unknown boundary", edit("boundary = cutoff", "boundary = sideways"),
       "bad.ntl:9:", "sideways"},
      {"3 values in 2-D", edit("min = [0, 0]", "min = [0, 0, 0]"), "bad.ntl:7:", "3"},
      {"missing module", base_ntl() + "use nosuchmodule\n",
       "bad.ntl:25:5:", "cannot find module 'nosuchmodule'"},
      {"unknown function", edit("s = s * k", "s = frobnicate(s)"), "bad.ntl:19:", "frobnicate"},
      {"word for a number", edit("cell = 1", "cell = abc"), "bad.ntl:6:10:", "abc"},
      {"number out of range", edit("cell = 1", "cell = 1e999"), "bad.ntl:6:10:", "1e999"},
      {"stray character", edit("s = s * k", "s = s * k $"), "bad.ntl:19:13:", "'$'"},
      {"unclosed step", edit("  r = r + v * dt\n}\n", "  r = r + v * dt\n"), "bad.ntl:", "'}'"},
      {"1 value in 2-D lattice", edit("origin = [x0, 0]", "origin = [x0]"), "bad.ntl:12:", "2"},
      {"keyword as a name", edit("field s = 1", "field step = 1"), "bad.ntl:16:7:", "step"},
      {"control byte", "\x01" + base_ntl(), "bad.ntl:1:1:", "unknown character (byte 0x01)"},
      {"no particle set",
       edit("particles p = lattice(origin = [x0, 0], size = [nx, 2], spacing = 1)\n"
            "particles q = file(\"pts.xyz\") gid = 1\n",
            ""),
       "bad.ntl:", "particle"},
      {"max not above min", edit("max = [L, 4]", "max = [0, 4]"),
       "bad.ntl:8:9:", "the domain's max must be above its min along x"},
      {"file() of nothing", edit("file(\"pts.xyz\")", "file(\"\")"), "bad.ntl:13:", "file"},
  };
  const auto before = names_in(d);
  auto with_input = before;
  with_input.push_back("bad.ntl");
  std::sort(with_input.begin(), with_input.end());
  for (const Row& row : rows) {
    write(d / "bad.ntl", row.input);
    expect_rejected(row, nautc(d, {"bad.ntl", "-o", "bad", "--no-native"}), d, with_input);
  }
  EXPECT_EQ(rows.size(), 29u);
}

// --------------------------------------------------------------------------------- XML

/// A valid minimal 2-D XML case; `workspace` and `equations` go inside the sections.
std::string xml_case(const std::string& domain_extra = "", const std::string& fields = "",
                     const std::string& equations = "", const std::string& grid = "") {
  return "<simulation>\n<case>\n<workspace>\n<constants>\n</constants>\n<variables>\n"
         "</variables>\n<particle_system>\n<domain>\n"
         "<minimum value=\"-1|-1\"/> <maximum value=\"1|1\"/>\n"
         "<cell_size value=\"0.1\"/> <boundary value=\"periodic|periodic\"/>\n" +
         domain_extra + "</domain>\n" +
         (grid.empty() ? "<grid><gid value=\"0\"/><gpos value=\"0|0\"/><gsize value=\"1|1\"/>"
                         "<gip_dist value=\"0.5|0.5\"/></grid>\n"
                       : grid) +
         "</particle_system>\n<fields>\n<s value=\"0\"/>\n" + fields +
         "</fields>\n</workspace>\n<equations>\n<e value=\"s=s+1\"/>\n" + equations +
         "</equations>\n</case>\n<parameter_space>\n<simulated_time value=\"1\"/>\n"
         "<print_interval value=\"0.1\"/>\n<output_format value=\"ASCII\"/>\n"
         "</parameter_space>\n</simulation>\n";
}

std::string xml_edit(const std::string& from, const std::string& to) {
  std::string s = xml_case();
  const auto at = s.find(from);
  EXPECT_NE(at, std::string::npos) << from;
  if (at != std::string::npos) s.replace(at, from.size(), to);
  return s;
}

TEST(BadInput, XmlCasesAreRejectedWithALocatedMessage) {
  const fs::path d = workdir("bad_xml");
  write(d / "ok.xml", xml_case());
  ASSERT_EQ(nautc(d, {"import", "ok.xml", "-o", "ok.ntl"}).code, 0) << "the base case imports";
  fs::remove(d / "ok.ntl");
  write(d / "words.xyz", "0 0\nabc 1\n");
  const std::string file_grid = "<grid><gid value=\"0\"/><file value=\"FILE\"/></grid>\n";
  auto grid_of = [&](const std::string& f) {
    std::string g = file_grid;
    return g.replace(g.find("FILE"), 4, f);
  };
  const std::vector<Row> rows = {
      {"empty", "", "bad.xml:1:1:", "no document element"},
      {"unclosed", "<simulation>\n<case>\n", "bad.xml:", "malformed XML"},
      {"wrong root", "<case/>\n", "bad.xml:1:", "expected <simulation>"},
      {"mismatched tags", xml_edit("</fields>", "</field>"), "bad.xml:", "mismatch"},
      {"unknown tag", xml_edit("<constants>\n</constants>", "<constant>\n</constant>"),
       "bad.xml:4:", "<constant>"},
      {"unknown name", xml_case("", "", "<e2 value=\"s=nope+1\"/>\n"), "bad.xml:", "nope"},
      {"word for cell size", xml_edit("<cell_size value=\"0.1\"/>", "<cell_size value=\"abc\"/>"),
       "bad.xml:11:", "abc"},
      {"cell size 0", xml_edit("<cell_size value=\"0.1\"/>", "<cell_size value=\"0\"/>"),
       "bad.xml:11:", "cell"},
      {"repeated attribute", xml_edit("<s value=\"0\"/>", "<s value=\"0\" value=\"1\"/>"),
       "bad.xml:", "repeated attribute"},
      {"equation syntax", xml_case("", "", "<e2 value=\"s=(1\"/>\n"), "bad.xml:", "s=(1"},
      {"missing point file", xml_case("", "", "", grid_of("nothere.xyz")),
       "bad.xml:", "cannot read the point file `nothere.xyz`"},
      {"words in a point file", xml_case("", "", "", grid_of("words.xyz")),
       "bad.xml:", "words.xyz`, line 2"},
      {"control byte in a file name", xml_case("", "", "", grid_of("a\x01.xyz")),
       "bad.xml:", "control character"},
      {"NaN constant", xml_edit("<constants>\n", "<constants>\n<c value=\"nan\"/>\n"),
       "bad.xml:", "nan"},
      {"elem index beyond int (fuzz_xml)", xml_case("", "<y value=\"elem(r,1,1e30)\"/>\n"),
       "bad.xml:17:", "the column index of `elem` is out of range"},
      {"unknown attribute", xml_edit("<e value=\"s=s+1\"/>", "<e value=\"s=s+1\" when=\"1\"/>"),
       "bad.xml:", "`when`"},
  };
  const auto before = names_in(d);
  auto with_input = before;
  with_input.push_back("bad.xml");
  std::sort(with_input.begin(), with_input.end());
  for (const Row& row : rows) {
    write(d / "bad.xml", row.input);
    expect_rejected(row, nautc(d, {"import", "bad.xml", "-o", "bad.ntl"}), d, with_input);
  }
  EXPECT_EQ(rows.size(), 16u);
}

// --------------------------------------------------------------------------------- the executable

/// The probe case, compiled once per test process (a cache hit after the first).
class Executable : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = workdir(::testing::UnitTest::GetInstance()->current_test_info()->name());
    exe_ = compile(dir_, "probe", {"pts.xyz"});
    ASSERT_FALSE(exe_.empty());
  }
  /// Runs the probe with `args`; the row passes if it is rejected and nothing was written.
  void expect_row(const Row& row, std::vector<std::string> args) {
    const auto before = names_in(dir_);
    const Result r = run(dir_, exe_, args);
    expect_rejected(row, r, dir_, before);
  }
  fs::path dir_;
  std::string exe_;
};

// A domain (from a param) whose cell list fits the int index but not the memory: under an
// address-space limit of 300 MB, 3e6 x 4 cells of 1 m (1.8e7 with the padding layers, 0.15 GiB)
// are more than half of what the process may use, so the set-up refuses them instead of
// failing in an allocation.
TEST_F(Executable, ACellListLargerThanHalfTheMemoryIsRefused) {
  const auto before = names_in(dir_);
  const Result r =
      run(dir_, "/bin/sh", {"-c", "ulimit -v 300000 && exec " + exe_ + " --quiet --set L=3e6"});
  expect_rejected({"cell list beyond the memory", "", "probe: error:",
                   "the domain's cell list of 1.8e+07 cells (0.2 GiB) does not fit in half of "
                   "the 0.3 GiB of memory available here: use a larger cell"},
                  r, dir_, before);
}

TEST_F(Executable, BadPointFilesAreRejectedWithTheirLine) {
  const std::vector<Row> rows = {
      {"empty", "", "pts.xyz:", "no points"},
      {"only a comment", "# nothing\n\n", "pts.xyz:", "no points"},
      {"a word", "1 2\nabc 3\n", "pts.xyz:2:", "expected a number, found 'abc'"},
      {"one column", "1 2\n3\n", "pts.xyz:2:", "expected 2 or 3 columns, found 1"},
      {"columns change", "1 2\n1 2 3\n", "pts.xyz:2:", "3 columns, but line 1 has 2"},
      {"NaN", "nan 1\n", "pts.xyz:1:", "non-finite coordinate 'nan'"},
      {"Inf", "1 2\n0.5 -inf\n", "pts.xyz:2:", "non-finite coordinate '-inf'"},
      {"overflow", "1e999 1\n", "pts.xyz:1:", "number out of range '1e999'"},
      {"four columns", "1 2 3 4\n", "pts.xyz:1:", "found 4"},
      {"comma separated", "1,2\n", "pts.xyz:1:", "expected 2 or 3 columns, found 1"},
      {"NUL byte", std::string("1 2\0\n", 5), "pts.xyz:1:", "expected a number"},
      {"hexadecimal", "0x10 1\n", "pts.xyz:1:", "'0x10'"},
      {"trailing garbage", "1 2\n3 4x\n", "pts.xyz:2:", "'4x'"},
  };
  for (const Row& row : rows) {
    write(dir_ / "pts.xyz", row.input);
    expect_row(row, {"--quiet", "--out", "o"});
  }
  fs::remove(dir_ / "pts.xyz");
  expect_row({"missing", "", "pts.xyz", "No such file or directory"}, {"--quiet", "--out", "o"});
  fs::create_directory(dir_ / "pts.xyz");
  expect_row({"a directory", "", "pts.xyz", "directory"}, {"--quiet", "--out", "o"});
  EXPECT_EQ(rows.size() + 2, 15u);
}

TEST_F(Executable, BadRestartFilesAreRejectedWithTheirPlace) {
  ASSERT_EQ(run(dir_, exe_, {"--quiet", "--out", "good", "--max-steps", "2"}).code, 0);
  ASSERT_EQ(
      run(dir_, exe_, {"--quiet", "--out", "goodb", "--max-steps", "2", "--format", "vtk-binary"})
          .code,
      0);
  ASSERT_EQ(
      run(dir_, exe_, {"--quiet", "--out", "goodh", "--max-steps", "2", "--format", "hdf5"}).code,
      0);
  const std::string vtk = slurp(dir_ / "good" / "step_000001.vtk");
  const std::string bin = slurp(dir_ / "goodb" / "step_000001.vtk");
  auto replaced = [&](std::string s, const std::string& from, const std::string& to) {
    const auto at = s.find(from);
    EXPECT_NE(at, std::string::npos) << from;
    return at == std::string::npos ? s : s.replace(at, from.size(), to);
  };
  std::string nan_time = vtk;  // the value on the line after the `time` array header
  {
    const auto at = nan_time.find("time 1 1 double\n") + 16;
    nan_time.replace(at, nan_time.find('\n', at) - at, "nan");
  }
  // A 3-D snapshot for the 2-D case, written by the runtime itself.
  {
    std::vector<double> r{0.5, 0.5, 0.5};
    std::vector<std::int64_t> id{0};
    std::vector<std::int32_t> gid{0};
    nrt::io::SnapshotView v;
    v.case_name = "probe";
    v.dim = 3;
    v.n = 1;
    v.r = r.data();
    v.id = id.data();
    v.gid = gid.data();
    ASSERT_FALSE(nrt::io::write_vtk((dir_ / "three.vtk").string(), v, false));
  }
  const std::vector<Row> rows = {
      {"not VTK", "root:x:0:0:root:/root:/bin/bash\n", "bad.vtk:1:", "not a legacy VTK file"},
      {"empty", "", "bad.vtk:1:", "not a legacy VTK file"},
      {"truncated ASCII", vtk.substr(0, vtk.size() / 2), "bad.vtk:", ""},
      {"truncated binary", bin.substr(0, bin.size() - 20), "bad.vtk", ""},
      {"NaN time", nan_time, "bad.vtk:7:", "nan"},
      {"word in POINTS", replaced(vtk, "POINTS 6 double\n", "POINTS 6 double\nabc "),
       "bad.vtk:", "abc"},
      {"negative count", replaced(vtk, "POINTS 6 double", "POINTS -6 double"), "bad.vtk:", "-6"},
      {"huge count", replaced(vtk, "POINTS 6 double", "POINTS 99999999999 double"),
       "bad.vtk:", "truncated: 299999999997 values needed"},
      {"3-D for 2-D", slurp(dir_ / "three.vtk"), "bad.vtk", "3-D"},
      {"missing field", replaced(vtk, "s 1 6 double", "t 1 6 double"), "bad.vtk", "'s'"},
  };
  for (const Row& row : rows) {
    write(dir_ / "bad.vtk", row.input);
    expect_row(row, {"--quiet", "--out", "o", "--restart", "bad.vtk"});
  }
  expect_row({"missing", "", "nothere.vtk", "No such file or directory"},
             {"--quiet", "--out", "o", "--restart", "nothere.vtk"});
  expect_row({"a directory", "", "good", "directory"},
             {"--quiet", "--out", "o", "--restart", "good"});
  // A good file, but the domain is set smaller than when it was written: a particle lies outside.
  expect_row({"another domain", "", "error: --restart:",
              "lies outside the domain, [0, 1] in x: the file was written with another domain"},
             {"--quiet", "--out", "o", "--restart", "good/step_000001.vtk", "--set", "L=1"});
  write(dir_ / "text.h5", "not hdf5\n");
  expect_row({"not HDF5", "", "text.h5", "HDF5"},
             {"--quiet", "--out", "o", "--restart", "text.h5"});
  expect_row({"no such group", "", "step_000099", "step_000099"},
             {"--quiet", "--out", "o", "--restart", "goodh/probe.h5:step_000099"});
  // Corrupted .h5 files on which libhdf5 1.10 itself crashes under ASan (found by fuzz_snapshot;
  // the first byte of a fuzz input selects the reader): the restart reads them in a child process
  // first, so the probe says "bad.h5 is not a readable restart file (the HDF5 library crashed
  // ...)" where HDF5 crashes, and gives HDF5's clean error where it does not (this build).
  const fs::path crashes = fs::path(RELY_CASES) / ".." / ".." / "fuzz" / "known_crashes";
  int h5_rows = 0;
  for (const char* name : {"hdf5-H5A__close-segv.bin", "hdf5-H5F_try_close-segv.bin"}) {
    ASSERT_TRUE(fs::is_regular_file(crashes / name)) << crashes / name;
    write(dir_ / "bad.h5", slurp(crashes / name).substr(1));
    expect_row({name, "", "error: --restart: bad.h5", "bad.h5"},
               {"--quiet", "--out", "o", "--restart", "bad.h5"});
    ++h5_rows;
  }
  EXPECT_EQ(rows.size() + 5 + h5_rows, 17u);
}

TEST_F(Executable, BadArgumentsAreRejectedNamingTheOption) {
  write(dir_ / "blocker", "x");
  const std::vector<std::pair<Row, std::vector<std::string>>> rows = {
      {{"unknown flag", "", "", "unknown option '--bogus'"}, {"--bogus"}},
      {{"0 threads", "", "", "--threads expects a positive integer, got '0'"}, {"--threads", "0"}},
      {{"word threads", "", "", "--threads expects a positive integer, got 'abc'"},
       {"--threads", "abc"}},
      {{"unknown format", "", "", "png"}, {"--format", "png"}},
      {{"format without value", "", "", "--format needs a value"}, {"--format"}},
      {{"NaN end time", "", "", "--end-time expects a non-negative number, got 'nan'"},
       {"--end-time", "nan"}},
      {{"negative end time", "", "", "got '-1'"}, {"--end-time", "-1"}},
      {{"negative max steps", "", "", "--max-steps expects a non-negative integer, got '-3'"},
       {"--max-steps", "-3"}},
      {{"fractional max steps", "", "", "got '1.5'"}, {"--max-steps", "1.5"}},
      {{"stray argument", "", "", "unexpected argument 'stray'"}, {"stray"}},
      {{"set without value", "", "", "--set needs a value"}, {"--set"}},
      {{"set without =", "", "", "--set expects NAME=VALUE, got 'k'"}, {"--set", "k"}},
      {{"set without a name", "", "", "is not a parameter name"}, {"--set", "=1"}},
      {{"set to a word", "", "", "--set k: 'abc' is not a number"}, {"--set", "k=abc"}},
      {{"set to NaN", "", "", "--set k: 'nan' is not a number"}, {"--set", "k=nan"}},
      {{"set to overflow", "", "", "'1e400' is not a number"}, {"--set", "k=1e400"}},
      {{"set an unknown param", "", "",
        "--set zz: no param of that name (params: dt0, x0, nx, k, L)"},
       {"--set", "zz=1"}},
      {{"word seed", "", "", "--seed expects a non-negative integer, got 'x'"}, {"--seed", "x"}},
      {{"empty out", "", "", "--out expects a directory, got ''"}, {"--out", ""}},
      {{"out below a file", "", "blocker/sub", "cannot create output directory"},
       {"--out", "blocker/sub"}},
      {{"out in /proc", "", "/proc/naut", "cannot create output directory"},
       {"--out", "/proc/naut"}},
      {{"restart without value", "", "", "--restart needs a value"}, {"--restart"}},
      {{"lattice too large", "", "", "a lattice (gid 0) of 2000000000 particles does not fit"},
       {"--set", "nx=1e9"}},
      {{"negative lattice size", "", "", "has size -1 and spacing 1 in x"}, {"--set", "nx=-1"}},
      {{"domain max below min", "", "", "the domain's max must be above its min along x (-1 <= 0)"},
       {"--set", "L=-1"}},
      {{"domain below one cell", "", "", "the domain is smaller than one cell along x (0.5 < 1)"},
       {"--set", "L=0.5"}},
      {{"domain of too many cells", "", "",
        "the domain has 6e+09 cells, more than the cell list can index (2.1e9)"},
       {"--set", "L=1e9"}},
      {{"particles outside the domain", "", "",
        "particle 1 of the set with gid 0 starts outside the domain: (-2.5, 0.5) is not within "
        "[0, 4] in x"},
       {"--set", "x0=-3"}},
  };
  for (auto [row, args] : rows) {
    row.where = row.where.empty() ? "probe: error:" : row.where;
    args.insert(args.begin(), "--quiet");
    expect_row(row, args);
  }
  EXPECT_EQ(rows.size(), 28u);
}

}  // namespace
}  // namespace naut::rely
