#pragma once

// The processes of one study run. Started by `mpirun -n R`, a run is R ranks
// of one MPI job: each samples its share of the chunks (rank r is shard r of
// R) into the shared output folder, then rank 0 finishes the study as a
// resumed run would. MPI itself lives in libconiectura_mpi.so, loaded only
// when the process was started by mpirun, so no other command maps it.

#include <memory>
#include <string>

namespace coniectura::studies {

class Ranks {
  public:
    virtual ~Ranks() = default;
    virtual int Rank() const = 0;
    virtual int Size() const = 0;
    // Returns once every rank has called it.
    virtual void Barrier() = 0;
    // The largest `value` any rank passed (every rank gets it): exit codes.
    virtual int MaxOf(int value) = 0;
};

// True when an MPI launcher (mpirun, srun) started this process with more
// than one rank.
bool LaunchedOnRanks();

// The ranks of this process's MPI job (MPI_Init on first call); nullptr when
// MPI cannot be used, with why in *error (this build has no MPI, or the
// module cannot be loaded).
std::unique_ptr<Ranks> JoinRanks(int argc, char **argv, std::string *error);

}  // namespace coniectura::studies
