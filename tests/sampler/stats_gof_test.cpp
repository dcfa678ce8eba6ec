#include <gtest/gtest.h>

#include <cmath>

#include "core/base/random.h"
#include "sampler/stats/gof.h"

namespace coniectura::sampler::stats {
namespace {

GofResult Gof(const std::vector<int64_t> &o, const std::vector<double> &p, GofMethod m,
              uint64_t cap = GofOptions{}.maxExactOutcomes) {
    GofOptions options;
    options.method = m;
    options.maxExactOutcomes = cap;
    return GoodnessOfFit(o, p, options);
}

TEST(StatsGof, PearsonAndGReference) {
    // statistics.md (scipy 1.10.1): obs [590, 215, 195] vs p [.6, .2, .2].
    const GofResult x2 = Gof({590, 215, 195}, {0.6, 0.2, 0.2}, GofMethod::Pearson);
    ASSERT_TRUE(x2.Ok());
    EXPECT_NEAR(x2.statistic, 1.416667, 1e-6);
    EXPECT_NEAR(x2.pValue, 0.492464, 1e-6);
    EXPECT_EQ(x2.df, 2.0);
    const GofResult g = Gof({590, 215, 195}, {0.6, 0.2, 0.2}, GofMethod::GTest);
    EXPECT_NEAR(g.statistic, 1.391540, 1e-6);
    EXPECT_NEAR(g.pValue, 0.498690, 1e-6);
    EXPECT_EQ(x2.ToString(), "χ²(2, N = 1000) = 1.42, p = .49");  // statistics.md's example
    EXPECT_EQ(g.ToString(), "G(2, N = 1000) = 1.39, p = .50");
}

TEST(StatsGof, ChiSquaredSurvivalClosedForms) {
    // Own reference: for df = 2 the chi-squared survival function is exp(−x/2); for df = 1
    // it is erfc(√(x/2)); hand-computed X² of [30, 20] vs [.5, .5] is 2.
    const GofResult three = Gof({590, 215, 195}, {0.6, 0.2, 0.2}, GofMethod::Pearson);
    EXPECT_NEAR(three.pValue, std::exp(-three.statistic / 2.0), 1e-14);
    const GofResult two = Gof({30, 20}, {0.5, 0.5}, GofMethod::Pearson);
    EXPECT_NEAR(two.statistic, 2.0, 1e-14);
    EXPECT_NEAR(two.pValue, std::erfc(1.0), 1e-14);
    // G = 2(30 ln(30/25) + 20 ln(20/25)) by hand.
    const GofResult g = Gof({30, 20}, {0.5, 0.5}, GofMethod::GTest);
    EXPECT_NEAR(g.statistic, 2.0 * (30.0 * std::log(1.2) + 20.0 * std::log(0.8)), 1e-13);
}

TEST(StatsGof, ExactReference) {
    // statistics.md (scipy 1.10.1): exact multinomial [9, 1, 0] vs [.6, .2, .2].
    const GofResult r = Gof({9, 1, 0}, {0.6, 0.2, 0.2}, GofMethod::Exact);
    ASSERT_TRUE(r.Ok());
    EXPECT_EQ(r.methodUsed, GofMethod::Exact);
    EXPECT_NEAR(r.pValue, 0.169399, 1e-6);
    EXPECT_EQ(r.outcomes, 66u);  // C(12, 2) compositions of 10 into 3 parts
    EXPECT_EQ(r.ToString(), "exact multinomial test, k = 3, N = 10, p = .17");
}

TEST(StatsGof, ExactHandEnumerated) {
    // Own reference, enumerated by hand. [2, 0] vs [.5, .5]: outcomes (2,0), (1,1), (0,2) have
    // probabilities 1/4, 1/2, 1/4, so p = 1/2.
    EXPECT_NEAR(Gof({2, 0}, {0.5, 0.5}, GofMethod::Exact).pValue, 0.5, 1e-15);
    // [3, 0, 0] vs thirds: (3,0,0)-like outcomes have 1/27 each (3 of them), (2,1,0)-like 3/27,
    // (1,1,1) 6/27; only the three ties are as improbable: p = 3/27. The ties are equal only up
    // to rounding, which the relative tolerance absorbs.
    const double third = 1.0 / 3.0;
    EXPECT_NEAR(Gof({3, 0, 0}, {third, third, third}, GofMethod::Exact).pValue, 1.0 / 9.0, 1e-14);
    // [1, 1, 1] vs thirds: the most probable outcome, so every outcome counts: p = 1.
    EXPECT_NEAR(Gof({1, 1, 1}, {third, third, third}, GofMethod::Exact).pValue, 1.0, 1e-14);
    // [4, 0] vs [.9, .1]: P(4,0) = .6561 is the largest, so p = 1; [0, 4]: P = 1e-4 is the
    // smallest, p = 1e-4; [2, 2]: P(2,2) = 6·.81·.01 = .0486, also (1,3) = 4·.9·.001 = .0036
    // and (0,4) = .0001 are smaller: p = .0523.
    EXPECT_NEAR(Gof({4, 0}, {0.9, 0.1}, GofMethod::Exact).pValue, 1.0, 1e-14);
    EXPECT_NEAR(Gof({0, 4}, {0.9, 0.1}, GofMethod::Exact).pValue, 1e-4, 1e-15);
    EXPECT_NEAR(Gof({2, 2}, {0.9, 0.1}, GofMethod::Exact).pValue, 0.0523, 1e-14);
}

TEST(StatsGof, AutoChoosesExactForSmallExpectedCounts) {
    EXPECT_EQ(Gof({9, 1, 0}, {0.6, 0.2, 0.2}, GofMethod::Auto).methodUsed, GofMethod::Exact);
    EXPECT_EQ(Gof({590, 215, 195}, {0.6, 0.2, 0.2}, GofMethod::Auto).methodUsed,
              GofMethod::Pearson);
    // Expected counts < 5 but too many outcomes for the cap: Monte Carlo, never Pearson
    // (whose approximation is anti-conservative there), with its standard error.
    const GofResult mc = Gof({9, 1, 0}, {0.6, 0.2, 0.2}, GofMethod::Auto, 10);
    EXPECT_EQ(mc.methodUsed, GofMethod::MonteCarlo);
    EXPECT_NEAR(mc.pValueError, std::sqrt(mc.pValue * (1 - mc.pValue) / 100000), 1e-15);
    EXPECT_NE(mc.ToString().find(" (standard error .0012)"), std::string::npos) << mc.ToString();
}

// Null replicates of the case, six outcomes with five of 1 % at N = 100: the
// expected counts are 1, and C(105, 5) ≈ 1.2e8 outcomes exceed the exact test's cap.
// Rejection rates at α over R replicates drawn from the declared probabilities.
struct NullRates {
    double at05 = 0, at01 = 0;
};
NullRates RejectionRates(GofMethod method, int replicates) {
    const std::vector<double> p{0.01, 0.01, 0.01, 0.01, 0.01, 0.95};
    NullRates rates;
    for (int r = 0; r < replicates; ++r) {
        base::RandomStream rng(0xCA11B8A7Eull + static_cast<uint64_t>(r));
        std::vector<int64_t> counts(p.size(), 0);
        for (int i = 0; i < 100; ++i) {
            double u = rng.Uniform(), acc = 0;
            size_t k = 0;
            while (k + 1 < p.size() && u >= (acc += p[k])) ++k;
            ++counts[k];
        }
        GofOptions options;
        options.method = method;
        options.monteCarloDraws = 999;  // any B gives a valid p = (b + 1)/(B + 1)
        options.seed = 0x5EED0000ull + static_cast<uint64_t>(r);
        const GofResult g = GoodnessOfFit(counts, p, options);
        rates.at05 += g.pValue <= 0.05;
        rates.at01 += g.pValue <= 0.01;
    }
    rates.at05 /= replicates;
    rates.at01 /= replicates;
    return rates;
}

TEST(StatsGof, AutoIsCalibratedWhereExpectedCountsAreSmall) {
    // 2,000 replicates: a calibrated (or, being discrete, conservative) test rejects at most
    // α plus 2.58 binomial standard errors: .05 + .0126 and .01 + .0057.
    const int R = 2000;
    const NullRates autoRates = RejectionRates(GofMethod::Auto, R);
    EXPECT_LE(autoRates.at05, 0.05 + 2.58 * std::sqrt(0.05 * 0.95 / R));
    EXPECT_LE(autoRates.at01, 0.01 + 2.58 * std::sqrt(0.01 * 0.99 / R));
    // The test has power to see the fault it guards against: Pearson on the same replicates
    // rejects far more often than α (the issue measured 7.8 % at .05).
    const NullRates pearson = RejectionRates(GofMethod::Pearson, R);
    RecordProperty("auto_at_05", std::to_string(autoRates.at05));
    RecordProperty("auto_at_01", std::to_string(autoRates.at01));
    RecordProperty("pearson_at_05", std::to_string(pearson.at05));
    RecordProperty("pearson_at_01", std::to_string(pearson.at01));
    EXPECT_GT(pearson.at05, 0.05 + 2.58 * std::sqrt(0.05 * 0.95 / R));
}

TEST(StatsGof, ExactFallsBackToMonteCarlo) {
    // Own reference: the Monte Carlo estimate of the statistics.md case with 100000 draws.
    // Standard error √(.169·.831/1e5) = .0012; the 4.5σ band fails by chance with probability
    // ~7e-6 (and, the seed being fixed, deterministically passes or fails).
    const GofResult mc = Gof({9, 1, 0}, {0.6, 0.2, 0.2}, GofMethod::Exact, 10);
    EXPECT_EQ(mc.methodUsed, GofMethod::MonteCarlo);
    EXPECT_EQ(mc.outcomes, 100000u);
    EXPECT_NEAR(mc.pValue, 0.169399, 4.5 * 0.0012);
    EXPECT_EQ(mc.ToString().rfind("Monte Carlo multinomial test (100000 draws)", 0), 0u);
    // Same seed, same answer.
    EXPECT_EQ(mc.pValue, Gof({9, 1, 0}, {0.6, 0.2, 0.2}, GofMethod::Exact, 10).pValue);
}

TEST(StatsGof, MonteCarloAgreesWithExactForLargeN) {
    // Own reference: exact enumeration (2 million outcomes) against the Monte Carlo estimate
    // whose binomial sampler walks far from zero (N = 2000). 4.5σ band: false-failure ~7e-6.
    const std::vector<int64_t> o{1230, 610, 160};
    const std::vector<double> p{0.6, 0.3, 0.1};
    const GofResult exact = Gof(o, p, GofMethod::Exact, 3'000'000);
    ASSERT_EQ(exact.methodUsed, GofMethod::Exact);
    EXPECT_EQ(exact.outcomes, 2'003'001u);
    const GofResult mc = Gof(o, p, GofMethod::MonteCarlo);
    const double se = std::sqrt(exact.pValue * (1.0 - exact.pValue) / 1e5);
    EXPECT_NEAR(mc.pValue, exact.pValue, 4.5 * se + 1e-5);
    // Large N: the exact p-value is close to the chi-squared approximation.
    EXPECT_NEAR(exact.pValue, Gof(o, p, GofMethod::Pearson).pValue, 0.02);
}

TEST(StatsGof, ZeroProbabilityCategories) {
    // p = 0 and O = 0: dropped (df counts the remaining categories only).
    const GofResult dropped = Gof({30, 20, 0}, {0.5, 0.5, 0.0}, GofMethod::Pearson);
    EXPECT_EQ(dropped.categories, 2);
    EXPECT_EQ(dropped.df, 1.0);
    EXPECT_NEAR(dropped.statistic, 2.0, 1e-14);
    EXPECT_FALSE(dropped.impossibleCategory);
    // p = 0 but O > 0: the declared model is impossible.
    const GofResult impossible = Gof({30, 20, 1}, {0.5, 0.5, 0.0}, GofMethod::Exact);
    EXPECT_TRUE(impossible.Ok());
    EXPECT_TRUE(impossible.impossibleCategory);
    EXPECT_EQ(impossible.pValue, 0.0);
    EXPECT_TRUE(std::isinf(impossible.statistic));
    EXPECT_NE(impossible.ToString().find("declared probability 0"), std::string::npos);
}

TEST(StatsGof, Invalid) {
    EXPECT_FALSE(Gof({1, 2}, {0.5}, GofMethod::Auto).Ok());
    EXPECT_FALSE(Gof({1, -2}, {0.5, 0.5}, GofMethod::Auto).Ok());
    EXPECT_FALSE(Gof({1, 2}, {0.5, 0.6}, GofMethod::Auto).Ok());
    EXPECT_FALSE(Gof({0, 0}, {0.5, 0.5}, GofMethod::Auto).Ok());
    EXPECT_TRUE(std::isnan(Gof({0, 0}, {0.5, 0.5}, GofMethod::Auto).pValue));
    // One category left: nothing to test.
    const GofResult single = Gof({7, 0}, {1.0, 0.0}, GofMethod::Pearson);
    EXPECT_EQ(single.pValue, 1.0);
    EXPECT_EQ(single.df, 0.0);
}

TEST(StatsGof, OutcomeCount) {
    EXPECT_EQ(MultinomialOutcomeCount(10, 3), 66u);
    EXPECT_EQ(MultinomialOutcomeCount(0, 5), 1u);
    EXPECT_EQ(MultinomialOutcomeCount(100, 1), 1u);
    EXPECT_EQ(MultinomialOutcomeCount(1000000, 30), UINT64_MAX);
}

}  // namespace
}  // namespace coniectura::sampler::stats
