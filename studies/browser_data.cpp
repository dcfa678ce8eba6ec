#include "studies/browser_data.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <map>
#include <string>
#include <unordered_map>

#include <tbb/parallel_for.h>

#include "core/base/hash.h"
#include "sampler/typicality.h"

namespace coniectura::studies {

namespace {

struct Derived {
    eval::DeriveResult r;
    double logProbability = NAN;
};

// A leaf's triangles with its coincident vertices welded (leaves repeat a
// vertex for each face's flat normal; the browser shades flat by itself).
reports::BrowserMesh LeafMesh(const geom::Mesh &mesh, const geom::Leaf &leaf) {
    reports::BrowserMesh out;
    std::map<std::array<uint32_t, 3>, uint32_t> ids;
    for (uint32_t i = leaf.firstIndex; i < leaf.firstIndex + leaf.indexCount; ++i) {
        const glm::vec3 &v = mesh.positions[mesh.indices[i]];
        std::array<uint32_t, 3> bits;
        std::memcpy(bits.data(), &v[0], sizeof bits);
        auto [it, added] = ids.try_emplace(bits, static_cast<uint32_t>(ids.size()));
        if (added) out.positions.insert(out.positions.end(), {v.x, v.y, v.z});
        out.indices.push_back(it->second);
    }
    return out;
}

uint64_t MeshHash(const reports::BrowserMesh &m) {
    uint64_t h = base::Hash(m.positions.size(), m.indices.size());
    for (float f : m.positions) {
        uint32_t bits;
        std::memcpy(&bits, &f, sizeof bits);
        h = base::HashCombine(h, bits);
    }
    for (uint32_t i : m.indices) h = base::HashCombine(h, i);
    return h;
}

bool SameMesh(const reports::BrowserMesh &a, const reports::BrowserMesh &b) {
    return a.positions == b.positions && a.indices == b.indices;
}

uint32_t Rgb(const glm::vec4 &c) {
    auto byte = [](float x) {
        return static_cast<uint32_t>(std::lround(std::clamp(x, 0.0f, 1.0f) * 255.0f));
    };
    return byte(c.r) << 16 | byte(c.g) << 8 | byte(c.b);
}

// Meshes and elements stored once across the hypotheses, with the bytes
// they take in the report (16-bit coordinates and indices, roughly).
class Builder {
  public:
    Builder(const Prepared &p, reports::HypothesisBrowserData &out) : p_(p), out_(out) {}

    // Adds the hypothesis when it fits `budget` (the first always does).
    bool Add(const Derived &d, int64_t sample, std::vector<std::string> roles, size_t budget) {
        const geom::Model &model = d.r.model;
        reports::BrowserHypothesis h;
        h.sample = sample;
        h.logProbability = d.logProbability;
        h.roles = std::move(roles);
        size_t cost = 0;
        std::vector<reports::BrowserMesh> newMeshes;
        std::vector<reports::BrowserElement> newElements;
        std::vector<std::pair<uint64_t, std::string>> newKeys;  // mesh hash, element identity
        for (const geom::Leaf &leaf : model.leaves) {
            if (leaf.indexCount == 0) continue;
            reports::BrowserMesh m = LeafMesh(model.mesh, leaf);
            uint64_t mh = MeshHash(m);
            uint32_t meshId = Find(mh, m, newMeshes);
            if (meshId == kNone) {
                meshId = static_cast<uint32_t>(out_.meshes.size() + newMeshes.size());
                cost += m.positions.size() * 2 + m.indices.size() * 2;
                newMeshes.push_back(std::move(m));
                meshIndex_.emplace(mh, meshId);
            }
            reports::BrowserElement e;
            e.key = leaf.key;
            if (p_.shapes.size() > 1) e.key = p_.shapes[leaf.initialShape].name + ":" + e.key;
            e.label = leaf.label;
            e.ruleLoc = leaf.ruleLoc;
            e.color = Rgb(leaf.color);
            e.mesh = meshId;
            std::string id = e.key + '\n' + e.ruleLoc + '\n' + std::to_string(e.color) + '\n' +
                             std::to_string(meshId);
            auto it = elementIds_.find(id);
            if (it == elementIds_.end()) {
                uint32_t next = static_cast<uint32_t>(out_.elements.size() + newElements.size());
                it = elementIds_.emplace(id, next).first;
                cost += 24 + e.key.size() / 4;
                newElements.push_back(std::move(e));
                newKeys.emplace_back(mh, id);
            }
            h.elements.push_back(it->second);
            cost += 2;
        }
        if (!out_.hypotheses.empty() && bytes_ + cost > budget) {
            // Undo what this hypothesis would have added.
            for (const auto &[mh, id] : newKeys) elementIds_.erase(id);
            for (auto it = meshIndex_.begin(); it != meshIndex_.end();) {
                it = it->second >= out_.meshes.size() ? meshIndex_.erase(it) : std::next(it);
            }
            return false;
        }
        bytes_ += cost;
        for (reports::BrowserMesh &m : newMeshes) out_.meshes.push_back(std::move(m));
        for (reports::BrowserElement &e : newElements) out_.elements.push_back(std::move(e));
        out_.hypotheses.push_back(std::move(h));
        return true;
    }

