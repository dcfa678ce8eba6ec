#pragma once

// Inline SVG histograms of attr values for the HTML report. Every bar is a
// <rect class="bar">, every declared-probability marker a <path class="declared">,
// so a reader (or a test) can count them. Each plot is an accessible image:
// role="img" with a <title> and a <desc> saying what it shows.

#include <cmath>
#include <cstdint>
#include <string>
#include <vector>

namespace coniectura::reports {

// One value of a discrete attr: observed among the accepted samples, beside
// the probability the rules declare for it (NaN when they declare none).
struct DiscreteBar {
    std::string value;
    int64_t count = 0;
    double frequency = 0, wilsonLo = 0, wilsonHi = 0;
    double declared = NAN;
};

// Bars of observed frequency with Wilson 95 % whiskers, and a marker at the
// declared probability of each value. `id` must be unique in the page (it
// names the title and description elements).
std::string DiscreteHistogramSvg(const std::string &id, const std::string &title,
                                 const std::vector<DiscreteBar> &bars, int64_t n);

// Prior versus posterior of a discrete attr under evidence: one row per
// value, a hollow <circle class="prior"> at the declared probability, a filled
// <circle class="posterior"> at the observed frequency with its Wilson 95 %
// whisker, and a <path class="shift"> between them (none when they coincide
// within half a percentage point). Values without a declared probability get
// no prior marker. A horizontal axis from 0 to the nicest bound that holds
// every marker.
std::string PriorPosteriorSvg(const std::string &id, const std::string &title,
                              const std::vector<DiscreteBar> &bars, int64_t n);

// Equal-width bins over [lo, hi].
struct Histogram {
    double lo = 0, hi = 1;
    std::vector<int64_t> counts;  // counts[i] covers [lo + i·w, lo + (i+1)·w), the last one closed
    int64_t n = 0;
    std::string rule;  // how the bin count was chosen, for the caption

    double Width() const {
        return counts.empty() ? 0 : (hi - lo) / static_cast<double>(counts.size());
    }
};

// The bin rule of the report, for continuous attrs and reported values:
// Freedman–Diaconis width h = 2·IQR·n^(−1/3) (quartiles by linear
// interpolation between order statistics), k = ceil((max − min)/h) bins,
// capped to [1, maxBins]; when the IQR is 0 (more than half the values tie),
// Sturges' k = ceil(log2 n) + 1, capped alike. Identical values give one bin
// of width 1 centred on them. Non-finite values are ignored; no values give
// an empty histogram.
Histogram BinValues(std::vector<double> values, int maxBins = 40);

// Bars of the fraction of samples per bin, with the axis range labelled.
std::string ContinuousHistogramSvg(const std::string &id, const std::string &title,
                                   const Histogram &h);

// A plot of sampled numbers (continuous attrs, reported values): one bar per
// value, with Wilson 95 % whiskers, when they take at most `maxDistinct`
// distinct values (a value computed from a few discrete choices); otherwise
// the histogram of BinValues.
std::string SampledValuesSvg(const std::string &id, const std::string &title,
                             const std::vector<double> &values, size_t maxDistinct = 12);

}  // namespace coniectura::reports
