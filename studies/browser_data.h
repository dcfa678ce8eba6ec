#pragma once

// The hypotheses of the report's interactive browser (reports/browser.h):
// re-derived from their seeds, each leaf's triangles as a mesh, every
// distinct element form stored once.

#include <cstddef>
#include <cstdint>
#include <memory>
#include <utility>
#include <vector>

#include "reports/browser.h"
#include "sampler/aggregate.h"
#include "studies/prepared.h"

namespace coniectura::studies {

// Of at most this many bytes (meshes at 16 bits a coordinate, elements and
// references) before base64: a study's browser keeps the hypotheses that fit.
inline constexpr size_t kBrowserBudgetBytes = 3'500'000;

// Which of the accepted hypotheses (indices into `accepted`) have a role.
struct BrowserPicks {
    size_t first = 0;  // the first `first` hypotheses (the contact sheet's)
    std::vector<std::pair<size_t, std::string>> roles;  // (index, "most typical"), …
};

// The browser's data for the picked hypotheses of `accepted` (index, seed),
// in sample order, then those with a role the first ones do not include.
// Hypotheses beyond `budget` bytes are left out, and the note says so. The
// same data for any thread count.
[[nodiscard]] std::shared_ptr<reports::HypothesisBrowserData> MakeBrowserData(
    const Prepared &p, const sampler::Aggregate &aggregate,
    const std::vector<std::pair<int64_t, uint64_t>> &accepted, const BrowserPicks &picks,
    size_t budget = kBrowserBudgetBytes);

}  // namespace coniectura::studies
