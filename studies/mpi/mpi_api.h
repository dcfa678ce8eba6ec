#pragma once

// Internal to studies: the table of functions libconiectura_mpi.so exports
// (studies/ranks.h is the interface the rest of the project uses).

#include <cstdint>

namespace coniectura::studies::mpi {

// Bumped whenever Api changes; the loader refuses a module of another version.
inline constexpr uint32_t kAbiVersion = 1;

struct Api {
    uint32_t abiVersion = kAbiVersion;
    int (*init)(int *argc, char ***argv, int *rank, int *size);  // 0: joined
    void (*barrier)();
    int (*maxOf)(int value);
    void (*finalize)();
};

inline constexpr const char *kEntryPoint = "coniectura_mpi_api";

}  // namespace coniectura::studies::mpi
