#pragma once
/// nrt::State<Case>: everything a generated case reads and writes while it runs: the particle
/// arrays (Case::Fields), the globals (Case::Globals), time, dt, step, seed, the neighbour grid,
/// and the calls generated code makes (neighbours, refresh, moved, finite checks, param, rand,
/// particle sets). nrt::StateCore<D> is its dimension-only part, compiled once in libnrt.a for
/// D = 1, 2, 3 (runtime/src/state_core.cpp), so a case compiles only its own code.
///
/// Needs: a Case as described in runtime/API.md (dim, Fields deriving from nrt::Particles<dim>
/// with visit(), Globals with a `dt` member and visit()).
/// Guarantees: arrays always hold n real entries followed by n_ghost ghost entries; `moved()`
/// confines r at once (wrap / reflect / remove) and marks the grid stale; `neighbours()` rebuilds
/// it only when stale (sort by cell, permute every array, ghosts, id/gid refresh).
#include <cstdint>
#include <limits>
#include <type_traits>
#include <vector>

#include "nrt/check.hpp"
#include "nrt/neighbours.hpp"
#include "nrt/reduce.hpp"
#include "nrt/rng.hpp"
#include "nrt/state_base.hpp"

namespace nrt {

/// r, id and gid of every particle: the base of a generated `Fields`.
template <int D>
struct Particles {
  std::vector<Vec<D>> r;
  std::vector<std::int64_t> id;   ///< creation order, kept through sorting
  std::vector<std::int32_t> gid;  ///< the particle set's group id
};

/// What the generated Case::info() returns (after params and vars are initialised).
template <int D>
struct CaseInfo {
  const char* name = "case";     ///< output file stem (CASE_out/, CASE.pvd)
  const char* source_dir = ".";  ///< directory of the .ntl file: base of relative file paths
  Domain<D> domain{};
  double end_time = std::numeric_limits<double>::infinity();  ///< `run until t >= E`
  std::int64_t end_steps = -1;                                ///< `run for N steps` (-1: none)
  Format format = Format::vtk;                                ///< `output ... as FORMAT`
  std::uint64_t seed = 0;                                     ///< `seed N`
};

template <int D>
class StateCore : public StateBase {
 public:
  /// The cell list, rebuilt first if r was written (or particles added) since the last build.
  const Neighbours<D>& neighbours() {
    if (stale) rebuild();
    return nb_;
  }
  /// After every equation that writes r: wrap / reflect / remove, then mark the grid stale.
  void moved();

  /// Appends a lattice: origin + spacing * (k + 1/2), k_a < floor(size_a / spacing_a + 1e-9),
  /// x fastest; ids continue the creation order. Returns the index range of the new particles.
  Range add_lattice(const Vec<D>& origin, const Vec<D>& size, const Vec<D>& spacing,
                    std::int32_t gid);
  /// Appends the points of a text file (path relative to CaseInfo::source_dir).
  Range add_points(const char* path, std::int32_t gid);
  /// Appends the particles of one of our snapshots: r, gid (the file's when `gid` < 0) and every
  /// field stored there with the same name and shape; `loaded(name)` on the result tells which.
  Range add_snapshot(const char* path, std::int32_t gid);

  // ---- the runtime's side ----
  void setup(const CaseInfo<D>& info);
  const CaseInfo<D>& info() const { return info_; }
  void rebuild();
  const Neighbours<D>& grid() const { return nb_; }

 protected:
  Vec<D>* positions() { return static_cast<Vec<D>*>(arrays[0].data(arrays[0].vec)); }
  Range append_positions(const double* xyz, int count, std::int32_t gid);
  /// After a restart (the n particles came from the file): false, with a set-up error, when one
  /// lies outside `dom` (the file was written with another domain).
  bool restored_inside(const Domain<D>& dom);

  CaseInfo<D> info_{};
  Neighbours<D> nb_{};
  std::vector<std::uint8_t> keep_;
};

extern template class StateCore<1>;
extern template class StateCore<2>;
extern template class StateCore<3>;

template <class Case>
class State : public StateCore<Case::dim> {
 public:
  static constexpr int D = Case::dim;
  using Fields = typename Case::Fields;
  using Globals = typename Case::Globals;

  Fields p{};   ///< particle arrays (generated code: `auto& P = s.p;`)
  Globals g{};  ///< params and vars (generated code: `auto& G = s.g;`)

  State() { register_all(); }

  /// Sets the ghost entries of `a` from their sources (call after neighbours(), before a pair
  /// pass, for every field the pass reads at j; r, id and gid are refreshed by the rebuild).
  template <class T>
  void refresh(std::vector<T>& a, bool antisymmetric = false) {
    if (!this->profiling) return this->nb_.refresh(a.data(), antisymmetric);
    const double t0 = wall_seconds();
    this->nb_.refresh(a.data(), antisymmetric);
    this->profile.refresh += wall_seconds() - t0;
    ++this->profile.refreshes;
  }

