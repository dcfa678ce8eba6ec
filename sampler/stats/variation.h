#pragma once

// Measures of variation over sample counts: entropy, the Good–Turing
// estimate of unseen mass, the rule of three, batch-means standard errors,
// and a mergeable quantile sketch for sizes and positions.

#include <cstddef>
#include <cstdint>
#include <utility>
#include <vector>

namespace coniectura::sampler::stats {

// Plug-in (maximum-likelihood) Shannon entropy in bits of a distribution
// given by counts, −Σ (c/n) log2(c/n); 0 for no or one category.
double EntropyBits(const std::vector<int64_t> &counts);

// Good–Turing estimate of the probability mass of categories never seen:
// N1 / N, N1 the categories seen exactly once, N the observations
// (Good 1953). 1 when nothing was observed.
double GoodTuringUnseen(const std::vector<int64_t> &counts);

// The rule of three: after n trials without an event, 3 / n is a 95 % upper
// bound for its probability (exact: 1 − 0.05^(1/n)). 1 for n = 0.
double RuleOfThree(int64_t n);

// Batch means: the standard error of a mean from `batches` batch means whose
// sum is `sum` and sum of squares `squares`: sd(batch means) / √batches.
// NaN with fewer than two batches.
double BatchMeansSe(double sum, double squares, int64_t batches);

// Quantiles of a stream of values, mergeable and exact to `tolerance` while
// at most kMaxBins distinct quantised values have been seen; beyond that,
// bins double in width (to tolerance · 2^shift) until they fit. Values are
// quantised as round(v / tolerance); bins of width 2^shift hold the
// quantised values q with q >> shift equal.
class QuantileSketch {
  public:
    static constexpr size_t kMaxBins = 128;

    void Add(double v, double tolerance);
    void Merge(const QuantileSketch &o);
    // The q-quantile (0 ≤ q ≤ 1, the smallest value whose cumulative share
    // reaches q): a bin's centre in units of `tolerance`; NaN when empty.
    double Quantile(double q, double tolerance) const;
    // The bin width in units of the tolerance: 2^shift.
    int64_t BinWidth() const { return int64_t{1} << shift_; }

    // (bin, count), sorted by bin: a few bins per element as a rule, so a
    // sorted vector with the last bin hit remembered beats a tree.
    std::vector<std::pair<int64_t, int64_t>> bins;
    int shift() const { return shift_; }
    void SetShift(int s) { shift_ = s; }

  private:
    // Halves the resolution until the shift is at least `shift` and the
    // bins fit.
    void Coarsen(int shift);
    int shift_ = 0;
    size_t last_ = 0;  // the bin the last value went to
};

}  // namespace coniectura::sampler::stats
