#pragma once

// N hypotheses in parallel. Sample i (i = 0, 1, …) derives with seed
// hash(study seed, i); samples are grouped in fixed chunks aggregated on their
// own and merged in chunk order, so every output is identical for any thread
// count. Memory holds the aggregate and one wave of chunks, never the
// geometry of the samples.

#include <cstdint>
#include <functional>
#include <string>
#include <unordered_set>
#include <vector>

#include "core/eval/interpreter.h"
#include "sampler/aggregate.h"
#include "sampler/evidence.h"
#include "sampler/table_rows.h"

namespace coniectura::sampler {

// The seed of sample `index` of a study seeded `studySeed`.
uint64_t SampleSeed(uint64_t studySeed, int64_t index);

struct SampleOptions;
// The chunk size in effect: options.chunkSize, or for 0 the power of two
// nearest n/32 clamped to 8..256 (a divisor of every multiple of 256).
int64_t ChunkSize(const SampleOptions &options);

struct SampleOptions {
    uint64_t seed = 0;
    int64_t n = 1000;            // accepted hypotheses wanted
    int threads = 0;             // 0: all cores
    eval::DeriveOptions derive;  // start rule, limits, attr overrides (seed is set per sample)
    std::vector<Evidence> evidence;
    // Samples aggregated together before merging; 0 picks one from n alone
    // (never from the thread count): 256, or fewer for small n so that even a
    // short run of expensive samples spreads over the threads.
    int64_t chunkSize = 0;
    // Rejection sampling gives up when fewer than 1 in `hopelessRate` samples
    // are accepted after `hopelessAfter` attempts, or after `maxAttempts`.
    int64_t hopelessAfter = 100'000;
    double hopelessRate = 1e-4;
    // It gives up at once when the first `failFastAfter` attempts (or more:
    // it looks at whole chunks) all failed with an error, none rejected by
    // the evidence: rules that always fail (runaway recursion, a shape
    // explosion). A study whose samples succeed with probability p stops so
    // with probability (1 - p)^100: 2.7e-5 for p = 10 %. 0: never.
    int64_t failFastAfter = 100;
    int64_t maxAttempts = 0;  // 0: n * 10,000 + hopelessAfter
    // Shard `shardIndex` of `shardCount` (job arrays, MPI ranks): only chunks
    // k with k % shardCount == shardIndex are sampled, each whole, until the
    // shard's accepted samples reach its share, ceil(n / shardCount) (or the
    // hopelessness rule stops it on its own counts). The run then holds those
    // chunks only; a resumed run over every shard's chunk files completes the
    // study (the chunks it needs and no shard made it samples itself, a last
    // chunk that a shard made whole it samples again up to the n-th).
    int shardIndex = 0, shardCount = 1;
};

struct SampleRun {
    Aggregate aggregate;
    int64_t attempts = 0;
    bool hopeless = false;  // stopped before reaching n accepted
    std::string stopReason;
    std::string error;  // the chunk sink failed (e.g. could not write); the run stopped
};

// Column names of samples.csv after index, seed, status: attrs (per initial
// shape when there are several: "name.attr"), then literal report keys.
std::vector<std::string> SampleColumns(const eval::Program &program,
                                       const std::vector<eval::InitialShape> &shapes);

// One distinct form (SampleRow::form): its (element hash, variant) pairs in
// leaf order.
struct FormRecord {
    uint64_t form = 0;
    std::vector<std::pair<uint64_t, uint64_t>> elements;
};

// A finished chunk: samples [index * size, index * size + rows.size()) of the
// run, their rows (every attempt, in index order), their aggregate, and the
// forms its accepted samples have, each once, in order of first appearance.
struct SampleChunk {
    int64_t index = 0;
    Aggregate aggregate;
    std::vector<SampleRow> rows;
    std::vector<FormRecord> forms;
};

// Which forms have been written: forms.csv lists each form once, where it
// first appears, so chunk k lists the forms no earlier chunk had. Chunks are
// taken in order, resumed or not, so the rows are the same for any thread
// count and after a resume.
class FormLedger {
  public:
    // Appends to `out` (when not null) the forms.csv rows of the chunk's new
    // forms, then notes every form of its rows as written.
    void Take(const SampleChunk &chunk, std::string *out);

