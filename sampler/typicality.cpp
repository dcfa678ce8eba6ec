#include "sampler/typicality.h"

#include <algorithm>
#include <cmath>

namespace coniectura::sampler {

Typicality::Typicality(const eval::Program &program, const Aggregate &aggregate,
                       std::vector<std::string> shapeNames)
    : program_(program), aggregate_(aggregate), names_(std::move(shapeNames)) {
    // Summed in key-hash order: the same total whatever the map's order.
    std::vector<std::pair<uint64_t, double>> absent;
    for (const auto &[h, e] : aggregate.elements)
        absent.emplace_back(h, LogP(aggregate.accepted - e.samples));
    std::sort(absent.begin(), absent.end());
    for (const auto &[h, l] : absent) {
        base_ += l;
        logAbsent_[h] = l;
    }
}

double Typicality::LogP(int64_t k) const {
    return std::log((static_cast<double>(k) + 0.5) /
                    (static_cast<double>(aggregate_.accepted) + 1));
}

double Typicality::LogProbability(const eval::DeriveResult &r) const {
    double score = base_;
    const bool forms = r.leafForms.size() == r.leafNodes.size();
    for (size_t i = 0; i < r.leafNodes.size(); ++i) {
        uint64_t h = aggregate_.ElementHash(r, names_, i);
        auto it = aggregate_.elements.find(h);
        if (it == aggregate_.elements.end()) {
            score += LogP(0);
            continue;
        }
        const ElementStat &e = it->second;
        int64_t k = e.samples;
        if (forms) {
            k = e.otherVariants;  // a form beyond the kept ones
            for (const VariantStat &v : e.variants) {
                if (v.variant == r.leafForms[i].variant) k = v.samples;
            }
        }
        score += LogP(k) - logAbsent_.at(h);
    }
    const size_t attrCount = program_.attrs.size();
    for (size_t shape = 0; shape < r.attrValues.size(); ++shape) {
        for (size_t slot = 0; slot < attrCount; ++slot) {
            if (program_.attrs[slot].isConst) continue;
            const AttrStat &a = aggregate_.attrs[shape * attrCount + slot];
            auto it = a.counts.find(eval::ToString(r.attrValues[shape][slot]));
            score += LogP(it == a.counts.end() ? 0 : it->second);
        }
    }
    return score;
}

}  // namespace coniectura::sampler
