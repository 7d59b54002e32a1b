#pragma once
/// nrt::mpi::State<Case>: nrt::State<Case> spread over the ranks of a communicator. It is the
/// serial state (same fields, globals, checks, rand, finite checks) holding this rank's particles
/// only, and it hides the calls whose meaning changes under MPI with collective versions:
///   setup        + cuts the grid over the ranks (Decomposition)
///   add_lattice  creates only this rank's share of the lattice (ids as in the serial run)
///   add_points, add_snapshot  read the file on every rank and keep this rank's share (the
///                file's particles are held whole for a moment: fine for point files, not for
///                10^9-particle snapshots: restart from HDF5 with read_h5_share instead)
///   moved        confine (wrap / reflect / remove, as serially), then migrate every particle to
///                the rank owning its cell and re-cut when unbalanced: s.n changes here, where
///                generated code already re-reads it (it never changes in neighbours())
///   distribute   the same migration without confinement: call it once after create (or a
///                restart), before the first step
///   neighbours   if r changed: sort by (cell, id), build the halo; returns the Halo (the
///                Neighbours interface)
///   refresh      halo exchange of the fields a pair pass reads at j
///   finite(_at)  collective: false on every rank when any rank found a NaN (the message is kept
///                by the failing rank; report_failure() prints it once)
///   reduce_*     exact global reductions (same bits on any rank count)
/// and adds write_h5 / restore for output and restart.
///
/// Needs: a Case as in runtime/API.md; MPI initialised (nrt::mpi::Session). Every call below is
/// collective (all ranks call it in the same order), except rand and the serial accessors.
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "nrt/io.hpp"
#include "nrt/mpi/decomposition.hpp"
#include "nrt/mpi/halo.hpp"
#include "nrt/mpi/migrate.hpp"
#include "nrt/mpi/reduce.hpp"
#include "nrt/state.hpp"

namespace nrt::mpi {

/// Non-template helpers of State (src/state.cpp).
void fill_output_view(StateBase& s, io::SnapshotView& v);
std::string restore_share(StateBase& s, const io::Snapshot& share, const Comm& c);
std::vector<double> lattice_share(const double* origin, const double* size, const double* spacing,
                                  int dim, const Comm& c, std::int64_t& first, std::int64_t& total);

template <class Case>
class State : public nrt::State<Case> {
  using Base = nrt::State<Case>;

 public:
  static constexpr int D = Case::dim;
  explicit State(const Comm& c = Comm::world()) : comm_(c) {}

  const Comm& comm() const { return comm_; }
  const Decomposition<D>& decomposition() const { return dec_; }
  /// Re-cut when the largest rank holds more than (1 + tolerance) times the mean.
  double balance_tolerance = 0.1;
  std::int64_t rebalances = 0;
  std::int64_t migrated = 0;  ///< particles this rank has sent to others (statistics)

  void setup(const CaseInfo<D>& info) {
    Base::setup(info);
    if (this->has_error()) return;  // a bad domain: the same on every rank, so none cuts it
    dec_.setup(comm_, info.domain);
    balanced_ = owners_ok_ = false;
  }

  Range add_lattice(const Vec<D>& origin, const Vec<D>& size, const Vec<D>& spacing,
                    std::int32_t gid) {
    owners_ok_ = false;
    std::int64_t first = 0, total = 0;
    const std::vector<double> xyz =
        lattice_share(origin.c, size.c, spacing.c, D, comm_, first, total);
    const std::int64_t base = this->next_id;
    this->next_id = base + first;
    Range rg = this->append_positions(xyz.data(), static_cast<int>(xyz.size() / D), gid);
    this->next_id = base + total;
    return rg;
  }

  void moved() {
    Base::moved();
    distribute();
  }
  /// Collective: every particle to the rank owning its cell; re-cut first when unbalanced.
  void distribute();

  Range add_points(const char* path, std::int32_t gid) {
    return keep_share(Base::add_points(path, gid));
  }
  Range add_snapshot(const char* path, std::int32_t gid) {
    return keep_share(Base::add_snapshot(path, gid));
  }

  const Halo<D>& neighbours() {
    if (this->stale) rebuild();
    return halo_;
  }
  template <class T>
  void refresh(std::vector<T>& a, bool antisymmetric = false) {
    halo_.refresh(antisymmetric, a.data());
  }
  /// Several fields in one exchange (none antisymmetric).
  template <class... T>
  void refresh_all(std::vector<T>&... a) {
    halo_.refresh(false, a.data()...);
  }

  template <class T>
  bool finite(const std::vector<T>& a, const char* equation, const char* field) {
    return finite_at(a, first_nonfinite(a.data(), this->n), equation, field);
  }
  template <class T>
  bool finite_at(const std::vector<T>& a, int bad, const char* equation, const char* field) {
    const bool ok = Base::finite_at(a, bad, equation, field);
    const int who = first_failure(comm_, ok);
    if (who >= 0 && failed_rank_ < 0) failed_rank_ = who;
    return who < 0;
  }
  /// Collective: the OR over the ranks of a loop's `bad` mask (bit k: equation k of the loop
  /// wrote a non-finite value). Generated code calls it before `if (bad != 0u)`, so that every
  /// rank then makes the same (collective) finite() calls.
  unsigned agree_bad(unsigned bad) const {
    unsigned all = 0;
    MPI_Allreduce(&bad, &all, 1, MPI_UNSIGNED, MPI_BOR, comm_.comm);
    return all;
  }
  /// The rank whose message is kept after a failed check (-1: none).
  int failed_rank() const { return failed_rank_; }
  /// Prints "PROGRAM: error: rank R: MESSAGE" once (on the failing rank) for a failed check.
  void report_failure(const char* program) const;

