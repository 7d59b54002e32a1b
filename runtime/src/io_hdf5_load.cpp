// Loads lib/libnrt_hdf5.so on first use (h5_module.hpp) and forwards H5Series and the .h5 reader
// to it. The MPI flavour links io_hdf5.cpp in (NRT_HDF5_LINKED) and uses it directly.
#include <dlfcn.h>

#include <cstdlib>
#include <mutex>

#include <fmt/format.h>

#include "h5_module.hpp"
#include "io_detail.hpp"

namespace nrt::io {
namespace detail {

namespace {

#ifndef NRT_HDF5_LINKED
struct Loaded {
  const H5Module* module = nullptr;
  std::string why;
};

/// dlopen of NRT_HDF5_MODULE, else of libnrt_hdf5.so through the executable's run path.
Loaded load() {
  const char* env = std::getenv("NRT_HDF5_MODULE");
  const std::string name = env && *env ? env : "libnrt_hdf5.so";
  void* handle = ::dlopen(name.c_str(), RTLD_NOW | RTLD_LOCAL);
  if (!handle) {
    const char* e = ::dlerror();
    return {nullptr, fmt::format("cannot load the runtime's HDF5 module: {}", e ? e : name)};
  }
  using Entry = const H5Module* (*)();
  auto entry = reinterpret_cast<Entry>(::dlsym(handle, "nrt_hdf5_module"));
  const H5Module* m = entry ? entry() : nullptr;
  if (!m || m->version != kH5ModuleVersion)
    return {nullptr, fmt::format("the runtime's HDF5 module '{}' does not match this runtime "
                                 "(rebuild or reinstall Nauticle)",
                                 name)};
  return {m, {}};
}
#endif

}  // namespace

const H5Module* h5_module(std::string* why) {
#ifdef NRT_HDF5_LINKED
  (void)why;
  return nrt_hdf5_module();
#else
  static std::once_flag once;
  static Loaded loaded;
  std::call_once(once, [] { loaded = load(); });
  if (!loaded.module && why) *why = loaded.why;
  return loaded.module;
#endif
}

std::variant<Snapshot, Error> read_h5(const std::string& path, const std::string& group) {
  std::string why;
  const H5Module* m = h5_module(&why);
  if (!m) return Error{fmt::format("cannot read '{}': {}", path, why)};
  return m->read(path, group);
}

}  // namespace detail

std::optional<Error> H5Series::open(const std::string& h5_path, bool keep_existing) {
  path_.clear();
  grids_.clear();
  std::string why;
  const detail::H5Module* m = detail::h5_module(&why);
  if (!m) return Error{fmt::format("cannot write '{}': {}", h5_path, why)};
  if (auto e = m->open_series(h5_path, keep_existing, grids_)) return e;
  path_ = h5_path;
  return std::nullopt;
}

std::optional<Error> H5Series::append(const SnapshotView& s) {
  if (path_.empty()) return Error{"cannot append to an HDF5 series that is not open"};
  std::string why;
  const detail::H5Module* m = detail::h5_module(&why);
  if (!m) return Error{fmt::format("cannot write '{}': {}", path_, why)};
  return m->append_series(path_, s, grids_);
}

void H5Series::close() {
  path_.clear();
  grids_.clear();
}

}  // namespace nrt::io
