#pragma once

#include <cstdint>
#include <string>
#include <vector>

// Goodness of fit of observed category counts to declared probabilities: did the sampler
// produce each outcome of a rule with the frequency the rule declares?
//
// Methods:
//   Pearson     X² = Σ (O−E)²/E, df = k − 1, p from the chi-squared survival function.
//   GTest       G = 2 Σ O ln(O/E) (terms with O = 0 count 0), df = k − 1, chi-squared p.
//   Exact       exact multinomial test: p = Σ P(y) over all outcomes y (compositions of N into
//               k parts) with P(y) <= P(obs)·(1 + 1e-7); the relative tolerance keeps outcomes
//               whose probability ties the observed one up to rounding. When the number of
//               outcomes C(N+k−1, k−1) exceeds GofOptions::maxExactOutcomes the p-value is
//               estimated by Monte Carlo instead (see MonteCarlo) and `methodUsed` says so.
//   MonteCarlo  B = GofOptions::monteCarloDraws multinomial samples (counter-based streams
//               keyed by GofOptions::seed and the draw index, so the result does not depend on
//               threads or call order); p = (b + 1)/(B + 1) with b the number of draws as or
//               less probable than the observation (the estimate never returns 0).
//               Time O(B·k·√N): ~50 ms for N = 10, ~1 s for N = 10⁶ and k = 4.
//   Auto        When some expected count E_i < 5 (where the chi-squared approximation is
//               anti-conservative): Exact when the enumeration fits under the cap, else
//               MonteCarlo. Pearson when every E_i >= 5.
//
// Categories with declared p = 0 and O = 0 are dropped before anything else. A category with
// p = 0 but O > 0 makes the declared model impossible: p-value 0, statistic +∞,
// `impossibleCategory` set.
namespace coniectura::sampler::stats {

enum class GofMethod { Auto, Pearson, GTest, Exact, MonteCarlo };

// "auto", "Pearson chi-squared", "G-test", "exact multinomial", "Monte Carlo multinomial".
const char *GofMethodName(GofMethod method);

struct GofOptions {
    GofMethod method = GofMethod::Auto;
    // Largest number of outcomes the exact test enumerates (~40 ms per million outcomes).
    uint64_t maxExactOutcomes = 1'000'000;
    // Draws of the Monte Carlo estimate: standard error <= 0.0016, ~0.0007 near p = .05.
    int64_t monteCarloDraws = 100'000;
    uint64_t seed = 0x436F6E6965637475ull;  // "Coniectu"
};

struct GofResult {
    GofMethod methodUsed = GofMethod::Pearson;  // never Auto
    std::string method;                         // GofMethodName(methodUsed)
    // X² for Pearson, G for GTest, P(observed outcome) for Exact and MonteCarlo.
    double statistic = 0.0;
    double df = 0.0;  // k − 1 after dropping empty impossible categories
    double pValue = 1.0;
    // MonteCarlo: the estimate's standard error, √(p(1 − p)/B); else 0.
    double pValueError = 0.0;
    double chiSquare = 0.0;           // Pearson X², whatever the method
    double gStatistic = 0.0;          // G, whatever the method
    int64_t n = 0;                    // total count N
    int categories = 0;               // k after dropping
    uint64_t outcomes = 0;            // outcomes enumerated (Exact) or draws (MonteCarlo); else 0
    bool impossibleCategory = false;  // some O > 0 where p = 0: p-value 0
    std::string error;                // empty on success; then pValue is NaN

    bool Ok() const { return error.empty(); }
    // "χ²(2, N = 1000) = 1.42, p = .49", "G(2, N = 1000) = 1.39, p = .50",
    // "exact multinomial test, k = 3, N = 10, p = .17".
    std::string ToString() const;
};

// Tests `observed` counts (non-negative) against `probabilities` (non-negative, same length,
// summing to 1 within 1e-6; they are renormalised to sum exactly 1). Failure (mismatched
// lengths, negative or non-finite entries, N = 0) is reported in `error`, never thrown.
GofResult GoodnessOfFit(const std::vector<int64_t> &observed,
                        const std::vector<double> &probabilities, const GofOptions &options = {});

// Number of outcomes of the exact test, C(N + k − 1, k − 1), saturated at UINT64_MAX.
uint64_t MultinomialOutcomeCount(int64_t n, int categories);

}  // namespace coniectura::sampler::stats
