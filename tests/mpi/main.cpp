// GoogleTest main for the MPI tests: MPI up for the whole run, output from rank 0 (other ranks
// print only their failures, prefixed with the rank), one exit code agreed by every rank.
#include <gtest/gtest.h>

#include <cstdio>

#include "nrt/mpi/comm.hpp"

namespace {
class RankFailures : public testing::EmptyTestEventListener {
 public:
  explicit RankFailures(int rank) : rank_(rank) {}
  void OnTestPartResult(const testing::TestPartResult& r) override {
    if (r.failed())
      std::fprintf(stderr, "rank %d: %s:%d: %s\n", rank_, r.file_name() ? r.file_name() : "?",
                   r.line_number(), r.summary());
  }

 private:
  int rank_;
};
}  // namespace

int main(int argc, char** argv) {
  nrt::mpi::Session session(argc, argv);
  testing::InitGoogleTest(&argc, argv);
  const nrt::mpi::Comm world = nrt::mpi::Comm::world();
  if (world.rank != 0) {
    auto& listeners = testing::UnitTest::GetInstance()->listeners();
    delete listeners.Release(listeners.default_result_printer());
    listeners.Append(new RankFailures(world.rank));
  }
  const int mine = RUN_ALL_TESTS();
  int worst = 0;
  MPI_Allreduce(&mine, &worst, 1, MPI_INT, MPI_MAX, MPI_COMM_WORLD);
  return worst;
}