  // ---- checks (generated code returns Status::failed when one is false) ----
  /// A separate pass over a written field: false (with a message) if any value is NaN/Inf.
  template <class T>
  bool finite(const std::vector<T>& a, const char* equation, const char* field) {
    return finite_at(a, first_nonfinite(a.data(), this->n), equation, field);
  }
  /// The same with the index found by the generated loop itself (bad >= n or < 0: all finite).
  template <class T>
  bool finite_at(const std::vector<T>& a, int bad, const char* equation, const char* field) {
    if (bad < 0 || bad >= this->n) return true;
    this->report_nonfinite(equation, field, bad, p.id[bad], tensor_data(a[bad]),
                           tensor_size(a[bad]));
    return false;
  }
  template <class T>
  bool finite_global(const T& value, const char* equation, const char* name) {
    if (is_finite(value)) return true;
    this->report_nonfinite(equation, name, -1, -1, tensor_data(value), tensor_size(value));
    return false;
  }
  /// A loop's `bad` mask as every process sees it: the identity here (one process); the MPI
  /// state (nrt::mpi::State) ORs it over the ranks. Generated code calls it before
  /// `if (bad != 0u)`, so one generated source serves both runtimes.
  unsigned agree_bad(unsigned bad) const { return bad; }

  /// The case's reductions (sum/mean/max/min over this process's particles): nrt::reduce_*;
  /// the MPI state's members of the same names reduce over every rank.
  template <class F>
  auto reduce_sum(int n, F&& f) const {
    return nrt::reduce_sum(n, f);
  }
  template <class F>
  auto reduce_mean(int n, F&& f) const {
    return nrt::reduce_mean(n, f);
  }
  template <class F>
  double reduce_max(int n, F&& f) const {
    return nrt::reduce_max(n, f);
  }
  template <class F>
  double reduce_min(int n, F&& f) const {
    return nrt::reduce_min(n, f);
  }

  /// After an equation assigning dt: false (with a message) unless 0 < g.dt < inf.
  bool positive_dt(const char* equation) { return this->check_dt(g.dt, equation); }

  /// rand(lo, hi) at call site `site` for particle `id` (0 for a global) at this step.
  double rand(std::int64_t id, std::uint64_t site, double lo, double hi) const {
    return uniform(this->seed, id, site, this->step, lo, hi);
  }

 private:
  template <class T>
  void add_array(const char* name, std::vector<T>& a, FieldTraits traits);
  template <class T>
  void add_global(const char* name, T& x, GlobalKind kind);
  void register_all();
};

// ---- registration of the case's arrays and globals ----------------------------------------------

template <class Case>
template <class T>
void State<Case>::add_array(const char* name, std::vector<T>& a, FieldTraits traits) {
  ArrayRef ref;
  ref.name = name;
  ref.traits = traits;
  if constexpr (std::is_same_v<T, std::int64_t>) {
    ref.kind = ArrayRef::Kind::int64;
  } else if constexpr (std::is_same_v<T, std::int32_t>) {
    ref.kind = ArrayRef::Kind::int32;
  } else if constexpr (std::is_same_v<T, double>) {
    ref.kind = ArrayRef::Kind::scalar;
  } else if constexpr (std::is_same_v<T, Vec<D>>) {
    ref.kind = ArrayRef::Kind::vector;
  } else {
    static_assert(std::is_same_v<T, Mat<D>>, "fields are double, nrt::Vec<dim> or nrt::Mat<dim>");
    ref.kind = ArrayRef::Kind::matrix;
  }
  ref.doubles = std::is_integral_v<T> ? 0 : static_cast<int>(sizeof(T) / sizeof(double));
  ref.elem_size = static_cast<int>(sizeof(T));
  ref.vec = &a;
  ref.resize = &detail::resize_vector<T>;
  ref.data = &detail::vector_data<T>;
  this->arrays.push_back(ref);
}

template <class Case>
template <class T>
void State<Case>::add_global(const char* name, T& x, GlobalKind kind) {
  static_assert(std::is_same_v<T, double> || std::is_same_v<T, Vec<D>> || std::is_same_v<T, Mat<D>>,
                "globals are double, nrt::Vec<dim> or nrt::Mat<dim>");
  GlobalRef ref;
  ref.name = name;
  ref.kind = kind;
  ref.data = const_cast<double*>(tensor_data(x));
  ref.components = tensor_size(x);
  this->globals.push_back(ref);
}

template <class Case>
void State<Case>::register_all() {
  this->dim = D;
  add_array("r", p.r, FieldTraits{});
  add_array("id", p.id, FieldTraits{});
  add_array("gid", p.gid, FieldTraits{});
  p.visit([this](const char* name, auto& a, FieldTraits tr) { this->add_array(name, a, tr); });
  g.visit([this](const char* name, auto& x, GlobalKind kind) { this->add_global(name, x, kind); });
  this->user_dt = &g.dt;
}

}  // namespace nrt
