#pragma once
/// Whole-state operations on a StateBase's type-erased arrays and globals (runtime-internal):
/// the output view, restoring from a snapshot (--restart), and in-memory backups.
#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

#include "nrt/io.hpp"
#include "nrt/state_base.hpp"

namespace nrt {

/// r, id, gid, the fields with traits.output and every global of the current state; after a
/// backup was restored (s.transient_unknown) without the transient fields.
void fill_view(StateBase& s, io::SnapshotView& v);

/// --restart: globals (vars, and params not given by --set), r, id, gid and every field, time and
/// step (a transient field the file lacks is set to 0). Returns an error message or "".
std::string restore_state(StateBase& s, const io::Snapshot& snap);

/// The names of the transient output fields, "F, M" ("" when there are none).
std::string transient_names(const StateBase& s);

/// What a failure message adds after the file that holds the last good state when that state
/// was written after a restored backup (s.transient_unknown), i.e. without the transient
/// fields: " (without F, M, not state: every step assigns them before reading them)", else "".
std::string without_transient(const StateBase& s);

/// A copy of the whole state in memory (arrays' real entries, globals, time, step, counters),
/// without the transient arrays (traits.transient: every step assigns them before reading them).
/// load() leaves those arrays' values as they are (sized to the restored count) and sets
/// s.transient_unknown.
class Backup {
 public:
  void save(const StateBase& s);
  void load(StateBase& s) const;
  std::size_t bytes() const { return bytes_; }

 private:
  std::vector<std::vector<unsigned char>> arrays_;
  std::vector<double> globals_;
  double t_ = 0.0;
  std::int64_t step_ = 0, next_id_ = 0, removed_ = 0;
  int n_ = 0;
  std::size_t bytes_ = 0;
};

}  // namespace nrt
