#include "sampler/stats/gof.h"

#include <algorithm>
#include <boost/math/special_functions/gamma.hpp>
#include <cmath>
#include <limits>

#include "core/base/hash.h"
#include "core/base/random.h"
#include "sampler/stats/apa.h"
#include "sampler/stats/chi_squared.h"

namespace coniectura::sampler::stats {

namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
constexpr double kInf = std::numeric_limits<double>::infinity();
// Relative tolerance of the comparison P(y) <= P(obs), as in scipy's exact tests.
constexpr double kTieTolerance = 1e-7;

// log(y!) for 0 <= y <= n: a table up to 2^21 (16 MB), summed in long double (error < 2e-12
// at 2^21), then Boost's lgamma (not std::lgamma: glibc's writes the global `signgam`, a data
// race when tests run in parallel).
class LogFactorial {
  public:
    explicit LogFactorial(int64_t n)
        : table_(static_cast<size_t>(std::clamp<int64_t>(n, 0, int64_t{1} << 21)) + 1) {
        long double sum = 0.0L;
        table_[0] = 0.0;
        for (size_t y = 1; y < table_.size(); ++y) {
            sum += std::log(static_cast<long double>(y));
            table_[y] = static_cast<double>(sum);
        }
    }
    double operator()(int64_t y) const {
        return static_cast<size_t>(y) < table_.size()
                   ? table_[static_cast<size_t>(y)]
                   : boost::math::lgamma(static_cast<double>(y) + 1.0);
    }

  private:
    std::vector<double> table_;
};

// Sums P(y) over the outcomes y at most as probable as the observation, enumerating the
// compositions of N category by category; the last category takes the remainder.
class ExactEnumeration {
  public:
    ExactEnumeration(const std::vector<double> &logP, int64_t n, double logThreshold)
        : logP_(logP), logFactorial_(n), logThreshold_(logThreshold), n_(n) {}

    void Run() { Visit(0, n_, logFactorial_(n_)); }
    double PValue() const { return std::min(1.0, static_cast<double>(sum_)); }
    uint64_t Outcomes() const { return outcomes_; }

  private:
    void Visit(size_t category, int64_t remaining, double partial) {
        if (category + 1 == logP_.size()) {
            const double logProbability = partial + Term(category, remaining);
            ++outcomes_;
            if (logProbability <= logThreshold_)
                sum_ += std::exp(static_cast<long double>(logProbability));
            return;
        }
        for (int64_t y = 0; y <= remaining; ++y)
            Visit(category + 1, remaining - y, partial + Term(category, y));
    }
    double Term(size_t category, int64_t y) const {
        return static_cast<double>(y) * logP_[category] - logFactorial_(y);
    }

