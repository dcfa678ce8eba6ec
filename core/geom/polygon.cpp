#include "core/geom/polygon.h"

#include <algorithm>
#include <cmath>
#include <numbers>

namespace coniectura::geom {

namespace {

using glm::dvec2;
using glm::dvec3;

// Points closer than this fraction of the polygon's extent count as coincident or collinear.
constexpr double kRelTolerance = 1e-10;

double Cross(const dvec2 &a, const dvec2 &b) {
    return a.x * b.y - a.y * b.x;
}

// Twice the signed area of (a, b, c): positive when c lies left of a→b.
double Orient(const dvec2 &a, const dvec2 &b, const dvec2 &c) {
    return Cross(b - a, c - a);
}

template <typename V>
bool AllFinite(const std::vector<V> &poly) {
    for (const V &p : poly) {
        for (int i = 0; i < V::length(); ++i) {
            if (!std::isfinite(p[i])) return false;
        }
    }
    return true;
}

// The diagonal of the bounding box: the length scale of the tolerances.
template <typename V>
double Extent(const std::vector<V> &poly) {
    if (poly.empty()) return 0;
    V lo = poly[0], hi = poly[0];
    for (const V &p : poly) {
        lo = glm::min(lo, p);
        hi = glm::max(hi, p);
    }
    return glm::length(hi - lo);
}

// Distance from p to the segment [a, b].
double SegmentDistance(const dvec2 &p, const dvec2 &a, const dvec2 &b) {
    dvec2 ab = b - a;
    double len2 = glm::dot(ab, ab);
    double t = len2 > 0 ? std::clamp(glm::dot(p - a, ab) / len2, 0.0, 1.0) : 0.0;
    return glm::length(p - (a + ab * t));
}

// Which side of the line a→b the point p lies on: +1 left, −1 right, 0 within eps of it.
int Side(const dvec2 &a, const dvec2 &b, const dvec2 &p, double eps) {
    double o = Orient(a, b, p);
    if (std::abs(o) <= eps * glm::length(b - a)) return 0;
    return o > 0 ? 1 : -1;
}

// The indices of the polygon's vertices with consecutive duplicates (within eps, including
// last against first) removed.
void DistinctVertices(const std::vector<dvec2> &poly, double eps, std::vector<uint32_t> &idx) {
    idx.clear();
    for (uint32_t i = 0; i < poly.size(); ++i) {
        if (!idx.empty() && glm::length(poly[i] - poly[idx.back()]) <= eps) continue;
        idx.push_back(i);
    }
    while (idx.size() > 1 && glm::length(poly[idx.back()] - poly[idx.front()]) <= eps) {
        idx.pop_back();
    }
}

// True when every listed vertex lies within eps of one line.
bool AllCollinear(const std::vector<dvec2> &poly, const std::vector<uint32_t> &idx, double eps) {
    const dvec2 &a = poly[idx[0]];
    uint32_t far = idx[0];
    double best = 0;
    for (uint32_t i : idx) {
        double d = glm::length(poly[i] - a);
        if (d > best) {
            best = d;
            far = i;
        }
    }
    if (best <= eps) return true;
    const dvec2 &b = poly[far];
    for (uint32_t i : idx) {
        if (Side(a, b, poly[i], eps) != 0) return false;
    }
    return true;
}

// Whether the closed segments [p1, p2] and [q1, q2] meet, touching within eps included.
bool SegmentsMeet(const dvec2 &p1, const dvec2 &p2, const dvec2 &q1, const dvec2 &q2, double eps) {
    int d1 = Side(p1, p2, q1, eps), d2 = Side(p1, p2, q2, eps);
    int d3 = Side(q1, q2, p1, eps), d4 = Side(q1, q2, p2, eps);
    if (d1 * d2 < 0 && d3 * d4 < 0) return true;
    return SegmentDistance(q1, p1, p2) <= eps || SegmentDistance(q2, p1, p2) <= eps ||
           SegmentDistance(p1, q1, q2) <= eps || SegmentDistance(p2, q1, q2) <= eps;
}

// The loop idx (distinct, not all collinear) is simple: no two edges meet except neighbours
// at their shared vertex, and neighbours do not fold back onto each other.
// Edges are compared only when their bounding boxes, grown by eps, overlap:
// sorted by their smallest x and swept, so a long ring of short edges (10,000
// collinear vertices along a street front) costs O(m log m), not O(m²).
bool IsSimpleLoop(const std::vector<dvec2> &poly, const std::vector<uint32_t> &idx, double eps) {
    const size_t m = idx.size();
    auto at = [&](size_t i) -> const dvec2 & { return poly[idx[i % m]]; };
    for (size_t i = 0; i < m; ++i) {
        // Neighbouring edges (i−1, i) and (i, i+1) fold back when they overlap along a ray.
        const dvec2 &a = at(i + m - 1), &v = at(i), &b = at(i + 1);
        if (SegmentDistance(b, v, a) <= eps || SegmentDistance(a, v, b) <= eps) return false;
    }
    struct Box {
        dvec2 lo, hi;
        size_t edge;
    };
    std::vector<Box> boxes(m);
    for (size_t i = 0; i < m; ++i) {
        boxes[i] = {glm::min(at(i), at(i + 1)) - eps, glm::max(at(i), at(i + 1)) + eps, i};
    }
    std::sort(boxes.begin(), boxes.end(), [](const Box &x, const Box &y) {
        return x.lo.x != y.lo.x ? x.lo.x < y.lo.x : x.edge < y.edge;
    });
    for (size_t s = 0; s < m; ++s) {
        const Box &p = boxes[s];
        for (size_t t = s + 1; t < m && boxes[t].lo.x <= p.hi.x; ++t) {
            const Box &q = boxes[t];
            if (q.lo.y > p.hi.y || q.hi.y < p.lo.y) continue;
            size_t i = std::min(p.edge, q.edge), j = std::max(p.edge, q.edge);
            if (j == i + 1 || (i == 0 && j == m - 1)) continue;  // neighbours
            if (SegmentsMeet(at(i), at(i + 1), at(j), at(j + 1), eps)) return false;
        }
    }
    return true;
}

PolygonStatus Check2D(const std::vector<dvec2> &poly, double eps, std::vector<uint32_t> &idx) {
    if (!AllFinite(poly)) return PolygonStatus::NonFinite;
    DistinctVertices(poly, eps, idx);
    if (idx.size() < 3) return PolygonStatus::TooFewVertices;
    if (AllCollinear(poly, idx, eps)) return PolygonStatus::Degenerate;
    if (!IsSimpleLoop(poly, idx, eps)) return PolygonStatus::SelfIntersecting;
    return PolygonStatus::Ok;
}

// A plane normal for a 3D polygon: Newell's, or when that vanishes (a bow tie with equal
// lobes), the normal of the widest triangle over its vertices. Zero when all are collinear.
dvec3 SupportNormal(const std::vector<dvec3> &poly, double eps) {
    dvec3 n = NewellNormal(poly);
    if (glm::length(n) > eps * Extent(poly)) return n;
    if (poly.size() < 3) return dvec3(0);
    const dvec3 &a = poly[0];
    size_t far = 0;
    for (size_t i = 1; i < poly.size(); ++i) {
        if (glm::length(poly[i] - a) > glm::length(poly[far] - a)) far = i;
    }
    dvec3 ab = poly[far] - a;
    dvec3 best(0);
    for (const dvec3 &p : poly) {
        dvec3 c = glm::cross(ab, p - a);
        if (glm::length(c) > glm::length(best)) best = c;
    }
    return glm::length(best) > eps * glm::length(ab) ? best : dvec3(0);
}

// Ear clipping of the simple counter-clockwise loop idx, emitting triangles in that winding.
void ClipEars(const std::vector<dvec2> &poly, const std::vector<uint32_t> &idx, double eps,
              std::vector<Triangle> &out) {
    const uint32_t m = static_cast<uint32_t>(idx.size());
    std::vector<uint32_t> prev(m), next(m);
    for (uint32_t i = 0; i < m; ++i) {
        prev[i] = (i + m - 1) % m;
        next[i] = (i + 1) % m;
    }
    auto pt = [&](uint32_t i) -> const dvec2 & { return poly[idx[i]]; };
    // Strictly convex: cur is more than eps left of the line prev→next's chord.
    auto convex = [&](uint32_t p, uint32_t c, uint32_t n) {
        return Orient(pt(p), pt(c), pt(n)) > eps * glm::length(pt(n) - pt(p));
    };
    auto isEar = [&](uint32_t p, uint32_t c, uint32_t n) {
        if (!convex(p, c, n)) return false;
        const dvec2 &a = pt(p), &b = pt(c), &d = pt(n);
        for (uint32_t q = next[n]; q != p; q = next[q]) {
            const dvec2 &x = pt(q);
            if (Side(a, b, x, eps) >= 0 && Side(b, d, x, eps) >= 0 && Side(d, a, x, eps) >= 0) {
                return false;  // inside or on the candidate triangle
            }
        }
        return true;
    };
    uint32_t remaining = m, cur = 0, misses = 0;
    while (remaining > 3) {
        uint32_t p = prev[cur], n = next[cur];
        bool clip = isEar(p, cur, n);
        if (!clip && misses >= remaining) {
            // No clean ear (only possible through rounding on nearly degenerate input):
            // take any left turn so that the loop still terminates with full coverage.
            for (uint32_t k = 0; k < remaining && !clip; ++k, cur = next[cur]) {
                p = prev[cur];
                n = next[cur];
                clip = Orient(pt(p), pt(cur), pt(n)) > 0;
                if (clip) break;
            }
            if (!clip) return;  // nothing left with area
        }
        if (clip) {
            out.push_back({idx[p], idx[cur], idx[n]});
            next[p] = n;
            prev[n] = p;
            --remaining;
            misses = 0;
            cur = n;
        } else {
            ++misses;
            cur = n;
        }
    }
    uint32_t p = prev[cur], n = next[cur];
    if (Orient(pt(p), pt(cur), pt(n)) > 0) out.push_back({idx[p], idx[cur], idx[n]});
}

PolygonStatus Triangulate2DImpl(const std::vector<dvec2> &poly, std::vector<Triangle> &out) {
    out.clear();
    double eps = kRelTolerance * Extent(poly);
    std::vector<uint32_t> idx;
    PolygonStatus status = Check2D(poly, eps, idx);
    if (status != PolygonStatus::Ok) return status;
    double area2 = 0;
    for (size_t i = 0; i < idx.size(); ++i) {
        area2 += Cross(poly[idx[i]], poly[idx[(i + 1) % idx.size()]]);
    }
    bool clockwise = area2 < 0;
    if (clockwise) std::reverse(idx.begin(), idx.end());
    ClipEars(poly, idx, eps, out);
    if (clockwise) {
        for (Triangle &t : out) std::swap(t[1], t[2]);
    }
    if (out.empty()) return PolygonStatus::Degenerate;
    return PolygonStatus::Ok;
}

// The turn at b between edges a→b and b→c, as (sine-like, cosine-like) components.
struct Turn {
    double cross;
    double dot;
};

// Convexity from the sequence of turns between consecutive non-degenerate edges: all turns
// one way (straight ones ignored) and a total turning of one full circle.
template <typename Edge, typename TurnOf>
bool ConvexFromEdges(size_t n, Edge edge, TurnOf turnOf, double eps) {
    if (n < 3) return false;
    // The non-degenerate edges, in order.
    size_t first = n;
    for (size_t i = 0; i < n; ++i) {
        if (glm::length(edge(i)) > eps) {
            first = i;
            break;
        }
    }
    if (first == n) return false;
    int sign = 0;
    size_t edges = 0;
    double turning = 0;
    const bool countTurning = n >= 5;  // a star winding twice needs five edges or more
    size_t i = first;
    do {
        size_t j = (i + 1) % n;
        while (glm::length(edge(j)) <= eps) j = (j + 1) % n;
        Turn t = turnOf(edge(i), edge(j));
        double longer = std::max(glm::length(edge(i)), glm::length(edge(j)));
        ++edges;
        // |cross| / longer is how far the shorter edge leaves the longer one's line.
        if (std::abs(t.cross) > eps * longer) {
            int s = t.cross > 0 ? 1 : -1;
            if (sign != 0 && s != sign) return false;
            sign = s;
        } else if (t.dot < 0) {
            return false;  // folds back on itself
        }
        if (countTurning) turning += std::atan2(t.cross, t.dot);
        i = j;
    } while (i != first);
    if (sign == 0 || edges < 3) return false;
    // One full turn, not a star winding k > 1 times (2πk).
    return !countTurning || std::abs(std::abs(turning) - 2 * std::numbers::pi) < 1e-6;
}

}  // namespace

// --- Normals, areas, orientation ----------------------------------------------------------

dvec3 NewellNormal(const std::vector<dvec3> &poly) {
    dvec3 n(0);
    const size_t m = poly.size();
    if (m < 3) return n;
    // Relative to the first vertex: the same normal, without cancellation for polygons far
    // from the origin.
    const dvec3 o = poly[0];
    for (size_t i = 0; i < m; ++i) {
        dvec3 a = poly[i] - o, b = poly[(i + 1) % m] - o;
        n.x += (a.y - b.y) * (a.z + b.z);
        n.y += (a.z - b.z) * (a.x + b.x);
        n.z += (a.x - b.x) * (a.y + b.y);
    }
    return n;
}

dvec3 UnitNormal(const std::vector<dvec3> &poly) {
    dvec3 n = NewellNormal(poly);
    double len = glm::length(n);
    return len > 0 && std::isfinite(len) ? n / len : dvec3(0);
}

double PolygonArea(const std::vector<dvec3> &poly) {
    return 0.5 * glm::length(NewellNormal(poly));
}

double SignedArea2D(const std::vector<dvec2> &poly) {
    const size_t m = poly.size();
    if (m < 3) return 0;
    const dvec2 o = poly[0];
    double a = 0;
    for (size_t i = 1; i + 1 < m; ++i) a += Cross(poly[i] - o, poly[i + 1] - o);
    return 0.5 * a;
}

bool IsCounterClockwise2D(const std::vector<dvec2> &poly) {
    return SignedArea2D(poly) > 0;
}

bool IsConvex2D(const std::vector<dvec2> &poly) {
    const size_t n = poly.size();
    double eps = kRelTolerance * Extent(poly);
    auto edge = [&](size_t i) { return poly[(i + 1) % n] - poly[i]; };
    auto turnOf = [](const dvec2 &a, const dvec2 &b) { return Turn{Cross(a, b), glm::dot(a, b)}; };
    return AllFinite(poly) && ConvexFromEdges(n, edge, turnOf, eps);
}

bool IsConvex(const std::vector<dvec3> &poly) {
    const size_t n = poly.size();
    dvec3 normal = UnitNormal(poly);
    if (normal == dvec3(0)) return false;
    double eps = kRelTolerance * Extent(poly);
    auto edge = [&](size_t i) { return poly[(i + 1) % n] - poly[i]; };
    auto turnOf = [&](const dvec3 &a, const dvec3 &b) {
        return Turn{glm::dot(glm::cross(a, b), normal), glm::dot(a, b)};
    };
    return AllFinite(poly) && ConvexFromEdges(n, edge, turnOf, eps);
}

// --- Projection ---------------------------------------------------------------------------

int DominantAxis(const dvec3 &normal) {
    dvec3 a = glm::abs(normal);
    if (a.x >= a.y && a.x >= a.z) return 0;
    return a.y >= a.z ? 1 : 2;
}

void ProjectToDominantPlane(const std::vector<dvec3> &poly, const dvec3 &normal,
                            std::vector<dvec2> &out) {
    // Dropping axis k keeps the cyclic pair (k+1, k+2), whose cross product is +axis k; swap
    // them when the normal points down that axis so the winding is preserved.
    int k = DominantAxis(normal);
    int u = (k + 1) % 3, v = (k + 2) % 3;
    if (normal[k] < 0) std::swap(u, v);
    out.clear();
    out.reserve(poly.size());
    for (const dvec3 &p : poly) out.emplace_back(p[u], p[v]);
}

// --- Validity -----------------------------------------------------------------------------

std::string_view ToString(PolygonStatus status) {
    switch (status) {
    case PolygonStatus::Ok: return "ok";
    case PolygonStatus::TooFewVertices: return "polygon has fewer than three vertices";
    case PolygonStatus::NonFinite: return "polygon has a non-finite coordinate";
    case PolygonStatus::Degenerate: return "polygon has no area";
    case PolygonStatus::SelfIntersecting: return "polygon intersects itself";
    }
    return "unknown polygon status";
}

PolygonStatus CheckSimplePolygon2D(const std::vector<dvec2> &poly) {
    std::vector<uint32_t> idx;
    return Check2D(poly, kRelTolerance * Extent(poly), idx);
}

PolygonStatus CheckSimplePolygon(const std::vector<dvec3> &poly) {
    if (!AllFinite(poly)) return PolygonStatus::NonFinite;
    double eps = kRelTolerance * Extent(poly);
    dvec3 n = SupportNormal(poly, eps);
    std::vector<dvec2> flat;
    ProjectToDominantPlane(poly, n == dvec3(0) ? dvec3(0, 0, 1) : n, flat);
    PolygonStatus status = CheckSimplePolygon2D(flat);
    // A polygon standing edge-on to every coordinate plane cannot be told from a line.
    if (status == PolygonStatus::Ok && n == dvec3(0)) return PolygonStatus::Degenerate;
    return status;
}

// --- Point location -----------------------------------------------------------------------

PointLocation LocatePoint2D(const dvec2 &p, const std::vector<dvec2> &poly) {
    const size_t m = poly.size();
    if (m == 0) return PointLocation::Outside;
    double eps = kRelTolerance * Extent(poly);
    bool inside = false;
    for (size_t i = 0, j = m - 1; i < m; j = i++) {
        const dvec2 &a = poly[j], &b = poly[i];
        if (SegmentDistance(p, a, b) <= eps) return PointLocation::Boundary;
        // Crossings of the horizontal ray to +x; half-open in y so vertices count once.
        if ((a.y > p.y) != (b.y > p.y)) {
            double x = a.x + (p.y - a.y) * (b.x - a.x) / (b.y - a.y);
            if (x > p.x) inside = !inside;
        }
    }
    return inside ? PointLocation::Inside : PointLocation::Outside;
}

bool PointInPolygon2D(const dvec2 &p, const std::vector<dvec2> &poly) {
    return LocatePoint2D(p, poly) != PointLocation::Outside;
}

// --- Triangulation ------------------------------------------------------------------------

PolygonStatus Triangulate2D(const std::vector<dvec2> &poly, std::vector<Triangle> &out) {
    return Triangulate2DImpl(poly, out);
}

PolygonStatus Triangulate(const std::vector<dvec3> &poly, std::vector<Triangle> &out) {
    out.clear();
    if (!AllFinite(poly)) return PolygonStatus::NonFinite;
    dvec3 n = SupportNormal(poly, kRelTolerance * Extent(poly));
    if (n == dvec3(0)) {
        // Either too few vertices or all collinear; let the 2D check say which.
        std::vector<dvec2> flat;
        ProjectToDominantPlane(poly, dvec3(0, 0, 1), flat);
        PolygonStatus s = CheckSimplePolygon2D(flat);
        return s == PolygonStatus::Ok ? PolygonStatus::Degenerate : s;
    }
    std::vector<dvec2> flat;
    ProjectToDominantPlane(poly, n, flat);
    return Triangulate2DImpl(flat, out);
}

std::vector<Triangle> Triangulate(const std::vector<dvec3> &poly) {
    std::vector<Triangle> out;
    Triangulate(poly, out);
    return out;
}

// --- Clipping -----------------------------------------------------------------------------

namespace {

// A cutting plane with a unit normal; distances within `tolerance` count as on it.
struct CutPlane {
    dvec3 point;
    dvec3 n;
    double tolerance;
    int axis = -1;  // the one axis the normal runs along, or −1

