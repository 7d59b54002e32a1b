// Our files as other tools see them: VTK's own reader (python3-vtk9), h5py, and the .pvd/.xdmf as
// XML (pugixml) pointing at files and datasets that exist.
#include <hdf5.h>
#include <pugixml.hpp>

#include <fmt/format.h>

#include "io_test_util.hpp"

namespace nrt::io::test {
namespace {

/// A Python list literal of exact doubles (shortest round-trip form, read back exactly).
std::string py_list(const std::vector<double>& v) {
  std::string out = "[";
  for (double x : v) out += fmt::format("float('{}'),", x);
  return out + "]";
}

/// The values of a field as VTK holds them: padded to 3 or 9 components.
std::vector<double> padded(const Array& a, int dim, std::size_t n) {
  std::vector<double> out;
  for (std::size_t k = 0; k < n; ++k) {
    for (int row = 0; row < (a.components == 9 ? 3 : 1); ++row) {
      const int width = a.components == 9 ? 3 : a.components;
      for (int c = 0; c < width; ++c) {
        const bool inside =
            a.components == 1 || (a.components == 3 ? c < dim : row < dim && c < dim);
        const std::size_t at = a.components == 9 ? static_cast<std::size_t>(row * dim + c)
                                                 : static_cast<std::size_t>(c);
        out.push_back(inside ? a.data[k * static_cast<std::size_t>(a.dim_components) + at] : 0.0);
      }
    }
  }
  return out;
}

std::vector<double> padded_points(const Snapshot& s) {
  std::vector<double> out;
  for (std::size_t k = 0; k < s.n; ++k)
    for (int c = 0; c < 3; ++c)
      out.push_back(
          c < s.dim ? s.r[k * static_cast<std::size_t>(s.dim) + static_cast<std::size_t>(c)] : 0.0);
  return out;
}

/// Python that reads `path` with vtkPolyDataReader and checks it against `s` (needs check_prelude).
std::string vtk_check(const std::string& path, const Snapshot& s) {
  std::string py = fmt::format(R"(
r = vtk.vtkPolyDataReader(); r.SetFileName('{0}'); r.Update(); d = r.GetOutput(); f = '{0}'
check(f, 'is polydata', r.IsFilePolyData(), 1)
check(f, 'points', d.GetNumberOfPoints(), {1})
check(f, 'verts', d.GetNumberOfVerts(), {1})
check(f, 'messages', out.GetOutput(), '')
pts = d.GetPoints()
check(f, 'coordinates', [pts.GetPoint(k)[c] for k in range(d.GetNumberOfPoints()) for c in range(3)] if pts else [], {2})
pd, fd = d.GetPointData(), d.GetFieldData()
check(f, 'point arrays', pd.GetNumberOfArrays(), {3})
array(f, pd, 'id', 1, [float(x) for x in {4}])
array(f, pd, 'gid', 1, [float(x) for x in {5}])
array(f, fd, 'time', 1, [float('{6}')])
array(f, fd, 'step', 1, [{7}.0])
)",
                               path, s.n, py_list(padded_points(s)), 2 + s.fields.size(),
                               fmt::format("[{}]", fmt::join(s.id, ",")),
                               fmt::format("[{}]", fmt::join(s.gid, ",")), s.time, s.step);
  for (const Array& a : s.fields)
    py += fmt::format("array(f, pd, '{}', {}, {})\n", a.name, a.components,
                      py_list(padded(a, s.dim, s.n)));
  for (const Global& g : s.globals)
    py += fmt::format("array(f, fd, '{}', {}, {})\n", g.name, g.components,
                      py_list({g.value.begin(), g.value.begin() + g.components}));
  return py;
}

constexpr const char* check_prelude = R"(import sys, vtk
out = vtk.vtkStringOutputWindow(); vtk.vtkOutputWindow.SetInstance(out)
bad = []
def check(f, what, got, want):
    if got != want: bad.append('%s: %s: got %r, want %r' % (f, what, got, want))
def values(a): return [a.GetComponent(t, c) for t in range(a.GetNumberOfTuples()) for c in range(a.GetNumberOfComponents())]
def array(f, data, name, comps, want):
    a = data.GetArray(name)
    if a is None: bad.append(f + ': missing ' + name); return
    check(f, name + ' components', a.GetNumberOfComponents(), comps)
    check(f, name + ' values', values(a), want)
)";

