#include <gtest/gtest.h>

#include <cmath>

#include "sampler/stats/contingency.h"

namespace coniectura::sampler::stats {
namespace {

TEST(StatsContingency, TwoByThreeReference) {
    // statistics.md (scipy 1.10.1): [[590, 215, 195], [560, 240, 200]].
    const ContingencyResult r = ContingencyTest({{590, 215, 195}, {560, 240, 200}});
    ASSERT_TRUE(r.Ok());
    EXPECT_NEAR(r.statistic, 2.219526, 1e-6);
    EXPECT_NEAR(r.pValue, 0.329637, 1e-6);
    EXPECT_EQ(r.df, 2.0);
    EXPECT_FALSE(r.yatesApplied);
    EXPECT_EQ(r.statistic, r.statisticUncorrected);
    // Own reference: df = 2, so p = exp(−X²/2); V = √(X²/(N·1)) by definition.
    EXPECT_NEAR(r.pValue, std::exp(-r.statistic / 2.0), 1e-14);
    EXPECT_NEAR(r.cramersV, std::sqrt(r.statistic / 2000.0), 1e-15);
    EXPECT_EQ(r.ToString(), "χ²(2, N = 2000) = 2.22, p = .33, V = .03");
}

TEST(StatsContingency, TwoByTwoYatesReference) {
    // statistics.md (scipy 1.10.1): [[590, 410], [560, 440]].
    const ContingencyResult r = ContingencyTest({{590, 410}, {560, 440}});
    ASSERT_TRUE(r.Ok());
    EXPECT_TRUE(r.yatesApplied);
    EXPECT_NEAR(r.statistic, 1.720716, 1e-6);
    EXPECT_NEAR(r.pValue, 0.189601, 1e-6);
    EXPECT_NEAR(r.statisticUncorrected, 1.841432, 1e-6);
    EXPECT_NEAR(r.pValueUncorrected, 0.174783, 1e-6);
    const ContingencyResult off = ContingencyTest({{590, 410}, {560, 440}}, {.yates = false});
    EXPECT_FALSE(off.yatesApplied);
    EXPECT_NEAR(off.statistic, 1.841432, 1e-6);
    EXPECT_NEAR(off.pValue, 0.174783, 1e-6);
    EXPECT_EQ(r.ToString(), "χ²(1, N = 2000) = 1.72, p = .19, V = .03, Yates-corrected");
}

TEST(StatsContingency, TwoByTwoTextbookFormula) {
    // Own reference: the textbook 2×2 shortcuts (valid when every |O − E| >= 0.5):
    // X² = N(ad − bc)²/(r1 r2 c1 c2), Yates N(|ad − bc| − N/2)²/(r1 r2 c1 c2), p = erfc(√(X²/2)).
    const double a = 12, b = 5, c = 7, d = 16, n = a + b + c + d;
    const double margins = (a + b) * (c + d) * (a + c) * (b + d);
    const double plain = n * (a * d - b * c) * (a * d - b * c) / margins;
    const double yates = n * std::pow(std::abs(a * d - b * c) - n / 2.0, 2) / margins;
    const ContingencyResult r = ContingencyTest({{12, 5}, {7, 16}});
    EXPECT_NEAR(r.statisticUncorrected, plain, 1e-12);
    EXPECT_NEAR(r.statistic, yates, 1e-12);
    EXPECT_NEAR(r.pValue, std::erfc(std::sqrt(yates / 2.0)), 1e-12);
    EXPECT_NEAR(r.cramersV, std::sqrt(plain / n), 1e-12);
}

TEST(StatsContingency, YatesNeverOvershoots) {
    // Hand-derived: in [[2, 3], [3, 5]] every |O − E| = 1/13 < 0.5, so scipy's correction
    // moves each count exactly onto its expectation: X² = 0, p = 1 (the textbook shortcut
    // would give 0.2458).
    const ContingencyResult r = ContingencyTest({{2, 3}, {3, 5}}, {.exactWhenSmall = false});
    EXPECT_TRUE(r.yatesApplied);
    EXPECT_NEAR(r.statistic, 0.0, 1e-15);
    EXPECT_NEAR(r.pValue, 1.0, 1e-12);
    EXPECT_NEAR(r.gStatistic, 0.0, 1e-12);
}

TEST(StatsContingency, FisherExactWhereExpectedCountsAreSmall) {
    // Hand-derived from the hypergeometric: [[5, 0], [0, 5]] has the two extreme tables of
    // probability 1/252 each, p = 2/252 (Yates' χ² gives .0114); [[3, 1], [1, 3]] (the
    // tea-tasting table) p = 34/70; scipy.stats.fisher_exact's documented [[1, 9], [11, 3]]
    // p = 0.0027594561852200836.
    EXPECT_NEAR(FisherExact2x2(5, 0, 0, 5), 2.0 / 252.0, 1e-15);
    EXPECT_NEAR(FisherExact2x2(3, 1, 1, 3), 34.0 / 70.0, 1e-14);
    EXPECT_NEAR(FisherExact2x2(1, 9, 11, 3), 0.0027594561852200836, 1e-14);
    EXPECT_NEAR(FisherExact2x2(2, 3, 3, 5), 1.0, 1e-14);  // the most probable table
    const ContingencyResult r = ContingencyTest({{5, 0}, {0, 5}});
    EXPECT_TRUE(r.fisherApplied);
    EXPECT_EQ(r.method, "Fisher's exact test");
    EXPECT_NEAR(r.pValue, 2.0 / 252.0, 1e-15);
    EXPECT_EQ(r.ToString(), "Fisher's exact test, N = 10, p = .008, V = 1.00");
    // Every expected count at least 5: the chi-squared test, as before.
    EXPECT_FALSE(ContingencyTest({{590, 410}, {560, 440}}).fisherApplied);
    // Larger tables keep the chi-squared test.
    EXPECT_FALSE(ContingencyTest({{5, 0, 1}, {0, 5, 1}}).fisherApplied);
}

TEST(StatsContingency, GStatistic) {
    // Own reference: G = 2 Σ O ln(O/E) by hand for the 2×3 table without correction,
    // expected counts R·C/N = 575, 227.5, 197.5 in both rows.
    const ContingencyResult r = ContingencyTest({{590, 215, 195}, {560, 240, 200}});
    const double g = 2.0 * (590 * std::log(590 / 575.0) + 215 * std::log(215 / 227.5) +
                            195 * std::log(195 / 197.5) + 560 * std::log(560 / 575.0) +
                            240 * std::log(240 / 227.5) + 200 * std::log(200 / 197.5));
    EXPECT_NEAR(r.gStatistic, g, 1e-10);
    EXPECT_NEAR(r.gPValue, std::exp(-g / 2.0), 1e-12);
    EXPECT_NEAR(r.expected[0][1], 227.5, 1e-12);
}

TEST(StatsContingency, DropsEmptyRowsAndColumns) {
    const ContingencyResult full = ContingencyTest({{590, 215, 195}, {560, 240, 200}});
    const ContingencyResult padded =
        ContingencyTest({{590, 0, 215, 195}, {0, 0, 0, 0}, {560, 0, 240, 200}});
    ASSERT_TRUE(padded.Ok());
    EXPECT_EQ(padded.rows, 2);
    EXPECT_EQ(padded.cols, 3);
    EXPECT_EQ(padded.df, 2.0);
    EXPECT_DOUBLE_EQ(padded.statistic, full.statistic);
    // A single non-empty row: df = 0, nothing to compare.
    const ContingencyResult single = ContingencyTest({{5, 6}, {0, 0}});
    EXPECT_EQ(single.df, 0.0);
    EXPECT_EQ(single.pValue, 1.0);
    EXPECT_TRUE(std::isnan(single.cramersV));
}

TEST(StatsContingency, PerfectAssociation) {
    // Hand-derived: [[n, 0], [0, n]] uncorrected X² = N, so V = 1.
    const ContingencyResult r = ContingencyTest({{50, 0}, {0, 50}}, {.yates = false});
    EXPECT_NEAR(r.statistic, 100.0, 1e-12);
    EXPECT_NEAR(r.cramersV, 1.0, 1e-15);
    EXPECT_LT(r.pValue, 1e-20);
    EXPECT_EQ(r.ToString(), "χ²(1, N = 100) = 100.00, p < .001, V = 1.00");
}

TEST(StatsContingency, Invalid) {
    EXPECT_FALSE(ContingencyTest({}).Ok());
    EXPECT_FALSE(ContingencyTest({{1, 2}, {3}}).Ok());
    EXPECT_FALSE(ContingencyTest({{1, -2}, {3, 4}}).Ok());
    EXPECT_FALSE(ContingencyTest({{0, 0}, {0, 0}}).Ok());
}

}  // namespace
}  // namespace coniectura::sampler::stats
