// nrt::mpi: start-up, fatal errors, failure agreement and chunked exchanges.
#include "nrt/mpi/comm.hpp"

#include <algorithm>
#include <cstdio>
#include <cstring>

namespace nrt::mpi {
namespace {
std::string g_program = "case";
}

Session::Session(int& argc, char**& argv) {
  int up = 0;
  MPI_Initialized(&up);
  if (up) return;
  int provided = 0;
  MPI_Init_thread(&argc, &argv, MPI_THREAD_FUNNELED, &provided);
  MPI_Comm_set_errhandler(MPI_COMM_WORLD, MPI_ERRORS_ARE_FATAL);
  owns_ = true;
}

Session::~Session() {
  int down = 0;
  MPI_Finalized(&down);
  if (owns_ && !down) MPI_Finalize();
}

Comm Comm::world() {
  Comm c;
  MPI_Comm_rank(MPI_COMM_WORLD, &c.rank);
  MPI_Comm_size(MPI_COMM_WORLD, &c.size);
  return c;
}

void set_program(const std::string& name) {
  g_program = name;
}

void fatal(const Comm& c, const std::string& message, int code) {
  std::fprintf(stderr, "%s: error: rank %d: %s\n", g_program.c_str(), c.rank, message.c_str());
  std::fflush(stderr);
  MPI_Abort(c.comm, code);
  std::abort();  // MPI_Abort does not return
}

int first_failure(const Comm& c, bool ok) {
  int mine = ok ? c.size : c.rank, lowest = c.size;
  MPI_Allreduce(&mine, &lowest, 1, MPI_INT, MPI_MIN, c.comm);
  return lowest == c.size ? -1 : lowest;
}

std::string agree_error(const Comm& c, const std::string& mine) {
  const int bad = first_failure(c, mine.empty());
  if (bad < 0) return {};
  std::int64_t len = bad == c.rank ? static_cast<std::int64_t>(mine.size()) : 0;
  MPI_Bcast(&len, 1, MPI_INT64_T, bad, c.comm);
  len = std::min<std::int64_t>(len, 1 << 20);  // a message, not data
  std::string text = bad == c.rank ? mine.substr(0, static_cast<std::size_t>(len))
                                   : std::string(static_cast<std::size_t>(len), '\0');
  MPI_Bcast(text.data(), static_cast<int>(len), MPI_CHAR, bad, c.comm);
  return "rank " + std::to_string(bad) + ": " + text;
}

void exchange(const Comm& c, int tag, const std::vector<Send>& sends,
              const std::vector<Recv>& recvs) {
  std::vector<MPI_Request> req;
  std::vector<const Send*> self_sends;
  std::vector<const Recv*> self_recvs;
  auto chunks = [](std::size_t bytes, auto&& post) {
    for (std::size_t at = 0; at < bytes; at += max_chunk)
      post(at, static_cast<int>(std::min(max_chunk, bytes - at)));
  };
  for (const Recv& r : recvs) {
    if (r.peer == c.rank) {
      self_recvs.push_back(&r);
      continue;
    }
    chunks(r.bytes, [&](std::size_t at, int len) {
      req.emplace_back();
      MPI_Irecv(static_cast<char*>(r.data) + at, len, MPI_BYTE, r.peer, tag, c.comm, &req.back());
    });
  }
  for (const Send& s : sends) {
    if (s.peer == c.rank) {
      self_sends.push_back(&s);
      continue;
    }
    chunks(s.bytes, [&](std::size_t at, int len) {
      req.emplace_back();
      MPI_Isend(static_cast<const char*>(s.data) + at, len, MPI_BYTE, s.peer, tag, c.comm,
                &req.back());
    });
  }
  if (self_sends.size() != self_recvs.size()) fatal(c, "internal error: unmatched self message");
  for (std::size_t k = 0; k < self_sends.size(); ++k) {
    if (self_sends[k]->bytes != self_recvs[k]->bytes)
      fatal(c, "internal error: self message size mismatch");
    if (self_sends[k]->bytes > 0)
      std::memcpy(self_recvs[k]->data, self_sends[k]->data, self_sends[k]->bytes);
  }
  if (!req.empty()) MPI_Waitall(static_cast<int>(req.size()), req.data(), MPI_STATUSES_IGNORE);
}

std::vector<std::int64_t> alltoall_counts(const Comm& c, const std::vector<std::int64_t>& counts) {
  std::vector<std::int64_t> in(static_cast<std::size_t>(c.size), 0);
  MPI_Alltoall(counts.data(), 1, MPI_INT64_T, in.data(), 1, MPI_INT64_T, c.comm);
  return in;
}

std::int64_t sum_i64(const Comm& c, std::int64_t x) {
  std::int64_t out = 0;
  MPI_Allreduce(&x, &out, 1, MPI_INT64_T, MPI_SUM, c.comm);
  return out;
}

std::int64_t max_i64(const Comm& c, std::int64_t x) {
  std::int64_t out = 0;
  MPI_Allreduce(&x, &out, 1, MPI_INT64_T, MPI_MAX, c.comm);
  return out;
}

std::int64_t exscan_i64(const Comm& c, std::int64_t x) {
  std::int64_t out = 0;
  MPI_Exscan(&x, &out, 1, MPI_INT64_T, MPI_SUM, c.comm);
  return c.rank == 0 ? 0 : out;
}

}  // namespace nrt::mpi