TEST(VtkReader, AcceptsAsciiAndBinaryIn1d2d3dWithExactValues) {
  if (!python_has("vtk")) GTEST_SKIP() << "/usr/bin/python3 has no vtk module";
  TempDir dir;
  std::string py = check_prelude;
  for (int dim = 1; dim <= 3; ++dim) {
    for (bool binary : {false, true}) {
      const Snapshot s = make_snapshot(dim, 30, static_cast<std::uint64_t>(dim + 10 * binary));
      const std::string path = dir.file(fmt::format("step_{}d_{}.vtk", dim, binary));
      ASSERT_EQ(write_vtk(path, s.view(), binary), std::nullopt);
      py += vtk_check(path, s);
    }
  }
  write_text(dir.file("check.py"), py + "print('\\n'.join(bad)); sys.exit(1 if bad else 0)\n");
  std::string out;
  EXPECT_EQ(run_python(dir.file("check.py"), out), 0) << out;
}

TEST(VtkForeign, ReadsFilesWrittenByVtkItself) {
  if (!python_has("vtk")) GTEST_SKIP() << "/usr/bin/python3 has no vtk module";
  TempDir dir;
  write_text(dir.file("make.py"), fmt::format(R"(import vtk
p = vtk.vtkPoints(); p.SetDataTypeToFloat()
for k in range(3): p.InsertNextPoint(k, 2.5 * k, -k)
v = vtk.vtkCellArray()
for k in range(3): v.InsertNextCell(1); v.InsertCellPoint(k)
d = vtk.vtkPolyData(); d.SetPoints(p); d.SetVerts(v)
rho = vtk.vtkDoubleArray(); rho.SetName('rho')
for k in range(3): rho.InsertNextValue(0.1 * k)
d.GetPointData().SetScalars(rho)
t = vtk.vtkDoubleArray(); t.SetName('time'); t.InsertNextValue(1.5); d.GetFieldData().AddArray(t)
for mode in ['ASCII', 'Binary']:
    w = vtk.vtkPolyDataWriter(); w.SetFileName('{}/vtk_' + mode + '.vtk')
    getattr(w, 'SetFileTypeTo' + mode)(); w.SetInputData(d); w.Write()
)",
                                              dir.path()));
  std::string out;
  ASSERT_EQ(run_python(dir.file("make.py"), out), 0) << out;
  for (const char* mode : {"ASCII", "Binary"}) {
    const std::string path = dir.file(std::string("vtk_") + mode + ".vtk");
    EXPECT_EQ(read_text(path).rfind("# vtk DataFile Version 5.1\n", 0), 0u);  // VTK 9's format
    auto result = read_snapshot(path);
    ASSERT_EQ(error_of(result), "") << mode;
    const Snapshot& s = std::get<Snapshot>(result);
    EXPECT_EQ(s.n, 3u);
    EXPECT_EQ(s.dim, 3);
    EXPECT_EQ(s.time, 1.5);
    EXPECT_EQ(s.r, (std::vector<double>{0, 0, 0, 1, 2.5, -1, 2, 5, -2}));
    EXPECT_EQ(s.id, (std::vector<std::int64_t>{0, 1, 2}));
    ASSERT_NE(s.find_field("rho"), nullptr);
    EXPECT_EQ(s.find_field("rho")->data, (std::vector<double>{0.0, 0.1, 0.2}));
  }
}

TEST(Hdf5External, H5pyReadsCountsNamesAndValues) {
  if (!python_has("h5py")) GTEST_SKIP() << "/usr/bin/python3 has no h5py module";
  TempDir dir;
  const Snapshot s = make_snapshot(2, 10, 5);
  H5Series series;
  ASSERT_EQ(series.open(dir.file("case.h5")), std::nullopt);
  ASSERT_EQ(series.append(s.view()), std::nullopt);
  std::string py =
      fmt::format(R"(import sys, h5py
f = h5py.File('{}', 'r'); g = f['step_000042']; bad = []
def check(what, got, want):
    if got != want: bad.append('%s: got %r, want %r' % (what, got, want))
check('r', [float(x) for x in g['r'][:].flatten()], {})
check('id', [int(x) for x in g['id'][:]], [{}])
check('gid dtype', str(g['gid'].dtype), 'int32')
check('sigma shape', g['sigma'].shape, ({}, 9))
check('time', float(g.attrs['time'][0]), float('{}'))
check('step', int(g.attrs['step'][0]), {})
check('g', [float(x) for x in g.attrs['g']], {})
check('vertices', [int(x) for x in f['vertices_{}'][:]], list(range({})))
print('\n'.join(bad)); sys.exit(1 if bad else 0)
)",
                  dir.file("case.h5"), py_list(padded_points(s)), fmt::join(s.id, ","), s.n, s.time,
                  s.step, py_list({s.globals[1].value[0], s.globals[1].value[1]}), s.n, s.n);
  write_text(dir.file("check.py"), py);
  std::string out;
  EXPECT_EQ(run_python(dir.file("check.py"), out), 0) << out;
}

