// Distributing an experiment's trials over MPI ranks, when texplore is built
// with MPI and launched by mpirun. Without MPI every function is a no-op and
// the process is the only rank.
#pragma once

#include "texplore/core/experiment.hpp"

namespace texplore::mpi {

bool compiled();
// Initialises MPI when this process was started by mpirun/mpiexec (and the
// world has more than one rank). Returns whether MPI is in use.
bool init_if_launched(int* argc, char*** argv);
bool active();
int rank();
int size();
void finalize();
// The local rank and how many ranks share this host (for the default --jobs).
int local_size();
// Ranks other than 0: receive the experiment from rank 0, run the trials it
// hands out and send them back. Returns the exit status.
int serve(const ExperimentOptions& options);
// Rank 0: tell the other ranks there is nothing to run (after an error).
void cancel();

}  // namespace texplore::mpi
