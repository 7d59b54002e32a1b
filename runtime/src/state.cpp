// nrt::StateBase: params and overrides, set-up errors, numerical failure messages.
#include <chrono>
#include <cmath>
#include <cstring>

#include <fmt/format.h>

#include "nrt/check.hpp"
#include "nrt/state_base.hpp"

namespace nrt {

namespace {
template <int B>
struct Blob {
  unsigned char b[B];
};

template <int B>
void gather(unsigned char* dst, const unsigned char* src, const int* perm, int count) {
  auto* out = reinterpret_cast<Blob<B>*>(dst);
  const auto* in = reinterpret_cast<const Blob<B>*>(src);
#pragma omp parallel for schedule(static) if (count > 16384)
  for (int k = 0; k < count; ++k) out[k] = in[perm[k]];
}

void gather_any(int size, unsigned char* dst, const unsigned char* src, const int* perm,
                int count) {
  switch (size) {
    case 4:
      return gather<4>(dst, src, perm, count);
    case 8:
      return gather<8>(dst, src, perm, count);
    case 16:
      return gather<16>(dst, src, perm, count);
    case 24:
      return gather<24>(dst, src, perm, count);
    case 32:
      return gather<32>(dst, src, perm, count);
    case 72:
      return gather<72>(dst, src, perm, count);
    default:
      for (int k = 0; k < count; ++k)
        std::memcpy(dst + static_cast<std::size_t>(k) * size,
                    src + static_cast<std::size_t>(perm[k]) * size, size);
  }
}
}  // namespace

void StateBase::resize_arrays(std::size_t size) {
  for (ArrayRef& a : arrays) a.resize(a.vec, size);
}

void StateBase::permute_arrays(const int* perm, int count) {
  static thread_local std::vector<unsigned char> scratch;
  for (ArrayRef& a : arrays) {
    const std::size_t bytes = static_cast<std::size_t>(count) * a.elem_size;
    if (scratch.size() < bytes) scratch.resize(bytes);
    auto* data = static_cast<unsigned char*>(a.data(a.vec));
    gather_any(a.elem_size, scratch.data(), data, perm, count);
    std::memcpy(data, scratch.data(), bytes);
  }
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
