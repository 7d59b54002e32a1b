// nrt::mpi::Halo<D>: the local cell list, the halo plan and its exchanges (D = 1, 2, 3).
#include "nrt/mpi/halo.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <climits>
#include <map>

namespace nrt::mpi {
namespace {

/// Calls f(g, local) for every padding cell of `b` (global coordinates g, index in the grid of b
/// with its padding layer), in increasing local index.
template <int D, class Box, class F>
void for_each_padding(const Box& b, F&& f) {
  int e[D], s[D];
  std::int64_t outer = 1;
  for (int a = 0; a < D; ++a) {
    e[a] = b.hi[a] - b.lo[a] + 2;
    s[a] = a == 0 ? 1 : s[a - 1] * e[a - 1];
    if (a > 0) outer *= e[a];
  }
  int g[D];
  for (std::int64_t q = 0; q < outer; ++q) {
    std::int64_t rest = q;
    bool inner = true;
    int base = 0;
    for (int a = 1; a < D; ++a) {
      const int c = static_cast<int>(rest % e[a]);
      rest /= e[a];
      inner = inner && c > 0 && c < e[a] - 1;
      g[a] = b.lo[a] - 1 + c;
      base += c * s[a];
    }
    const int step = inner ? e[0] - 1 : 1;
    for (int x = 0; x < e[0]; x += step) {
      g[0] = b.lo[0] - 1 + x;
      f(static_cast<const int*>(g), base + x);
    }
  }
}

/// The source cell and image operation of padding cell g; false when it lies beyond a cutoff face.
template <int D>
bool source_of(const Decomposition<D>& dec, const int* g, int* src, std::uint32_t& op) {
  op = 0;
  for (int a = 0; a < D; ++a) {
    const int nc = dec.cells(a);
    const Boundary bc = dec.domain().boundary[a];
    std::uint32_t k = 0;
    src[a] = g[a];
    if (g[a] < 0 || g[a] >= nc) {
      if (bc == Boundary::cutoff) return false;
      const bool low = g[a] < 0;
      if (bc == Boundary::periodic) {
        src[a] = low ? nc - 1 : 0;
        k = low ? 2 : 1;
      } else {
        src[a] = low ? 0 : nc - 1;
        k = low ? 3 : 4;
      }
    }
    op |= k << (3 * a);
  }
  return true;
}

}  // namespace

template <int D>
void Halo<D>::plan(const Decomposition<D>& dec) {
  dom_ = dec.domain();
  comm_ = dec.comm();
  me_ = comm_.rank;
  version_ = dec.version();
  dec_ = &dec;
  const auto& box = dec.my_box();
  std::int64_t total = 1;
  for (int a = 0; a < D; ++a) {
    origin_[a] = box.lo[a] - 1;
    ext_[a] = box.hi[a] - box.lo[a] + 2;
    stride_[a] = static_cast<int>(total);
    total *= ext_[a];
    if (total > INT_MAX / 2) fatal(comm_, "the rank's box has too many cells for an int index");
  }
  cells_total_ = static_cast<int>(total);
  stencil_size_ = 1;
  for (int a = 0; a < D; ++a) stencil_size_ *= 3;
  for (int o = 0; o < stencil_size_; ++o) {
    int rest = o, off = 0;
    for (int a = 0; a < D; ++a) {
      off += (rest % 3 - 1) * stride_[a];
      rest /= 3;
    }
    stencil_[o] = off;
  }
  range_.assign(2 * static_cast<std::size_t>(cells_total_), 0);
  count_.assign(static_cast<std::size_t>(cells_total_) + 1, 0);
  // Receiving: my padding cells in local order, grouped by the rank owning their source.
  std::map<int, std::vector<Link>> recv;
  for_each_padding<D>(box, [&](const int* g, int local) {
    int src[D];
    std::uint32_t op = 0;
    if (source_of(dec, g, src, op)) recv[dec.owner(src)].push_back(Link{local, op});
  });
  recv_peer_.clear();
  recv_links_.clear();
  for (auto& [peer, links] : recv) {
    recv_peer_.push_back(peer);
    recv_links_.push_back(std::move(links));
  }
  // Sending: for every rank whose padding cells may have sources in my box.
  send_peer_.clear();
  send_links_.clear();
  for (int t = 0; t < comm_.size; ++t) add_links_to(dec, t);
  const std::size_t ns = send_peer_.size(), nr = recv_peer_.size();
  send_idx_.assign(ns, {});
  send_op_.assign(ns, {});
  send_buf_.assign(ns, {});
  recv_count_.assign(nr, {});
  recv_slot_.assign(nr, {});
  recv_buf_.assign(nr, {});
}

template <int D>
void Halo<D>::add_links_to(const Decomposition<D>& dec, int target) {
  const auto& mine = dec.my_box();
  const auto& b = dec.box(target);
  for (int a = 0; a < D; ++a) {  // cheap rejection: no source coordinate of b's padding is mine
    const int nc = dec.cells(a);
    const Boundary bc = dec.domain().boundary[a];
    const int lo = std::max(b.lo[a] - 1, 0), hi = std::min(b.hi[a], nc - 1);
    bool hit = lo < mine.hi[a] && hi >= mine.lo[a];
    auto in = [&](int k) { return k >= mine.lo[a] && k < mine.hi[a]; };
    if (bc != Boundary::cutoff && b.lo[a] == 0)
      hit = hit || in(bc == Boundary::periodic ? nc - 1 : 0);
    if (bc != Boundary::cutoff && b.hi[a] == nc)
      hit = hit || in(bc == Boundary::periodic ? 0 : nc - 1);
    if (!hit) return;
  }
  std::vector<Link> links;
  for_each_padding<D>(b, [&](const int* g, int) {
    int src[D];
    std::uint32_t op = 0;
    if (!source_of(dec, g, src, op) || !mine.contains(src)) return;
    int local = 0;
    for (int a = 0; a < D; ++a) local += (src[a] - origin_[a]) * stride_[a];
    links.push_back(Link{local, op});
  });
  if (links.empty()) return;
  send_peer_.push_back(target);
  send_links_.push_back(std::move(links));
}

template <int D>
bool Halo<D>::sort(const Vec<D>* r, const std::int64_t* id, int n) {
  cell_.resize(static_cast<std::size_t>(n));
  const auto& box = dec_->my_box();
  bool sorted = true;
  for (int i = 0; i < n; ++i) {
    int k[D];
    dec_->cell_coords(r[i], k);
    if (!box.contains(k))
      fatal(comm_, fmt::format("internal error: particle id {} is outside the rank's box", id[i]));
    int c = 0;
    for (int a = 0; a < D; ++a) c += (k[a] - origin_[a]) * stride_[a];
    cell_[i] = c;
    if (i > 0) sorted = sorted && (c > cell_[i - 1] || (c == cell_[i - 1] && id[i] > id[i - 1]));
  }
  n_ = n;
  if (sorted) {
    perm_.clear();
    return false;
  }
  int* cnt = count_.data();
  std::fill(count_.begin(), count_.end(), 0);
  for (int i = 0; i < n; ++i) ++cnt[cell_[i] + 1];
  for (int c = 0; c < cells_total_; ++c) cnt[c + 1] += cnt[c];
  perm_.resize(static_cast<std::size_t>(n));
  for (int i = 0; i < n; ++i) perm_[cnt[cell_[i]]++] = i;
  cell_tmp_.resize(static_cast<std::size_t>(n));
  for (int k = 0; k < n; ++k) cell_tmp_[k] = cell_[perm_[k]];
  cell_.swap(cell_tmp_);
  for (int k = 0; k < n;) {  // within a cell: by id
    int e = k + 1;
    while (e < n && cell_[e] == cell_[k]) ++e;
    if (e - k > 1)
      std::sort(perm_.begin() + k, perm_.begin() + e, [&](int x, int y) { return id[x] < id[y]; });
    k = e;
  }
  return true;
}

template <int D>
Vec<D> Halo<D>::image(Vec<D> x, std::uint32_t op) const {
  for (int a = 0; a < D; ++a) {
    const std::uint32_t k = (op >> (3 * a)) & 7u;
    const double lo = dom_.min[a], hi = dom_.max[a];
    if (k == 1) x[a] = x[a] + (hi - lo);
    if (k == 2) x[a] = x[a] - (hi - lo);
    if (k == 3) x[a] = 2.0 * lo - x[a];
    if (k == 4) x[a] = 2.0 * hi - x[a];
  }
  return x;
}

template <int D>
int Halo<D>::build(const Vec<D>* r, int n) {
  n_ = n;
  // Owned cell ranges (the particles are sorted by cell).
  std::vector<int> start(static_cast<std::size_t>(cells_total_) + 1, 0);
  for (int i = 0; i < n; ++i) ++start[cell_[i] + 1];
  for (int c = 0; c < cells_total_; ++c) start[c + 1] += start[c];
  exchange_counts(start);
  lay_out(start);
  send_positions(r);
  return n_ghost_;
}

template <int D>
void Halo<D>::exchange_counts(const std::vector<int>& start) {
  // What goes where: per target, the particles of each linked cell, and the count per link.
  std::vector<std::vector<int>> send_count(send_peer_.size());
  std::vector<Send> sends;
  std::vector<Recv> recvs;
  for (std::size_t p = 0; p < send_peer_.size(); ++p) {
    send_idx_[p].clear();
    send_op_[p].clear();
    for (const Link& l : send_links_[p]) {
      send_count[p].push_back(start[l.cell + 1] - start[l.cell]);
      for (int i = start[l.cell]; i < start[l.cell + 1]; ++i) {
        send_idx_[p].push_back(i);
        send_op_[p].push_back(l.op);
      }
    }
    sends.push_back(Send{send_peer_[p], send_count[p].data(), send_count[p].size() * sizeof(int)});
  }
  for (std::size_t p = 0; p < recv_peer_.size(); ++p) {
    recv_count_[p].resize(recv_links_[p].size());
    recvs.push_back(
        Recv{recv_peer_[p], recv_count_[p].data(), recv_count_[p].size() * sizeof(int)});
  }
  exchange(comm_, tag_halo_counts, sends, recvs);
}

template <int D>
void Halo<D>::lay_out(const std::vector<int>& start) {
  // Cell ranges: owned particles in interior cells, halo entries in padding cells (cell order).
  std::fill(count_.begin(), count_.end(), 0);
  for (int c = 0; c < cells_total_; ++c) count_[c + 1] = start[c + 1] - start[c];
  for (std::size_t p = 0; p < recv_peer_.size(); ++p)
    for (std::size_t k = 0; k < recv_links_[p].size(); ++k)
      count_[recv_links_[p][k].cell + 1] = recv_count_[p][k];
  int real_at = 0, ghost_at = n_;
  for (int c = 0; c < cells_total_; ++c) {
    int local = c, pad = 0;
    for (int a = D - 1; a >= 0; --a) {
      const int q = local / stride_[a];
      local %= stride_[a];
      pad |= (q == 0 || q == ext_[a] - 1) ? 1 : 0;
    }
    int& at = pad ? ghost_at : real_at;
    range_[2 * c] = at;
    at += count_[c + 1];
    range_[2 * c + 1] = at;
  }
  n_ghost_ = ghost_at - n_;
  // The halo slot of every entry each source sends (in its link order).
  for (std::size_t p = 0; p < recv_peer_.size(); ++p) {
    recv_slot_[p].clear();
    for (std::size_t k = 0; k < recv_links_[p].size(); ++k) {
      const int c = recv_links_[p][k].cell;
      for (int j = range_[2 * c]; j < range_[2 * c + 1]; ++j) recv_slot_[p].push_back(j - n_);
    }
  }
}

template <int D>
void Halo<D>::send_positions(const Vec<D>* r) {
  // Positions, imaged by the sender (ids and gids follow in fill()).
  constexpr std::size_t rec = sizeof(Vec<D>);
  std::vector<Send> sends;
  std::vector<Recv> recvs;
  for (std::size_t p = 0; p < send_peer_.size(); ++p) {
    std::vector<unsigned char>& buf = send_buf_[p];
    buf.resize(send_idx_[p].size() * rec);
    for (std::size_t k = 0; k < send_idx_[p].size(); ++k) {
      const Vec<D> x = image(r[send_idx_[p][k]], send_op_[p][k]);
      std::memcpy(buf.data() + k * rec, &x, rec);
    }
    sends.push_back(Send{send_peer_[p], buf.data(), buf.size()});
  }
  for (std::size_t p = 0; p < recv_peer_.size(); ++p) {
    recv_buf_[p].resize(recv_slot_[p].size() * rec);
    recvs.push_back(Recv{recv_peer_[p], recv_buf_[p].data(), recv_buf_[p].size()});
  }
  exchange(comm_, tag_halo, sends, recvs);
}

template <int D>
void Halo<D>::fill(Vec<D>* r, std::int64_t* id, std::int32_t* gid) {
  for (std::size_t p = 0; p < recv_peer_.size(); ++p) {
    const unsigned char* at = recv_buf_[p].data();
    for (std::size_t k = 0; k < recv_slot_[p].size(); ++k)
      std::memcpy(&r[n_ + recv_slot_[p][k]], at + k * sizeof(Vec<D>), sizeof(Vec<D>));
  }
  refresh(false, id, gid);
}

template class Halo<1>;
template class Halo<2>;
template class Halo<3>;

}  // namespace nrt::mpi
