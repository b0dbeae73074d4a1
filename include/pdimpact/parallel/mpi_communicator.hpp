#pragma once
// The communicator comm:: calls use now (MPI_COMM_WORLD or this rank's group), for the few
// places that call MPI or parallel HDF5 directly.
#include <mpi.h>

namespace pdimpact::comm {

MPI_Comm communicator();

}  // namespace pdimpact::comm