/// "case.h5:/step_000001/r" exists in the file with the given dimensions.
void expect_dataset(const std::string& dir, const std::string& ref, const std::string& dims) {
  const auto colon = ref.find(':');
  ASSERT_NE(colon, std::string::npos) << ref;
  const std::string file = dir + "/" + ref.substr(0, colon), object = ref.substr(colon + 1);
  const hid_t f = H5Fopen(file.c_str(), H5F_ACC_RDONLY, H5P_DEFAULT);
  ASSERT_GE(f, 0) << file;
  const hid_t d = H5Dopen2(f, object.c_str(), H5P_DEFAULT);
  EXPECT_GE(d, 0) << ref;
  if (d >= 0) {
    const hid_t space = H5Dget_space(d);
    hsize_t shape[4] = {0, 0, 0, 0};
    const int rank = H5Sget_simple_extent_dims(space, shape, nullptr);
    EXPECT_EQ(rank == 1 ? fmt::format("{}", shape[0]) : fmt::format("{} {}", shape[0], shape[1]),
              dims)
        << ref;
    H5Sclose(space);
    H5Dclose(d);
  }
  H5Fclose(f);
}

TEST(Xdmf, WellFormedTemporalCollectionOfExistingDatasets) {
  TempDir dir;
  H5Series series;
  ASSERT_EQ(series.open(dir.file("case.h5")), std::nullopt);
  const double times[] = {0.0, 0.25, 0.5};
  for (int k = 0; k < 3; ++k) {
    Snapshot s = make_snapshot(k + 1, 4 + static_cast<std::size_t>(k));
    s.output_index = k;
    s.time = times[k];
    ASSERT_EQ(series.append(s.view()), std::nullopt);
  }
  pugi::xml_document doc;
  ASSERT_TRUE(doc.load_file(dir.file("case.xdmf").c_str()));
  const auto collection = doc.select_node("/Xdmf/Domain/Grid[@CollectionType='Temporal']").node();
  ASSERT_TRUE(collection);
  EXPECT_STREQ(doc.child("Xdmf").attribute("Version").value(), "3.0");
  int k = 0;
  for (const auto grid : collection.children("Grid")) {
    EXPECT_EQ(grid.child("Time").attribute("Value").as_double(), times[k]);
    EXPECT_EQ(grid.child("Topology").attribute("NumberOfElements").as_int(), 4 + k);
    int items = 0;
    for (const auto& item : grid.select_nodes(".//DataItem[@Format='HDF']")) {
      ++items;
      expect_dataset(dir.path(), item.node().text().get(),
                     item.node().attribute("Dimensions").value());
    }
    EXPECT_EQ(items, 1 + 1 + 2 + 3);  // topology, geometry, id/gid, 3 fields
    ++k;
  }
  EXPECT_EQ(k, 3);
}

TEST(Pvd, WellFormedCollectionOfExistingFiles) {
  TempDir dir;
  std::vector<std::pair<double, std::string>> entries;
  for (int k = 0; k < 3; ++k) {
    Snapshot s = make_snapshot(2, 3);
    entries.emplace_back(0.1 * k, step_name(k, ".vtk"));
    ASSERT_EQ(write_vtk(dir.file(entries.back().second), s.view(), k % 2 == 1), std::nullopt);
    ASSERT_EQ(write_pvd(dir.file("case.pvd"), entries), std::nullopt);
  }
  pugi::xml_document doc;
  ASSERT_TRUE(doc.load_file(dir.file("case.pvd").c_str()));
  EXPECT_STREQ(doc.child("VTKFile").attribute("type").value(), "Collection");
  int k = 0;
  for (const auto set : doc.child("VTKFile").child("Collection").children("DataSet")) {
    EXPECT_EQ(set.attribute("timestep").as_double(), 0.1 * k);
    EXPECT_TRUE(std::filesystem::is_regular_file(dir.file(set.attribute("file").value())));
    ++k;
  }
  EXPECT_EQ(k, 3);
}

}  // namespace
}  // namespace nrt::io::test
