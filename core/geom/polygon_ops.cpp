// offset, setback and the hole-free pieces of a region, on CGAL: straight skeletons with
// Epick (exact predicates; skeleton nodes are doubles), Booleans with Epeck (CGAL's
// Booleans assume exact constructions). CGAL's headers stay in this file (libraries.md).

#include "core/geom/polygon_ops.h"

#include <CGAL/Boolean_set_operations_2.h>
#include <CGAL/Exact_predicates_exact_constructions_kernel.h>
#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Polygon_set_2.h>
#include <CGAL/Polygon_with_holes_2.h>
#include <CGAL/arrange_offset_polygons_2.h>
#include <CGAL/create_offset_polygons_2.h>
#include <CGAL/create_offset_polygons_from_polygon_with_holes_2.h>
#include <CGAL/create_straight_skeleton_from_polygon_with_holes_2.h>

#include <algorithm>
#include <cmath>
#include <exception>
#include <iterator>
#include <map>
#include <utility>

#include "core/geom/polygon.h"
#include "core/geom/roof.h"

namespace coniectura::geom {

namespace {

using glm::dvec2;
using glm::dvec3;

using Ik = CGAL::Exact_predicates_inexact_constructions_kernel;
using IPolygon = CGAL::Polygon_2<Ik>;
using IPolygonWithHoles = CGAL::Polygon_with_holes_2<Ik>;
using Skeleton = CGAL::Straight_skeleton_2<Ik>;

using Ek = CGAL::Exact_predicates_exact_constructions_kernel;
using EPolygon = CGAL::Polygon_2<Ek>;
using EPolygonWithHoles = CGAL::Polygon_with_holes_2<Ek>;
using EPolygonSet = CGAL::Polygon_set_2<Ek>;

// ---------------------------------------------------------------------------
// Conversions

template <typename Polygon>
Polygon ToCgal(const Loop2 &loop) {
    Polygon p;
    for (const dvec2 &v : loop) p.push_back(typename Polygon::Point_2(v.x, v.y));
    return p;
}

template <typename Polygon>
Loop2 FromCgal(const Polygon &p) {
    Loop2 out;
    out.reserve(p.size());
    for (auto it = p.vertices_begin(); it != p.vertices_end(); ++it) {
        out.emplace_back(CGAL::to_double(it->x()), CGAL::to_double(it->y()));
    }
    return out;
}

template <typename PolygonWithHoles>
PolygonWithHoles ToCgalWithHoles(const PolygonWithHoles2 &p) {
    using Polygon = typename PolygonWithHoles::Polygon_2;
    PolygonWithHoles out(ToCgal<Polygon>(p.outer));
    for (const Loop2 &h : p.holes) out.add_hole(ToCgal<Polygon>(h));
    return out;
}

double Extent(const Loop2 &loop) {
    dvec2 lo(INFINITY), hi(-INFINITY);
    for (const dvec2 &v : loop) lo = glm::min(lo, v), hi = glm::max(hi, v);
    return loop.empty() ? 0.0 : glm::length(hi - lo);
}

double Cross(const dvec2 &a, const dvec2 &b) {
    return a.x * b.y - a.y * b.x;
}

// ---------------------------------------------------------------------------
// Hole-free pieces (exact)

void AppendPieces(const EPolygonWithHoles &p, std::vector<Loop2> &out, int depth) {
    if (p.outer_boundary().size() < 3) return;
    if (p.number_of_holes() == 0 || depth > 64) {
        EPolygon outer = p.outer_boundary();
        if (outer.orientation() == CGAL::CLOCKWISE) outer.reverse_orientation();
        out.push_back(FromCgal(outer));
        return;
    }
    // A vertical line through the middle of the first hole opens it on both sides.
    const EPolygon &hole = *p.holes_begin();
    Ek::FT lo = hole.left_vertex()->x(), hi = hole.right_vertex()->x();
    Ek::FT cut = (lo + hi) / 2;
    CGAL::Bbox_2 box = p.outer_boundary().bbox();
    Ek::FT y0 = box.ymin() - 1, y1 = box.ymax() + 1, x0 = box.xmin() - 1, x1 = box.xmax() + 1;
    for (int side = 0; side < 2; ++side) {
        Ek::FT a = side == 0 ? x0 : cut, b = side == 0 ? cut : x1;
        EPolygon half;
        half.push_back({a, y0});
        half.push_back({b, y0});
        half.push_back({b, y1});
        half.push_back({a, y1});
        std::vector<EPolygonWithHoles> parts;
        CGAL::intersection(p, half, std::back_inserter(parts));
        for (const EPolygonWithHoles &part : parts) AppendPieces(part, out, depth + 1);
    }
}

void AppendPieces(const EPolygonSet &set, std::vector<Loop2> &out) {
    std::vector<EPolygonWithHoles> parts;
    set.polygons_with_holes(std::back_inserter(parts));
    for (const EPolygonWithHoles &part : parts) AppendPieces(part, out, 0);
}

EPolygonWithHoles ToExact(const IPolygonWithHoles &p) {
    EPolygonWithHoles out(ToCgal<EPolygon>(FromCgal(p.outer_boundary())));
    for (auto h = p.holes_begin(); h != p.holes_end(); ++h) {
        out.add_hole(ToCgal<EPolygon>(FromCgal(*h)));
    }
    return out;
}

// ---------------------------------------------------------------------------
// Straight-skeleton faces, each cut at a distance from its edge

// The edges of a region's loops: where each starts, to look a contour halfedge up.
struct EdgeIndex {
    std::map<std::pair<double, double>, int> byStart;
    std::vector<dvec2> from, to;

