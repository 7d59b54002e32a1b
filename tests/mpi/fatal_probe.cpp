// nrt::mpi::fatal on one rank: the run must stop on every rank (the others wait in a barrier
// that never completes) with the message printed once, naming the rank (checked by CTest's
// regular expressions in tests/mpi/CMakeLists.txt).
#include "nrt/mpi/comm.hpp"

int main(int argc, char** argv) {
  nrt::mpi::Session session(argc, argv);
  const nrt::mpi::Comm c = nrt::mpi::Comm::world();
  nrt::mpi::set_program("fatal_probe");
  if (c.rank == c.size - 1) nrt::mpi::fatal(c, "boom: a bad file", 3);
  MPI_Barrier(c.comm);
  return 0;
}