  template <class F>
  auto reduce_sum(int n, F&& f) const {
    return mpi::sum(comm_, n, f);
  }
  template <class F>
  auto reduce_mean(int n, F&& f) const {
    return mpi::mean(comm_, n, f);
  }
  template <class F>
  double reduce_max(int n, F&& f) const {
    return mpi::max(comm_, n, f);
  }
  template <class F>
  double reduce_min(int n, F&& f) const {
    return mpi::min(comm_, n, f);
  }
  /// Particles on all ranks.
  std::int64_t total() const { return sum_i64(comm_, this->n); }

  /// The output view of this rank's particles and the replicated globals (+ state entries).
  void output_view(io::SnapshotView& v) { fill_output_view(*this, v); }
  /// --restart from this rank's share of a snapshot (read_h5_share): particles migrate to their
  /// owners at the next neighbours(). Returns "" or, on every rank, the lowest failing rank's
  /// error ("rank R: ..."). `removed` goes to rank 0 (the output sums the ranks' counts).
  std::string restore(const io::Snapshot& share) {
    owners_ok_ = false;
    return restore_share(*this, share, comm_);
  }

  /// Forces a re-cut at the next rebuild.
  void rebalance() {
    balanced_ = false;
    this->stale = true;
  }
  void rebuild();

 private:
  void migrate_to_owners();
  bool unbalanced() const;
  Range keep_share(Range rg);

  Comm comm_;
  Decomposition<D> dec_;
  Halo<D> halo_;
  std::vector<int> dest_;
  bool balanced_ = false, owners_ok_ = false;
  int failed_rank_ = -1;
};

template <class Case>
void State<Case>::migrate_to_owners() {
  const Vec<D>* r = this->p.r.data();
  dest_.resize(static_cast<std::size_t>(this->n));
  for (int i = 0; i < this->n; ++i) {
    dest_[i] = dec_.owner_of(r[i]);
    migrated += dest_[i] != comm_.rank ? 1 : 0;
  }
  this->n = migrate(comm_, this->arrays, this->n, dest_);
}

template <class Case>
Range State<Case>::keep_share(Range rg) {
  owners_ok_ = false;
  const std::int64_t count = rg.end - rg.begin;
  const int first = rg.begin + static_cast<int>(count * comm_.rank / comm_.size);
  const int last = rg.begin + static_cast<int>(count * (comm_.rank + 1) / comm_.size);
  std::vector<std::uint8_t> keep(static_cast<std::size_t>(this->n), 1);
  for (int i = rg.begin; i < rg.end; ++i) keep[i] = i >= first && i < last ? 1 : 0;
  const int dropped = static_cast<int>(count) - (last - first);
  this->resize_arrays(static_cast<std::size_t>(this->n));
  this->compact_arrays(keep.data(), this->n - dropped);
  this->removed -= dropped;  // not removed: owned by other ranks
  rg.end = rg.begin + (last - first);
  return rg;
}

template <class Case>
bool State<Case>::unbalanced() const {
  if (comm_.size == 1) return false;
  const std::int64_t most = max_i64(comm_, this->n), all = sum_i64(comm_, this->n);
  return static_cast<double>(most) * comm_.size > (1.0 + balance_tolerance) * all + comm_.size;
}

template <class Case>
void State<Case>::distribute() {
  this->resize_arrays(static_cast<std::size_t>(this->n));  // drop the old halo
  migrate_to_owners();
  if (!balanced_ || unbalanced()) {
    dec_.balance(this->p.r.data(), this->n);
    migrate_to_owners();
    balanced_ = true;
    ++rebalances;
  }
  owners_ok_ = true;
  this->stale = true;
}

template <class Case>
void State<Case>::rebuild() {
  if (!owners_ok_) distribute();  // particles created or restored without distribute()
  this->resize_arrays(static_cast<std::size_t>(this->n));  // drop the old halo
  if (halo_.planned_version() != dec_.version()) halo_.plan(dec_);
  if (halo_.sort(this->p.r.data(), this->p.id.data(), this->n))
    this->permute_arrays(halo_.perm().data(), this->n);
  const int ng = halo_.build(this->p.r.data(), this->n);
  this->resize_arrays(static_cast<std::size_t>(this->n) + ng);
  halo_.fill(this->p.r.data(), this->p.id.data(), this->p.gid.data());
  this->stale = false;
}

template <class Case>
void State<Case>::report_failure(const char* program) const {
  if (failed_rank_ == comm_.rank && this->has_error())
    std::fprintf(stderr, "%s: error: rank %d: %s\n", program, comm_.rank, this->error().c_str());
}

}  // namespace nrt::mpi