    CutPlane(const dvec3 &p, const dvec3 &normal, double tol) : point(p), tolerance(tol) {
        double len = glm::length(normal);
        n = len > 0 ? normal / len : dvec3(0);
        if ((n.x != 0) + (n.y != 0) + (n.z != 0) == 1) axis = n.x != 0 ? 0 : (n.y != 0 ? 1 : 2);
    }

    double Distance(const dvec3 &p) const {
        double d = glm::dot(p - point, n);
        return std::abs(d) <= tolerance ? 0.0 : d;
    }

    // Where the edge a–b with distances da, db of opposite signs meets the plane. The
    // interpolation runs from the lexicographically smaller endpoint, so that the other
    // side's cut (the negated normal) yields the very same point; on an axis-aligned plane the
    // coordinate along its axis is the plane's, exactly.
    dvec3 Crossing(const dvec3 &a, const dvec3 &b, double da, double db) const {
        bool swap = b.x < a.x || (b.x == a.x && (b.y < a.y || (b.y == a.y && b.z < a.z)));
        const dvec3 &p = swap ? b : a, &q = swap ? a : b;
        double dp = swap ? db : da, dq = swap ? da : db;
        dvec3 x = p + (q - p) * (dp / (dp - dq));
        if (axis >= 0) x[axis] = point[axis];
        return x;
    }
};

// Appends p unless it repeats the last point.
void PushDistinct(std::vector<dvec3> &out, const dvec3 &p) {
    if (out.empty() || out.back() != p) out.push_back(p);
}

// Closes a loop: drops a last point equal to the first; empties loops of fewer than three.
void FinishLoop(std::vector<dvec3> &loop) {
    while (loop.size() > 1 && loop.back() == loop.front()) loop.pop_back();
    if (loop.size() < 3) loop.clear();
}

}  // namespace

std::vector<dvec3> ClipPolygonByPlane(const std::vector<dvec3> &poly, const dvec3 &planePoint,
                                      const dvec3 &planeNormal, double tolerance) {
    std::vector<dvec3> out;
    const size_t m = poly.size();
    if (m < 3) return out;
    CutPlane plane(planePoint, planeNormal, tolerance);
    out.reserve(m + 2);
    double d0 = plane.Distance(poly[0]);
    double di = d0;
    for (size_t i = 0; i < m; ++i) {
        const dvec3 &a = poly[i];
        const dvec3 &b = poly[(i + 1) % m];
        double dj = i + 1 < m ? plane.Distance(b) : d0;
        if (di >= 0) PushDistinct(out, a);
        if ((di > 0 && dj < 0) || (di < 0 && dj > 0))
            PushDistinct(out, plane.Crossing(a, b, di, dj));
        di = dj;
    }
    FinishLoop(out);
    return out;
}

std::vector<std::vector<dvec3>> SplitPolygonByPlane(const std::vector<dvec3> &poly,
                                                    const dvec3 &planePoint,
                                                    const dvec3 &planeNormal, double tolerance) {
    std::vector<std::vector<dvec3>> pieces;
    const size_t m = poly.size();
    if (m < 3) return pieces;
    CutPlane plane(planePoint, planeNormal, tolerance);
    std::vector<double> d(m);
    bool anyNegative = false, anyPositive = false;
    for (size_t i = 0; i < m; ++i) {
        d[i] = plane.Distance(poly[i]);
        anyNegative = anyNegative || d[i] < 0;
        anyPositive = anyPositive || d[i] > 0;
    }
    if (!anyPositive) return pieces;
    if (!anyNegative) {
        std::vector<dvec3> whole = ClipPolygonByPlane(poly, planePoint, planeNormal, tolerance);
        if (!whole.empty()) pieces.push_back(std::move(whole));
        return pieces;
    }
    // The cut line runs along u. Vertices on the plane are treated as lying just beyond it
    // (on the discarded side): the kept region is then cut transversally, the boundary
    // crossings alternate entry/exit along the line, and consecutive crossings along u bound
    // the stretches of the line inside the polygon. A piece follows the boundary to an exit,
    // then the line to the entry paired with it.
    dvec3 u = glm::cross(UnitNormal(poly), plane.n);
    auto fallback = [&]() {
        pieces.clear();
        std::vector<dvec3> loop = ClipPolygonByPlane(poly, planePoint, planeNormal, tolerance);
        if (!loop.empty()) pieces.push_back(std::move(loop));
        return pieces;
    };
    if (glm::length(u) < 1e-9) return fallback();  // not planar enough to have a cut line
    enum Kind : uint8_t { Vertex, Exit, Entry };
    struct Node {
        dvec3 p;
        Kind kind;
        double along;  // position along u
        double tie;    // order of crossings at the same on-plane vertex (first-order term)
        size_t partner = 0;
    };
    std::vector<Node> nodes;
    nodes.reserve(m + 4);
    for (size_t i = 0; i < m; ++i) {
        const size_t j = (i + 1) % m;
        const dvec3 &a = poly[i], &b = poly[j];
        const double da = d[i], db = d[j];
        if (da > 0) nodes.push_back({a, Vertex, 0, 0});
        if (da > 0 && db <= 0) {
            dvec3 x = db == 0 ? b : plane.Crossing(a, b, da, db);
            double tie = db == 0 ? glm::dot(a - b, u) / da : 0.0;
            nodes.push_back({x, Exit, glm::dot(x, u), tie});
        } else if (da <= 0 && db > 0) {
            dvec3 x = da == 0 ? a : plane.Crossing(a, b, da, db);
            double tie = da == 0 ? glm::dot(b - a, u) / db : 0.0;
            nodes.push_back({x, Entry, glm::dot(x, u), tie});
        }
    }
    std::vector<size_t> crossings;
    for (size_t k = 0; k < nodes.size(); ++k) {
        if (nodes[k].kind != Vertex) crossings.push_back(k);
    }
    std::sort(crossings.begin(), crossings.end(), [&](size_t x, size_t y) {
        const Node &a = nodes[x], &b = nodes[y];
        return a.along != b.along ? a.along < b.along : a.tie < b.tie;
    });
    if (crossings.size() % 2 != 0) return fallback();
    for (size_t k = 0; k < crossings.size(); k += 2) {
        Node &a = nodes[crossings[k]], &b = nodes[crossings[k + 1]];
        if (a.kind == b.kind) return fallback();  // not simple, or rounding: keep one loop
        a.partner = crossings[k + 1];
        b.partner = crossings[k];
    }
    std::vector<bool> visited(nodes.size(), false);
    for (size_t start = 0; start < nodes.size(); ++start) {
        if (visited[start]) continue;
        std::vector<dvec3> loop;
        size_t cur = start;
        for (size_t steps = 0; !visited[cur] && steps <= nodes.size(); ++steps) {
            visited[cur] = true;
            PushDistinct(loop, nodes[cur].p);
            cur = nodes[cur].kind == Exit ? nodes[cur].partner : (cur + 1) % nodes.size();
        }
        FinishLoop(loop);
        if (loop.size() >= 3 && PolygonArea(loop) > 0) pieces.push_back(std::move(loop));
    }
    return pieces;
}

}  // namespace coniectura::geom
