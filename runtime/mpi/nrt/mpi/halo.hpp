#pragma once
/// nrt::mpi::Halo<D>: one rank's cell list over its box plus a one-cell padding layer, and the
/// halo: copies of the particles other ranks own (and periodic images / symmetric mirrors across
/// the domain's faces, from this or another rank) in the padding cells.
///
/// Needs: a Decomposition; owned particles r[0, n) inside this rank's box (after `migrate`).
/// Guarantees:
///   - the same accessors as nrt::Neighbours<D> (cell_of, stencil_size, stencil, cell_begin,
///     cell_end, for_each_candidate, n_real, n_ghost), with the same index layout: owned
///     particles [0, n) in interior cells, halo entries [n, n + n_ghost) in padding cells, so a
///     generated pair loop runs unchanged;
///   - `sort` orders the owned particles by (cell, id): together with halo cells filled in the
///     source cell's order, every pair loop visits each particle's neighbours in the same order on
///     any number of ranks (pair sums have the same bits on 1, 2 or 4 ranks);
///   - a padding cell outside the domain on a periodic axis holds the image of the cell across
///     the domain (position shifted by exactly +-(max - min), the serial ghost's operation), on a
///     symmetric axis the mirror of the boundary cell (2*min - x or 2*max - x; vectors flip the
///     mirrored components, matrices become F M F, antisymmetric fields negate once per mirror),
///     on a cutoff axis nothing; corners combine the axes, as the serial ghosts do;
///   - `build` (collective) exchanges counts, then positions, ids and gids with the ranks owning
///     this rank's padding cells; `refresh` (collective) sends the current values of one or more
///     fields along the same lists (one message per neighbour rank and call);
///   - all per-particle buffers are local: O(owned + halo) memory; message sizes are 64-bit and
///     chunked (comm.hpp).
#include <cstdint>
#include <cstring>
#include <vector>

#include "nrt/mpi/decomposition.hpp"
#include "nrt/neighbours.hpp"

namespace nrt::mpi {

template <int D>
class Halo {
 public:
  /// Lays the local grid over this rank's box and computes who sends which cells to whom
  /// (no communication: every rank knows every box). Call after every Decomposition cut.
  void plan(const Decomposition<D>& dec);
  std::int64_t planned_version() const { return version_; }

  /// Local cells of r[0, n) and the permutation sorting them by (cell, id): after it perm()[k] is
  /// the old index of the particle now at k. False (perm empty) if already sorted. A particle
  /// outside the box is a fatal error (migrate first).
  bool sort(const Vec<D>* r, const std::int64_t* id, int n);
  const std::vector<int>& perm() const { return perm_; }

  /// Collective. With the arrays sorted: the halo of r, id, gid. Returns n_ghost; the caller
  /// resizes every array to n + n_ghost before calling `fill`.
  int build(const Vec<D>* r, int n);
  /// Writes the received halo positions, ids and gids (after `build`) into the arrays' tails.
  void fill(Vec<D>* r, std::int64_t* id, std::int32_t* gid);

  /// Collective: halo entries of the fields (each a T* into an array of n + n_ghost entries).
  template <class... T>
  void refresh(bool antisymmetric, T*... a);

  // ---- what the generated pair loop calls ----
  int n_real() const { return n_; }
  int n_ghost() const { return n_ghost_; }
  int cell_of(int i) const { return cell_[i]; }
  int stencil_size() const { return stencil_size_; }
  int stencil(int o) const { return stencil_[o]; }
  int cell_begin(int c) const { return range_[2 * c]; }
  int cell_end(int c) const { return range_[2 * c + 1]; }
  template <class F>
  void for_each_candidate(int i, F&& f) const {
    const int c = cell_[i];
    for (int o = 0; o < stencil_size_; ++o) {
      const int cc = c + stencil_[o];
      for (int j = range_[2 * cc], e = range_[2 * cc + 1]; j < e; ++j) f(j);
    }
  }
  int cells_total() const { return cells_total_; }
  /// Ranks this rank receives halo cells from / sends to (sorted; may include itself).
  const std::vector<int>& sources() const { return recv_peer_; }
  const std::vector<int>& targets() const { return send_peer_; }

 private:
  struct Link {        // one padding cell of a receiver, fed from one source cell
    int cell;          // sender: local source cell; receiver: local padding cell
    std::uint32_t op;  // 3 bits per axis: 0 none, 1 +L, 2 -L, 3 2*min-x, 4 2*max-x
  };
  void add_links_to(const Decomposition<D>& dec, int target);
  void exchange_counts(const std::vector<int>& start);
  void lay_out(const std::vector<int>& start);
  void send_positions(const Vec<D>* r);
  Vec<D> image(Vec<D> x, std::uint32_t op) const;
  static std::uint32_t mirror_of(std::uint32_t op);

