#pragma once
/// nrt::mpi::Comm and the message helpers every other part of the MPI layer uses: start-up and
/// shut-down, errors that stop all ranks with one message, agreement on a failure, and
/// point-to-point exchanges whose sizes are 64-bit (split into chunks under the int limit).
///
/// Needs: MPI (Open MPI 4.1 on Debian 12). Guarantees:
///   - `Session` calls MPI_Init_thread(FUNNELED) once and MPI_Finalize at the end;
///   - `fatal` prints "PROGRAM: error: rank R: MESSAGE" once (only the calling rank prints) and
///     stops every rank (MPI_Abort); use it for failures seen by one rank only;
///   - `first_failure(ok)` is collective: the lowest rank whose `ok` is false, or -1;
///   - `exchange` posts every send and receive (any byte count: chunks of at most 2^30 bytes with
///     one tag, which MPI keeps in order) and waits for all of them; sends to / receives from the
///     own rank are copied.
#include <mpi.h>

#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

namespace nrt::mpi {

/// MPI_Init_thread / MPI_Finalize for the lifetime of the object (no-op if MPI is already up).
class Session {
 public:
  Session(int& argc, char**& argv);
  ~Session();
  Session(const Session&) = delete;
  Session& operator=(const Session&) = delete;

 private:
  bool owns_ = false;
};

/// A communicator with its rank and size (MPI_COMM_WORLD by default).
struct Comm {
  MPI_Comm comm = MPI_COMM_WORLD;
  int rank = 0;
  int size = 1;
  static Comm world();
  bool root() const { return rank == 0; }
};

/// The program name used in messages ("case" until set).
void set_program(const std::string& name);

/// Prints "PROGRAM: error: rank R: message" on stderr (this rank only) and aborts every rank.
[[noreturn]] void fatal(const Comm& c, const std::string& message, int code = 1);

/// Collective: the lowest rank with ok == false, or -1 when every rank is ok.
int first_failure(const Comm& c, bool ok);

/// Collective: "" when `mine` is empty on every rank, else "rank R: MESSAGE" on every rank, with
/// R the lowest rank whose `mine` is not empty and MESSAGE that rank's `mine`.
std::string agree_error(const Comm& c, const std::string& mine);

/// One message of an exchange: `bytes` may exceed INT_MAX (it is sent in chunks).
struct Send {
  int peer;
  const void* data;
  std::size_t bytes;
};
struct Recv {
  int peer;
  void* data;
  std::size_t bytes;
};

/// Largest single MPI message the helpers post (bytes).
inline constexpr std::size_t max_chunk = std::size_t{1} << 30;

/// Posts all sends and receives (chunked) with `tag` and waits for them. Messages to self are
/// matched in order with receives from self and copied.
void exchange(const Comm& c, int tag, const std::vector<Send>& sends,
              const std::vector<Recv>& recvs);

/// Collective: counts[p] = what this rank sends to rank p; returns what each rank sends here.
std::vector<std::int64_t> alltoall_counts(const Comm& c, const std::vector<std::int64_t>& counts);

/// Collective sums / maxima of 64-bit integers.
std::int64_t sum_i64(const Comm& c, std::int64_t x);
std::int64_t max_i64(const Comm& c, std::int64_t x);
/// Collective: sum of x over the ranks below this one (0 on rank 0: MPI_Exscan leaves it
/// undefined).
std::int64_t exscan_i64(const Comm& c, std::int64_t x);

/// Message tags of the layer (distinct per kind of exchange).
enum Tag : int { tag_migrate = 101, tag_halo_counts, tag_halo, tag_refresh, tag_ring };

}  // namespace nrt::mpi
