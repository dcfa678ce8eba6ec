// WallFaces: the polygons of one wall segment's solid. Besides roof_skeleton.cpp, the only
// translation unit that includes CGAL (its headers cost ~17 s and ~1 GB to compile), so
// they stay behind floor_plan.h's plain types.
//
// A wall face minus its openings is a polygon with holes in general (windows), which
// FaceSet/AppendMesh cannot triangulate, so the difference is cut into hole-free pieces by
// CGAL's vertical decomposition: a vertical line (along h) through every vertex, up and down
// to the nearest edge. For rectangular openings the pieces are rectangles (the piers
// between openings, the wall below and above each one); a piece keeps the straight vertices
// where a neighbouring piece's corner touches its side, so the pieces of a face share their
// vertices.

#include <CGAL/Boolean_set_operations_2.h>
#include <CGAL/Exact_predicates_exact_constructions_kernel.h>
#include <CGAL/Polygon_set_2.h>
#include <CGAL/Polygon_vertical_decomposition_2.h>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <iterator>
#include <unordered_map>
#include <utility>

#include "core/geom/floor_plan.h"
#include "core/geom/polygon.h"

namespace coniectura::geom {

namespace {

// Exact constructions: the difference and the decomposition construct the points where a cut
// meets an edge. Exactly computed, each such point of horizontal and vertical edges is a pair
// of input coordinates, so CGAL::to_double gives back the input bits and faces that share a
// corner share it exactly. Epick would round those constructions (and CGAL's booleans
// assume exact ones); measured, it is no faster here: the sweep's bookkeeping dominates
// (~0.1 ms for the difference and ~0.2 ms for the decomposition of a wall with three
// openings).
using Kernel = CGAL::Exact_predicates_exact_constructions_kernel;
using Polygon = CGAL::Polygon_2<Kernel>;
using PolygonWithHoles = CGAL::Polygon_with_holes_2<Kernel>;
using PolygonSet = CGAL::Polygon_set_2<Kernel>;
using Poly2 = std::vector<glm::dvec2>;
using Poly3 = std::vector<glm::dvec3>;

constexpr double kEps = 1e-9;  // metres, as in floor_plan.cpp

// An axis-aligned rectangle in wall coordinates: s along the segment, h up.
struct Rect2 {
    double s0, h0, s1, h1;
};

// The wall's own coordinates: s from a towards b, h up, t across towards the `left` room
// (the plan's left of a→b, (−dv, du) for the direction (du, dv)).
struct WallFrame {
    const PlanFrame &frame;
    glm::dvec2 a, b, across;
    double length;

