// Polygon operations on a 50-vertex concave footprint with a hole: offset
// (shrinking and growing), setback (some edges, every edge) and innerRectangle
// (scope- and edge-aligned). Target: 200 µs
// each. Figures go to bench/README.md.
#include <benchmark/benchmark.h>

#include <cmath>

#include "core/geom/polygon_ops.h"

using namespace coniectura;

namespace {

// A star of 50 vertices, radii alternating about 20 m and 15 m (25 reflex
// vertices), with a 5 x 4 m courtyard off its centre. The radii and angles are
// perturbed: a regular star's skeleton events all coincide, a degenerate case that
// sends CGAL's predicates to exact arithmetic (~60 ms) and no real footprint has.
geom::PolygonWithHoles2 Footprint() {
    geom::PolygonWithHoles2 p;
    for (int k = 0; k < 50; ++k) {
        double a = 2 * M_PI * (k + 0.3 * std::sin(2.3 * k)) / 50;
        double r = (k % 2 == 0 ? 20.0 : 15.0) + 0.8 * std::sin(1.7 * k);
        p.outer.emplace_back(r * std::cos(a), r * std::sin(a));
    }
    p.holes.push_back({{-3, -1}, {-3, 3}, {2, 3}, {2, -1}});
    return p;
}

void BM_OffsetShrink(benchmark::State &state) {
    const geom::PolygonWithHoles2 p = Footprint();
    for (auto _ : state) benchmark::DoNotOptimize(geom::OffsetPolygon(p, -1.0));
}
void BM_OffsetGrow(benchmark::State &state) {
    const geom::PolygonWithHoles2 p = Footprint();
    for (auto _ : state) benchmark::DoNotOptimize(geom::OffsetPolygon(p, 1.0));
}
// Every fifth edge set back by 1.5 m (the others stay).
void BM_SetbackSomeEdges(benchmark::State &state) {
    const geom::PolygonWithHoles2 p = Footprint();
    std::vector<double> d(geom::EdgeCount(p), 0.0);
    for (size_t e = 0; e < 50; e += 5) d[e] = 1.5;
    for (auto _ : state) benchmark::DoNotOptimize(geom::SetbackPolygon(p, d));
}
void BM_SetbackAllEdges(benchmark::State &state) {
    const geom::PolygonWithHoles2 p = Footprint();
    std::vector<double> d(geom::EdgeCount(p), 1.5);
    for (auto _ : state) benchmark::DoNotOptimize(geom::SetbackPolygon(p, d));
}

void BM_InnerRectangleScope(benchmark::State &state) {
    const geom::PolygonWithHoles2 p = Footprint();
    for (auto _ : state) benchmark::DoNotOptimize(geom::InnerRectangle(p, false));
}
void BM_InnerRectangleEdge(benchmark::State &state) {
    const geom::PolygonWithHoles2 p = Footprint();
    for (auto _ : state) benchmark::DoNotOptimize(geom::InnerRectangle(p, true));
}

}  // namespace

BENCHMARK(BM_InnerRectangleScope)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_InnerRectangleEdge)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_OffsetShrink)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_OffsetGrow)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_SetbackSomeEdges)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_SetbackAllEdges)->Unit(benchmark::kMicrosecond);
BENCHMARK_MAIN();
