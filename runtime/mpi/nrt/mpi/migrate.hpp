#pragma once
/// nrt::mpi::migrate: moves particles (every array: r, id, gid and every field) to the ranks that
/// own them, and nrt::mpi::array_refs, the type-erased arrays of any Fields struct (via visit()).
///
/// Needs: the same array list (same order, same element sizes) on every rank; dest[i] a valid
/// rank for each owned particle i in [0, n). Guarantees: the particles that stay keep their
/// order and come first, then the arrivals, by source rank and in the sender's order (so the
/// result is deterministic); every array is resized to the new count, which is returned. One
/// MPI_Alltoall of 64-bit counts, then one (chunked) message per pair of ranks that trade
/// particles; buffers are O(particles moved).
#include <cstdint>
#include <type_traits>
#include <vector>

#include "nrt/mpi/comm.hpp"
#include "nrt/state_base.hpp"
#include "nrt/tensor.hpp"

namespace nrt::mpi {

int migrate(const Comm& c, const std::vector<ArrayRef>& arrays, int n,
            const std::vector<int>& dest);

namespace detail {
template <class T>
ArrayRef array_ref(const char* name, std::vector<T>& a, FieldTraits traits) {
  ArrayRef ref;
  ref.name = name;
  ref.traits = traits;
  ref.kind = std::is_same_v<T, std::int64_t>   ? ArrayRef::Kind::int64
             : std::is_same_v<T, std::int32_t> ? ArrayRef::Kind::int32
             : std::is_same_v<T, double>       ? ArrayRef::Kind::scalar
             : sizeof(T) <= 3 * sizeof(double) ? ArrayRef::Kind::vector
                                               : ArrayRef::Kind::matrix;
  ref.doubles = std::is_integral_v<T> ? 0 : static_cast<int>(sizeof(T) / sizeof(double));
  ref.elem_size = static_cast<int>(sizeof(T));
  ref.vec = &a;
  ref.resize = &nrt::detail::resize_vector<T>;
  ref.data = &nrt::detail::vector_data<T>;
  return ref;
}
}  // namespace detail

/// r, id, gid, then every field of `p` in visit() order (what nrt::State registers, too).
template <class Fields>
std::vector<ArrayRef> array_refs(Fields& p) {
  std::vector<ArrayRef> out;
  out.push_back(detail::array_ref("r", p.r, FieldTraits{}));
  out.push_back(detail::array_ref("id", p.id, FieldTraits{}));
  out.push_back(detail::array_ref("gid", p.gid, FieldTraits{}));
  p.visit([&](const char* name, auto& a, FieldTraits tr) {
    out.push_back(detail::array_ref(name, a, tr));
  });
  return out;
}

}  // namespace nrt::mpi
