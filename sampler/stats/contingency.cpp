#include "sampler/stats/contingency.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include "sampler/stats/apa.h"
#include "sampler/stats/chi_squared.h"

namespace coniectura::sampler::stats {

namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

ContingencyResult Fail(std::string error) {
    ContingencyResult r;
    r.method = "Pearson chi-squared test of independence";
    r.statistic = r.pValue = r.statisticUncorrected = r.pValueUncorrected = kNaN;
    r.gStatistic = r.gPValue = r.cramersV = kNaN;
    r.error = std::move(error);
    return r;
}

// log C(n, k).
double LogChoose(int64_t n, int64_t k) {
    return std::lgamma(double(n) + 1) - std::lgamma(double(k) + 1) - std::lgamma(double(n - k) + 1);
}

}  // namespace

double FisherExact2x2(int64_t a, int64_t b, int64_t c, int64_t d) {
    const int64_t row1 = a + b, col1 = a + c, n = a + b + c + d;
    const int64_t lo = std::max<int64_t>(0, row1 + col1 - n), hi = std::min(row1, col1);
    // P(x) of the table whose top-left cell is x, given the margins (hypergeometric).
    auto logP = [&](int64_t x) {
        return LogChoose(col1, x) + LogChoose(n - col1, row1 - x) - LogChoose(n, row1);
    };
    const double threshold = logP(a) + std::log1p(1e-7);
    double p = 0.0;
    for (int64_t x = lo; x <= hi; ++x) {
        const double l = logP(x);
        if (l <= threshold) p += std::exp(l);
    }
    return std::min(1.0, p);
}

ContingencyResult ContingencyTest(const std::vector<std::vector<int64_t>> &table,
                                  const ContingencyOptions &options) {
    if (table.empty() || table.front().empty()) return Fail("empty table");
    const size_t width = table.front().size();
    for (size_t i = 0; i < table.size(); ++i) {
        if (table[i].size() != width)
            return Fail("row " + std::to_string(i) + " has a different length");
        for (int64_t v : table[i]) {
            if (v < 0) return Fail("negative count in row " + std::to_string(i));
        }
    }

    // Drop all-zero rows and columns.
    std::vector<size_t> keepRows, keepCols;
    for (size_t i = 0; i < table.size(); ++i) {
        if (std::any_of(table[i].begin(), table[i].end(), [](int64_t v) { return v > 0; }))
            keepRows.push_back(i);
    }
    for (size_t j = 0; j < width; ++j) {
        if (std::any_of(table.begin(), table.end(), [&](const auto &row) { return row[j] > 0; })) {
            keepCols.push_back(j);
        }
    }
    if (keepRows.empty()) return Fail("no observations (N = 0)");

    ContingencyResult r;
    r.method = "Pearson chi-squared test of independence";
    r.rows = static_cast<int>(keepRows.size());
    r.cols = static_cast<int>(keepCols.size());
    std::vector<double> rowSum(keepRows.size(), 0.0), colSum(keepCols.size(), 0.0);
    for (size_t i = 0; i < keepRows.size(); ++i) {
        for (size_t j = 0; j < keepCols.size(); ++j) {
            const int64_t v = table[keepRows[i]][keepCols[j]];
            r.n += v;
            rowSum[i] += static_cast<double>(v);
            colSum[j] += static_cast<double>(v);
        }
    }
    const double n = static_cast<double>(r.n);
    r.df = static_cast<double>((r.rows - 1) * (r.cols - 1));
    r.expected.assign(keepRows.size(), std::vector<double>(keepCols.size()));
    for (size_t i = 0; i < keepRows.size(); ++i) {
        for (size_t j = 0; j < keepCols.size(); ++j) r.expected[i][j] = rowSum[i] * colSum[j] / n;
    }
    if (r.df == 0.0) {
        r.cramersV = kNaN;
        return r;  // X² = G = 0, p = 1: nothing to compare
    }

    r.yatesApplied = options.yates && r.df == 1.0;
    if (r.yatesApplied) r.method += ", Yates-corrected";
    double chiSquare = 0.0, corrected = 0.0, g = 0.0;
    for (size_t i = 0; i < keepRows.size(); ++i) {
        for (size_t j = 0; j < keepCols.size(); ++j) {
            const double o = static_cast<double>(table[keepRows[i]][keepCols[j]]);
            const double e = r.expected[i][j];
            chiSquare += (o - e) * (o - e) / e;
            double adjusted = o;
            if (r.yatesApplied) {
                const double diff = e - o;
                adjusted = o + std::copysign(std::min(0.5, std::abs(diff)), diff);
            }
            corrected += (adjusted - e) * (adjusted - e) / e;
            if (adjusted > 0.0) g += 2.0 * adjusted * std::log(adjusted / e);
        }
    }
    r.statisticUncorrected = chiSquare;
    r.pValueUncorrected = ChiSquaredSf(chiSquare, r.df);
    r.statistic = corrected;
    r.pValue = ChiSquaredSf(corrected, r.df);
    r.gStatistic = std::max(0.0, g);
    r.gPValue = ChiSquaredSf(r.gStatistic, r.df);
    const double smaller = static_cast<double>(std::min(r.rows, r.cols) - 1);
    r.cramersV = std::sqrt(chiSquare / (n * smaller));
    bool small = false;
    for (const auto &row : r.expected)
        for (double e : row) small = small || e < 5.0;
    if (options.exactWhenSmall && small && r.rows == 2 && r.cols == 2) {
        auto at = [&](size_t i, size_t j) { return table[keepRows[i]][keepCols[j]]; };
        r.fisherApplied = true;
        r.method = "Fisher's exact test";
        r.pValue = FisherExact2x2(at(0, 0), at(0, 1), at(1, 0), at(1, 1));
    }
    return r;
}

std::string ContingencyResult::ToString() const {
    if (!Ok()) return method + ": invalid (" + error + ")";
    if (fisherApplied) {
        return "Fisher's exact test, N = " + std::to_string(n) + ", " + FormatPValue(pValue) +
               ", V = " + FormatUnit(cramersV);
    }
    std::string text = "χ²(" + FormatStatistic(df, 0) + ", N = " + std::to_string(n) +
                       ") = " + FormatStatistic(statistic) + ", " + FormatPValue(pValue);
    if (!std::isnan(cramersV)) text += ", V = " + FormatUnit(cramersV);
    if (yatesApplied) text += ", Yates-corrected";
    return text;
}

}  // namespace coniectura::sampler::stats
