#pragma once

#include <cstdint>
#include <string>
#include <vector>

// Independence of two classifications in an r×c table of counts: e.g. do two studies (rows)
// produce the outcomes of a rule (columns) with the same frequencies?
//
// Follows scipy.stats.chi2_contingency: expected counts E_ij = R_i·C_j/N, df = (r−1)(c−1);
// when df = 1 and the correction is enabled, every observed count moves toward its expected
// count by min(0.5, |O − E|) (Yates) before both X² and G are computed. Rows and columns that
// are all zero are dropped first (scipy refuses such tables). A table left with df = 0 (one
// row or one column) gives X² = G = 0 and p = 1.
namespace coniectura::sampler::stats {

struct ContingencyOptions {
    bool yates = true;  // continuity correction when df = 1, as scipy's default
    // A 2×2 table with an expected count below 5 is tested by Fisher's exact test
    // (pValue, method), where the chi-squared approximation is unreliable.
    bool exactWhenSmall = true;
};

// Fisher's exact test of the 2×2 table [[a, b], [c, d]], two-sided as
// scipy.stats.fisher_exact: the probability, given the margins, of every table
// no more probable than the observed one (within a relative 1e-7, for ties).
double FisherExact2x2(int64_t a, int64_t b, int64_t c, int64_t d);

struct ContingencyResult {
    std::string method;      // "Pearson chi-squared test of independence[, Yates-corrected]"
    double statistic = 0.0;  // X², Yates-corrected when yatesApplied
    double df = 0.0;
    double pValue = 1.0;
    double statisticUncorrected = 0.0;  // X² without correction (equals statistic unless df = 1)
    double pValueUncorrected = 1.0;
    double gStatistic = 0.0;  // 2 Σ O ln(O/E), with the same correction as `statistic`
    double gPValue = 1.0;
    // Cramér's V = √(X²_uncorrected / (N·min(r−1, c−1))) in [0, 1]; NaN when df = 0.
    double cramersV = 0.0;
    bool yatesApplied = false;
    bool fisherApplied = false;  // pValue is Fisher's exact (statistic stays X²)
    int64_t n = 0;
    int rows = 0;                               // after dropping all-zero rows
    int cols = 0;                               // after dropping all-zero columns
    std::vector<std::vector<double>> expected;  // rows × cols, of the reduced table
    std::string error;                          // empty on success; then pValue is NaN

    bool Ok() const { return error.empty(); }
    // "χ²(2, N = 2000) = 2.22, p = .33, V = .03"; "…, Yates-corrected" when applied;
    // "Fisher's exact test, N = 10, p = .008, V = 1.00" when that decided.
    std::string ToString() const;
};

// `table[row][col]` holds non-negative counts; rows must have equal length. Failure (ragged
// or empty table, negative count, N = 0) is reported in `error`, never thrown.
ContingencyResult ContingencyTest(const std::vector<std::vector<int64_t>> &table,
                                  const ContingencyOptions &options = {});

}  // namespace coniectura::sampler::stats
