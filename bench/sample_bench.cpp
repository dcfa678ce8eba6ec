// Sampling speed with full aggregation (variants, sizes, hypotheses) and the
// per-sample records (samples.csv rows with their form, forms.csv):
// hypotheses per second on 1 and 2 threads, and the parallel efficiency. Figures go to
// bench/README.md.
#include <benchmark/benchmark.h>

#include "bench/bench_util.h"
#include "core/eval/compile.h"
#include "sampler/sampler.h"

using namespace coniectura;

using bench::Load;
using bench::Mass;

static void Sample(benchmark::State &state, const char *rules, eval::InitialShape shape,
                   int64_t n) {
    eval::Program p = Load(rules);
    sampler::SampleOptions o;
    o.n = n;
    o.threads = static_cast<int>(state.range(0));
    int64_t samples = 0, rows = 0;
    for (auto _ : state) {
        // Per-sample records on: every row formatted as samples.csv has it
        // (its form included) and forms.csv's rows made, as a run writes them.
        std::string line;
        sampler::StreamSink sink(
            [&](const sampler::SampleRow &r) {
                line.clear();
                sampler::AppendSampleRow(r, line);
                rows += static_cast<int64_t>(line.size());
            },
            [&](const std::string &forms) { rows += static_cast<int64_t>(forms.size()); });
        sampler::SampleRun run = sampler::RunSamples(p, {shape}, o, sink);
        samples += run.aggregate.accepted;
        ++o.seed;
    }
    state.counters["samples/s"] =
        benchmark::Counter(static_cast<double>(samples), benchmark::Counter::kIsRate);
    benchmark::DoNotOptimize(rows);
}

static void BM_SampleListing3(benchmark::State &s) {
    Sample(s, "rules/paper/listing3.cga", Mass(20, 12, 15), 20000);
}
static void BM_SampleDenseFacade(benchmark::State &s) {
    Sample(s, "rules/bench/dense_facade.cga", Mass(60, 40, 30), 100);
}
BENCHMARK(BM_SampleListing3)->Arg(1)->Arg(2)->Unit(benchmark::kMillisecond)->UseRealTime();
BENCHMARK(BM_SampleDenseFacade)->Arg(1)->Arg(2)->Unit(benchmark::kMillisecond)->UseRealTime();
BENCHMARK_MAIN();