    explicit EdgeIndex(const PolygonWithHoles2 &p) {
        auto add = [&](const Loop2 &loop) {
            for (size_t i = 0; i < loop.size(); ++i) {
                byStart.emplace(std::pair(loop[i].x, loop[i].y), static_cast<int>(from.size()));
                from.push_back(loop[i]);
                to.push_back(loop[(i + 1) % loop.size()]);
            }
        };
        add(p.outer);
        for (const Loop2 &h : p.holes) add(h);
    }
};

// The part of every skeleton face within `depth` of its edge's line, by edge. The faces lie
// left of their halfedges (counter-clockwise); the distance to the line grows linearly
// across the face, so one cut by a line parallel to the edge gives that part.
bool FaceBands(const Skeleton &sk, const EdgeIndex &edges, double depth,
               std::vector<std::vector<Loop2>> &bands) {
    bands.assign(edges.from.size(), {});
    for (auto f = sk.faces_begin(); f != sk.faces_end(); ++f) {
        Skeleton::Halfedge_const_handle start = f->halfedge(), h = start, contour;
        std::vector<dvec3> loop;
        size_t guard = 0;
        do {
            if (!h->is_bisector()) contour = h;
            loop.emplace_back(h->vertex()->point().x(), h->vertex()->point().y(), 0.0);
            h = h->next();
            if (++guard > 1000000) return false;
        } while (h != start);
        if (contour == Skeleton::Halfedge_const_handle()) return false;
        auto src = contour->opposite()->vertex()->point();
        auto it = edges.byStart.find({src.x(), src.y()});
        if (it == edges.byStart.end()) return false;
        const int e = it->second;
        dvec2 a = edges.from[e], b = edges.to[e];
        dvec2 dir = b - a;
        double len = glm::length(dir);
        if (len <= 0) return false;
        dvec2 inward = dvec2(-dir.y, dir.x) / len;
        dvec3 planePoint(a + inward * depth, 0.0), planeNormal(-inward, 0.0);
        for (const auto &piece : SplitPolygonByPlane(loop, planePoint, planeNormal)) {
            // Start at the vertex nearest the edge's start: the piece's first edge is
            // (a part of) its edge, wherever CGAL began the face.
            Loop2 flat;
            size_t first = 0;
            for (size_t k = 0; k < piece.size(); ++k) {
                if (glm::length(dvec2(piece[k]) - a) < glm::length(dvec2(piece[first]) - a))
                    first = k;
            }
            for (size_t k = 0; k < piece.size(); ++k) {
                const dvec3 &v = piece[(first + k) % piece.size()];
                flat.emplace_back(v.x, v.y);
            }
            if (std::abs(SignedArea2D(flat)) > 0) bands[e].push_back(std::move(flat));
        }
    }
    return true;
}

// The region's interior offset at `depth`, as regions with holes.
std::vector<IPolygonWithHoles> InteriorOffset(const Skeleton &sk, double depth) {
    std::vector<boost::shared_ptr<IPolygon>> loops =
        CGAL::create_offset_polygons_2<IPolygon>(depth, sk);
    std::vector<IPolygonWithHoles> out;
    for (const auto &pwh : CGAL::arrange_offset_polygons_2<IPolygonWithHoles>(loops)) {
        out.push_back(*pwh);
    }
    return out;
}

bool CheckRegion(const PolygonWithHoles2 &p, std::string &error) {
    if (CheckSimplePolygon2D(p.outer) != PolygonStatus::Ok || !IsCounterClockwise2D(p.outer)) {
        error = "the face is not a simple polygon with area";
        return false;
    }
    for (const Loop2 &h : p.holes) {
        if (CheckSimplePolygon2D(h) != PolygonStatus::Ok || IsCounterClockwise2D(h)) {
            error = "a hole of the face is not a simple clockwise polygon";
            return false;
        }
    }
    return true;
}

void AppendHoleFree(const std::vector<IPolygonWithHoles> &parts, std::vector<Loop2> &out) {
    for (const IPolygonWithHoles &part : parts) {
        if (part.number_of_holes() == 0) {
            out.push_back(FromCgal(part.outer_boundary()));
        } else {
            AppendPieces(ToExact(part), out, 0);
        }
    }
}

void ShrinkRegion(const PolygonWithHoles2 &p, double d, OffsetResult &r) {
    boost::shared_ptr<Skeleton> sk =
        CGAL::create_interior_straight_skeleton_2(ToCgalWithHoles<IPolygonWithHoles>(p));
    if (!sk) {
        r.error = "CGAL could not build the straight skeleton";
        return;
    }
    std::vector<std::vector<Loop2>> bands;
    if (!FaceBands(*sk, EdgeIndex(p), d, bands)) {
        r.error = "CGAL returned an inconsistent straight skeleton";
        return;
    }
    for (auto &pieces : bands) {
        for (Loop2 &piece : pieces) r.border.push_back(std::move(piece));
    }
    AppendHoleFree(InteriorOffset(*sk, d), r.inside);
}

void GrowRegion(const PolygonWithHoles2 &p, double d, OffsetResult &r) {
    EPolygonSet grown;
    for (const auto &pwh : CGAL::create_exterior_skeleton_and_offset_polygons_with_holes_2(
             d, ToCgal<IPolygon>(p.outer))) {
        grown.join(ToExact(*pwh));
    }
    for (const Loop2 &h : p.holes) {
        IPolygon hole = ToCgal<IPolygon>(h);
        hole.reverse_orientation();
        for (const auto &shrunk : CGAL::create_interior_skeleton_and_offset_polygons_2(d, hole)) {
            grown.difference(ToCgal<EPolygon>(FromCgal(*shrunk)));
        }
    }
    AppendPieces(grown, r.inside);
    EPolygonSet border = grown;
    border.difference(ToCgalWithHoles<EPolygonWithHoles>(p));
    AppendPieces(border, r.border);
    for (Loop2 &piece : r.border) std::reverse(piece.begin(), piece.end());
}

// ---------------------------------------------------------------------------
// setback's moved region: edges not set back pushed outwards past the setback depth

struct Moved {
    PolygonWithHoles2 region;
    std::vector<int> edgeOf;  // the input edge of each of its edges (-1: a connecting step)
};

// One loop with edge k's line pushed outwards (to the right) by shift[k].
Loop2 PushLoop(const Loop2 &loop, const double *shift, int firstEdge, std::vector<int> &edgeOf) {
    const size_t n = loop.size();
    const double tol = 1e-12;
    Loop2 out;
    auto dirOf = [&](size_t k) { return glm::normalize(loop[(k + 1) % n] - loop[k]); };
    for (size_t k = 0; k < n; ++k) {
        size_t prev = (k + n - 1) % n;
        dvec2 dp = dirOf(prev), dk = dirOf(k);
        dvec2 np(dp.y, -dp.x), nk(dk.y, -dk.x);  // outward (right) normals
        dvec2 a = loop[k] + np * shift[prev], b = loop[k] + nk * shift[k];
        double c = Cross(dp, dk);
        if (std::abs(c) > tol) {
            // Line prev through a (direction dp) meets line k through b (direction dk).
            double t = Cross(b - a, dk) / c;
            out.push_back(a + dp * t);
            edgeOf.push_back(firstEdge + static_cast<int>(k));
        } else if (std::abs(shift[prev] - shift[k]) <= tol) {
            out.push_back(b);
            edgeOf.push_back(firstEdge + static_cast<int>(k));
        } else {  // straight vertex between edges moved differently: a step across
            out.push_back(a);
            edgeOf.push_back(-1);
            out.push_back(b);
            edgeOf.push_back(firstEdge + static_cast<int>(k));
        }
    }
    return out;
}

Moved MoveEdges(const PolygonWithHoles2 &p, const std::vector<double> &shift,
                const std::vector<bool> &setBack) {
    Moved m;
    m.region.outer = PushLoop(p.outer, shift.data(), 0, m.edgeOf);
    int first = static_cast<int>(p.outer.size());
    for (const Loop2 &h : p.holes) {
        bool any = false;
        for (size_t k = 0; k < h.size(); ++k) any = any || setBack[first + k];
        // A hole none of whose edges move never reaches the region before the depth.
        if (any) m.region.holes.push_back(PushLoop(h, shift.data() + first, first, m.edgeOf));
        first += static_cast<int>(h.size());
    }
    return m;
}

// ---------------------------------------------------------------------------
// The largest axis-aligned rectangle

bool InsideRegion(const dvec2 &q, const PolygonWithHoles2 &p) {
    if (LocatePoint2D(q, p.outer) != PointLocation::Inside) return false;
    for (const Loop2 &h : p.holes) {
        if (LocatePoint2D(q, h) != PointLocation::Outside) return false;
    }
    return true;
}

// The candidate side positions along one axis: every vertex coordinate and a grid.
std::vector<double> Candidates(const PolygonWithHoles2 &p, int axis) {
    std::vector<double> c;
    auto add = [&](const Loop2 &l) {
        for (const dvec2 &v : l) c.push_back(v[axis]);
    };
    add(p.outer);
    for (const Loop2 &h : p.holes) add(h);
    auto [lo, hi] = std::minmax_element(c.begin(), c.end());
    const double a = *lo, b = *hi;
    for (int k = 1; k < 48; ++k) c.push_back(a + (b - a) * k / 48);
    std::sort(c.begin(), c.end());
    c.erase(std::unique(c.begin(), c.end()), c.end());
    return c;
}

// The tallest inside span [y0, y1] of the strip x0 < x < x1: the heights no edge
// crosses within the strip, in a gap whose middle lies inside the region.
bool TallestSpan(const PolygonWithHoles2 &p, double x0, double x1, double &y0, double &y1) {
    std::vector<std::pair<double, double>> blocked;
    const double tol = 1e-12 * (std::abs(x0) + std::abs(x1) + 1);
    auto scan = [&](const Loop2 &l) {
        for (size_t i = 0; i < l.size(); ++i) {
            dvec2 a = l[i], b = l[(i + 1) % l.size()];
            if (a.x > b.x) std::swap(a, b);
            // Edges meeting the open strip only at its sides block nothing; the others
            // block the heights they pass through inside it.
            if (b.x <= x0 + tol || a.x >= x1 - tol) continue;
            double ya = a.y, yb = b.y;
            if (b.x - a.x > tol) {
                auto at = [&](double x) { return a.y + (b.y - a.y) * (x - a.x) / (b.x - a.x); };
                ya = at(std::max(a.x, x0));
                yb = at(std::min(b.x, x1));
            }
            blocked.emplace_back(std::min(ya, yb), std::max(ya, yb));
        }
    };
    scan(p.outer);
    for (const Loop2 &h : p.holes) scan(h);
    std::sort(blocked.begin(), blocked.end());
    bool found = false;
    double reach = -INFINITY;
    for (size_t k = 0; k < blocked.size(); ++k) {
        reach = std::max(reach, blocked[k].second);
        if (k + 1 == blocked.size()) break;
        double lo = reach, hi = blocked[k + 1].first;
        if (hi <= lo || (found && hi - lo <= y1 - y0)) continue;
        if (!InsideRegion({(x0 + x1) / 2, (lo + hi) / 2}, p)) continue;
        y0 = lo, y1 = hi, found = true;
    }
    return found;
}

// The largest axis-aligned rectangle larger than `best` (updated), or nothing.
Loop2 LargestAxisAlignedRectangle(const PolygonWithHoles2 &p, double &best) {
    std::vector<double> xs = Candidates(p, 0);
    double ylo = INFINITY, yhi = -INFINITY;
    for (const dvec2 &v : p.outer) ylo = std::min(ylo, v.y), yhi = std::max(yhi, v.y);
    Loop2 rect;
    // Widest strips first: a strip no taller than the region cannot beat `best`.
    for (size_t i = 0; i < xs.size(); ++i) {
        for (size_t j = xs.size() - 1; j > i; --j) {
            if ((xs[j] - xs[i]) * (yhi - ylo) <= best) break;
            double y0 = 0, y1 = 0;
            if (!TallestSpan(p, xs[i], xs[j], y0, y1)) continue;
            double area = (xs[j] - xs[i]) * (y1 - y0);
            if (area > best) {
                best = area;
                rect = {{xs[i], y0}, {xs[j], y0}, {xs[j], y1}, {xs[i], y1}};
            }
        }
    }
    return rect;
}

Loop2 Rotated(const Loop2 &l, double c, double s) {
    Loop2 out;
    for (const dvec2 &v : l) out.emplace_back(c * v.x - s * v.y, s * v.x + c * v.y);
    return out;
}

// The largest rectangle with a side along one of the long edges.
Loop2 LargestEdgeAlignedRectangle(const PolygonWithHoles2 &p) {
    double best = 0;
    Loop2 rect;
    auto tryLoop = [&](const Loop2 &l) {
        double longest = 0;
        for (size_t i = 0; i < l.size(); ++i)
            longest = std::max(longest, glm::length(l[(i + 1) % l.size()] - l[i]));
        for (size_t i = 0; i < l.size(); ++i) {
            dvec2 d = l[(i + 1) % l.size()] - l[i];
            double len = glm::length(d);
            if (len <= 0.25 * longest || len <= 0) continue;
            // Turn the region so the edge runs along x, search, turn the result back.
            double c = d.x / len, s = -d.y / len;
            PolygonWithHoles2 turned{Rotated(p.outer, c, s), {}};
            for (const Loop2 &h : p.holes) turned.holes.push_back(Rotated(h, c, s));
            Loop2 r = LargestAxisAlignedRectangle(turned, best);
            if (!r.empty()) rect = Rotated(r, c, -s);
        }
    };
    tryLoop(p.outer);
    for (const Loop2 &h : p.holes) tryLoop(h);
    return rect;
}

}  // namespace

size_t EdgeCount(const PolygonWithHoles2 &p) {
    size_t n = p.outer.size();
    for (const Loop2 &h : p.holes) n += h.size();
    return n;
}

Loop2 CleanLoop(const Loop2 &loop, std::vector<size_t> *kept) {
    const double tol = 1e-9 * Extent(loop);
    std::vector<size_t> idx;
    for (size_t i = 0; i < loop.size(); ++i) {
        if (idx.empty() || glm::length(loop[i] - loop[idx.back()]) > tol) idx.push_back(i);
    }
    while (idx.size() > 1 && glm::length(loop[idx.front()] - loop[idx.back()]) <= tol) {
        idx.pop_back();
    }
    bool changed = true;
    while (changed && idx.size() >= 3) {
        changed = false;
        for (size_t k = 0; k < idx.size() && idx.size() >= 3; ++k) {
            const dvec2 &a = loop[idx[(k + idx.size() - 1) % idx.size()]];
            const dvec2 &b = loop[idx[k]];
            const dvec2 &c = loop[idx[(k + 1) % idx.size()]];
            double len = glm::length(c - a);
            bool straight = len > 0 ? std::abs(Cross(b - a, c - a)) / len <= tol : true;
            if (straight && glm::dot(b - a, c - b) >= 0) {
                idx.erase(idx.begin() + static_cast<std::ptrdiff_t>(k));
                changed = true;
            }
        }
    }
    Loop2 out;
    for (size_t i : idx) out.push_back(loop[i]);
    if (kept) *kept = idx;
    return out;
}

std::vector<Loop2> HoleFreePieces(const PolygonWithHoles2 &p) {
    std::vector<Loop2> out;
    if (p.holes.empty()) {
        out.push_back(p.outer);
        return out;
    }
    AppendPieces(ToCgalWithHoles<EPolygonWithHoles>(p), out, 0);
    return out;
}

InnerRectangleResult InnerRectangle(const PolygonWithHoles2 &p, bool alongEdges) {
    InnerRectangleResult r;
    if (!CheckRegion(p, r.error)) return r;
    double best = 0;
    r.rectangle =
        alongEdges ? LargestEdgeAlignedRectangle(p) : LargestAxisAlignedRectangle(p, best);
    try {
        if (r.rectangle.empty()) {
            r.remainder = HoleFreePieces(p);
            return r;
        }
        EPolygonSet rest(ToCgalWithHoles<EPolygonWithHoles>(p));
        rest.difference(ToCgal<EPolygon>(r.rectangle));
        AppendPieces(rest, r.remainder);
    } catch (const std::exception &e) {
        r.error = std::string("CGAL failed: ") + e.what();
        r.rectangle.clear();
        r.remainder.clear();
    }
    return r;
}

std::vector<Loop2> UnionOfLoops(const std::vector<Loop2> &loops) {
    EPolygonSet set;
    for (const Loop2 &l : loops) {
        EPolygon p = ToCgal<EPolygon>(l);
        if (p.size() >= 3 && p.is_simple() && p.orientation() == CGAL::COUNTERCLOCKWISE)
            set.join(p);
    }
    std::vector<Loop2> out;
    AppendPieces(set, out);
    return out;
}

OffsetResult OffsetPolygon(const PolygonWithHoles2 &p, double distance) {
    OffsetResult r;
    if (!std::isfinite(distance)) {
        r.error = "the offset distance is not finite";
        return r;
    }
    if (!CheckRegion(p, r.error)) return r;
    if (distance != 0) r.error = SkeletonSizeError(EdgeCount(p));
    if (!r.error.empty()) return r;
    try {
        if (distance < 0) {
            ShrinkRegion(p, -distance, r);
        } else if (distance > 0) {
            GrowRegion(p, distance, r);
        } else {
            r.inside = HoleFreePieces(p);
        }
    } catch (const std::exception &e) {
        r.error = std::string("CGAL failed: ") + e.what();
    }
    if (!r.error.empty()) r.inside.clear(), r.border.clear();
    return r;
}

SetbackResult SetbackPolygon(const PolygonWithHoles2 &p, const std::vector<double> &distances) {
    SetbackResult r;
    const size_t n = EdgeCount(p);
    r.strips.assign(n, {});
    if (distances.size() != n) {
        r.error = "setback: one distance per edge is needed";
        return r;
    }
    if (!CheckRegion(p, r.error)) return r;
    double depth = 0;
    for (double d : distances) {
        if (!std::isfinite(d)) {
            r.error = "the setback distance is not finite";
            return r;
        }
        depth = std::max(depth, d);
    }
    if (depth <= 0) {
        r.remainder = HoleFreePieces(p);
        return r;
    }
    r.error = SkeletonSizeError(n);
    if (!r.error.empty()) return r;
    // Edges set back move by depth - d on the way out, so that the skeleton's offset at
    // `depth` puts them d inside; the others move out past `depth` and never come in.
    const double beyond = depth * 1.001 + 1e-9;
    std::vector<double> shift(n);
    std::vector<bool> setBack(n);
    for (size_t e = 0; e < n; ++e) {
        setBack[e] = distances[e] > 0;
        shift[e] = setBack[e] ? depth - distances[e] : beyond;
    }
    Moved moved = MoveEdges(p, shift, setBack);
    std::string unused;
    if (!CheckRegion(moved.region, unused)) {
        r.error =
            "setback: the edges that stay fold over each other at this distance "
            "(not supported yet)";
        return r;
    }
    try {
        boost::shared_ptr<Skeleton> sk = CGAL::create_interior_straight_skeleton_2(
            ToCgalWithHoles<IPolygonWithHoles>(moved.region));
        std::vector<std::vector<Loop2>> bands;
        if (!sk || !FaceBands(*sk, EdgeIndex(moved.region), depth, bands)) {
            r.error = "CGAL could not build the straight skeleton";
            return r;
        }
        const EPolygonWithHoles region = ToCgalWithHoles<EPolygonWithHoles>(p);
        for (size_t k = 0; k < bands.size(); ++k) {
            int e = moved.edgeOf[k];
            if (e < 0 || !setBack[e]) continue;
            for (const Loop2 &band : bands[k]) {
                EPolygonSet piece(region);
                piece.intersection(ToCgal<EPolygon>(band));
                AppendPieces(piece, r.strips[e]);
            }
        }
        EPolygonSet rest;
        for (const IPolygonWithHoles &part : InteriorOffset(*sk, depth)) rest.join(ToExact(part));
        rest.intersection(region);
        AppendPieces(rest, r.remainder);
    } catch (const std::exception &e) {
        r.error = std::string("CGAL failed: ") + e.what();
        r.strips.assign(n, {});
        r.remainder.clear();
    }
    return r;
}

}  // namespace coniectura::geom
