#include "core/eval/pack_order.h"

#include <algorithm>
#include <numeric>

namespace coniectura::eval {

namespace {

int Find(std::vector<int> &parent, int i) {
    while (parent[i] != i) i = parent[i] = parent[parent[i]];
    return i;
}

// Uniform integer in [0, n).
int Below(base::RandomStream &rng, int n) {
    return static_cast<int>(rng.NextBits() % static_cast<uint64_t>(n));
}

}  // namespace

PackOrder OrderParts(const PackOrderRequest &req, base::RandomStream &rng) {
    const int n = req.parts;
    PackOrder out;
    std::vector<std::vector<int>> next(n);
    std::vector<int> parent(n);
    std::iota(parent.begin(), parent.end(), 0);
    for (size_t k = 0; k < req.adjacent.size(); ++k) {
        auto [a, b] = req.adjacent[k];
        // A pair already kept (either way round) asks for nothing new: every
        // order meeting the first copy meets it, so it is not dropped.
        if (req.shuffle && std::find(next[a].begin(), next[a].end(), b) != next[a].end()) continue;
        bool ok = a != b && next[a].size() < 2 && next[b].size() < 2 &&
                  Find(parent, a) != Find(parent, b);
        if (!req.shuffle) ok = a != b && (a - b == 1 || b - a == 1);
        if (!ok) {
            out.droppedPairs.push_back(static_cast<int>(k));
            continue;
        }
        next[a].push_back(b);
        next[b].push_back(a);
        parent[Find(parent, a)] = Find(parent, b);
    }
    if (!req.shuffle) {
        out.order.resize(n);
        std::iota(out.order.begin(), out.order.end(), 0);
        out.firstDropped = req.first > 0;
        out.lastDropped = req.last >= 0 && req.last != n - 1;
        return out;
    }

    // The paths, each walked from its lowest-numbered end.
    std::vector<std::vector<int>> paths;
    std::vector<int> pathOf(n, -1);
    for (int i = 0; i < n; ++i) {
        if (pathOf[i] >= 0 || next[i].size() == 2) continue;
        std::vector<int> path;
        for (int prev = -1, cur = i; cur >= 0;) {
            path.push_back(cur);
            pathOf[cur] = static_cast<int>(paths.size());
            int step = -1;
            for (int m : next[cur]) {
                if (m != prev) step = m;
            }
            prev = cur;
            cur = step;
        }
        paths.push_back(std::move(path));
    }

    // A demanded end must be an end of its path; first and last share a path
    // only when that path is the whole order.
    auto isEnd = [&](int part) {
        const std::vector<int> &p = paths[pathOf[part]];
        return p.front() == part || p.back() == part;
    };
    int first = req.first, last = req.last;
    if (first >= 0 && !isEnd(first)) first = -1, out.firstDropped = true;
    if (last >= 0 && !isEnd(last)) last = -1, out.lastDropped = true;
    if (first >= 0 && last >= 0 &&
        ((first == last && n > 1) || (pathOf[first] == pathOf[last] && paths.size() > 1))) {
        last = -1, out.lastDropped = true;
    }

    std::vector<int> middle;
    for (int p = 0; p < static_cast<int>(paths.size()); ++p) {
        if ((first >= 0 && p == pathOf[first]) || (last >= 0 && p == pathOf[last])) continue;
        middle.push_back(p);
    }
    for (int i = static_cast<int>(middle.size()) - 1; i > 0; --i) {
        std::swap(middle[i], middle[Below(rng, i + 1)]);
    }
    auto append = [&](int p, int startWith, int endWith) {
        std::vector<int> path = paths[p];
        bool flip = false;
        if (startWith >= 0) {
            flip = path.front() != startWith;
        } else if (endWith >= 0) {
            flip = path.back() != endWith;
        } else if (path.size() > 1) {
            flip = (rng.NextBits() & 1) != 0;
        }
        if (flip) std::reverse(path.begin(), path.end());
        out.order.insert(out.order.end(), path.begin(), path.end());
    };
    if (first >= 0) {
        bool together = last >= 0 && pathOf[last] == pathOf[first];
        append(pathOf[first], first, together ? last : -1);
    }
    for (int p : middle) append(p, -1, -1);
    if (last >= 0 && (first < 0 || pathOf[last] != pathOf[first])) append(pathOf[last], -1, last);
    return out;
}

}  // namespace coniectura::eval
