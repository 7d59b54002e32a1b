// nrt::mpi::migrate: particle migration over type-erased arrays.
#include "nrt/mpi/migrate.hpp"

#include <cstring>

namespace nrt::mpi {

namespace {

using Buffers = std::vector<std::vector<unsigned char>>;

/// Particle-major records of the leavers, one buffer per target rank.
Buffers pack(const Comm& c, const std::vector<ArrayRef>& arrays, int n,
             const std::vector<int>& dest, const std::vector<std::int64_t>& out_count,
             std::size_t rec) {
  Buffers out(static_cast<std::size_t>(c.size));
  std::vector<std::size_t> at(static_cast<std::size_t>(c.size), 0);
  for (int p = 0; p < c.size; ++p) out[p].resize(static_cast<std::size_t>(out_count[p]) * rec);
  for (int i = 0; i < n; ++i) {
    const int p = dest[i];
    if (p == c.rank) continue;
    unsigned char* w = out[p].data() + at[p];
    for (const ArrayRef& a : arrays) {
      const auto size = static_cast<std::size_t>(a.elem_size);
      std::memcpy(
          w, static_cast<unsigned char*>(a.data(a.vec)) + static_cast<std::size_t>(i) * size, size);
      w += size;
    }
    at[p] += rec;
  }
  return out;
}

/// Keeps the stayers in order (returns their count).
int compact(const Comm& c, const std::vector<ArrayRef>& arrays, int n,
            const std::vector<int>& dest) {
  int kept = 0;
  for (int i = 0; i < n; ++i) {
    if (dest[i] != c.rank) continue;
    if (kept != i)
      for (const ArrayRef& a : arrays) {
        const auto size = static_cast<std::size_t>(a.elem_size);
        unsigned char* b = static_cast<unsigned char*>(a.data(a.vec));
        std::memmove(b + static_cast<std::size_t>(kept) * size,
                     b + static_cast<std::size_t>(i) * size, size);
      }
    ++kept;
  }
  return kept;
}

}  // namespace

int migrate(const Comm& c, const std::vector<ArrayRef>& arrays, int n,
            const std::vector<int>& dest) {
  std::size_t rec = 0;
  for (const ArrayRef& a : arrays) rec += static_cast<std::size_t>(a.elem_size);
  std::vector<std::int64_t> out_count(static_cast<std::size_t>(c.size), 0);
  for (int i = 0; i < n; ++i)
    if (dest[i] != c.rank) ++out_count[dest[i]];
  const std::vector<std::int64_t> in_count = alltoall_counts(c, out_count);
  const Buffers out = pack(c, arrays, n, dest, out_count, rec);
  Buffers in(static_cast<std::size_t>(c.size));
  std::vector<Send> sends;
  std::vector<Recv> recvs;
  std::int64_t arriving = 0;
  for (int p = 0; p < c.size; ++p) {
    if (p == c.rank) continue;
    if (out_count[p] > 0) sends.push_back(Send{p, out[p].data(), out[p].size()});
    if (in_count[p] > 0) {
      in[p].resize(static_cast<std::size_t>(in_count[p]) * rec);
      recvs.push_back(Recv{p, in[p].data(), in[p].size()});
      arriving += in_count[p];
    }
  }
  exchange(c, tag_migrate, sends, recvs);
  const int kept = compact(c, arrays, n, dest);
  const std::int64_t total = kept + arriving;
  if (total > 2000000000LL) fatal(c, "more than 2e9 particles on one rank");
  for (const ArrayRef& a : arrays) a.resize(a.vec, static_cast<std::size_t>(total));
  std::size_t to = static_cast<std::size_t>(kept);
  for (int p = 0; p < c.size; ++p) {  // arrivals by source rank, in the sender's order
    for (std::int64_t q = 0; q < in_count[p] && p != c.rank; ++q, ++to) {
      const unsigned char* r = in[p].data() + static_cast<std::size_t>(q) * rec;
      for (const ArrayRef& a : arrays) {
        const auto size = static_cast<std::size_t>(a.elem_size);
        std::memcpy(static_cast<unsigned char*>(a.data(a.vec)) + to * size, r, size);
        r += size;
      }
    }
  }
  return static_cast<int>(total);
}

}  // namespace nrt::mpi