  private:
    std::unordered_set<uint64_t> written_;
};

// Where a run's chunks go, in chunk order, never concurrently.
class ChunkSink {
  public:
    virtual ~ChunkSink() = default;
    // Samples per chunk: a multiple of ChunkSize(options), or 0 for ChunkSize
    // itself. A chunk is sampled in parallel pieces of ChunkSize(options),
    // merged in order.
    virtual int64_t ChunkSamples() const { return 0; }
    // Chunk `index` as an earlier run of the same inputs left it, filled into
    // `chunk` (whose aggregate is empty): true when there is one, so it is not
    // sampled again. Errors are data loss only: return false to resample.
    [[nodiscard]] virtual bool Resume(SampleChunk &chunk) {
        (void)chunk;
        return false;
    }
    // Takes a chunk (`resumed`: it came from Resume). Returns an error
    // message, or "": an error stops the run.
    [[nodiscard]] virtual std::string Take(const SampleChunk &chunk, bool resumed) = 0;
};

// Keeps every row, and forms.csv's rows, in memory (tests, small runs).
class MemorySink : public ChunkSink {
  public:
    [[nodiscard]] std::string Take(const SampleChunk &chunk, bool resumed) override;
    std::vector<SampleRow> rows;
    std::string forms;  // forms.csv without its header

  private:
    FormLedger ledger_;
};

// Hands every row (in index order) to `rows` and forms.csv's rows, chunk by
// chunk, to `forms` (when set).
class StreamSink : public ChunkSink {
  public:
    StreamSink(std::function<void(const SampleRow &)> rows,
               std::function<void(const std::string &)> forms = {})
        : rows_(std::move(rows)), forms_(std::move(forms)) {}
    [[nodiscard]] std::string Take(const SampleChunk &chunk, bool resumed) override;

  private:
    std::function<void(const SampleRow &)> rows_;
    std::function<void(const std::string &)> forms_;
    FormLedger ledger_;
};

// Runs the study: chunk after chunk until options.n samples are accepted
// (the last chunk stops at the n-th), the hopelessness rule stops it, or the
// sink fails. Chunks are fixed (chunk k holds samples from k * size) and
// merged in order, so every output is the same for any thread count; a wave
// of chunks is sampled at once. `progress` is called after each wave with
// (accepted, attempts). Neither it nor the sink is called concurrently.
[[nodiscard]] SampleRun RunSamples(const eval::Program &program,
                                   const std::vector<eval::InitialShape> &shapes,
                                   const SampleOptions &options, ChunkSink &sink,
                                   const std::function<void(int64_t, int64_t)> &progress = {});

// The same, handing every row (in index order) to `rows`.
[[nodiscard]] SampleRun RunSamples(const eval::Program &program,
                                   const std::vector<eval::InitialShape> &shapes,
                                   const SampleOptions &options,
                                   const std::function<void(const SampleRow &)> &rows,
                                   const std::function<void(int64_t, int64_t)> &progress = {});

// An empty aggregate for the program, shapes and options (for merging ranges).
Aggregate NewAggregate(const eval::Program &program, const std::vector<eval::InitialShape> &shapes,
                       const SampleOptions &options);

// An attr's initial expression for a run: its override, else its declaration.
const eval::CExpr &AttrInit(const eval::Program &program, int32_t slot,
                            const std::vector<eval::AttrOverride> &overrides);

// Whether an attr is continuous (values kept for histograms and KS) rather
// than discrete: its initial value is not a literal nor a stochastic choice
// among literals.
bool IsContinuousAttr(const eval::Program &program, int32_t slot,
                      const std::vector<eval::AttrOverride> &overrides);

// The declared distribution of a discrete attr: value (as text) -> probability.
// Empty for continuous attrs and attrs whose value depends on a case.
std::vector<std::pair<std::string, double>> DeclaredDistribution(
    const eval::Program &program, int32_t slot, const std::vector<eval::AttrOverride> &overrides);

}  // namespace coniectura::sampler
