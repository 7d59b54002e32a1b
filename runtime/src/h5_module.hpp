#pragma once
/// The HDF5 half of the runtime as a loadable module (not part of the runtime's interface).
///
/// Debian's libhdf5 and what it links (libcurl, gnutls, krb5, ...) cost every process ~8.4 MiB of
/// resident memory and their start-up, whether or not the case writes or reads an .h5. So the
/// serial runtime keeps its HDF5 code (io_hdf5.cpp) in lib/libnrt_hdf5.so, which libnrt.a loads
/// (io_hdf5_load.cpp) the first time an HDF5 series is opened or an .h5 snapshot is read. The
/// MPI flavour (lib/mpi/libnrt.a) links parallel HDF5 anyway and compiles io_hdf5.cpp in
/// (NRT_HDF5_LINKED): there h5_module() returns the table directly.
///
/// Needs: the module beside libnrt.a, found through the executable's run path (nautc and the
/// runtime's CMake set it), or NRT_HDF5_MODULE naming the file.
/// Guarantees: the same behaviour as a direct link; when the module cannot be loaded, every HDF5
/// entry point returns an Error that says why (dlerror), and nothing else is affected.
#include <cstdint>
#include <map>
#include <optional>
#include <string>
#include <variant>

#include "nrt/io.hpp"

namespace nrt::io::detail {

/// The module's entry points (H5Series's state is passed in: path and the .xdmf's grids).
struct H5Module {
  int version;  ///< kH5ModuleVersion of the module's build
  std::optional<Error> (*open_series)(const std::string& h5_path, bool keep_existing,
                                      std::map<std::int64_t, std::string>& grids);
  std::optional<Error> (*append_series)(const std::string& h5_path, const SnapshotView& s,
                                        std::map<std::int64_t, std::string>& grids);
  std::variant<Snapshot, Error> (*read)(const std::string& path, const std::string& group);
};
inline constexpr int kH5ModuleVersion = 1;

/// The loaded module (loaded once, thread-safe), or nullptr with `why` set to the reason.
const H5Module* h5_module(std::string* why);

}  // namespace nrt::io::detail

/// The module's one exported symbol.
extern "C" const nrt::io::detail::H5Module* nrt_hdf5_module();
