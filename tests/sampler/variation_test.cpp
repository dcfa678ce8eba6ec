// Variants, statuses, forms and the measures of variation (issue 13), on
// rules whose answers are known exactly.
#include <gtest/gtest.h>

#include <unistd.h>

#include <filesystem>
#include <map>
#include <set>

#include "core/base/file_util.h"
#include "sampler/chunk_files.h"
#include "sampler/sampler.h"
#include "sampler/stats/variation.h"
#include "sampler/tables.h"
#include "tests/sampler/programs.h"

namespace coniectura::sampler {
namespace {

namespace fs = std::filesystem;

using testing::FromSource;
using testing::Listing3;
using testing::Mass;

SampleRun Sample(const eval::Program &p, int64_t n, uint64_t seed, MemorySink &sink,
                 int threads = 2) {
    SampleOptions o;
    o.n = n;
    o.seed = seed;
    o.threads = threads;
    return RunSamples(p, {Mass(10, 8, 6)}, o, sink);
}

// elements.csv's rows of a run, by key, read back through the schema.
std::map<std::string, ElementRow> ElementTable(const eval::Program &p, const SampleRun &run) {
    fs::path dir = fs::temp_directory_path() / ("coniectura_var_" + std::to_string(::getpid()));
    fs::create_directories(dir);
    StudyInfo info;
    info.shapeNames = {"Mass"};
    info.n = run.aggregate.accepted;
    EXPECT_EQ(WriteTables(dir.string(), p, run, info), "");
    base::DiagnosticSink sink;
    std::optional<std::vector<ElementRow>> rows =
        ReadCsvFile(ElementsSchema(), (dir / "elements.csv").string(), sink);
    EXPECT_TRUE(rows) << sink.ToString();
    fs::remove_all(dir);
    std::map<std::string, ElementRow> out;
    if (rows) {
        for (ElementRow &r : *rows) out[r.key] = std::move(r);
    }
    return out;
}

const ElementStat &Element(const SampleRun &run, const std::string &key) {
    for (const auto &[h, e] : run.aggregate.elements) {
        if (e.key == key) return e;
    }
    static ElementStat none;
    ADD_FAILURE() << "no element " << key;
    return none;
}

// A roof that is a gable in 70 % and a hip in 30 % of the hypotheses is
// present in every one: it varies in form, not in presence.
TEST(Variants, GableOrHipRoofVariesInForm) {
    eval::Program p = FromSource(R"(
Lot --> comp(f){ top : Top | side : Side. }
Top --> 70%: roofGable(30) Roof. else: roofHip(30) Roof.
)");
    MemorySink sink;
    SampleRun run = Sample(p, 1000, 11, sink);
    const ElementStat &roof = Element(run, "Lot/Top/Roof");
    EXPECT_EQ(roof.samples, 1000);
    ASSERT_EQ(roof.variants.size(), 2u);
    int64_t gable = run.aggregate.siteCounts[0][0];
    EXPECT_EQ(roof.variants[0].samples + roof.variants[1].samples, 1000);
    EXPECT_TRUE(roof.variants[0].samples == gable || roof.variants[1].samples == gable);
    std::map<std::string, ElementRow> t = ElementTable(p, run);
    EXPECT_EQ(t.at("Lot/Top/Roof").status, ElementStatus::VariesInForm);
    EXPECT_FALSE(t.at("Lot/Top/Roof").certain);
    EXPECT_EQ(t.at("Lot/Top/Roof").variants, 2);
    double f = static_cast<double>(gable) / 1000;
    EXPECT_DOUBLE_EQ(t.at("Lot/Top/Roof").entropy, -f * std::log2(f) - (1 - f) * std::log2(1 - f));
    EXPECT_EQ(t.at("Lot/Side").status, ElementStatus::Certain);
    EXPECT_EQ(t.at("Lot/Side").statement,
              "present in all 1,000, in one form; P(absent) < 0.3 % at 95 % (rule of three)");
    EXPECT_EQ(t.at("Lot/Side").entropy, 0);
}

// A choice is on the path of the shapes made in its branch only: a leaf made
// after a block keeps one form whatever the block chose, while a leaf made in
// either branch of a choice with the same geometry has two (its rule path).
TEST(Variants, ABlockChoiceIsOnThePathOfItsBranchOnly) {
    eval::Program p = FromSource(R"(
Lot --> 50%: color("#ff0000") else: color("#0000ff") After. Inner
Inner --> 50%: Same. else: Same.
)");
    MemorySink sink;
    SampleRun run = Sample(p, 400, 5, sink);
    EXPECT_EQ(Element(run, "Lot/After").variants.size(), 1u);
    EXPECT_EQ(Element(run, "Lot/Inner/Same").variants.size(), 2u);
}

// S --> 99.9 %: A else: B at N = 1000: with this seed B occurs once, so A is
// no longer "certain" but varies in presence.
TEST(Variants, NearlyCertainChoiceVariesInPresence) {
    eval::Program p = FromSource("S --> 99.9%: A. else: B.\n");
    MemorySink sink;
    SampleRun run = Sample(p, 1000, 3, sink);
    std::map<std::string, ElementRow> t = ElementTable(p, run);
    ASSERT_TRUE(t.count("S/B"));
    int64_t b = t.at("S/B").samples;
    EXPECT_GE(b, 1);
    EXPECT_EQ(t.at("S/A").samples, 1000 - b);
    EXPECT_EQ(t.at("S/A").status, ElementStatus::VariesInPresence);
    EXPECT_EQ(t.at("S/B").status, ElementStatus::VariesInPresence);
    EXPECT_EQ(
        t.at("S/A").statement.rfind("present in " + std::to_string(1000 - b) + " of 1,000", 0), 0u)
        << t.at("S/A").statement;
}

// Listing 3's frozen winH gives every Sub window three forms, as often as
// the attr's three values, and three hypotheses.
TEST(Variants, Listing3WindowHeightVaries) {
    std::optional<eval::Program> p = Listing3();
    MemorySink sink;
    SampleOptions o;
    o.n = 500;
    o.seed = 2026;
    SampleRun run = RunSamples(*p, {Mass(20, 12, 15)}, o, sink);
    const AttrStat &winH = run.aggregate.attrs[static_cast<size_t>(p->attrByName.at("winH"))];
    const ElementStat &w = Element(run, "Building/Facade/Floor/Tile/Sub/Window");
    ASSERT_EQ(w.variants.size(), 3u);
    std::multiset<int64_t> forms, values;
    for (const VariantStat &v : w.variants) forms.insert(v.samples);
    for (const auto &[value, count] : winH.counts) values.insert(count);
    EXPECT_EQ(forms, values);
    for (const VariantStat &v : w.variants) {
        EXPECT_EQ(v.samples, winH.counts.at(eval::ToString(v.size[1] == 1.5   ? 1.5
                                                           : v.size[1] < 1.65 ? 1.6
                                                                              : 1.7)));
    }
    EXPECT_EQ(run.aggregate.hypotheses.size(), 3u);
    HypothesisSummary h = SummariseHypotheses(run.aggregate);
    EXPECT_EQ(h.distinct, 3);
    EXPECT_EQ(h.modal.count, winH.counts.at("1.5"));
    EXPECT_EQ(h.unseen, 0);
    std::map<std::string, ElementRow> t = ElementTable(*p, run);
    EXPECT_EQ(t.at("Building/Facade/Floor/Tile/Sub/Window").status, ElementStatus::VariesInForm);
    // The sizes' quantiles: sy of the window is 1.5 in most samples.
    EXPECT_EQ(w.sketches[1].Quantile(0.5, eval::kFormTolerance), 1.5);
    EXPECT_EQ(w.sketches[1].Quantile(1.0, eval::kFormTolerance), 1.7);
    // forms.csv: each of the three forms once, every element of it.
    size_t lines = static_cast<size_t>(std::count(sink.forms.begin(), sink.forms.end(), '\n'));
    EXPECT_EQ(lines, 3 * 393u);
}

// forms.csv and samples.csv of a chunked, resumed run equal those of an
// uninterrupted one on another thread count.
TEST(Forms, AResumedChunkedRunWritesTheSameForms) {
    eval::Program p = FromSource(R"(
attr h = 25%: 1 25%: 2 25%: 3 else: 4
Lot --> split(x){ { ~1 : Bay }* }
Bay --> 50%: s('1, h, '1) Door. else: Wall.
)");
    std::vector<eval::InitialShape> shapes = {Mass(4, 1, 6)};
    SampleOptions o;
    o.n = 700;
    o.seed = 8;
    o.threads = 2;
    MemorySink memory;
    SampleRun whole = RunSamples(p, shapes, o, memory);
    fs::path dir = fs::temp_directory_path() / ("coniectura_forms_" + std::to_string(::getpid()));
    fs::remove_all(dir);
    fs::create_directories(dir);
    std::vector<std::string> columns = SampleColumns(p, shapes);
    ChunkFileSink first(dir.string(), 256, columns);
    SampleRun a = RunSamples(p, shapes, o, first);
    ASSERT_EQ(first.TakenChunks(), 3);
    fs::remove(dir / "chunk-00000002.json");
    fs::remove(dir / "chunk-00000001.json");
    o.threads = 1;
    ChunkFileSink second(dir.string(), 256, columns);
    SampleRun b = RunSamples(p, shapes, o, second);
    EXPECT_EQ(second.ResumedChunks(), 1);
    ASSERT_EQ(WriteChunkedForms(dir.string(), 3, (dir / "forms.csv").string()), "");
    EXPECT_EQ(*base::ReadFile((dir / "forms.csv").string()),
              CsvHeader(FormsSchema()) + memory.forms);
    EXPECT_EQ(b.aggregate.hypotheses.size(), whole.aggregate.hypotheses.size());
    fs::remove_all(dir);
    // Every accepted row names a form that forms.csv defines.
    std::set<std::string> defined;
    for (size_t at = 0; at < memory.forms.size(); at = memory.forms.find('\n', at) + 1)
        defined.insert(memory.forms.substr(at, 16));
    for (const SampleRow &r : memory.rows) EXPECT_TRUE(defined.count(HexId(r.form)));
    // 4 bays, each a door of the sample's height (4 values) or a wall: 4 · 15
    // forms with a door and the one with none, all seen in 700 samples.
    EXPECT_EQ(defined.size(), 61u);
}

TEST(VariationStats, KnownValues) {
    EXPECT_DOUBLE_EQ(stats::EntropyBits({1, 1}), 1.0);
    EXPECT_DOUBLE_EQ(stats::EntropyBits({5}), 0.0);
    EXPECT_DOUBLE_EQ(stats::EntropyBits({1, 1, 1, 1, 0}), 2.0);
    EXPECT_DOUBLE_EQ(stats::GoodTuringUnseen({3, 1, 1, 2}), 2.0 / 7);
    EXPECT_DOUBLE_EQ(stats::GoodTuringUnseen({}), 1.0);
    EXPECT_DOUBLE_EQ(stats::RuleOfThree(1000), 0.003);
    // Batch means 0.2, 0.4, 0.6: sd 0.2, se 0.2 / √3.
    EXPECT_DOUBLE_EQ(stats::BatchMeansSe(1.2, 0.04 + 0.16 + 0.36, 3), 0.2 / std::sqrt(3.0));
    EXPECT_TRUE(std::isnan(stats::BatchMeansSe(0.5, 0.25, 1)));
}

TEST(VariationStats, QuantileSketchIsExactUntilItCoarsens) {
    stats::QuantileSketch a, b;
    for (int i = 0; i < 100; ++i) a.Add(1.5 + 0.01 * (i % 10), 1e-3);
    EXPECT_EQ(a.BinWidth(), 1);
    EXPECT_DOUBLE_EQ(a.Quantile(0.5, 1e-3), 1.54);
    EXPECT_DOUBLE_EQ(a.Quantile(0.0, 1e-3), 1.5);
    for (int i = 0; i < 1000; ++i) b.Add(i * 0.001, 1e-3);  // 1000 distinct values
    EXPECT_EQ(b.BinWidth(), 8);
    EXPECT_LE(b.bins.size(), stats::QuantileSketch::kMaxBins);
    EXPECT_NEAR(b.Quantile(0.5, 1e-3), 0.5, 0.008);
    a.Merge(b);
    int64_t total = 0;
    for (const auto &[bin, c] : a.bins) total += c;
    EXPECT_EQ(total, 1100);
    EXPECT_EQ(a.BinWidth(), 16);  // the union needs one more halving
}

// Good–Turing on a known distribution: x uniform on 1000 values, 300
// samples. The mass never seen is exactly (1000 − distinct) / 1000; N1 / N
// estimates it (expected 0.741; the estimate's sd is about 0.03).
TEST(VariationStats, GoodTuringEstimatesTheUnseenMassOfAUniformAttr) {
    eval::Program p = FromSource(R"(
attr x = floor(rand(0, 1000))
Lot --> Box.
)");
    MemorySink sink;
    SampleRun run = Sample(p, 300, 17, sink);
    HypothesisSummary h = SummariseHypotheses(run.aggregate);
    double unseen = static_cast<double>(1000 - h.distinct) / 1000;
    EXPECT_NEAR(h.unseen, unseen, 0.1);  // 3 sd: fails wrongly about 3 times in 1000 seeds
    EXPECT_NEAR(unseen, 0.741, 0.05);
}

}  // namespace
}  // namespace coniectura::sampler
