#pragma once

// `coniectura study run STUDY.toml`: the product's main job. Loads and checks
// the study (nothing is written before it is known to be valid), samples in
// resumable chunks, writes the tables, pictures, exports, provenance and the
// report into the output folder.

#include <optional>
#include <string>
#include <utility>
#include <vector>

namespace coniectura::studies {

struct RunOptions {
    std::string output;  // default: out/<study name>
    bool resume = false;
    bool quiet = false;
    bool json = false;  // a machine-readable summary on stdout at the end
    int threads = -1;   // -1: the study's setting
    std::string command;
    // `--shard I/N`: sample only shard I of N into the output's chunk files
    // (job arrays, MPI ranks), no tables; `study merge` completes the study.
    int shardIndex = 0, shardCount = 0;  // 0: not sharded
};

// Returns the process exit code (see cli.h).
[[nodiscard]] int RunStudy(const std::string &studyPath, const RunOptions &options);

// `coniectura study merge DIR…`: the chunk files of every shard folder (each
// written by `study run --shard`) gathered into `options.output` (default:
// the first folder), then the study they name resumed there: tables,
// pictures and report byte-identical to a single run's (provenance aside).
[[nodiscard]] int MergeShards(const std::vector<std::string> &dirs, RunOptions options);

// The first step of a run alone: checks the study and opens its output's
// chunk folder as RunStudy would (emptied unless resuming or sharding).
// Returns 0 or the exit code, with the diagnostics printed.
[[nodiscard]] int OpenStudyOutput(const std::string &studyPath, const RunOptions &options);

// `mpirun -n R coniectura study run …`: this process is one rank of R. Rank
// 0 opens the output, every rank samples its shard (rank r is shard r of R)
// into the shared output folder, then rank 0 finishes the study as a resumed
// run (tables, pictures, report). Returns the process exit code; every rank
// fails when one does.
[[nodiscard]] int RunStudyOnRanks(const std::string &studyPath, RunOptions options, int argc,
                                  char **argv);

// "I/N" with 0 <= I < N: the shard; nothing when malformed.
std::optional<std::pair<int, int>> ParseShard(const std::string &text);

struct Prepared;
// `coniectura render`: samples `p.study.n` hypotheses and writes one
// thumbnail each, the contact sheet and the label maps into `dir` (no tables,
// no report). `p` is a study made in memory from the command line and
// prepared (PrepareStudy). Returns the process exit code.
[[nodiscard]] int RenderHypotheses(const Prepared &p, const std::string &dir, bool quiet);

// Checks a study file and everything it names without running it; prints
// the diagnostics and returns the process exit code.
[[nodiscard]] int CheckStudy(const std::string &studyPath, bool quiet = false);

}  // namespace coniectura::studies
