// nrt::mpi::State helpers: output view, restart from a share, lattice shares.
#include <cmath>

#include <fmt/format.h>

#include "nrt/mpi/state.hpp"
#include "src/snapshot.hpp"

namespace nrt::mpi {

void fill_output_view(StateBase& s, io::SnapshotView& v) {
  fill_view(s, v);
}

std::string restore_share(StateBase& s, const io::Snapshot& share, const Comm& c) {
  if (std::string e = agree_error(c, restore_state(s, share)); !e.empty()) return e;
  auto state = [&](const char* name, double fallback) {
    const io::Global* g = share.find_state(name);
    return g ? g->value[0] : fallback;
  };
  s.next_id = static_cast<std::int64_t>(state("next_id", static_cast<double>(sum_i64(c, s.n))));
  // The file holds the sum over the ranks; the output sums the ranks' counts again.
  s.removed = c.rank == 0 ? static_cast<std::int64_t>(state("removed", 0.0)) : 0;
  s.seed = static_cast<std::uint64_t>(state("seed_lo", 0.0)) |
           static_cast<std::uint64_t>(state("seed_hi", 0.0)) << 32;
  return {};
}

std::vector<double> lattice_share(const double* origin, const double* size, const double* spacing,
                                  int dim, const Comm& c, std::int64_t& first,
                                  std::int64_t& total) {
  std::int64_t count[3] = {0, 0, 0};
  total = 1;
  for (int a = 0; a < dim; ++a) {
    const double k = spacing[a] > 0.0 ? std::floor(size[a] / spacing[a] + 1e-9) : 0.0;
    count[a] = k > 0.0 && k < 4e18 ? static_cast<std::int64_t>(k) : 0;
    total *= count[a];
  }
  first = total * c.rank / c.size;
  const std::int64_t last = total * (c.rank + 1) / c.size;
  std::vector<double> xyz(static_cast<std::size_t>(last - first) * dim);
  for (std::int64_t q = first; q < last; ++q) {
    std::int64_t rest = q;
    for (int a = 0; a < dim; ++a) {
      const std::int64_t k = rest % count[a];
      rest /= count[a];
      xyz[static_cast<std::size_t>(q - first) * dim + a] =
          origin[a] + spacing[a] * (static_cast<double>(k) + 0.5);
    }
  }
  return xyz;
}

}  // namespace nrt::mpi
