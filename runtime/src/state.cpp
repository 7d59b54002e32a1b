// nrt::StateBase: params and overrides, set-up errors, numerical failure messages.
#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdint>
#include <cstring>

#include <fmt/format.h>

#include "nrt/check.hpp"
#include "nrt/parallel.hpp"
#include "nrt/state_base.hpp"

namespace nrt {

namespace {
template <int B>
struct Blob {
  unsigned char b[B];
};

/// a[k] <- a[base + perm[k]] for k < count, in place (perm's entries are base + [0, count)):
/// each cycle of the permutation is walked once (`done`: one bit per entry, cleared by the
/// caller). Pure data movement, so the result is the same bits as a gather into a copy.
template <class T>
void permute_cycles(T* a, const int* perm, int count, int base, std::uint64_t* done) {
  for (int s = 0; s < count; ++s) {
    if ((done[s >> 6] >> (s & 63) & 1u) != 0u) continue;
    done[s >> 6] |= std::uint64_t{1} << (s & 63);
    if (perm[s] - base == s) continue;
    const T first = a[s];
    int k = s;
    for (int next = perm[k] - base; next != s; next = perm[k] - base) {
      a[k] = a[next];
      done[next >> 6] |= std::uint64_t{1} << (next & 63);
      k = next;
    }
    a[k] = first;
  }
}

/// The permutation's arguments: the new k <- old perm[k - begin] for k in [begin, begin + count).
struct PermRange {
  const int* perm;
  int begin, count;
};

/// In place by cycles (`done`), or with a `scratch` of count entries: a gather, then one copy
/// back (faster for a short range).
template <int B>
void permute_blobs(unsigned char* data, PermRange p, std::uint64_t* done, unsigned char* scratch) {
  auto* a = reinterpret_cast<Blob<B>*>(data);
  if (scratch == nullptr) return permute_cycles(a + p.begin, p.perm, p.count, p.begin, done);
  auto* t = reinterpret_cast<Blob<B>*>(scratch);
  for (int k = 0; k < p.count; ++k) t[k] = a[p.perm[k]];
  std::memcpy(a + p.begin, t, static_cast<std::size_t>(p.count) * B);
}

void permute_any(int size, unsigned char* data, PermRange p, std::uint64_t* done,
                 unsigned char* scratch = nullptr) {
  const int* perm = p.perm;
  const int count = p.count;
  switch (size) {
    case 4:
      return permute_blobs<4>(data, p, done, scratch);
    case 8:
      return permute_blobs<8>(data, p, done, scratch);
    case 16:
      return permute_blobs<16>(data, p, done, scratch);
    case 24:
      return permute_blobs<24>(data, p, done, scratch);
    case 32:
      return permute_blobs<32>(data, p, done, scratch);
    case 72:
      return permute_blobs<72>(data, p, done, scratch);
    default: {
      std::vector<unsigned char> copy(static_cast<std::size_t>(count) * size);
      for (int k = 0; k < count; ++k)
        std::memcpy(copy.data() + static_cast<std::size_t>(k) * size,
                    data + static_cast<std::size_t>(perm[k]) * size, size);
      std::memcpy(data + static_cast<std::size_t>(p.begin) * size, copy.data(), copy.size());
    }
  }
}
}  // namespace

void StateBase::resize_arrays(std::size_t size) {
  for (ArrayRef& a : arrays) a.resize(a.vec, size);
}

void StateBase::permute_arrays(const int* perm, int count) {
  permute_arrays(perm, 0, count);
}

void StateBase::permute_arrays(const int* perm, int begin, int end) {
  // In place, one array per thread (no copy of any array; each thread its own bit set).
  const int na = static_cast<int>(arrays.size());
  const int count = end - begin;
  const std::size_t words = (static_cast<std::size_t>(count) + 63) / 64;
  if (count <= 4096) {  // a few moved particles' range: a gather each, no thread team
    std::size_t widest = 0;
    for (const ArrayRef& a : arrays) widest = std::max<std::size_t>(widest, a.elem_size);
    permute_scratch_.resize(widest * static_cast<std::size_t>(count));
    for (ArrayRef& a : arrays)
      permute_any(a.elem_size, static_cast<unsigned char*>(a.data(a.vec)),
                  PermRange{perm, begin, count}, nullptr, permute_scratch_.data());
    return;
  }
  parallel_run(count > 4096, [&] {
    std::vector<std::uint64_t> done(words);
#pragma omp for schedule(dynamic, 1) nowait
    for (int k = 0; k < na; ++k) {
      std::fill(done.begin(), done.end(), 0);
      ArrayRef& a = arrays[k];
      permute_any(a.elem_size, static_cast<unsigned char*>(a.data(a.vec)),
                  PermRange{perm, begin, count}, done.data());
    }
  });
}

void StateBase::compact_arrays(const std::uint8_t* keep, int kept) {
  for (ArrayRef& a : arrays) {
    auto* data = static_cast<unsigned char*>(a.data(a.vec));
    const std::size_t size = a.elem_size;
    int w = 0;
    for (int i = 0; i < n; ++i) {
      if (!keep[i]) continue;
      if (w != i) std::memcpy(data + w * size, data + i * size, size);
      ++w;
    }
    a.resize(a.vec, kept);
  }
  removed += n - kept;
  n = kept;
}

const std::int64_t* StateBase::ids() const {
  return static_cast<const std::int64_t*>(arrays[1].data(arrays[1].vec));
}

bool StateBase::check_all_finite(const char* equation) {
  for (const ArrayRef& a : arrays) {
    if (!a.is_real()) continue;
    const double* d = static_cast<const double*>(a.data(a.vec));
    const std::size_t total = static_cast<std::size_t>(n) * a.doubles;
    for (std::size_t k = 0; k < total; ++k) {
      if (is_finite(d[k])) continue;
      const int i = static_cast<int>(k / a.doubles);
      report_nonfinite(equation, a.name, i, ids()[i], d + static_cast<std::size_t>(i) * a.doubles,
                       a.doubles);
      return false;
    }
  }
  return true;
}

double wall_seconds() {
  return std::chrono::duration<double>(std::chrono::steady_clock::now().time_since_epoch()).count();
}

bool Range::loaded(const char* name) const {
  for (const char* f : from_file)
    if (std::strcmp(f, name) == 0) return true;
  return false;
}

double StateBase::param(const char* name, double default_value) {
  ParamValue pv{name, default_value, false};
  // The last --set of a name wins.
  for (auto it = overrides.rbegin(); it != overrides.rend(); ++it) {
    if (it->name != name) continue;
    pv.value = it->value;
    pv.overridden = true;
    break;
  }
  for (Override& o : overrides)
    if (o.name == name) o.used = true;
  for (ParamValue& known : params)
    if (known.name == name) {
      known = pv;
      return pv.value;
    }
  params.push_back(pv);
  return pv.value;
}

void StateBase::setup_error(const std::string& message) {
  if (error_.empty()) error_ = message;
}

Status StateBase::radius_exceeded(const char* pair, double radius, double cell) {
  setup_error(
      fmt::format("{}: the interaction radius has grown to {} at t = {} (step {}), beyond "
                  "the cell size {}: pairs more than one cell apart would be missed (use "
                  "a cell at least as large as the largest radius)",
                  pair, radius, t, step + 1, cell));
  return Status::failed;
}

namespace {
std::string format_value(const double* v, int components) {
  if (components == 1) return fmt::format("{}", v[0]);
  std::string s = "[";
  for (int k = 0; k < components; ++k) s += fmt::format("{}{}", k ? ", " : "", v[k]);
  return s + "]";
}
}  // namespace

void StateBase::report_nonfinite(const char* equation, const char* name, int index, std::int64_t id,
                                 const double* value, int components) {
  if (!error_.empty()) return;
  const std::string what = format_value(value, components);
  if (index < 0) {
    error_ = fmt::format("{} made global '{}' non-finite ({} = {}) at step {}, t = {}", equation,
                         name, name, what, step, t);
    if (n == 0 && removed > 0)  // the likely cause: a max/min/mean over no particles
      error_ += fmt::format(
          " (no particles are left: {} left through the cutoff boundaries; a "
          "max or min over none is -inf or +inf, a mean NaN)",
          removed);
  } else {
    error_ =
        fmt::format("{} made field '{}' non-finite for particle id {} ({} = {}) at step {}, t = {}",
                    equation, name, id, name, what, step, t);
  }
}

bool StateBase::check_dt(double user_dt, const char* equation) {
  if (user_dt > 0.0 && is_finite(user_dt)) return true;
  if (error_.empty()) {
    error_ = fmt::format("{} set dt = {} at step {}, t = {} (dt must be positive and finite)",
                         equation, user_dt, step, t);
  }
  return false;
}

std::string StateBase::resolve(const char* path) const {
  if (path[0] == '/' || source_dir.empty()) return path;
  return source_dir + "/" + path;
}

}  // namespace nrt
