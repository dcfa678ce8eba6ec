#pragma once

// The chunks of a resumable run as files, so an interrupted run (Ctrl-C,
// kill -9) resumes where it was and ends byte-identical to an uninterrupted
// one. Chunk k is three files in the folder: chunk-0000000k.csv, its rows as
// samples.csv writes them (without the header line), chunk-0000000k.forms,
// the forms.csv rows of every form its accepted samples have (each once), and
// chunk-0000000k.json, its aggregate (Aggregate::ToJson). Each is written
// atomically, the aggregate last: a chunk counts as done only once it exists.
// A chunk's files depend on nothing but the chunk, so chunk k is the same
// bytes whichever process made it (shards, MPI ranks, a resumed run); forms
// are listed once across chunks only when forms.csv is written.

#include <cstdint>
#include <string>
#include <utility>
#include <vector>

#include "sampler/sampler.h"

namespace coniectura::sampler {

class ChunkFileSink : public ChunkSink {
  public:
    // `dir` exists; `chunkSamples` is a multiple of ChunkSize(options);
    // `columns` are SampleColumns of the run's program and shapes.
    ChunkFileSink(std::string dir, int64_t chunkSamples, std::vector<std::string> columns);

    int64_t ChunkSamples() const override { return chunkSamples_; }
    // A chunk whose two files read back (through the samples.csv schema and
    // Aggregate::FromJson); an unreadable one is sampled again.
    [[nodiscard]] bool Resume(SampleChunk &chunk) override;
    [[nodiscard]] std::string Take(const SampleChunk &chunk, bool resumed) override;

    // (index, seed) of the accepted samples of every chunk taken, in order.
    const std::vector<std::pair<int64_t, uint64_t>> &Accepted() const { return accepted_; }
    int64_t ResumedChunks() const { return resumed_; }
    int64_t TakenChunks() const { return taken_; }

  private:
    std::string Path(int64_t index, const char *extension) const;

    std::string dir_;
    int64_t chunkSamples_;
    std::vector<std::string> columns_;
    std::vector<std::pair<int64_t, uint64_t>> accepted_;
    int64_t resumed_ = 0, taken_ = 0;
};

// samples.csv of a chunked run: the header for `columns`, then the rows of
// chunks 0 … count - 1 of `dir`.
std::string ChunkedSamplesCsv(const std::string &dir, int64_t count,
                              const std::vector<std::string> &columns);

// Writes forms.csv of a chunked run to `path` (atomically), streaming the
// forms files of chunks 0 … count - 1 of `dir` and keeping each form where it
// first appears (as FormLedger does in memory). Returns an error or "".
[[nodiscard]] std::string WriteChunkedForms(const std::string &dir, int64_t count,
                                            const std::string &path);

}  // namespace coniectura::sampler
