// Write -> read is exact to the bit for VTK ASCII, VTK binary and HDF5, in 1, 2 and 3 dimensions.
#include <hdf5.h>

#include "io_test_util.hpp"

namespace nrt::io::test {
namespace {

enum class Format { ascii, binary, hdf5 };

struct Case {
  int dim;
  Format format;
};

std::string name_of(const testing::TestParamInfo<Case>& info) {
  const char* f[] = {"ascii", "binary", "hdf5"};
  return f[static_cast<int>(info.param.format)] + std::to_string(info.param.dim) + "d";
}

class RoundTrip : public testing::TestWithParam<Case> {
 protected:
  /// Writes `s` in the parameter's format and reads it back.
  Snapshot write_and_read(const Snapshot& s) {
    std::string path;
    if (GetParam().format == Format::hdf5) {
      path = dir_.file("case.h5");
      H5Series series;
      EXPECT_EQ(series.open(path), std::nullopt);
      const auto e = series.append(s.view());
      EXPECT_FALSE(e) << e->message;
    } else {
      path = dir_.file("step.vtk");
      const auto e = write_vtk(path, s.view(), GetParam().format == Format::binary);
      EXPECT_FALSE(e) << e->message;
    }
    auto result = read_snapshot(path);
    EXPECT_EQ(error_of(result), "");
    return std::holds_alternative<Snapshot>(result) ? std::get<Snapshot>(result) : Snapshot{};
  }
  TempDir dir_;
};

TEST_P(RoundTrip, EveryBitSurvives) {
  const Snapshot s = make_snapshot(GetParam().dim, 200, 7 + GetParam().dim);
  expect_same(s, write_and_read(s));
}

TEST_P(RoundTrip, EmptySnapshotSurvives) {
  Snapshot s = make_snapshot(GetParam().dim, 0);
  const Snapshot back = write_and_read(s);
  EXPECT_EQ(back.n, 0u);
  expect_same(s, back);
}

TEST_P(RoundTrip, NoFieldsNoGlobals) {
  Snapshot s = make_snapshot(GetParam().dim, 5);
  s.fields.clear();
  s.globals.clear();
  s.state.clear();
  s.case_name.clear();
  expect_same(s, write_and_read(s));
}

INSTANTIATE_TEST_SUITE_P(AllFormats, RoundTrip,
                         testing::Values(Case{1, Format::ascii}, Case{2, Format::ascii},
                                         Case{3, Format::ascii}, Case{1, Format::binary},
                                         Case{2, Format::binary}, Case{3, Format::binary},
                                         Case{1, Format::hdf5}, Case{2, Format::hdf5},
                                         Case{3, Format::hdf5}),
                         name_of);

TEST(RoundTripHdf5, PicksTheRequestedOrTheLastStep) {
  TempDir dir;
  const std::string path = dir.file("c.h5");
  H5Series series;
  ASSERT_EQ(series.open(path), std::nullopt);
  for (int k = 0; k < 3; ++k) {
    Snapshot s = make_snapshot(2, 4 + static_cast<std::size_t>(k), static_cast<std::uint64_t>(k));
    s.output_index = k;
    s.time = 0.5 * k;
    ASSERT_EQ(series.append(s.view()), std::nullopt);
  }
  auto last = read_snapshot(path);
  ASSERT_EQ(error_of(last), "");
  EXPECT_EQ(std::get<Snapshot>(last).output_index, 2);
  EXPECT_EQ(std::get<Snapshot>(last).n, 6u);
  auto first = read_snapshot(path + ":step_000000");
  ASSERT_EQ(error_of(first), "");
  EXPECT_EQ(std::get<Snapshot>(first).n, 4u);
  EXPECT_EQ(std::get<Snapshot>(first).time, 0.0);
}

TEST(RoundTripHdf5, RestartReplacesLaterStepsAndKeepsEarlierOnes) {
  TempDir dir;
  const std::string path = dir.file("c.h5");
  {
    H5Series series;
    ASSERT_EQ(series.open(path), std::nullopt);
    for (int k = 0; k < 5; ++k) {
      Snapshot s = make_snapshot(3, 3);
      s.output_index = k;
      ASSERT_EQ(series.append(s.view()), std::nullopt);
    }
  }
  H5Series again;
  ASSERT_EQ(again.open(path, /*keep_existing=*/true), std::nullopt);
  Snapshot s = make_snapshot(3, 8, 99);
  s.output_index = 2;
  ASSERT_EQ(again.append(s.view()), std::nullopt);
  auto last = read_snapshot(path);
  ASSERT_EQ(error_of(last), "");
  expect_same(s, std::get<Snapshot>(last));
  EXPECT_EQ(error_of(read_snapshot(path + ":step_000001")), "");
  EXPECT_EQ(error_of(read_snapshot(path + ":step_000003")),
            path + ": no output step 'step_000003'");
  const std::string xdmf = read_text(dir.file("c.xdmf"));
  std::size_t grids = 0;
  for (auto at = xdmf.find("<Grid Name=\"step_"); at != std::string::npos;
       at = xdmf.find("<Grid Name=\"step_", at + 1))
    ++grids;
  EXPECT_EQ(grids, 3u);
  EXPECT_NE(xdmf.find("NumberOfElements=\"8\""), std::string::npos);
  // A fresh open (no keep_existing) starts a new file.
  H5Series fresh;
  ASSERT_EQ(fresh.open(path), std::nullopt);
  EXPECT_EQ(error_of(read_snapshot(path)), path + ": no complete output step");
}

// The writer records no object times (h5_handle.hpp, untimed), so the same data give the same
// bytes whenever they are written: a group's and a dataset's times read back as 0.
TEST(RoundTripHdf5, ObjectsCarryNoTimestamps) {
  TempDir dir;
  const std::string path = dir.file("c.h5");
  H5Series series;
  ASSERT_EQ(series.open(path), std::nullopt);
  ASSERT_EQ(series.append(make_snapshot(2, 3).view()), std::nullopt);
  const hid_t file = H5Fopen(path.c_str(), H5F_ACC_RDONLY, H5P_DEFAULT);
  ASSERT_GE(file, 0);
  for (const char* object : {"step_000042", "step_000042/r", "step_000042/id"}) {
    SCOPED_TRACE(object);
    H5O_info_t info{};
    ASSERT_GE(H5Oget_info_by_name2(file, object, &info, H5O_INFO_TIME, H5P_DEFAULT), 0);
    EXPECT_EQ(info.ctime, 0);
    EXPECT_EQ(info.mtime, 0);
  }
  H5Fclose(file);
}

TEST(RoundTripHdf5, IncompleteGroupIsIgnoredAndReported) {
  TempDir dir;
  const std::string path = dir.file("c.h5");
  H5Series series;
  ASSERT_EQ(series.open(path), std::nullopt);
  const Snapshot s = make_snapshot(2, 3);
  ASSERT_EQ(series.append(s.view()), std::nullopt);
  {  // what a kill during an append leaves: a group without __complete
    const hid_t file = H5Fopen(path.c_str(), H5F_ACC_RDWR, H5P_DEFAULT);
    ASSERT_GE(file, 0);
    const hid_t group = H5Gcreate2(file, "step_000050", H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT);
    H5Gclose(group);
    H5Fclose(file);
  }
  auto last = read_snapshot(path);
  ASSERT_EQ(error_of(last), "");
  EXPECT_EQ(std::get<Snapshot>(last).output_index, 42);
  EXPECT_EQ(error_of(read_snapshot(path + ":step_000050")),
            path +
                ":step_000050: incomplete output step (the run was interrupted while "
                "writing it)");
  EXPECT_EQ(read_text(dir.file("c.xdmf")).find("step_000050"), std::string::npos);
  // A restarted series that reaches index 50 replaces the incomplete group.
  H5Series again;
  ASSERT_EQ(again.open(path, true), std::nullopt);
  Snapshot later = make_snapshot(2, 4, 3);
  later.output_index = 50;
  ASSERT_EQ(again.append(later.view()), std::nullopt);
  auto replaced = read_snapshot(path + ":step_000050");
  ASSERT_EQ(error_of(replaced), "");
  expect_same(later, std::get<Snapshot>(replaced));
}

TEST(RoundTripVtk, AsciiUsesShortestExactNumbers) {
  TempDir dir;
  Snapshot s = make_snapshot(2, 1);
  s.time = 0.1;
  ASSERT_EQ(write_vtk(dir.file("a.vtk"), s.view(), false), std::nullopt);
  const std::string text = read_text(dir.file("a.vtk"));
  EXPECT_NE(text.find("time 1 1 double\n0.1\n"), std::string::npos);
  EXPECT_EQ(text.rfind("# vtk DataFile Version 4.2\nnauticle case dam_break\nASCII\n", 0), 0u);
}

TEST(Names, StepNamesArePaddedToSixDigits) {
  EXPECT_EQ(step_name(0), "step_000000");
  EXPECT_EQ(step_name(12, ".vtk"), "step_000012.vtk");
  EXPECT_EQ(step_name(1234567), "step_1234567");
}

}  // namespace
}  // namespace nrt::io::test
