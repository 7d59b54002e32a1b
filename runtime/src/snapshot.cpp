// The output view, restart and backups over a StateBase's array and global references.
#include "snapshot.hpp"

#include <cstring>

#include <fmt/format.h>

namespace nrt {
namespace {

int vtk_components(ArrayRef::Kind kind) {
  return kind == ArrayRef::Kind::vector ? 3 : kind == ArrayRef::Kind::matrix ? 9 : 1;
}

void* data_of(const ArrayRef& a) {
  return a.data(a.vec);
}

}  // namespace

void fill_view(StateBase& s, io::SnapshotView& v) {
  v.dim = s.dim;
  v.n = static_cast<std::size_t>(s.n);
  v.r = static_cast<const double*>(data_of(s.arrays[0]));
  v.id = static_cast<const std::int64_t*>(data_of(s.arrays[1]));
  v.gid = static_cast<const std::int32_t*>(data_of(s.arrays[2]));
  v.fields.clear();
  for (std::size_t k = 3; k < s.arrays.size(); ++k) {
    const ArrayRef& a = s.arrays[k];
    if (!a.traits.output || (a.traits.transient && s.transient_unknown)) continue;
    v.fields.push_back(io::ArrayView{a.name, vtk_components(a.kind), a.doubles,
                                     static_cast<const double*>(data_of(a))});
  }
  v.globals.clear();
  for (const GlobalRef& g : s.globals) {
    io::Global gl;
    gl.name = g.name;
    gl.components = g.components;
    for (int c = 0; c < g.components; ++c) gl.value[c] = g.data[c];
    v.globals.push_back(gl);
  }
}

namespace {
std::string restore_globals(StateBase& s, const io::Snapshot& snap) {
  for (const GlobalRef& g : s.globals) {
    bool overridden = false;
    if (g.kind == GlobalKind::param)
      for (const auto& pv : s.params)
        overridden = overridden || (pv.name == g.name && pv.overridden);
    if (overridden) continue;  // --set wins over the file
    const io::Global* gl = snap.find_global(g.name);
    if (!gl) return fmt::format("the file has no value for global '{}'", g.name);
    if (gl->components != g.components)
      return fmt::format("global '{}' has {} components in the file, the case expects {}", g.name,
                         gl->components, g.components);
    for (int c = 0; c < g.components; ++c) g.data[c] = gl->value[c];
  }
  return {};
}
}  // namespace

std::string restore_state(StateBase& s, const io::Snapshot& snap) {
  if (snap.dim != s.dim) return fmt::format("a {}-D snapshot for a {}-D case", snap.dim, s.dim);
  if (std::string e = restore_globals(s, snap); !e.empty()) return e;
  s.n = static_cast<int>(snap.n);
  s.resize_arrays(snap.n);
  if (snap.n > 0) {
    std::memcpy(data_of(s.arrays[0]), snap.r.data(), snap.n * s.arrays[0].elem_size);
    std::memcpy(data_of(s.arrays[1]), snap.id.data(), snap.n * sizeof(std::int64_t));
    std::memcpy(data_of(s.arrays[2]), snap.gid.data(), snap.n * sizeof(std::int32_t));
  }
  for (std::size_t k = 3; k < s.arrays.size(); ++k) {
    const ArrayRef& a = s.arrays[k];
    const io::Array* src = snap.find_field(a.name);
    if (!src && a.traits.transient) {  // not state: the first step assigns it before reading it
      if (snap.n > 0) std::memset(data_of(a), 0, snap.n * a.elem_size);
      continue;
    }
    if (!src && std::strcmp(a.name, "nrt.list_r") == 0) {
      // the Verlet list's reference positions, from a build without the list (--no-fusion, an
      // older nautc for particles that never move): the list starts afresh from r, as at t = 0
      if (snap.n > 0) std::memcpy(data_of(a), snap.r.data(), snap.n * a.elem_size);
      continue;
    }
    if (!src)
      return fmt::format("the file has no field '{}'{}", a.name,
                         a.traits.output ? ""
                                         : " (the case's output leaves it out, so its files "
                                           "cannot be used to restart)");
    if (src->dim_components != a.doubles)
      return fmt::format(
          "field '{}' has {} components per particle in the file, the case "
          "expects {}",
          a.name, src->dim_components, a.doubles);
    if (snap.n > 0) std::memcpy(data_of(a), src->data.data(), snap.n * a.elem_size);
  }
  s.t = snap.time;
  s.step = snap.step;
  s.stale = true;
  return {};
}

std::string transient_names(const StateBase& s) {
  std::string names;
  for (const ArrayRef& a : s.arrays)
    if (a.traits.transient && a.traits.output)
      names += (names.empty() ? "" : ", ") + std::string(a.name);
  return names;
}

std::string without_transient(const StateBase& s) {
  const std::string names = s.transient_unknown ? transient_names(s) : std::string();
  if (names.empty()) return names;
  const bool one = names.find(',') == std::string::npos;
  return " (without " + names + ", not state: every step assigns " + (one ? "it" : "them") +
         " before reading " + (one ? "it" : "them") + ")";
}

void Backup::save(const StateBase& s) {
  arrays_.resize(s.arrays.size());
  bytes_ = 0;
  for (std::size_t k = 0; k < s.arrays.size(); ++k) {
    const ArrayRef& a = s.arrays[k];
    std::vector<unsigned char>& b = arrays_[k];
    if (a.traits.transient) {  // not state: load() leaves it as it is
      std::vector<unsigned char>().swap(b);
      continue;
    }
    b.resize(static_cast<std::size_t>(s.n) * a.elem_size);
    if (!b.empty()) std::memcpy(b.data(), data_of(a), b.size());
    bytes_ += b.size();
  }
  globals_.clear();
  for (const GlobalRef& g : s.globals)
    globals_.insert(globals_.end(), g.data, g.data + g.components);
  t_ = s.t;
  step_ = s.step;
  next_id_ = s.next_id;
  removed_ = s.removed;
  n_ = s.n;
}

void Backup::load(StateBase& s) const {
  s.n = n_;
  s.resize_arrays(static_cast<std::size_t>(n_));
  for (std::size_t k = 0; k < s.arrays.size(); ++k)
    if (!arrays_[k].empty())
      std::memcpy(data_of(s.arrays[k]), arrays_[k].data(), arrays_[k].size());
  std::size_t at = 0;
  for (const GlobalRef& g : s.globals)
    for (int c = 0; c < g.components; ++c) g.data[c] = globals_[at++];
  s.t = t_;
  s.step = step_;
  s.next_id = next_id_;
  s.removed = removed_;
  s.stale = true;
  s.transient_unknown = true;
}

}  // namespace nrt
