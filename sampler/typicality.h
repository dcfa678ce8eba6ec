#pragma once

// How typical a hypothesis is: the log-probability of its configuration under
// the study's empirical marginals, each attr value and each element's form
// (or absence) counted as independent:
//   log L = Σ_attrs log p̂(value) + Σ_elements log p̂(its variant, or absent),
// with every p̂ = (k + ½) / (n + 1) from the aggregate's counts (k of n), so
// an unseen value or form is unlikely, never impossible. The most typical
// hypothesis maximises it, the least typical minimises it.

#include <string>
#include <unordered_map>
#include <vector>

#include "core/eval/interpreter.h"
#include "sampler/aggregate.h"

namespace coniectura::sampler {

class Typicality {
  public:
    // `program` is the one `aggregate` was made for; `shapeNames` its shapes.
    Typicality(const eval::Program &program, const Aggregate &aggregate,
               std::vector<std::string> shapeNames);

    // log L of a derivation made with recordForms (natural log).
    double LogProbability(const eval::DeriveResult &r) const;

  private:
    double LogP(int64_t k) const;

    const eval::Program &program_;
    const Aggregate &aggregate_;
    std::vector<std::string> names_;
    double base_ = 0;  // Σ over the elements of log p̂(absent)
    std::unordered_map<uint64_t, double> logAbsent_;
};

}  // namespace coniectura::sampler
