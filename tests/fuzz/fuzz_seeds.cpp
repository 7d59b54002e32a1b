// Writes the seed corpora of the fuzz targets into OUT/{ntl,xml,points,snapshot}, generated from
// the source tree at run time: every .ntl and .xml of examples/, lib/ and tests/ (and the paper's
// XML cases in shared/reference when present), every .xyz with a dimension byte in front, and
// snapshots written by the runtime's own writers (VTK ASCII, VTK binary and HDF5 in 1, 2, 3-D).
// Usage: fuzz_seeds OUT
#include <cstdint>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <sstream>
#include <string>
#include <vector>

#include "nrt/io.hpp"

namespace fs = std::filesystem;

namespace {

std::string slurp(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

void put(const fs::path& dir, const std::string& name, const std::string& bytes) {
  std::ofstream(dir / name, std::ios::binary) << bytes;
}

/// Copies every file ending in `ext` under the source folders into `dir`, with `prefix` bytes.
int copy_tree(const fs::path& dir, const std::string& ext,
              const std::vector<std::string>& prefixes) {
  int n = 0;
  for (const char* top : {"examples", "lib", "tests", "../shared/reference"}) {
    const fs::path root = fs::path(NAUT_SOURCE_DIR) / top;
    std::error_code ec;
    if (!fs::is_directory(root, ec)) continue;
    for (const auto& e : fs::recursive_directory_iterator(root, ec)) {
      if (!e.is_regular_file() || e.path().extension() != ext) continue;
      if (e.file_size() > 64 * 1024) continue;
      const std::string text = slurp(e.path());
      for (const auto& p : prefixes) put(dir, std::to_string(n++) + ext, p + text);
    }
  }
  return n;
}

/// A small snapshot in `dim` dimensions with a scalar, a vector, globals and state.
int write_snapshots(const fs::path& dir) {
  int n = 0;
  for (int dim = 1; dim <= 3; ++dim) {
    const std::size_t count = 3;
    std::vector<double> r, s, v;
    std::vector<std::int64_t> id;
    std::vector<std::int32_t> gid;
    for (std::size_t k = 0; k < count; ++k) {
      for (int c = 0; c < dim; ++c) r.push_back(0.25 * double(k) + 0.1 * c), v.push_back(-1.5 + c);
      s.push_back(1.0 / 3.0 + double(k));
      id.push_back(std::int64_t(k));
      gid.push_back(std::int32_t(k % 2));
    }
    nrt::io::SnapshotView view;
    view.case_name = "seed";
    view.dim = dim;
    view.time = 0.125;
    view.step = 7;
    view.output_index = 1;
    view.n = count;
    view.r = r.data();
    view.id = id.data();
    view.gid = gid.data();
    view.fields = {{"rho", 1, 1, s.data()}, {"v", 3, dim, v.data()}};
    nrt::io::Global g{"ekin", 1, {}};
    g.value[0] = 2.5;
    nrt::io::Global st{"next_output", 1, {}};
    st.value[0] = 0.25;
    view.globals = {g};
    view.state = {st};
    const fs::path tmp = dir / ("tmp" + std::to_string(dim));
    fs::create_directories(tmp);
    for (bool binary : {false, true}) {
      const fs::path f = tmp / "s.vtk";
      if (auto e = nrt::io::write_vtk(f.string(), view, binary)) {
        std::cerr << e->message << "\n";
        continue;
      }
      put(dir, std::to_string(n++) + ".bin", std::string(1, '\0') + slurp(f));
    }
    nrt::io::H5Series h5;
    const fs::path f = tmp / "s.h5";
    if (!h5.open(f.string()) && !h5.append(view))
      put(dir, std::to_string(n++) + ".bin", std::string(1, '\1') + slurp(f));
    fs::remove_all(tmp);
  }
  return n;
}

}  // namespace

int main(int argc, char** argv) {
  if (argc != 2) {
    std::cerr << "usage: fuzz_seeds OUT\n";
    return 1;
  }
  const fs::path out = argv[1];
  for (const char* t : {"ntl", "xml", "points", "snapshot"}) fs::create_directories(out / t);
  const int a = copy_tree(out / "ntl", ".ntl", {""});
  const int b = copy_tree(out / "xml", ".xml", {""});
  const int c = copy_tree(out / "points", ".xyz", {"\1", "\2", "\3"});
  const int d = write_snapshots(out / "snapshot");
  std::cout << "seeds: ntl " << a << ", xml " << b << ", points " << c << ", snapshot " << d
            << "\n";
  return a > 0 && b > 0 && c > 0 && d > 0 ? 0 : 1;
}