  private:
    static constexpr uint32_t kNone = UINT32_MAX;

    // A stored mesh (or one of this hypothesis's new ones) equal to `m`.
    uint32_t Find(uint64_t hash, const reports::BrowserMesh &m,
                  const std::vector<reports::BrowserMesh> &pending) const {
        auto [first, last] = meshIndex_.equal_range(hash);
        for (auto it = first; it != last; ++it) {
            uint32_t id = it->second;
            const reports::BrowserMesh &other =
                id < out_.meshes.size() ? out_.meshes[id] : pending[id - out_.meshes.size()];
            if (SameMesh(other, m)) return id;
        }
        return kNone;
    }

    const Prepared &p_;
    reports::HypothesisBrowserData &out_;
    std::unordered_multimap<uint64_t, uint32_t> meshIndex_;
    std::unordered_map<std::string, uint32_t> elementIds_;
    size_t bytes_ = 0;
};

}  // namespace

std::shared_ptr<reports::HypothesisBrowserData> MakeBrowserData(
    const Prepared &p, const sampler::Aggregate &aggregate,
    const std::vector<std::pair<int64_t, uint64_t>> &accepted, const BrowserPicks &picks,
    size_t budget) {
    auto out = std::make_shared<reports::HypothesisBrowserData>();
    out->sortAttr = p.study.sort;
    // The hypotheses with a role first (they must fit), then the first ones.
    std::vector<std::pair<size_t, std::vector<std::string>>> order;
    for (const auto &[i, role] : picks.roles) {
        if (i >= accepted.size()) continue;
        auto it =
            std::find_if(order.begin(), order.end(), [&](const auto &o) { return o.first == i; });
        if (it == order.end())
            order.push_back({i, {role}});
        else
            it->second.push_back(role);
    }
    size_t first = std::min(picks.first, accepted.size());
    for (size_t i = 0; i < first; ++i) {
        auto it =
            std::find_if(order.begin(), order.end(), [&](const auto &o) { return o.first == i; });
        if (it == order.end()) order.push_back({i, {}});
    }
    std::vector<std::string> names;
    for (const eval::InitialShape &s : p.shapes) names.push_back(s.name);
    sampler::Typicality typicality(p.program, aggregate, names);
    Builder builder(p, *out);
    // Blocks derived in parallel, added in order: the same data for any
    // thread count, and never more than a block of models in memory.
    constexpr size_t kBlock = 16;
    size_t kept = 0;
    bool full = false;
    for (size_t b = 0; b < order.size() && !full; b += kBlock) {
        size_t end = std::min(order.size(), b + kBlock);
        std::vector<Derived> derived(end - b);
        tbb::parallel_for(b, end, [&](size_t k) {
            eval::Interpreter interp(p.program);
            eval::DeriveOptions o = p.options.derive;
            o.seed = accepted[order[k].first].second;
            o.recordForms = true;
            Derived &d = derived[k - b];
            d.r = interp.Derive(p.shapes, o);
            if (d.r.ok) d.logProbability = typicality.LogProbability(d.r);
        });
        for (size_t k = b; k < end && !full; ++k) {
            if (!derived[k - b].r.ok) continue;
            full = !builder.Add(derived[k - b], accepted[order[k].first].first, order[k].second,
                                budget);
            kept += !full;
        }
    }
    if (kept < order.size()) {
        char mb[32];
        std::snprintf(mb, sizeof mb, "%.1f", static_cast<double>(budget) / 1e6);
        out->note = "Only " + std::to_string(kept) + " of the " + std::to_string(order.size()) +
                    " hypotheses picked for the browser fit its size budget of " + mb + " MB.";
    }
    return out;
}

}  // namespace coniectura::studies
