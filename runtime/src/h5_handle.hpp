#pragma once
// Shared by the serial and the MPI HDF5 code (io_hdf5.cpp, mpi/src/io_h5.cpp): an owning HDF5
// identifier, error printing off for a scope, and creation property lists without timestamps.
#include <hdf5.h>

#include <utility>

namespace nrt::io::h5 {

/// An HDF5 identifier closed by its close function.
class H5 {
 public:
  H5() = default;
  H5(hid_t id, herr_t (*close)(hid_t)) : id_(id), close_(close) {}
  H5(H5&& o) noexcept : id_(o.id_), close_(o.close_) { o.id_ = H5I_INVALID_HID; }
  H5& operator=(H5&& o) noexcept {
    std::swap(id_, o.id_);
    std::swap(close_, o.close_);
    return *this;
  }
  H5(const H5&) = delete;
  H5& operator=(const H5&) = delete;
  ~H5() { reset(); }
  bool reset() {
    const bool ok = id_ < 0 || close_(id_) >= 0;
    id_ = H5I_INVALID_HID;
    return ok;
  }
  explicit operator bool() const { return id_ >= 0; }
  hid_t get() const { return id_; }

 private:
  hid_t id_ = H5I_INVALID_HID;
  herr_t (*close_)(hid_t) = nullptr;
};

/// Silences HDF5's automatic error printing while it lives (errors become our messages).
class Quiet {
 public:
  Quiet() {
    H5Eget_auto2(H5E_DEFAULT, &func_, &data_);
    H5Eset_auto2(H5E_DEFAULT, nullptr, nullptr);
  }
  ~Quiet() { H5Eset_auto2(H5E_DEFAULT, func_, data_); }
  Quiet(const Quiet&) = delete;
  Quiet& operator=(const Quiet&) = delete;

 private:
  H5E_auto2_t func_ = nullptr;
  void* data_ = nullptr;
};

/// A creation property list of `cls` (H5P_DATASET_CREATE, H5P_GROUP_CREATE) that records no
/// access, modification or change times, so the same data give the same bytes on disk: output is
/// reproducible byte for byte, and so is the fuzz seed corpus written from it.
inline H5 untimed(hid_t cls) {
  H5 plist(H5Pcreate(cls), H5Pclose);
  if (plist) H5Pset_obj_track_times(plist.get(), false);
  return plist;
}

}  // namespace nrt::io::h5
