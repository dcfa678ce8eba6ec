#include "core/geom/plan_drawing.h"

#include <algorithm>
#include <cmath>

namespace coniectura::geom {

double DrawnWallThickness(const FloorPlan &plan, const WallSegment &w) {
    return w.thickness > 0 ? w.thickness : plan.wallThickness;
}

PlanBox PlanDrawingBounds(const FloorPlan &plan) {
    PlanBox b;
    for (const PlanRoom &r : plan.rooms) b.Add(r.min), b.Add(r.max);
    for (const WallSegment &w : plan.walls) {
        glm::dvec2 h(DrawnWallThickness(plan, w) / 2);
        for (glm::dvec2 p : {w.a, w.b}) b.Add(p - h), b.Add(p + h);
    }
    return b;
}

std::vector<WallSpan> WallPieces(const WallSegment &w) {
    std::vector<WallSpan> pieces;
    double length = glm::length(w.b - w.a);
    if (!(length > 0)) return pieces;
    // Rooms meet on the centre lines: where no collinear wall goes on, the end reaches half a
    // thickness further (extendA/extendB), so a corner closes without a notch of (t/2)².
    double at = -w.extendA;
    for (size_t i = 0; i < w.openings.size(); ++i) {
        const WallOpening &o = w.openings[i];
        double from = std::clamp(o.from, 0.0, length), to = std::clamp(o.to, 0.0, length);
        if (from > at + 1e-9) pieces.push_back({at, from, static_cast<int>(i)});
        at = std::max(at, to);
    }
    double end = length + w.extendB;
    if (end > at + 1e-9) pieces.push_back({at, end, -1});
    return pieces;
}

ScaleBar ScaleBarLength(double target) {
    ScaleBar best;
    if (!(target > 0)) return best;
    int e = static_cast<int>(std::floor(std::log10(std::max(target, 1e-6))));
    double bestRatio = std::numeric_limits<double>::infinity();
    for (int k = e - 1; k <= e + 1; ++k) {
        for (int m : {1, 2, 5}) {
            double v = m * std::pow(10.0, k);
            double ratio = std::max(v / target, target / v);
            if (ratio >= bestRatio) continue;
            bestRatio = ratio;
            best = {v, k >= 0 ? std::to_string(m) + std::string(size_t(k), '0')
                              : "0." + std::string(size_t(-k - 1), '0') + std::to_string(m)};
        }
    }
    return best;
}

}  // namespace coniectura::geom
