// Malformed inputs: every one gives a located Error with an exact message, never a crash.
#include <fmt/format.h>

#include "io_test_util.hpp"

namespace nrt::io::test {
namespace {

class Malformed : public testing::Test {
 protected:
  /// Writes `text` to `name` in the test's directory and returns the path.
  std::string file(const std::string& name, const std::string& text) {
    write_text(dir_.file(name), text);
    return dir_.file(name);
  }
  std::string points_error(const std::string& text, int dim) {
    return error_of(read_points(file("p.xyz", text), dim));
  }
  std::string vtk_error(const std::string& text) {
    return error_of(read_snapshot(file("s.vtk", text)));
  }
  static std::string head(const char* mode = "ASCII") {
    return fmt::format("# vtk DataFile Version 4.2\nnauticle case c\n{}\nDATASET POLYDATA\n", mode);
  }
  std::string p() const { return dir_.file("p.xyz"); }
  std::string s() const { return dir_.file("s.vtk"); }
  TempDir dir_;
};

// ---- read_points ------------------------------------------------------------------------------

TEST_F(Malformed, PointsGoodFileWithCommentsBlankLinesAndCrlf) {
  auto result = read_points(file("p.xyz", "# x y\n\n1 2   # first\r\n+3.5\t-4e1\n\n"), 2);
  ASSERT_EQ(error_of(result), "");
  EXPECT_EQ(std::get<Points>(result).n, 2u);
  EXPECT_EQ(std::get<Points>(result).xyz, (std::vector<double>{1, 2, 3.5, -40}));
  auto xyz = read_points(file("q.xyz", "1 2 9\n3 4 9"), 2);  // 3 columns in 2-D: z dropped
  ASSERT_EQ(error_of(xyz), "");
  EXPECT_EQ(std::get<Points>(xyz).xyz, (std::vector<double>{1, 2, 3, 4}));
  auto line = read_points(file("l.xyz", "0.5\n-2\n"), 1);
  ASSERT_EQ(error_of(line), "");
  EXPECT_EQ(std::get<Points>(line).xyz, (std::vector<double>{0.5, -2}));
}

TEST_F(Malformed, PointsMissingFile) {
  EXPECT_EQ(error_of(read_points(dir_.file("none.xyz"), 3)),
            "cannot open '" + dir_.file("none.xyz") + "': No such file or directory");
}

TEST_F(Malformed, PointsDirectory) {
  EXPECT_EQ(error_of(read_points(dir_.path(), 3)),
            "cannot read '" + dir_.path() + "': Is a directory");
}

TEST_F(Malformed, PointsNonNumeric) {
  EXPECT_EQ(points_error("1 2 3\n4 5 6\n7 abc 9\n", 3), p() + ":3: expected a number, found 'abc'");
}

TEST_F(Malformed, PointsTooManyColumns) {
  EXPECT_EQ(points_error("1 2\n1 2 3 4\n", 2), p() + ":2: expected 2 or 3 columns, found 4");
}

TEST_F(Malformed, PointsTooFewColumnsIn3d) {
  EXPECT_EQ(points_error("# header\n1 2\n", 3), p() + ":2: expected 3 columns, found 2");
}

TEST_F(Malformed, PointsNan) {
  EXPECT_EQ(points_error("1 2\nnan 2\n", 2), p() + ":2: non-finite coordinate 'nan'");
}

TEST_F(Malformed, PointsInfinity) {
  EXPECT_EQ(points_error("-inf 1 0\n", 1), p() + ":1: non-finite coordinate '-inf'");
}

TEST_F(Malformed, PointsHugeNumber) {
  EXPECT_EQ(points_error("1e999 0\n", 2), p() + ":1: number out of range '1e999'");
}

TEST_F(Malformed, PointsInconsistentColumns) {
  EXPECT_EQ(points_error("1 2 0\n3 4 0\n\n5 6\n", 2), p() + ":4: 2 columns, but line 1 has 3");
}

TEST_F(Malformed, PointsNoPoints) {
  EXPECT_EQ(points_error("# nothing\n\n", 2), p() + ": no points");
}

TEST_F(Malformed, PointsTwoDots) {
  EXPECT_EQ(points_error("1.0.0 2\n", 2), p() + ":1: expected a number, found '1.0.0'");
}

TEST_F(Malformed, PointsBinaryGarbage) {
  EXPECT_EQ(points_error(std::string("\x89PNG\r\n\x1a\n\0\0\0\rIHDR", 16), 2),
            p() + ":1: expected 2 or 3 columns, found 1");
  EXPECT_EQ(points_error(std::string("1 \x01\x02\n", 5), 2),
            p() + ":1: expected a number, found '" + std::string(2, '?') + "'");
}

// ---- read_snapshot: files and headers -----------------------------------------------------------

TEST_F(Malformed, SnapshotMissingFile) {
  EXPECT_EQ(error_of(read_snapshot(dir_.file("none.vtk"))),
            "cannot open '" + dir_.file("none.vtk") + "': No such file or directory");
  EXPECT_EQ(error_of(read_snapshot(dir_.file("none.h5"))),
            "cannot open '" + dir_.file("none.h5") + "': No such file or directory");
}

TEST_F(Malformed, SnapshotDirectory) {
  EXPECT_EQ(error_of(read_snapshot(dir_.path())),
            "cannot read '" + dir_.path() + "': Is a directory");
}

TEST_F(Malformed, SnapshotEmptyFile) {
  EXPECT_EQ(vtk_error(""),
            s() + ":1: not a legacy VTK file (expected '# vtk DataFile Version', found '')");
}

TEST_F(Malformed, SnapshotBinaryGarbage) {
  EXPECT_EQ(vtk_error(std::string("\x7f"
                                  "ELF\x02\x01\x01\0\0",
                                  9)),
            s() + ":1: not a legacy VTK file (expected '# vtk DataFile Version', found '?ELF" +
                std::string(5, '?') + "')");
}

TEST_F(Malformed, SnapshotBadMode) {
  EXPECT_EQ(vtk_error("# vtk DataFile Version 3.0\ntitle\nTEXT\n"),
            s() + ":3: expected ASCII or BINARY, found 'TEXT'");
}

TEST_F(Malformed, SnapshotNotPolydata) {
  EXPECT_EQ(vtk_error("# vtk DataFile Version 3.0\ntitle\nASCII\nDATASET UNSTRUCTURED_GRID\n"),
            s() + ":4: expected 'DATASET POLYDATA', found 'DATASET UNSTRUCTURED_GRID'");
}

TEST_F(Malformed, SnapshotNoPoints) {
  EXPECT_EQ(vtk_error(head() + "FIELD FieldData 1\ntime 1 1 double\n0\n"),
            s() + ": no POINTS section");
}

TEST_F(Malformed, SnapshotUnknownSection) {
  EXPECT_EQ(vtk_error(head() + "POINTS 1 double\n0 0 0\nBANANAS 3\n"),
            s() + ":7: unexpected 'BANANAS'");
}

// ---- read_snapshot: data ----------------------------------------------------------------------

TEST_F(Malformed, SnapshotNonNumericPoint) {
  EXPECT_EQ(vtk_error(head() + "POINTS 2 double\n0 0 0\n1 abc 1\n"),
            s() + ":7: expected a number in array 'POINTS', found 'abc'");
}

TEST_F(Malformed, SnapshotTruncatedAscii) {
  EXPECT_EQ(vtk_error(head() + "POINTS 2 double\n0 0 0\n1 1\n"),
            s() + ":8: unexpected end of file in array 'POINTS' (5 of 6 values)");
}

TEST_F(Malformed, SnapshotHugeCount) {
  EXPECT_EQ(vtk_error(head() + "POINTS 99999999999 double\n0 0 0\n"),
            s() + ":5: array 'POINTS' is truncated: 299999999997 values needed, 7 bytes left");
  EXPECT_EQ(vtk_error(head() + "POINTS 99999999999999999999 double\n"),
            s() + ":5: expected the number of points, found '99999999999999999999'");
}

TEST_F(Malformed, SnapshotPointDataCountMismatch) {
  EXPECT_EQ(vtk_error(head() + "POINTS 2 double\n0 0 0\n1 1 1\nPOINT_DATA 3\n"),
            s() + ":8: POINT_DATA 3 does not match 2 points");
}

TEST_F(Malformed, SnapshotFieldTupleMismatch) {
  EXPECT_EQ(vtk_error(head() + "POINTS 2 double\n0 0 0\n1 1 1\nPOINT_DATA 2\nFIELD FieldData 1\n"
                               "p 1 3 double\n1 2 3\n"),
            s() + ":10: array 'p' has 3 tuples, expected 2");
}

TEST_F(Malformed, SnapshotNanInField) {
  EXPECT_EQ(vtk_error(head() + "POINTS 2 double\n0 0 0\n1 1 1\nPOINT_DATA 2\nFIELD FieldData 1\n"
                               "p 1 2 double\n1\nnan\n"),
            s() + ":12: non-finite value in array 'p': 'nan'");
}

TEST_F(Malformed, SnapshotHugeNumberInField) {
  EXPECT_EQ(vtk_error(head() + "POINTS 1 double\n0 0 0\nPOINT_DATA 1\nFIELD FieldData 1\n"
                               "p 1 1 double\n1e400\n"),
            s() + ":10: number out of range in array 'p': '1e400'");
}

TEST_F(Malformed, SnapshotUnknownType) {
  EXPECT_EQ(vtk_error(head() + "POINTS 1 quaternion\n0 0 0\n"),
            s() + ":5: unknown data type 'quaternion' for array 'POINTS'");
}

TEST_F(Malformed, SnapshotNonIntegerId) {
  EXPECT_EQ(vtk_error(head() + "POINTS 1 double\n0 0 0\nPOINT_DATA 1\nFIELD FieldData 1\n"
                               "id 1 1 vtktypeint64\n1.5\n"),
            s() + ":10: expected an integer in array 'id', found '1.5'");
}

TEST_F(Malformed, SnapshotGidOutOfRange) {
  EXPECT_EQ(vtk_error(head() + "POINTS 1 double\n0 0 0\nPOINT_DATA 1\nFIELD FieldData 1\n"
                               "gid 1 1 vtktypeint64\n3000000000\n"),
            s() + ": gid 3000000000 of point 0 is out of range");
}

TEST_F(Malformed, SnapshotTwoComponentArray) {
  EXPECT_EQ(vtk_error(head() + "POINTS 1 double\n0 0 0\nPOINT_DATA 1\nFIELD FieldData 1\n"
                               "q 2 1 double\n1 2\n"),
            s() + ": point array 'q' has 2 components (expected 1, 3 or 9)");
}

TEST_F(Malformed, SnapshotBadDim) {
  EXPECT_EQ(vtk_error(head() + "FIELD FieldData 1\n__dim 1 1 int\n7\nPOINTS 1 double\n0 0 0\n"),
            s() + ": dimension 7 in '__dim'");
}

TEST_F(Malformed, SnapshotTruncatedBinary) {
  const std::string text = head("BINARY") + "POINTS 2 double\n" + std::string(20, '\0');
  EXPECT_EQ(vtk_error(text), s() + ":6: array 'POINTS' is truncated: 48 bytes needed, 20 left");
}

TEST_F(Malformed, SnapshotNanInBinary) {
  std::string text = head("BINARY") + "POINTS 1 double\n";
  const std::size_t at = text.size() + 8;
  text += std::string(8, '\0') + "\x7f\xf8" + std::string(6, '\0') + std::string(8, '\0');
  EXPECT_EQ(vtk_error(text),
            fmt::format("{}: byte {}: non-finite value in array 'POINTS'", s(), at));
}

TEST_F(Malformed, SnapshotTruncatedWrittenFilesNeverCrash) {
  const Snapshot snap = make_snapshot(3, 4);
  for (bool binary : {false, true}) {
    ASSERT_EQ(write_vtk(dir_.file("w.vtk"), snap.view(), binary), std::nullopt);
    const std::string whole = read_text(dir_.file("w.vtk"));
    int errors = 0;
    for (std::size_t cut = 0; cut < whole.size(); cut += 3) {
      auto result = read_snapshot(file("cut.vtk", whole.substr(0, cut)));
      if (const Error* e = std::get_if<Error>(&result)) {
        ++errors;
        EXPECT_TRUE(e->message.starts_with(dir_.file("cut.vtk"))) << e->message;
      }
    }
    EXPECT_GT(errors, static_cast<int>(whole.size() / 3) * 9 / 10) << "binary=" << binary;
  }
}

TEST_F(Malformed, SnapshotFlippedBytesNeverCrash) {
  const Snapshot snap = make_snapshot(2, 4);
  ASSERT_EQ(write_vtk(dir_.file("w.vtk"), snap.view(), true), std::nullopt);
  const std::string whole = read_text(dir_.file("w.vtk"));
  std::mt19937_64 rng(11);
  for (int k = 0; k < 300; ++k) {
    std::string bad = whole;
    for (int flips = 0; flips < 3; ++flips) bad[rng() % bad.size()] = static_cast<char>(rng());
    auto result = read_snapshot(file("flip.vtk", bad));
    if (const Error* e = std::get_if<Error>(&result))
      EXPECT_TRUE(e->message.starts_with(dir_.file("flip.vtk"))) << e->message;
    else
      EXPECT_LE(std::get<Snapshot>(result).n, 4u);
  }
}

// ---- read_snapshot: HDF5 ------------------------------------------------------------------------

TEST_F(Malformed, Hdf5NotAnHdf5File) {
  const std::string path = file("x.h5", "hello\n");
  EXPECT_EQ(error_of(read_snapshot(path)), path + ": not an HDF5 file");
}

TEST_F(Malformed, Hdf5MissingStep) {
  H5Series series;
  ASSERT_EQ(series.open(dir_.file("c.h5")), std::nullopt);
  ASSERT_EQ(series.append(make_snapshot(2, 2).view()), std::nullopt);
  EXPECT_EQ(error_of(read_snapshot(dir_.file("c.h5") + ":step_000009")),
            dir_.file("c.h5") + ": no output step 'step_000009'");
}

TEST_F(Malformed, Hdf5TruncatedFile) {
  H5Series series;
  ASSERT_EQ(series.open(dir_.file("c.h5")), std::nullopt);
  ASSERT_EQ(series.append(make_snapshot(3, 50).view()), std::nullopt);
  const std::string whole = read_text(dir_.file("c.h5"));
  for (std::size_t cut : {std::size_t{0}, std::size_t{100}, whole.size() / 2, whole.size() - 8}) {
    const std::string path = file("cut.h5", whole.substr(0, cut));
    const std::string message = error_of(read_snapshot(path));
    EXPECT_TRUE(message.starts_with(path + ": ") || message.starts_with(path + ":step_000042: "))
        << cut << ": " << message;
  }
}

}  // namespace
}  // namespace nrt::io::test
