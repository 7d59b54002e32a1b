// nrt::mpi: the exact accumulator, NaN-aware maxima and the ring shift.
#include "nrt/mpi/reduce.hpp"

#include <algorithm>

namespace nrt::mpi {

void ExactSum::merge(const ExactSum& o) {
  ExactSum b = o;
  b.normalise();
  normalise();
  for (int k = 0; k < limbs; ++k) digit_[k] += b.digit_[k];
  nan_ += o.nan_;
  pos_inf_ += o.pos_inf_;
  neg_inf_ += o.neg_inf_;
  normalise();
}

void ExactSum::normalise() {
  for (int k = 0; k + 1 < limbs; ++k) {
    const std::int64_t carry = digit_[k] >> 32;  // floor division by 2^32
    digit_[k] -= carry * (std::int64_t{1} << 32);
    digit_[k + 1] += carry;
  }
  adds_ = 0;
}

double ExactSum::value() const {
  if (nan_ > 0 || (pos_inf_ > 0 && neg_inf_ > 0)) return std::numeric_limits<double>::quiet_NaN();
  if (pos_inf_ > 0) return std::numeric_limits<double>::infinity();
  if (neg_inf_ > 0) return -std::numeric_limits<double>::infinity();
  ExactSum a = *this;
  a.normalise();
  const bool neg = a.digit_[limbs - 1] < 0;
  if (neg) {
    for (auto& d : a.digit_) d = -d;
    a.normalise();
  }
  int top = limbs - 1;
  while (top >= 0 && a.digit_[top] == 0) --top;
  if (top < 0) return 0.0;
  // The top three digits (96 bits, the leading one non-zero) and a sticky bit for the rest.
  auto digit = [&](int k) { return k >= 0 ? static_cast<std::uint64_t>(a.digit_[k]) : 0u; };
  uint128 v = (static_cast<uint128>(digit(top)) << 64) |
              (static_cast<uint128>(digit(top - 1)) << 32) | digit(top - 2);
  bool sticky = false;
  for (int k = top - 3; k >= 0 && !sticky; --k) sticky = a.digit_[k] != 0;
  int bits = 0;
  for (uint128 t = v; t != 0; t >>= 1) ++bits;
  const int shift = std::max(0, bits - 64);
  if (shift > 0) {
    const uint128 mask = (static_cast<uint128>(1) << shift) - 1;
    sticky = sticky || (v & mask) != 0;
    v >>= shift;
  }
  auto u = static_cast<std::uint64_t>(v);
  if (sticky) u |= 1u;  // below the rounding bit: breaks ties the right way
  const double mag = std::ldexp(static_cast<double>(u), 32 * (top - 2) + bias + shift);
  return neg ? -mag : mag;
}

void ExactSum::allreduce(const Comm& c) {
  allreduce(c, this, 1);
}

void ExactSum::allreduce(const Comm& c, ExactSum* sums, int count) {
  constexpr int w = limbs + 3;
  std::vector<std::int64_t> local(static_cast<std::size_t>(count) * w), global(local.size());
  for (int q = 0; q < count; ++q) {
    sums[q].normalise();
    std::int64_t* p = &local[static_cast<std::size_t>(q) * w];
    std::copy(sums[q].digit_.begin(), sums[q].digit_.end(), p);
    p[limbs] = sums[q].nan_;
    p[limbs + 1] = sums[q].pos_inf_;
    p[limbs + 2] = sums[q].neg_inf_;
  }
  MPI_Allreduce(local.data(), global.data(), static_cast<int>(local.size()), MPI_INT64_T, MPI_SUM,
                c.comm);
  for (int q = 0; q < count; ++q) {
    const std::int64_t* p = &global[static_cast<std::size_t>(q) * w];
    std::copy(p, p + limbs, sums[q].digit_.begin());
    sums[q].nan_ = p[limbs];
    sums[q].pos_inf_ = p[limbs + 1];
    sums[q].neg_inf_ = p[limbs + 2];
    sums[q].normalise();
  }
}

namespace detail {
double max_all(const Comm& c, double local) {
  const bool nan = local != local;
  double in[2] = {nan ? -std::numeric_limits<double>::infinity() : local, nan ? 1.0 : 0.0};
  double out[2] = {0, 0};
  MPI_Allreduce(in, out, 2, MPI_DOUBLE, MPI_MAX, c.comm);
  return out[1] > 0 ? std::numeric_limits<double>::quiet_NaN() : out[0];
}
}  // namespace detail

void ring_shift(const Comm& c, const std::vector<double>& out, std::vector<double>& in,
                std::int64_t in_doubles, std::vector<MPI_Request>& req) {
  const int right = (c.rank + 1) % c.size, left = (c.rank - 1 + c.size) % c.size;
  in.resize(static_cast<std::size_t>(in_doubles));
  const std::size_t per = max_chunk / sizeof(double);
  for (std::size_t at = 0; at < in.size(); at += per) {
    req.emplace_back();
    MPI_Irecv(in.data() + at, static_cast<int>(std::min(per, in.size() - at)), MPI_DOUBLE, left,
              tag_ring, c.comm, &req.back());
  }
  for (std::size_t at = 0; at < out.size(); at += per) {
    req.emplace_back();
    MPI_Isend(out.data() + at, static_cast<int>(std::min(per, out.size() - at)), MPI_DOUBLE, right,
              tag_ring, c.comm, &req.back());
  }
}

}  // namespace nrt::mpi
