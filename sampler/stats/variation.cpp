#include "sampler/stats/variation.h"

#include <algorithm>
#include <cmath>

namespace coniectura::sampler::stats {

double EntropyBits(const std::vector<int64_t> &counts) {
    int64_t n = 0;
    for (int64_t c : counts) n += c;
    if (n == 0) return 0;
    double h = 0;
    for (int64_t c : counts) {
        if (c <= 0) continue;
        double p = static_cast<double>(c) / static_cast<double>(n);
        h -= p * std::log2(p);
    }
    return h == 0 ? 0.0 : h;  // never -0
}

double GoodTuringUnseen(const std::vector<int64_t> &counts) {
    int64_t n = 0, singletons = 0;
    for (int64_t c : counts) {
        n += c;
        singletons += c == 1;
    }
    return n == 0 ? 1.0 : static_cast<double>(singletons) / static_cast<double>(n);
}

double RuleOfThree(int64_t n) {
    return n <= 0 ? 1.0 : std::min(1.0, 3.0 / static_cast<double>(n));
}

double BatchMeansSe(double sum, double squares, int64_t batches) {
    if (batches < 2) return NAN;
    double b = static_cast<double>(batches);
    double variance = std::max(0.0, (squares - sum * sum / b) / (b - 1));
    return std::sqrt(variance / b);
}

void QuantileSketch::Add(double v, double tolerance) {
    if (!std::isfinite(v)) return;
    int64_t b = std::llround(v / tolerance) >> shift_;
    if (last_ < bins.size() && bins[last_].first == b) {
        ++bins[last_].second;
        return;
    }
    auto it = std::lower_bound(bins.begin(), bins.end(), std::make_pair(b, int64_t{0}));
    if (it != bins.end() && it->first == b) {
        ++it->second;
    } else {
        it = bins.insert(it, {b, 1});
    }
    last_ = static_cast<size_t>(it - bins.begin());
    if (bins.size() > kMaxBins) Coarsen(shift_);
}

// Adds `count` to `bin` of the sorted `bins` (appending when it is the last).
static void AddBin(std::vector<std::pair<int64_t, int64_t>> &bins, int64_t bin, int64_t count) {
    if (!bins.empty() && bins.back().first == bin) {
        bins.back().second += count;
        return;
    }
    auto it = std::lower_bound(bins.begin(), bins.end(), std::make_pair(bin, int64_t{0}));
    if (it != bins.end() && it->first == bin) {
        it->second += count;
    } else {
        bins.insert(it, {bin, count});
    }
}

void QuantileSketch::Coarsen(int shift) {
    while (shift_ < shift || bins.size() > kMaxBins) {
        std::vector<std::pair<int64_t, int64_t>> coarse;
        for (const auto &[b, c] : bins) AddBin(coarse, b >> 1, c);
        bins = std::move(coarse);
        ++shift_;
    }
    last_ = 0;
}

void QuantileSketch::Merge(const QuantileSketch &o) {
    if (o.bins.empty()) return;
    if (o.shift_ > shift_) Coarsen(o.shift_);
    int step = shift_ - o.shift_;
    for (const auto &[b, c] : o.bins) AddBin(bins, b >> step, c);
    Coarsen(shift_);
}

double QuantileSketch::Quantile(double q, double tolerance) const {
    int64_t n = 0;
    for (const auto &[b, c] : bins) n += c;
    if (n == 0) return NAN;
    double want = q * static_cast<double>(n);
    int64_t cum = 0;
    for (const auto &[b, c] : bins) {
        cum += c;
        if (static_cast<double>(cum) >= want) {
            if (shift_ == 0) return static_cast<double>(b) * tolerance;
            double width = static_cast<double>(BinWidth());
            return ((static_cast<double>(b) + 0.5) * width - 0.5) * tolerance;
        }
    }
    return static_cast<double>(bins.rbegin()->first) * tolerance;
}

}  // namespace coniectura::sampler::stats
