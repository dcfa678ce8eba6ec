// The MPI module (studies/ranks.h): the few MPI calls a study run needs, in a
// shared object of its own, loaded only when mpirun started the process.

#include <mpi.h>

#include "studies/mpi/mpi_api.h"

namespace coniectura::studies::mpi {

namespace {

int Init(int *argc, char ***argv, int *rank, int *size) {
    int initialized = 0;
    MPI_Initialized(&initialized);
    if (!initialized && MPI_Init(argc, argv) != MPI_SUCCESS) return 1;
    if (MPI_Comm_rank(MPI_COMM_WORLD, rank) != MPI_SUCCESS) return 1;
    if (MPI_Comm_size(MPI_COMM_WORLD, size) != MPI_SUCCESS) return 1;
    return 0;
}

void Barrier() {
    MPI_Barrier(MPI_COMM_WORLD);
}

int MaxOf(int value) {
    int out = value;
    MPI_Allreduce(&value, &out, 1, MPI_INT, MPI_MAX, MPI_COMM_WORLD);
    return out;
}

void Finalize() {
    int finalized = 0;
    MPI_Finalized(&finalized);
    if (!finalized) MPI_Finalize();
}

const Api kApi{kAbiVersion, Init, Barrier, MaxOf, Finalize};

}  // namespace

}  // namespace coniectura::studies::mpi

extern "C" __attribute__((visibility("default"))) const void *coniectura_mpi_api() {
    return &coniectura::studies::mpi::kApi;
}