    // std::lerp gives a and b exactly at s = 0 and s = length.
    glm::dvec3 operator()(double s, double h, double t) const {
        double f = s / length;
        glm::dvec2 p(std::lerp(a.x, b.x, f), std::lerp(a.y, b.y, f));
        p += across * t;
        return frame.World(p.x, p.y, h);
    }
    // A world direction, for the outward side of a face.
    glm::dvec3 Dir(double ds, double dh, double dt) const {
        return (*this)(ds, dh, dt) - (*this)(0, 0, 0);
    }
};

Polygon ToCgal(const Rect2 &r) {
    Polygon p;  // counter-clockwise, as Polygon_set_2 requires
    p.push_back({r.s0, r.h0});
    p.push_back({r.s1, r.h0});
    p.push_back({r.s1, r.h1});
    p.push_back({r.s0, r.h1});
    return p;
}

bool LexLess(const glm::dvec2 &p, const glm::dvec2 &q) {
    return p.x < q.x || (p.x == q.x && p.y < q.y);
}

// A decomposition piece in doubles, counter-clockwise and starting at its lexicographically
// smallest vertex, so that sorting the pieces makes the output independent of the order in
// which CGAL's arrangement lists its faces.
Poly2 Canonical(const Polygon &piece) {
    Poly2 out;
    for (const auto &v : piece.vertices())
        out.emplace_back(CGAL::to_double(v.x()), CGAL::to_double(v.y()));
    if (SignedArea2D(out) < 0) std::reverse(out.begin(), out.end());
    std::rotate(out.begin(), std::min_element(out.begin(), out.end(), LexLess), out.end());
    return out;
}

// The wall face minus the openings, as hole-free convex pieces in (s, h).
std::vector<Poly2> CutFace(const Rect2 &face, const std::vector<Rect2> &openings) {
    std::vector<Polygon> holes;
    for (const Rect2 &r : openings) holes.push_back(ToCgal(r));
    PolygonSet cut;
    cut.join(holes.begin(), holes.end());
    PolygonSet wall(ToCgal(face));
    wall.difference(cut);
    std::vector<PolygonWithHoles> parts;
    wall.polygons_with_holes(std::back_inserter(parts));
    std::vector<Polygon> convex;
    CGAL::Polygon_vertical_decomposition_2<Kernel> decompose;
    for (const PolygonWithHoles &part : parts) decompose(part, std::back_inserter(convex));
    std::vector<Poly2> pieces;
    for (const Polygon &p : convex) pieces.push_back(Canonical(p));
    std::sort(pieces.begin(), pieces.end(), [](const Poly2 &x, const Poly2 &y) {
        return std::lexicographical_compare(x.begin(), x.end(), y.begin(), y.end(), LexLess);
    });
    return pieces;
}

// The same cut, remembered: hypotheses of one study repeat the same walls
// (rooms of the same sizes, doors in the same places), and the boolean
// difference and decomposition are most of a house's cost. Keyed by the
// exact bits of the face and openings in the wall's own coordinates, so a
// remembered cut is exactly the one computed; one table per thread, emptied
// when it grows past kMaxCuts.
struct CutKey {
    std::vector<double> bits;
    bool operator==(const CutKey &) const = default;
};
struct CutKeyHash {
    size_t operator()(const CutKey &k) const {
        uint64_t h = 0x9E3779B97F4A7C15ull;
        for (double d : k.bits) {
            uint64_t u;
            std::memcpy(&u, &d, sizeof u);
            h = (h ^ u) * 0x100000001B3ull;
            h ^= h >> 29;
        }
        return static_cast<size_t>(h);
    }
};
constexpr size_t kMaxCuts = 1 << 14;

std::vector<Poly2> FacePieces(const Rect2 &face, const std::vector<Rect2> &openings) {
    if (openings.empty())
        return {{{face.s0, face.h0}, {face.s1, face.h0}, {face.s1, face.h1}, {face.s0, face.h1}}};
    CutKey key;
    key.bits = {face.s0, face.h0, face.s1, face.h1};
    for (const Rect2 &r : openings) key.bits.insert(key.bits.end(), {r.s0, r.h0, r.s1, r.h1});
    thread_local std::unordered_map<CutKey, std::vector<Poly2>, CutKeyHash> cuts;
    auto it = cuts.find(key);
    if (it != cuts.end()) return it->second;
    std::vector<Poly2> pieces = CutFace(face, openings);
    if (cuts.size() >= kMaxCuts) cuts.clear();
    cuts.emplace(std::move(key), pieces);
    return pieces;
}

// The openings clipped to the wall face; empty ones (or with non-finite bounds) dropped.
std::vector<Rect2> OpeningRects(const WallSegment &w, double length) {
    std::vector<Rect2> out;
    for (const WallOpening &o : w.openings) {
        Rect2 r{std::max(o.from, 0.0), std::max(o.bottom, 0.0), std::min(o.to, length),
                std::min(o.top, w.height)};
        if (r.s1 - r.s0 > kEps && r.h1 - r.h0 > kEps) out.push_back(r);
    }
    return out;
}

// Appends `poly` wound counter-clockwise seen from the side `outward` points to (its Newell
// normal along `outward`).
void AddOriented(Poly3 poly, const glm::dvec3 &outward, std::vector<Poly3> &out) {
    if (glm::dot(NewellNormal(poly), outward) < 0) std::reverse(poly.begin(), poly.end());
    out.push_back(std::move(poly));
}

// A rectangle from its four corners (s, h, t) in boundary order.
void AddQuad(const WallFrame &f, const glm::dvec3 (&c)[4], const glm::dvec3 &outward,
             std::vector<Poly3> &out) {
    Poly3 poly;
    for (const glm::dvec3 &p : c) poly.push_back(f(p.x, p.y, p.z));
    AddOriented(std::move(poly), outward, out);
}

// The two faces at t = ±thickness/2, each facing away from the centre line.
void AddFaces(const WallFrame &f, const std::vector<Poly2> &pieces, double halfT,
              std::vector<Poly3> &out) {
    for (double side : {1.0, -1.0}) {  // the left face first
        for (const Poly2 &piece : pieces) {
            Poly3 poly;
            for (const glm::dvec2 &p : piece) poly.push_back(f(p.x, p.y, side * halfT));
            AddOriented(std::move(poly), f.Dir(0, 0, side), out);
        }
    }
}

// Top and the two ends, the solid running from s0 to s1.
void AddShell(const WallFrame &f, double s0, double s1, double height, double halfT,
              std::vector<Poly3> &out) {
    const double h = height, t = halfT;
    AddQuad(f, {{s0, h, -t}, {s1, h, -t}, {s1, h, t}, {s0, h, t}}, f.Dir(0, 1, 0), out);
    AddQuad(f, {{s0, 0, -t}, {s0, 0, t}, {s0, h, t}, {s0, h, -t}}, f.Dir(-1, 0, 0), out);
    AddQuad(f, {{s1, 0, -t}, {s1, 0, t}, {s1, h, t}, {s1, h, -t}}, f.Dir(1, 0, 0), out);
}

// The inner faces of one opening through the thickness, facing into it: both jambs, the
// head, and the sill when there is wall below the opening (windows; doors reach the floor).
void AddReveals(const WallFrame &f, const Rect2 &r, double halfT, std::vector<Poly3> &out) {
    const double t = halfT;
    AddQuad(f, {{r.s0, r.h0, -t}, {r.s0, r.h0, t}, {r.s0, r.h1, t}, {r.s0, r.h1, -t}},
            f.Dir(1, 0, 0), out);
    AddQuad(f, {{r.s1, r.h0, -t}, {r.s1, r.h0, t}, {r.s1, r.h1, t}, {r.s1, r.h1, -t}},
            f.Dir(-1, 0, 0), out);
    AddQuad(f, {{r.s0, r.h1, -t}, {r.s1, r.h1, -t}, {r.s1, r.h1, t}, {r.s0, r.h1, t}},
            f.Dir(0, -1, 0), out);
    if (r.h0 > kEps)
        AddQuad(f, {{r.s0, r.h0, -t}, {r.s1, r.h0, -t}, {r.s1, r.h0, t}, {r.s0, r.h0, t}},
                f.Dir(0, 1, 0), out);
}

}  // namespace

std::vector<std::vector<glm::dvec3>> WallFaces(const FloorPlan &plan, int wall) {
    if (wall < 0 || wall >= static_cast<int>(plan.walls.size())) return {};
    const WallSegment &w = plan.walls[wall];
    const double length = glm::distance(w.a, w.b);
    if (!(length > kEps) || !(w.height > kEps) || !(w.thickness >= 0)) return {};
    const glm::dvec2 along = (w.b - w.a) / length;
    const WallFrame f{plan.frame, w.a, w.b, glm::dvec2(-along.y, along.x), length};
    const std::vector<Rect2> openings = OpeningRects(w, length);
    std::vector<Poly2> pieces;
    try {
        pieces = FacePieces({-w.extendA, 0, length + w.extendB, w.height}, openings);
    } catch (...) {  // a CGAL precondition; not expected with exact arithmetic
        return {};
    }
    const double halfT = w.thickness / 2;
    std::vector<Poly3> out;
    AddFaces(f, pieces, halfT, out);
    if (!(halfT > kEps)) return out;  // a sheet: the faces alone, nothing else has area
    AddShell(f, -w.extendA, length + w.extendB, w.height, halfT, out);
    for (const Rect2 &r : openings) AddReveals(f, r, halfT, out);
    return out;
}

}  // namespace coniectura::geom