  const Decomposition<D>* dec_ = nullptr;
  Domain<D> dom_{};
  int me_ = 0;
  Comm comm_{};
  std::int64_t version_ = -1;
  int origin_[D] = {};  // global cell coordinate of local cell 0 (box.lo - 1)
  int ext_[D] = {}, stride_[D] = {};
  int cells_total_ = 0, stencil_size_ = 0, stencil_[27] = {};
  int n_ = 0, n_ghost_ = 0;
  std::vector<int> cell_, perm_, range_, cell_tmp_, count_;
  // plan: per peer, the links in the receiver's padding order
  std::vector<int> send_peer_, recv_peer_;
  std::vector<std::vector<Link>> send_links_, recv_links_;
  // build: per send peer the particles (index, op); per recv peer the halo slot of each entry
  std::vector<std::vector<int>> send_idx_, recv_count_;
  std::vector<std::vector<std::uint32_t>> send_op_;
  std::vector<std::vector<int>> recv_slot_;  // halo slot (0-based after n) of each received entry
  std::vector<std::vector<unsigned char>> send_buf_, recv_buf_;
};

/// A candidate buffer over a Halo (the shape of an nrt::Candidates<D> over Neighbours<D>): the
/// branch-free candidates within reach of particle i, in the cell loops' visiting order.
///   nrt::mpi::Candidates<D> cand(nb, i);
///   int hit[nrt::mpi::Candidates<D>::capacity];
///   for (int nh; (nh = cand.next(r, r[i], reach2, hit)) > 0;)
///     for (int h = 0; h < nh; ++h) { const int j = hit[h]; ... }
template <int D>
class Candidates {
 public:
  static constexpr int capacity = 128;

  Candidates(const Halo<D>& nb, int i) : nb_(nb), c_(nb.cell_of(i)) { enter(); }

  /// Fills hit[0, k) with the next candidates within reach; k = 0 once every cell is done.
  int next(const Vec<D>* r, const Vec<D>& ri, double reach2, int* hit) {
    int nh = 0;
    while (o_ < nb_.stencil_size()) {
      for (; j_ < e_ && nh < capacity; ++j_) {
        const Vec<D> d = r[j_] - ri;
        hit[nh] = j_;
        nh += dot(d, d) < reach2 ? 1 : 0;
      }
      if (j_ < e_) return nh;  // the buffer is full: continue here next time
      if (++o_ < nb_.stencil_size()) enter();
    }
    return nh;
  }

 private:
  void enter() {
    const int cc = c_ + nb_.stencil(o_);
    j_ = nb_.cell_begin(cc);
    e_ = nb_.cell_end(cc);
  }

  const Halo<D>& nb_;
  int c_, o_ = 0, j_ = 0, e_ = 0;
};

extern template class Halo<1>;
extern template class Halo<2>;
extern template class Halo<3>;

template <int D>
std::uint32_t Halo<D>::mirror_of(std::uint32_t op) {
  std::uint32_t m = 0;
  for (int a = 0; a < D; ++a) {
    const std::uint32_t k = (op >> (3 * a)) & 7u;
    if (k == 3 || k == 4) m |= 1u << a;
  }
  return m;
}

template <int D>
template <class... T>
void Halo<D>::refresh(bool antisymmetric, T*... a) {
  constexpr std::size_t rec = (sizeof(T) + ... + 0);
  std::vector<Send> sends;
  std::vector<Recv> recvs;
  for (std::size_t p = 0; p < send_peer_.size(); ++p) {
    const std::vector<int>& idx = send_idx_[p];
    const std::vector<std::uint32_t>& op = send_op_[p];
    std::vector<unsigned char>& buf = send_buf_[p];
    buf.resize(idx.size() * rec);
    unsigned char* at = buf.data();
    auto pack = [&](auto* arr) {
      using E = std::remove_pointer_t<decltype(arr)>;
      for (std::size_t k = 0; k < idx.size(); ++k) {
        const std::uint32_t m = mirror_of(op[k]);
        const bool negate = antisymmetric && (__builtin_popcount(m) & 1);
        const E v = nrt::detail::ghost_value(arr[idx[k]], m, negate);
        std::memcpy(at, &v, sizeof(E));
        at += sizeof(E);
      }
    };
    (pack(a), ...);
    sends.push_back(Send{send_peer_[p], buf.data(), buf.size()});
  }
  for (std::size_t p = 0; p < recv_peer_.size(); ++p) {
    recv_buf_[p].resize(recv_slot_[p].size() * rec);
    recvs.push_back(Recv{recv_peer_[p], recv_buf_[p].data(), recv_buf_[p].size()});
  }
  exchange(comm_, tag_refresh, sends, recvs);
  for (std::size_t p = 0; p < recv_peer_.size(); ++p) {
    const unsigned char* at = recv_buf_[p].data();
    const std::vector<int>& slot = recv_slot_[p];
    auto unpack = [&](auto* arr) {
      using E = std::remove_pointer_t<decltype(arr)>;
      for (std::size_t k = 0; k < slot.size(); ++k) {
        std::memcpy(&arr[n_ + slot[k]], at, sizeof(E));
        at += sizeof(E);
      }
    };
    (unpack(a), ...);
  }
}

}  // namespace nrt::mpi