    const std::vector<double> &logP_;
    LogFactorial logFactorial_;
    double logThreshold_;
    int64_t n_;
    long double sum_ = 0.0L;
    uint64_t outcomes_ = 0;
};

// One Binomial(n, p) variate by inversion, searching outward from the mode (mode, mode+1,
// mode−1, mode+2, …): exact in distribution, O(√(np(1−p))) steps, one uniform per variate.
int64_t SampleBinomial(int64_t n, double p, const LogFactorial &logFactorial,
                       base::RandomStream &rng) {
    if (n <= 0 || p <= 0.0) return 0;
    if (p >= 1.0) return n;
    const double q = 1.0 - p;
    const double nd = static_cast<double>(n);
    const int64_t mode =
        std::clamp<int64_t>(static_cast<int64_t>(std::floor((nd + 1.0) * p)), 0, n);
    const double md = static_cast<double>(mode);
    const double pMode = std::exp(logFactorial(n) - logFactorial(mode) - logFactorial(n - mode) +
                                  md * std::log(p) + (nd - md) * std::log(q));
    double u = rng.Uniform() - pMode;
    if (u < 0.0) return mode;
    int64_t up = mode, down = mode;
    double pUp = pMode, pDown = pMode;
    const double odds = p / q;
    while (up < n || down > 0) {
        if (up < n) {
            pUp *= static_cast<double>(n - up) / static_cast<double>(up + 1) * odds;
            ++up;
            u -= pUp;
            if (u < 0.0) return up;
        }
        if (down > 0) {
            pDown *= static_cast<double>(down) / static_cast<double>(n - down + 1) / odds;
            --down;
            u -= pDown;
            if (u < 0.0) return down;
        }
    }
    return mode;  // u left positive by rounding of the pmf sum: vanishingly rare
}

// Fraction (b + 1)/(B + 1) of multinomial draws at most as probable as the observation.
double MonteCarloPValue(const std::vector<double> &p, const std::vector<double> &logP, int64_t n,
                        double logThreshold, int64_t draws, uint64_t seed) {
    const size_t k = p.size();
    std::vector<double> tail(k + 1, 0.0);  // tail[i] = p[i] + … + p[k−1]
    for (size_t i = k; i-- > 0;) tail[i] = tail[i + 1] + p[i];
    const LogFactorial logFactorial(n);
    int64_t asExtreme = 0;
    for (int64_t draw = 0; draw < draws; ++draw) {
        base::RandomStream rng(base::Hash(seed, static_cast<uint64_t>(draw)));
        int64_t remaining = n;
        double logProbability = logFactorial(n);
        for (size_t i = 0; i < k; ++i) {
            int64_t y = remaining;
            if (i + 1 < k)
                y = SampleBinomial(remaining, std::min(1.0, p[i] / tail[i]), logFactorial, rng);
            remaining -= y;
            logProbability += static_cast<double>(y) * logP[i] - logFactorial(y);
        }
        if (logProbability <= logThreshold) ++asExtreme;
    }
    return static_cast<double>(asExtreme + 1) / static_cast<double>(draws + 1);
}

GofResult Fail(std::string error) {
    GofResult r;
    r.pValue = kNaN;
    r.statistic = kNaN;
    r.method = GofMethodName(r.methodUsed);
    r.error = std::move(error);
    return r;
}

}  // namespace

const char *GofMethodName(GofMethod method) {
    switch (method) {
    case GofMethod::Auto: return "auto";
    case GofMethod::Pearson: return "Pearson chi-squared";
    case GofMethod::GTest: return "G-test";
    case GofMethod::Exact: return "exact multinomial";
    case GofMethod::MonteCarlo: return "Monte Carlo multinomial";
    }
    return "?";
}

uint64_t MultinomialOutcomeCount(int64_t n, int categories) {
    if (n < 0 || categories <= 0) return 0;
    const uint64_t un = static_cast<uint64_t>(n);
    uint64_t count = 1;  // C(n + i, i) for i = 0 … k − 1
    for (uint64_t i = 1; i < static_cast<uint64_t>(categories); ++i) {
        if (count > std::numeric_limits<uint64_t>::max() / (un + i))
            return std::numeric_limits<uint64_t>::max();
        count = count * (un + i) / i;
    }
    return count;
}

