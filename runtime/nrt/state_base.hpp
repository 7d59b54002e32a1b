#pragma once
/// nrt::StateBase: the dimension-independent part of a running case (time, step, seed, particle
/// count, params and --set overrides, failure messages) and type-erased references to every
/// particle array and global, so that the cold work (output, restart, backups, sorting
/// permutations) is compiled once in libnrt.a instead of in every case. The small types of the
/// case contract (Format, Status, FieldTraits, GlobalKind, Range) live here too.
///
/// Needs: nothing case-specific. Guarantees: `param()` returns the --set value when one was given
/// (and marks it used, so unused --set names can be reported), else the default; failure reports
/// keep the first message only; `arrays` lists r, id, gid first, then Fields::visit's order.
#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

namespace nrt {

/// Output formats (`output ... as vtk | vtk_binary | hdf5 | none`).
enum class Format : std::uint8_t { vtk, vtk_binary, hdf5, none };

/// What Case::step returns: ok, or failed after a check reported a message.
enum class Status : std::uint8_t { ok, failed };

/// Per-array properties passed to Fields::visit's callback.
struct FieldTraits {
  bool antisymmetric = false;  ///< changes sign in a mirror ghost
  bool output = true;          ///< written to output files (needed for restart when true)
  /// Every step assigns it at every particle before reading it (nautc proves it): not state.
  /// Backups skip it, so after a failure it holds no known value and the last good state is
  /// written without it; a restart does not need it (missing from the file: zeros).
  bool transient = false;
};

/// Globals::visit's callback gets the kind of each global.
enum class GlobalKind : std::uint8_t { param, var };

/// A range of particle indices created by one particle set (Case::create).
struct Range {
  int begin = 0, end = 0;
  std::vector<const char*> from_file;  ///< snapshot sets: the fields read from the file
  bool contains(int i) const { return i >= begin && i < end; }
  /// True when field `name` came from the snapshot file (so its initial expression is skipped).
  bool loaded(const char* name) const;
};

/// A type-erased particle array (a std::vector<T> of the case).
struct ArrayRef {
  enum class Kind : std::uint8_t { int64, int32, scalar, vector, matrix };
  const char* name = "";
  FieldTraits traits{};
  Kind kind = Kind::scalar;
  int doubles = 0;    ///< doubles per element (1, D, D*D); 0 for the integer arrays
  int elem_size = 0;  ///< sizeof(T)
  void* vec = nullptr;
  void (*resize)(void* vec, std::size_t n) = nullptr;
  void* (*data)(void* vec) = nullptr;
  bool is_real() const { return doubles > 0; }
};

/// A type-erased global (a double, Vec or Mat member of the case's Globals).
struct GlobalRef {
  const char* name = "";
  GlobalKind kind = GlobalKind::var;
  double* data = nullptr;
  int components = 1;  ///< 1, D or D*D
};

class StateBase {
 public:
  StateBase() = default;
  StateBase(const StateBase&) = delete;  // arrays/globals point into the derived State
  StateBase& operator=(const StateBase&) = delete;

  int n = 0;               ///< real particles; arrays hold n + ghosts entries
  double t = 0.0;          ///< simulated time
  double dt = 0.0;         ///< this step's dt: the user's g.dt, clipped to hit output/end times
  std::int64_t step = 0;   ///< steps taken
  std::uint64_t seed = 0;  ///< random seed (case default, --seed, or the restart file's)

  /// A param's value: the --set override if given, else `default_value`. Records the param.
  double param(const char* name, double default_value);
  /// A set-up error (bad points file, radius above the cell size...): run() exits 1 with it.
  void setup_error(const std::string& message);
  /// A pair radius that has grown beyond the smallest cell width during the run (the cell list
  /// would miss the pairs farther apart than one cell): records the message, naming the pair, the
  /// radius, the cell and the time, and returns Status::failed (the run stops with exit 2 and its
  /// last good state, as for a non-finite value).
  Status radius_exceeded(const char* pair, double radius, double cell);
  bool has_error() const { return !error_.empty(); }
  const std::string& error() const { return error_; }
  void clear_error() { error_.clear(); }

  // ---- used by the runtime ----
  struct Override {
    std::string name;
    double value = 0.0;
    bool used = false;
  };
  struct ParamValue {
    std::string name;
    double value = 0.0;
    bool overridden = false;
  };
  std::vector<Override> overrides;  ///< from --set, in command-line order
  std::vector<ParamValue> params;   ///< filled by param() calls in Case::init
  std::vector<ArrayRef> arrays;     ///< r, id, gid, then every field (Fields::visit order)
  std::vector<GlobalRef> globals;   ///< Globals::visit order
  double* user_dt = nullptr;        ///< &Globals::dt
  std::int64_t next_id = 0;         ///< id of the next created particle
  std::int64_t removed = 0;         ///< particles removed through cutoff boundaries so far
  std::string source_dir = ".";     ///< base directory of relative particle-set files
  bool stale = true;                ///< the cell list must be rebuilt before the next pair pass
  bool transient_unknown = false;   ///< a backup was restored: outputs leave transient arrays out
  int dim = 0;

  /// Where the runtime's own time goes (filled when `profiling`, i.e. NRT_PROFILE is set; printed
  /// on stderr at the end of the run).
  struct Profile {
    double rebuild = 0, sort = 0, permute = 0, ghosts = 0, refresh = 0, moved = 0, backup = 0,
           output = 0;
    std::int64_t rebuilds = 0, refreshes = 0, backups = 0, outputs = 0;
  };
  Profile profile;
  bool profiling = false;

  void resize_arrays(std::size_t size);
  /// Applies a sort permutation (new k <- old perm[k]) to the first `count` entries of every array.
  void permute_arrays(const int* perm, int count);
  /// The same for the entries [begin, end) only: new k <- old perm[k - begin] (every perm entry
  /// in [begin, end)); the other entries stay.
  void permute_arrays(const int* perm, int begin, int end);
  /// Keeps the entries with keep[i] != 0 (stable) of the n real particles.
  void compact_arrays(const std::uint8_t* keep, int kept);
  /// Lowest-index non-finite value of any real-valued array among the n particles: reports it
  /// naming `equation` and returns false.
  bool check_all_finite(const char* equation);
  /// The id array (arrays[1]).
  const std::int64_t* ids() const;

 protected:
  void report_nonfinite(const char* equation, const char* name, int index, std::int64_t id,
                        const double* value, int components);
  bool check_dt(double value, const char* equation);
  std::string resolve(const char* path) const;

 private:
  std::string error_;
  std::vector<unsigned char> permute_scratch_;  // a small permuted range's gather buffer
};

/// Wall-clock seconds (steady clock), for profiles.
double wall_seconds();

namespace detail {
template <class T>
void resize_vector(void* v, std::size_t n) {
  static_cast<std::vector<T>*>(v)->resize(n);
}
template <class T>
void* vector_data(void* v) {
  return static_cast<std::vector<T>*>(v)->data();
}
}  // namespace detail

}  // namespace nrt
