#include "studies/ranks.h"

#include <cstdlib>

#include "core/base/module.h"
#include "studies/mpi/mpi_api.h"

namespace coniectura::studies {

namespace {

int EnvInt(const char *name) {
    const char *v = std::getenv(name);
    return v ? std::atoi(v) : 0;
}

class MpiRanks : public Ranks {
  public:
    MpiRanks(const mpi::Api *api, int rank, int size) : api_(api), rank_(rank), size_(size) {}
    ~MpiRanks() override { api_->finalize(); }
    int Rank() const override { return rank_; }
    int Size() const override { return size_; }
    void Barrier() override { api_->barrier(); }
    int MaxOf(int value) override { return api_->maxOf(value); }

  private:
    const mpi::Api *api_;
    int rank_, size_;
};

}  // namespace

bool LaunchedOnRanks() {
    // Open MPI's mpirun, then PMIx and Slurm's srun.
    return EnvInt("OMPI_COMM_WORLD_SIZE") > 1 || EnvInt("PMIX_SIZE") > 1 ||
           EnvInt("PMI_SIZE") > 1 || EnvInt("SLURM_NTASKS") > 1;
}

std::unique_ptr<Ranks> JoinRanks(int argc, char **argv, std::string *error) {
#ifdef CONIECTURA_MPI_MODULE
    std::string why;
    auto api = static_cast<const mpi::Api *>(
        base::LoadModule(CONIECTURA_MPI_FILE, CONIECTURA_MPI_MODULE, mpi::kEntryPoint, &why));
    if (!api || api->abiVersion != mpi::kAbiVersion) {
        if (error) *error = "the MPI module cannot be loaded; " + why;
        return nullptr;
    }
    int rank = 0, size = 1;
    if (api->init(&argc, &argv, &rank, &size) != 0) {
        if (error) *error = "MPI_Init failed";
        return nullptr;
    }
    return std::make_unique<MpiRanks>(api, rank, size);
#else
    (void)argc;
    (void)argv;
    if (error) {
        *error =
            "this build has no MPI (install libopenmpi-dev, e.g. with "
            "scripts/install-deps.sh, and build again)";
    }
    return nullptr;
#endif
}

}  // namespace coniectura::studies
