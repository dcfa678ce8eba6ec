// The report's hypothesis browser data (studies/browser_data.h): the picked
// hypotheses re-derived, hypotheses with a role first, every distinct element
// form stored once, leaves' vertices welded, the size budget.

#include "studies/browser_data.h"

#include <gtest/gtest.h>

#include <cmath>
#include <set>

#include "command.h"
#include "sampler/sampler.h"

namespace coniectura::studies {
namespace {

using testing::ScratchDir;

// Base is the same box in every hypothesis (it copies the mass before the
// scale); Block is 4 or 6 m wide and a Tower or a Low.
const char *kRules = R"(attr w = 50%: 4 else: 6

@StartRule
Mass --> Base s(w, 3, 2) Block

Block --> 50%: Tower.
          else: Low.
)";

const char *kStudy = R"([study]
name = "browser"
rules = "browser.cga"
seed = 7
n = 40

[shapes]
mass = "10x3x8"
)";

class BrowserData : public ScratchDir {
  protected:
    void SetUp() override {
        ScratchDir::SetUp();
        Write("browser.cga", kRules);
        base::DiagnosticSink sink;
        prepared_ = Prepare(Write("browser.toml", kStudy), 2, sink);
        ASSERT_TRUE(prepared_) << sink.ToString();
        run_.emplace(sampler::RunSamples(prepared_->program, prepared_->shapes, prepared_->options,
                                         [&](const sampler::SampleRow &r) {
                                             if (r.status == sampler::SampleStatus::Ok)
                                                 accepted_.emplace_back(r.index, r.seed);
                                         }));
        ASSERT_EQ(accepted_.size(), 40u);
    }
    std::optional<Prepared> prepared_;
    std::optional<sampler::SampleRun> run_;  // no default Aggregate
    std::vector<std::pair<int64_t, uint64_t>> accepted_;
};

TEST_F(BrowserData, PicksRolesFirstAndStoresEachElementFormOnce) {
    BrowserPicks picks{6, {{9, "most typical"}, {2, "least typical"}, {9, "modal"}}};
    std::shared_ptr<reports::HypothesisBrowserData> d =
        MakeBrowserData(*prepared_, run_->aggregate, accepted_, picks);
    ASSERT_TRUE(d);
    std::vector<int64_t> samples;
    for (const reports::BrowserHypothesis &h : d->hypotheses) samples.push_back(h.sample);
    EXPECT_EQ(samples,
              (std::vector<int64_t>{accepted_[9].first, accepted_[2].first, accepted_[0].first,
                                    accepted_[1].first, accepted_[3].first, accepted_[4].first,
                                    accepted_[5].first}));
    EXPECT_EQ(d->hypotheses[0].roles, (std::vector<std::string>{"most typical", "modal"}));
    EXPECT_EQ(d->hypotheses[1].roles, (std::vector<std::string>{"least typical"}));
    EXPECT_TRUE(d->hypotheses[2].roles.empty());
    EXPECT_TRUE(d->note.empty());
    for (const reports::BrowserHypothesis &h : d->hypotheses) {
        EXPECT_TRUE(std::isfinite(h.logProbability));
        ASSERT_EQ(h.elements.size(), 2u);  // Base and the Block's leaf
    }

    // Base: one element, one mesh, a box welded to 8 vertices and 12 triangles.
    std::set<uint32_t> bases;
    for (const reports::BrowserHypothesis &h : d->hypotheses) bases.insert(h.elements[0]);
    ASSERT_EQ(bases.size(), 1u);
    const reports::BrowserElement &base = d->elements[*bases.begin()];
    EXPECT_EQ(base.key, "Mass/Base");
    EXPECT_EQ(base.label, "Base");
    EXPECT_NE(base.ruleLoc.find("browser.cga:4:"), std::string::npos) << base.ruleLoc;
    const reports::BrowserMesh &box = d->meshes[base.mesh];
    EXPECT_EQ(box.positions.size(), 8u * 3);
    EXPECT_EQ(box.indices.size(), 12u * 3);
    float maxX = 0;
    for (size_t i = 0; i < box.positions.size(); i += 3) maxX = std::max(maxX, box.positions[i]);
    EXPECT_EQ(maxX, 10.0f);

    // The Block's leaf: at most 2 widths x 2 labels forms; meshes are shared
    // by width alone (a Tower and a Low of one width have one mesh).
    std::set<uint32_t> blocks, blockMeshes;
    for (const reports::BrowserHypothesis &h : d->hypotheses) {
        blocks.insert(h.elements[1]);
        blockMeshes.insert(d->elements[h.elements[1]].mesh);
    }
    EXPECT_LE(blocks.size(), 4u);
    EXPECT_LE(blockMeshes.size(), 2u);
    EXPECT_EQ(d->meshes.size(), 1 + blockMeshes.size());
    EXPECT_EQ(d->elements.size(), 1 + blocks.size());
    for (uint32_t e : blocks) {
        const std::string &key = d->elements[e].key;
        EXPECT_TRUE(key == "Mass/Block/Tower" || key == "Mass/Block/Low") << key;
    }
}

TEST_F(BrowserData, KeepsWhatFitsTheBudgetAndSaysSo) {
    BrowserPicks picks{8, {{5, "most typical"}}};
    std::shared_ptr<reports::HypothesisBrowserData> d =
        MakeBrowserData(*prepared_, run_->aggregate, accepted_, picks, 1);
    ASSERT_EQ(d->hypotheses.size(), 1u);  // the first always fits
    EXPECT_EQ(d->hypotheses[0].sample, accepted_[5].first);
    EXPECT_EQ(d->note,
              "Only 1 of the 8 hypotheses picked for the browser fit its size budget of "
              "0.0 MB.");
    // Nothing of the left-out hypotheses stays behind.
    EXPECT_EQ(d->elements.size(), 2u);
    EXPECT_EQ(d->meshes.size(), 2u);
}

}  // namespace
}  // namespace coniectura::studies
