// bench/hand/hand.hpp — the small common part of the hand-written baselines (bench/hand/*.cpp).
//
// Needs: nothing of Nauticle (the baselines are independent of our runtime on purpose); C++20,
// OpenMP. Gives: reading the initial state from a legacy ASCII VTK file that a nautc executable
// wrote (`--format vtk --max-steps 0`: points, `id`, `gid` and every field as POINT_DATA
// arrays), writing the final state as CSV for bench/benchlib.py's comparison, a wall-clock
// timer, the command line every baseline shares, and a cell grid with counting-sort reordering.
//
// Command line of every baseline:  PROGRAM INIT.vtk STEPS THREADS [OUT.csv]
// prints "loop T s for S steps with N particles" (the stepping loop only, as ours reports it).
#pragma once

#include <omp.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <map>
#include <sstream>
#include <string>
#include <vector>

namespace hand {

/// One POINT_DATA array: `comps` values per particle, particle-major.
struct Array {
  int comps = 1;
  std::vector<double> v;
};

/// The particles of one VTK file: positions (3 per particle, z = 0 in 2-D) and named arrays.
struct Snapshot {
  int n = 0;
  std::vector<double> points;
  std::map<std::string, Array> arrays;

  /// Component k of array `name` (or of the positions for "r") as one column.
  std::vector<double> column(const std::string& name, int k) const {
    std::vector<double> out(n);
    if (name == "r") {
      for (int i = 0; i < n; ++i) out[i] = points[3 * i + k];
      return out;
    }
    auto it = arrays.find(name);
    if (it == arrays.end()) {
      std::fprintf(stderr, "hand: the initial state has no field '%s'\n", name.c_str());
      std::exit(1);
    }
    const Array& a = it->second;
    for (int i = 0; i < n; ++i) out[i] = a.v[a.comps * i + k];
    return out;
  }
};

inline void need(bool ok, const char* what) {
  if (!ok) {
    std::fprintf(stderr, "hand: cannot read the VTK file: %s\n", what);
    std::exit(1);
  }
}

/// Reads what runtime/src/io_vtk_write.cpp writes in ASCII: POINTS, then POINT_DATA FIELD arrays.
inline Snapshot read_vtk(const char* path) {
  std::ifstream in(path);
  need(bool(in), path);
  Snapshot s;
  std::string word;
  while (in >> word && word != "POINTS") {
  }
  need(bool(in), "no POINTS");
  std::string type;
  in >> s.n >> type;
  s.points.resize(3 * std::size_t(s.n));
  for (double& x : s.points) in >> x;
  while (in >> word && word != "POINT_DATA") {
  }
  need(bool(in), "no POINT_DATA");
  int n2 = 0, count = 0;
  in >> n2 >> word >> word >> count;  // N FIELD FieldData COUNT
  need(n2 == s.n, "POINT_DATA count differs from POINTS");
  for (int a = 0; a < count; ++a) {
    std::string name;
    int comps = 0, tuples = 0;
    in >> name >> comps >> tuples >> type;
    need(bool(in) && tuples == s.n, "array header");
    Array arr;
    arr.comps = comps;
    arr.v.resize(std::size_t(comps) * tuples);
    for (double& x : arr.v) in >> x;
    need(bool(in), "array values");
    s.arrays[name] = std::move(arr);
  }
  return s;
}

/// Writes columns as CSV with a header line (`id,r.x,r.y,v.x,…`), 17 significant digits.
inline void write_csv(const char* path, const std::vector<std::string>& names,
                      const std::vector<const std::vector<double>*>& cols) {
  FILE* f = std::fopen(path, "w");
  need(f != nullptr, path);
  for (std::size_t k = 0; k < names.size(); ++k)
    std::fprintf(f, "%s%s", k ? "," : "", names[k].c_str());
  std::fprintf(f, "\n");
  const std::size_t n = cols.empty() ? 0 : cols[0]->size();
  for (std::size_t i = 0; i < n; ++i) {
    for (std::size_t k = 0; k < cols.size(); ++k)
      std::fprintf(f, "%s%.17g", k ? "," : "", (*cols[k])[i]);
    std::fprintf(f, "\n");
  }
  std::fclose(f);
}

/// The shared command line.
struct Args {
  const char* init = nullptr;
  int steps = 0;
  int threads = 1;
  const char* out = nullptr;
};

inline Args parse_args(int argc, char** argv) {
  if (argc < 4 || argc > 5) {
    std::fprintf(stderr, "usage: %s INIT.vtk STEPS THREADS [OUT.csv]\n", argv[0]);
    std::exit(1);
  }
  Args a;
  a.init = argv[1];
  a.steps = std::atoi(argv[2]);
  a.threads = std::atoi(argv[3]);
  a.out = argc == 5 ? argv[4] : nullptr;
  omp_set_num_threads(a.threads);
  return a;
}

inline double now() {
  return omp_get_wtime();
}

inline void report(double seconds, int steps, int n) {
  std::printf("loop %.6f s for %d steps with %d particles\n", seconds, steps, n);
}

/// Gathers a[perm[k]] into position k (perm: new order → old index).
inline void permute(std::vector<double>& a, const std::vector<int>& perm,
                    std::vector<double>& scratch) {
  const int n = int(perm.size());
  scratch.resize(n);
  for (int k = 0; k < n; ++k) scratch[k] = a[perm[k]];
  a.swap(scratch);
}

/// A uniform grid of cells with one empty layer around the box, so that every particle's 3^D
/// neighbour cells exist without bounds checks. Cells are numbered x fastest: in sorted order
/// the three cells of a row (dx = -1, 0, 1) hold one contiguous range of particles.
template <int D>
struct Grid {
  double lo[D]{}, inv = 1.0;
  int nc[D]{};             ///< cells per axis, including the two padding layers
  int stride[D]{};         ///< index step per axis
  std::vector<int> start;  ///< particles of cell c: [start[c], start[c + 1]) after sort()
  std::vector<int> cell, perm, count;

  /// A grid over [lo, hi] with cells of `size` (≥ the interaction range).
  void init(const double* lo_, const double* hi_, double size) {
    inv = 1.0 / size;
    int total = 1;
    for (int d = 0; d < D; ++d) {
      lo[d] = lo_[d] - size;  // one padding cell below
      nc[d] = int(std::ceil((hi_[d] - lo_[d]) * inv)) + 2;
      stride[d] = total;
      total *= nc[d];
    }
    start.assign(total + 1, 0);
  }
  int cells() const { return int(start.size()) - 1; }

  /// Cell of every particle (clamped into the interior), then a counting sort: perm[k] is the
  /// old index of the k-th particle in cell order (stable: by old index within a cell).
  void sort(int n, const double* const* x) {
    cell.resize(n);
    for (int i = 0; i < n; ++i) {
      int c = 0;
      for (int d = 0; d < D; ++d) {
        int k = int(std::floor((x[d][i] - lo[d]) * inv));
        k = std::clamp(k, 1, nc[d] - 2);
        c += k * stride[d];
      }
      cell[i] = c;
    }
    count.assign(cells() + 1, 0);
    for (int i = 0; i < n; ++i) ++count[cell[i] + 1];
    for (int c = 0; c < cells(); ++c) count[c + 1] += count[c];
    start = count;
    perm.resize(n);
    for (int i = 0; i < n; ++i) perm[count[cell[i]]++] = i;
    std::vector<int> sorted_cell(n);
    for (int k = 0; k < n; ++k) sorted_cell[k] = cell[perm[k]];
    cell.swap(sorted_cell);
  }
};

}  // namespace hand