GofResult GoodnessOfFit(const std::vector<int64_t> &observed,
                        const std::vector<double> &probabilities, const GofOptions &options) {
    if (observed.size() != probabilities.size()) {
        return Fail(std::to_string(observed.size()) + " counts but " +
                    std::to_string(probabilities.size()) + " probabilities");
    }
    if (observed.empty()) return Fail("no categories");
    double sumP = 0.0;
    for (size_t i = 0; i < observed.size(); ++i) {
        if (observed[i] < 0) return Fail("negative count in category " + std::to_string(i));
        if (!(probabilities[i] >= 0.0) || std::isinf(probabilities[i])) {
            return Fail("probability of category " + std::to_string(i) +
                        " is not a finite value >= 0");
        }
        sumP += probabilities[i];
    }
    if (!(std::abs(sumP - 1.0) <= 1e-6))
        return Fail("probabilities sum to " + std::to_string(sumP) + ", not 1");

    GofResult r;
    std::vector<int64_t> counts;
    std::vector<double> p;
    for (size_t i = 0; i < observed.size(); ++i) {
        if (probabilities[i] == 0.0) {
            if (observed[i] > 0) r.impossibleCategory = true;
            continue;  // p = 0, O = 0: no information, dropped
        }
        counts.push_back(observed[i]);
        p.push_back(probabilities[i] / sumP);
    }
    for (int64_t c : observed) r.n += c;
    if (r.n == 0) return Fail("no observations (N = 0)");
    r.categories = static_cast<int>(counts.size());
    r.df = static_cast<double>(counts.size()) - 1.0;

    GofMethod method = options.method;
    const uint64_t outcomeCount = MultinomialOutcomeCount(r.n, r.categories);
    if (method == GofMethod::Auto) {
        bool smallExpected = false;
        for (double pi : p) smallExpected = smallExpected || static_cast<double>(r.n) * pi < 5.0;
        method = !smallExpected                             ? GofMethod::Pearson
                 : outcomeCount <= options.maxExactOutcomes ? GofMethod::Exact
                                                            : GofMethod::MonteCarlo;
    }
    if (method == GofMethod::Exact && outcomeCount > options.maxExactOutcomes)
        method = GofMethod::MonteCarlo;
    r.methodUsed = method;
    r.method = GofMethodName(method);

    if (r.impossibleCategory) {
        r.statistic = r.chiSquare = r.gStatistic = kInf;
        r.pValue = 0.0;
        return r;
    }

    const double nd = static_cast<double>(r.n);
    for (size_t i = 0; i < counts.size(); ++i) {
        const double o = static_cast<double>(counts[i]);
        const double e = nd * p[i];
        r.chiSquare += (o - e) * (o - e) / e;
        if (counts[i] > 0) r.gStatistic += 2.0 * o * std::log(o / e);
    }
    r.gStatistic = std::max(0.0, r.gStatistic);  // G >= 0; rounding can leave −1e-16

    if (method == GofMethod::Pearson || method == GofMethod::GTest) {
        r.statistic = method == GofMethod::Pearson ? r.chiSquare : r.gStatistic;
        r.pValue = r.categories > 1 ? ChiSquaredSf(r.statistic, r.df) : 1.0;
        return r;
    }

    std::vector<double> logP(p.size());
    for (size_t i = 0; i < p.size(); ++i) logP[i] = std::log(p[i]);
    const LogFactorial logFactorial(r.n);
    double logObserved = logFactorial(r.n);
    for (size_t i = 0; i < counts.size(); ++i) {
        logObserved += static_cast<double>(counts[i]) * logP[i] - logFactorial(counts[i]);
    }
    r.statistic = std::exp(logObserved);
    const double logThreshold = logObserved + std::log1p(kTieTolerance);
    if (method == GofMethod::Exact) {
        ExactEnumeration enumeration(logP, r.n, logThreshold);
        enumeration.Run();
        r.pValue = enumeration.PValue();
        r.outcomes = enumeration.Outcomes();
    } else {
        const int64_t draws = std::max<int64_t>(1, options.monteCarloDraws);
        r.pValue = MonteCarloPValue(p, logP, r.n, logThreshold, draws, options.seed);
        r.pValueError = std::sqrt(r.pValue * (1.0 - r.pValue) / static_cast<double>(draws));
        r.outcomes = static_cast<uint64_t>(draws);
    }
    return r;
}

std::string GofResult::ToString() const {
    if (!Ok()) return std::string(method) + " test: invalid (" + error + ")";
    const std::string df = FormatStatistic(this->df, 0);
    const std::string nText = "N = " + std::to_string(n);
    std::string text;
    switch (methodUsed) {
    case GofMethod::Pearson:
    case GofMethod::Auto:
        text = "χ²(" + df + ", " + nText + ") = " + FormatStatistic(statistic) + ", " +
               FormatPValue(pValue);
        break;
    case GofMethod::GTest:
        text = "G(" + df + ", " + nText + ") = " + FormatStatistic(statistic) + ", " +
               FormatPValue(pValue);
        break;
    case GofMethod::Exact:
        text = "exact multinomial test, k = " + std::to_string(categories) + ", " + nText + ", " +
               FormatPValue(pValue);
        break;
    case GofMethod::MonteCarlo:
        text = "Monte Carlo multinomial test (" + std::to_string(outcomes) +
               " draws), k = " + std::to_string(categories) + ", " + nText + ", " +
               FormatPValue(pValue) + " (standard error " + FormatUnit(pValueError, 4) + ")";
        break;
    }
    if (impossibleCategory) text += " (a category of declared probability 0 was observed)";
    return text;
}

}  // namespace coniectura::sampler::stats
