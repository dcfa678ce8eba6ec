#include "core/geom/polygon.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <glm/gtc/matrix_transform.hpp>
#include <map>
#include <numbers>
#include <random>
#include <set>
#include <tuple>
#include <vector>

namespace coniectura::geom {
namespace {

using glm::dvec2;
using glm::dvec3;
using Poly2 = std::vector<dvec2>;
using Poly3 = std::vector<dvec3>;

Poly2 Reversed(Poly2 p) {
    std::reverse(p.begin(), p.end());
    return p;
}

Poly3 Lift(const Poly2 &p, double z = 0) {
    Poly3 out;
    for (const dvec2 &v : p) out.emplace_back(v.x, v.y, z);
    return out;
}

// Rotates and moves a polygon so that it lies in a general plane.
Poly3 Place(const Poly3 &p, double angleDeg, dvec3 axis, dvec3 offset) {
    glm::dmat4 m = glm::translate(glm::dmat4(1), offset) *
                   glm::rotate(glm::dmat4(1), glm::radians(angleDeg), glm::normalize(axis));
    Poly3 out;
    for (const dvec3 &v : p) out.emplace_back(dvec3(m * glm::dvec4(v, 1)));
    return out;
}

Poly2 Square() {
    return {{0, 0}, {1, 0}, {1, 1}, {0, 1}};
}
Poly2 LShape() {
    return {{0, 0}, {2, 0}, {2, 1}, {1, 1}, {1, 2}, {0, 2}};
}  // area 3
Poly2 UShape() {  // area 7
    return {{0, 0}, {3, 0}, {3, 3}, {2, 3}, {2, 1}, {1, 1}, {1, 3}, {0, 3}};
}
Poly2 TShape() {  // area 5
    return {{1, 0}, {2, 0}, {2, 2}, {3, 2}, {3, 3}, {0, 3}, {0, 2}, {1, 2}};
}
// k teeth of width 1 and height 2 on a base of height 1: area 4k − 1. The gaps' bottoms are
// collinear, which ear clipping must cope with.
Poly2 Comb(int k) {
    Poly2 p = {{0, 0}, {2.0 * k - 1, 0}};
    for (int t = k - 1; t >= 1; --t) {
        p.push_back({2.0 * t + 1, 3});
        p.push_back({2.0 * t, 3});
        p.push_back({2.0 * t, 1});
        p.push_back({2.0 * t - 1, 1});
    }
    p.push_back({1, 3});
    p.push_back({0, 3});
    return p;
}

double TriangleArea2(const dvec2 &a, const dvec2 &b, const dvec2 &c) {
    return (b.x - a.x) * (c.y - a.y) - (b.y - a.y) * (c.x - a.x);
}

// Checks a triangulation of a 2D polygon: the count, every triangle with positive area in
// the polygon's winding, areas summing to the polygon's, indices in range and each vertex
// used, and every triangle's centroid inside the polygon.
void ExpectGoodTriangulation(const Poly2 &poly, const std::vector<Triangle> &tris,
                             size_t expectedCount) {
    ASSERT_EQ(tris.size(), expectedCount);
    double sign = SignedArea2D(poly) > 0 ? 1 : -1;
    double sum = 0;
    std::set<uint32_t> used;
    for (const Triangle &t : tris) {
        for (uint32_t i : t) {
            ASSERT_LT(i, poly.size());
            used.insert(i);
        }
        double a2 = sign * TriangleArea2(poly[t[0]], poly[t[1]], poly[t[2]]);
        EXPECT_GT(a2, 0);
        sum += 0.5 * a2;
        dvec2 centroid = (poly[t[0]] + poly[t[1]] + poly[t[2]]) / 3.0;
        EXPECT_EQ(LocatePoint2D(centroid, poly), PointLocation::Inside);
    }
    EXPECT_NEAR(sum, std::abs(SignedArea2D(poly)), 1e-9 * (1 + sum));
    // A proper triangulation of a polygon without repeated vertices: every boundary edge lies
    // in exactly one triangle, in the polygon's direction; every other edge (a diagonal) in
    // exactly two, once each way.
    std::map<std::pair<uint32_t, uint32_t>, int> directed;
    for (const Triangle &t : tris) {
        for (int k = 0; k < 3; ++k) ++directed[{t[k], t[(k + 1) % 3]}];
    }
    const uint32_t n = static_cast<uint32_t>(poly.size());
    for (uint32_t i = 0; i < n; ++i) {
        auto it = directed.find({i, (i + 1) % n});
        ASSERT_TRUE(it != directed.end()) << "boundary edge " << i << " unused";
        EXPECT_EQ(it->second, 1);
        directed.erase(it);
    }
    for (const auto &[edge, count] : directed) {
        EXPECT_EQ(count, 1);
        EXPECT_EQ(directed.count({edge.second, edge.first}), 1u) << "unpaired diagonal";
    }
}

// --- Normals, areas, orientation ----------------------------------------------------------

TEST(Polygon, NewellNormalOfSquare) {
    Poly3 sq = Lift(Square());
    EXPECT_EQ(NewellNormal(sq), dvec3(0, 0, 2));
    EXPECT_EQ(UnitNormal(sq), dvec3(0, 0, 1));
    EXPECT_DOUBLE_EQ(PolygonArea(sq), 1.0);
    Poly3 cw(sq.rbegin(), sq.rend());
    EXPECT_EQ(UnitNormal(cw), dvec3(0, 0, -1));
}

TEST(Polygon, NewellNormalInGeneralPlaneFarFromOrigin) {
    Poly3 l = Place(Lift(LShape()), 37, dvec3(1, 2, 3), dvec3(512345.25, 31.5, -4123456.75));
    dvec3 expected = glm::normalize(
        dvec3(glm::rotate(glm::dmat4(1), glm::radians(37.0), glm::normalize(dvec3(1, 2, 3))) *
              glm::dvec4(0, 0, 1, 0)));
    dvec3 n = UnitNormal(l);
    EXPECT_NEAR(n.x, expected.x, 1e-9);
    EXPECT_NEAR(n.y, expected.y, 1e-9);
    EXPECT_NEAR(n.z, expected.z, 1e-9);
    EXPECT_NEAR(PolygonArea(l), 3.0, 1e-6);
}

TEST(Polygon, DegenerateNormalIsZero) {
    EXPECT_EQ(UnitNormal({{0, 0, 0}, {1, 1, 1}, {2, 2, 2}}), dvec3(0));
    EXPECT_EQ(UnitNormal({{0, 0, 0}, {1, 0, 0}}), dvec3(0));
    EXPECT_EQ(PolygonArea({}), 0.0);
}

TEST(Polygon, SignedAreaAndOrientation) {
    EXPECT_DOUBLE_EQ(SignedArea2D(LShape()), 3.0);
    EXPECT_DOUBLE_EQ(SignedArea2D(Reversed(LShape())), -3.0);
    EXPECT_TRUE(IsCounterClockwise2D(UShape()));
    EXPECT_FALSE(IsCounterClockwise2D(Reversed(UShape())));
    EXPECT_DOUBLE_EQ(SignedArea2D(Comb(4)), 15.0);
    EXPECT_FALSE(IsCounterClockwise2D({{0, 0}, {1, 1}}));
}

TEST(Polygon, Convexity) {
    EXPECT_TRUE(IsConvex2D(Square()));
    EXPECT_TRUE(IsConvex2D(Reversed(Square())));
    EXPECT_FALSE(IsConvex2D(LShape()));
    EXPECT_TRUE(IsConvex2D({{0, 0}, {0.5, 0}, {1, 0}, {1, 1}, {0, 1}}));  // straight vertex
    EXPECT_TRUE(IsConvex2D({{0, 0}, {1, 0}, {1, 0}, {1, 1}, {0, 1}}));    // duplicate vertex
    EXPECT_FALSE(IsConvex2D({{0, 0}, {2, 0}, {1, 0.5}, {1, 2}}));         // dart
    EXPECT_FALSE(IsConvex2D({{0, 0}, {1, 0}}));
    EXPECT_FALSE(IsConvex2D({{0, 0}, {1, 0}, {2, 0}}));
    // A pentagram turns the same way at every vertex but winds twice.
    Poly2 star;
    for (int i = 0; i < 5; ++i) {
        double a = 2 * std::numbers::pi * (2 * i) / 5;
        star.push_back({std::cos(a), std::sin(a)});
    }
    EXPECT_FALSE(IsConvex2D(star));
    // 3D, in a general plane, both windings.
    Poly3 quad = Place(Lift({{0, 0}, {3, 0}, {3.5, 2}, {-1, 2}}), 70, dvec3(1, 0, 1), dvec3(5));
    EXPECT_TRUE(IsConvex(quad));
    EXPECT_TRUE(IsConvex(Poly3(quad.rbegin(), quad.rend())));
    EXPECT_FALSE(IsConvex(Place(Lift(UShape()), 20, dvec3(0, 1, 0), dvec3(1))));
    EXPECT_FALSE(IsConvex({{0, 0, 0}, {1, 1, 1}, {2, 2, 2}}));
}

TEST(Polygon, ProjectionKeepsWinding) {
    for (dvec3 axis : {dvec3(1, 0, 0), dvec3(0, 1, 0), dvec3(0, 0, 1), dvec3(-1, 0, 0),
                       dvec3(0, -1, 0), dvec3(0, 0, -1)}) {
        // A square facing `axis`.
        dvec3 u = std::abs(axis.x) > 0.5 ? dvec3(0, 1, 0) : dvec3(1, 0, 0);
        dvec3 v = glm::cross(axis, u);
        Poly3 sq = {dvec3(0), u, u + v, v};
        ASSERT_GT(glm::dot(NewellNormal(sq), axis), 0);
        Poly2 flat;
        ProjectToDominantPlane(sq, NewellNormal(sq), flat);
        EXPECT_DOUBLE_EQ(SignedArea2D(flat), 1.0);
    }
}

// --- Validity -----------------------------------------------------------------------------

TEST(Polygon, SimpleShapesAreValid) {
    for (const Poly2 &p : {Square(), LShape(), UShape(), TShape(), Comb(5)}) {
        EXPECT_EQ(CheckSimplePolygon2D(p), PolygonStatus::Ok);
        EXPECT_EQ(CheckSimplePolygon2D(Reversed(p)), PolygonStatus::Ok);
        EXPECT_EQ(CheckSimplePolygon(Place(Lift(p), 50, dvec3(1, 1, 0), dvec3(3, 4, 5))),
                  PolygonStatus::Ok);
    }
    // A GeoJSON ring repeats its first vertex at the end.
    Poly2 ring = LShape();
    ring.push_back(ring.front());
    EXPECT_EQ(CheckSimplePolygon2D(ring), PolygonStatus::Ok);
    // Collinear vertices on edges are fine.
    EXPECT_EQ(CheckSimplePolygon2D({{0, 0}, {1, 0}, {2, 0}, {2, 2}, {0, 2}}), PolygonStatus::Ok);
}

// Long rings of short edges (a street front of 10,000 collinear vertices) are
// checked edge against nearby edge only, and still see crossings between edges
// far apart in the ring: a last edge that dips through the first run.
TEST(Polygon, LongRingsAreCheckedAgainstNearbyEdges) {
    std::vector<dvec2> ring;
    for (int i = 0; i <= 10000; ++i) ring.push_back({i * 0.001, 0.0});
    ring.push_back({10, 5});
    ring.push_back({0, 5});
    EXPECT_EQ(CheckSimplePolygon2D(ring), PolygonStatus::Ok);
    std::vector<Triangle> tris;
    EXPECT_EQ(Triangulate2D(ring, tris), PolygonStatus::Ok);
    EXPECT_EQ(tris.size(), ring.size() - 2);
    // Closing through (5, -1): the last edge crosses the collinear run near its middle.
    ring.back() = {5, 5};
    ring.push_back({5, -1});
    ring.push_back({0, 1});
    EXPECT_EQ(CheckSimplePolygon2D(ring), PolygonStatus::SelfIntersecting);
}

TEST(Polygon, InvalidShapesAreReported) {
    EXPECT_EQ(CheckSimplePolygon2D({{0, 0}, {1, 0}}), PolygonStatus::TooFewVertices);
    EXPECT_EQ(CheckSimplePolygon2D({{0, 0}, {1, 0}, {1, 0}, {0, 0}}),
              PolygonStatus::TooFewVertices);
    EXPECT_EQ(CheckSimplePolygon2D({{0, 0}, {1, 0}, {3, 0}}), PolygonStatus::Degenerate);
    EXPECT_EQ(CheckSimplePolygon2D({{0, 0}, {1, 0}, {2, 0}, {1, 0}}), PolygonStatus::Degenerate);
    EXPECT_EQ(CheckSimplePolygon2D({{0, 0}, {1, 0}, {std::nan(""), 1}}), PolygonStatus::NonFinite);
    // Bow tie.
    EXPECT_EQ(CheckSimplePolygon2D({{0, 0}, {1, 1}, {1, 0}, {0, 1}}),
              PolygonStatus::SelfIntersecting);
    // Two squares touching at one vertex (a figure eight through a repeated vertex).
    EXPECT_EQ(
        CheckSimplePolygon2D({{0, 0}, {1, 0}, {1, 1}, {2, 1}, {2, 2}, {1, 2}, {1, 1}, {0, 1}}),
        PolygonStatus::SelfIntersecting);
    // A vertex touching a non-adjacent edge.
    EXPECT_EQ(CheckSimplePolygon2D({{0, 0}, {4, 0}, {4, 2}, {2, 0}, {0, 2}}),
              PolygonStatus::SelfIntersecting);
    // A zero-width spike: the boundary doubles back along itself.
    EXPECT_EQ(CheckSimplePolygon2D({{0, 0}, {2, 0}, {2, 2}, {3, 2}, {2, 2}, {0, 2}}),
              PolygonStatus::SelfIntersecting);
    // Overlapping collinear edges that are not neighbours.
    EXPECT_EQ(
        CheckSimplePolygon2D({{0, 0}, {3, 0}, {3, 1}, {2, 1}, {2, 0}, {1, 0}, {1, 2}, {0, 2}}),
        PolygonStatus::SelfIntersecting);
    // A bow tie with equal lobes has a zero Newell normal in 3D; still reported as crossing.
    Poly3 tie = Place(Lift({{0, 0}, {1, 1}, {1, 0}, {0, 1}}), 30, dvec3(1, 0, 0), dvec3(0));
    EXPECT_EQ(CheckSimplePolygon(tie), PolygonStatus::SelfIntersecting);
    EXPECT_EQ(CheckSimplePolygon({{0, 0, 0}, {1, 1, 1}, {2, 2, 2}}), PolygonStatus::Degenerate);
    EXPECT_FALSE(ToString(PolygonStatus::SelfIntersecting).empty());
}

// --- Point location -----------------------------------------------------------------------

TEST(Polygon, PointLocation) {
    for (const Poly2 &l : {LShape(), Reversed(LShape())}) {
        EXPECT_EQ(LocatePoint2D({0.5, 0.5}, l), PointLocation::Inside);
        EXPECT_EQ(LocatePoint2D({0.5, 1.5}, l), PointLocation::Inside);
        EXPECT_EQ(LocatePoint2D({1.5, 1.5}, l), PointLocation::Outside);  // the notch
        EXPECT_EQ(LocatePoint2D({3, 0.5}, l), PointLocation::Outside);
        EXPECT_EQ(LocatePoint2D({1, 1.5}, l), PointLocation::Boundary);
        EXPECT_EQ(LocatePoint2D({2, 1}, l), PointLocation::Boundary);  // a vertex
        EXPECT_EQ(LocatePoint2D({-1, 1}, l), PointLocation::Outside);  // ray through vertex
        EXPECT_EQ(LocatePoint2D({0.5, 1}, l), PointLocation::Inside);  // level with a vertex
        EXPECT_TRUE(PointInPolygon2D({1, 1.5}, l));
        EXPECT_FALSE(PointInPolygon2D({1.5, 1.5}, l));
    }
    EXPECT_EQ(LocatePoint2D({0, 0}, {}), PointLocation::Outside);
}

// --- Triangulation ------------------------------------------------------------------------

TEST(Polygon, TriangulateBasicShapes) {
    for (const Poly2 &base : {Square(), LShape(), UShape(), TShape(), Comb(2), Comb(7)}) {
        for (const Poly2 &p : {base, Reversed(base)}) {
            std::vector<Triangle> tris;
            ASSERT_EQ(Triangulate2D(p, tris), PolygonStatus::Ok);
            ExpectGoodTriangulation(p, tris, p.size() - 2);
        }
    }
}

TEST(Polygon, TriangulateIn3DKeepsWinding) {
    for (const Poly2 &base : {Square(), LShape(), UShape(), TShape(), Comb(6)}) {
        for (const Poly2 &p : {base, Reversed(base)}) {
            Poly3 q = Place(Lift(p), 63, dvec3(2, -1, 0.5), dvec3(1000.5, -20, 333));
            dvec3 n = UnitNormal(q);
            std::vector<Triangle> tris = Triangulate(q);
            ASSERT_EQ(tris.size(), p.size() - 2);
            double area = 0;
            for (const Triangle &t : tris) {
                dvec3 c = glm::cross(q[t[1]] - q[t[0]], q[t[2]] - q[t[0]]);
                EXPECT_GT(glm::dot(c, n), 0);  // same winding as the polygon
                area += 0.5 * glm::length(c);
            }
            EXPECT_NEAR(area, std::abs(SignedArea2D(p)), 1e-8);
        }
    }
    // Vertical wall facing -x: the projection drops x.
    Poly3 wall = {{0, 0, 1}, {0, 0, 0}, {0, 1, 0}, {0, 1, 1}};
    EXPECT_EQ(Triangulate(wall).size(), 2u);
}

TEST(Polygon, TriangulateCollinearVertices) {
    // A square with a vertex in the middle of every edge: n − 2 triangles, none flat.
    Poly2 p = {{0, 0}, {1, 0}, {2, 0}, {2, 1}, {2, 2}, {1, 2}, {0, 2}, {0, 1}};
    std::vector<Triangle> tris;
    ASSERT_EQ(Triangulate2D(p, tris), PolygonStatus::Ok);
    ExpectGoodTriangulation(p, tris, 6);
    // Several vertices along one edge of a triangle.
    Poly2 q = {{0, 0}, {1, 0}, {2, 0}, {3, 0}, {4, 0}, {2, 3}};
    ASSERT_EQ(Triangulate2D(q, tris), PolygonStatus::Ok);
    ExpectGoodTriangulation(q, tris, 4);
    ASSERT_EQ(Triangulate2D(Reversed(q), tris), PolygonStatus::Ok);
    ExpectGoodTriangulation(Reversed(q), tris, 4);
}

TEST(Polygon, TriangulateSkipsDuplicateVertices) {
    Poly2 p = {{0, 0}, {1, 0}, {1, 0}, {1, 1}, {0, 1}, {0, 0}};
    std::vector<Triangle> tris;
    ASSERT_EQ(Triangulate2D(p, tris), PolygonStatus::Ok);
    ASSERT_EQ(tris.size(), 2u);
    for (const Triangle &t : tris) {
        for (uint32_t i : t) EXPECT_TRUE(i != 2 && i != 5) << i;
    }
}

TEST(Polygon, TriangulateRejectsBadPolygons) {
    std::vector<Triangle> tris{{0, 1, 2}};
    EXPECT_EQ(Triangulate2D({{0, 0}, {1, 1}, {1, 0}, {0, 1}}, tris),
              PolygonStatus::SelfIntersecting);
    EXPECT_TRUE(tris.empty());
    EXPECT_EQ(Triangulate2D({{0, 0}, {1, 0}, {2, 0}}, tris), PolygonStatus::Degenerate);
    EXPECT_EQ(Triangulate2D({{0, 0}, {1, 0}}, tris), PolygonStatus::TooFewVertices);
    EXPECT_EQ(Triangulate({{0, 0, 0}, {1, 0, 0}, {2, 0, 0}}, tris), PolygonStatus::Degenerate);
    EXPECT_EQ(Triangulate({{0, 0, 0}, {1, 0, 0}}, tris), PolygonStatus::TooFewVertices);
    EXPECT_EQ(Triangulate({{0, 0, 0}, {1, 0, 0}, {0, INFINITY, 0}}, tris),
              PolygonStatus::NonFinite);
    Poly3 tie = Lift({{0, 0}, {2, 2}, {2, 0}, {0, 2}});
    EXPECT_EQ(Triangulate(tie, tris), PolygonStatus::SelfIntersecting);
    EXPECT_TRUE(Triangulate(tie).empty());
}

// Random star-shaped polygons (simple by construction) with collinear runs mixed in.
Poly2 RandomStarPolygon(std::mt19937_64 &rng, int n) {
    std::uniform_real_distribution<double> u(0, 1);
    std::vector<double> angles(n);
    for (double &a : angles) a = 2 * std::numbers::pi * u(rng);
    std::sort(angles.begin(), angles.end());
    Poly2 p;
    for (int i = 0; i < n; ++i) {
        double r = 0.2 + u(rng);
        p.push_back({r * std::cos(angles[i]), r * std::sin(angles[i])});
        if (u(rng) < 0.15 && i + 1 < n) {  // a straight vertex halfway to the next one
            double r2 = 0.2 + u(rng);
            dvec2 q{r2 * std::cos(angles[i + 1]), r2 * std::sin(angles[i + 1])};
            p.push_back(0.5 * (p.back() + q));
            p.push_back(q);
            ++i;
        }
    }
    return p;
}

TEST(PolygonProperty, RandomStarPolygonsTriangulate) {
    std::mt19937_64 rng(12345);
    int ok = 0;
    for (int iter = 0; iter < 2000; ++iter) {
        int n = std::uniform_int_distribution<int>(3, 60)(rng);
        Poly2 p = RandomStarPolygon(rng, n);
        if (iter % 2) p = Reversed(p);
        // Sorted angles with random radii can still produce near-touching edges; only
        // polygons the checker accepts are required to triangulate.
        if (CheckSimplePolygon2D(p) != PolygonStatus::Ok) continue;
        ++ok;
        std::vector<Triangle> tris;
        ASSERT_EQ(Triangulate2D(p, tris), PolygonStatus::Ok) << iter;
        ExpectGoodTriangulation(p, tris, p.size() - 2);
    }
    EXPECT_GT(ok, 1900);
}

// Proper crossings between non-adjacent edges, in plain arithmetic.
bool NaiveSelfIntersects(const Poly2 &p) {
    const size_t n = p.size();
    auto orient = [](dvec2 a, dvec2 b, dvec2 c) { return TriangleArea2(a, b, c); };
    for (size_t i = 0; i < n; ++i) {
        for (size_t j = i + 2; j < n; ++j) {
            if (i == 0 && j == n - 1) continue;
            dvec2 a = p[i], b = p[(i + 1) % n], c = p[j], d = p[(j + 1) % n];
            if (orient(a, b, c) * orient(a, b, d) < 0 && orient(c, d, a) * orient(c, d, b) < 0) {
                return true;
            }
        }
    }
    return false;
}

TEST(PolygonProperty, StarPolygonsAreSimple) {
    // Evenly spread angles with jitter and radii in [0.2, 1.2]: star-shaped, hence simple.
    std::mt19937_64 rng(4242);
    std::uniform_real_distribution<double> u(0, 1);
    int crossing = 0;
    for (int iter = 0; iter < 2000; ++iter) {
        int n = std::uniform_int_distribution<int>(3, 80)(rng);
        Poly2 p;
        for (int i = 0; i < n; ++i) {
            double a = 2 * std::numbers::pi * (i + 0.8 * u(rng)) / n;
            double r = 0.2 + u(rng);
            p.push_back({r * std::cos(a), r * std::sin(a)});
        }
        ASSERT_EQ(CheckSimplePolygon2D(p), PolygonStatus::Ok) << iter;
        std::vector<Triangle> tris;
        ASSERT_EQ(Triangulate2D(Reversed(p), tris), PolygonStatus::Ok) << iter;
        ExpectGoodTriangulation(Reversed(p), tris, p.size() - 2);
        // Swapping two vertices far apart in the loop usually makes it cross itself; the
        // checker must agree with a plain all-pairs test (random data: no near-touching).
        std::swap(p[0], p[n / 2]);
        bool crosses = NaiveSelfIntersects(p);
        crossing += crosses;
        EXPECT_EQ(CheckSimplePolygon2D(p),
                  crosses ? PolygonStatus::SelfIntersecting : PolygonStatus::Ok)
            << iter;
    }
    EXPECT_GT(crossing, 1500);
}

TEST(PolygonProperty, LargeCombTriangulates) {
    Poly2 p = Comb(50);  // 198 vertices
    std::vector<Triangle> tris;
    ASSERT_EQ(Triangulate2D(p, tris), PolygonStatus::Ok);
    ExpectGoodTriangulation(p, tris, p.size() - 2);
}

// --- Clipping -----------------------------------------------------------------------------

TEST(Polygon, ClipSquareInHalf) {
    Poly3 sq = Lift(Square());
    Poly3 right = ClipPolygonByPlane(sq, {0.5, 0, 0}, {1, 0, 0});
    Poly3 expected = {{0.5, 0, 0}, {1, 0, 0}, {1, 1, 0}, {0.5, 1, 0}};
    EXPECT_EQ(right, expected);
    Poly3 left = ClipPolygonByPlane(sq, {0.5, 0, 0}, {-1, 0, 0});
    EXPECT_EQ(left, (Poly3{{0, 0, 0}, {0.5, 0, 0}, {0.5, 1, 0}, {0, 1, 0}}));
    EXPECT_DOUBLE_EQ(PolygonArea(right) + PolygonArea(left), 1.0);
}

TEST(Polygon, ClipIsExactOnAxisAlignedPlanes) {
    // A cut at a third: every produced vertex has x == 1/3 bit for bit.
    Poly3 quad = {{0, 0, 0}, {1, 0.1, 0}, {0.9, 1, 0.3}, {0.05, 0.8, 0.2}};
    double cut = 1.0 / 3;
    for (dvec3 n : {dvec3(1, 0, 0), dvec3(-1, 0, 0)}) {
        Poly3 part = ClipPolygonByPlane(quad, {cut, 0, 0}, n);
        int onPlane = 0;
        for (const dvec3 &p : part) onPlane += p.x == cut;
        EXPECT_EQ(onPlane, 2);
    }
}

TEST(Polygon, ClipThroughVerticesKeepsThemExactly) {
    Poly3 sq = Lift(Square());
    // The diagonal x = y passes through (0,0) and (1,1): keep the lower right triangle.
    Poly3 tri = ClipPolygonByPlane(sq, {0, 0, 0}, {1, -1, 0});
    EXPECT_EQ(tri, (Poly3{{0, 0, 0}, {1, 0, 0}, {1, 1, 0}}));
    // A plane along an edge keeps the whole square on its positive side...
    EXPECT_EQ(ClipPolygonByPlane(sq, {0, 0, 0}, {0, 1, 0}), sq);
    // ...and nothing on its negative side (only the edge touches it).
    EXPECT_TRUE(ClipPolygonByPlane(sq, {0, 0, 0}, {0, -1, 0}).empty());
    // Touching at a single vertex.
    EXPECT_TRUE(ClipPolygonByPlane(sq, {0, 0, 0}, {-1, -1, 0}).empty());
    EXPECT_EQ(ClipPolygonByPlane(sq, {0, 0, 0}, {1, 1, 0}), sq);
}

TEST(Polygon, ClipAllOrNothing) {
    Poly3 l = Place(Lift(LShape()), 10, dvec3(0, 0, 1), dvec3(0));
    EXPECT_EQ(ClipPolygonByPlane(l, {-10, 0, 0}, {1, 0, 0}), l);
    EXPECT_TRUE(ClipPolygonByPlane(l, {10, 0, 0}, {1, 0, 0}).empty());
    EXPECT_TRUE(ClipPolygonByPlane({{0, 0, 0}, {1, 0, 0}}, {0, 0, 0}, {1, 0, 0}).empty());
}

TEST(Polygon, ClipTolerance) {
    // A vertex 1e-13 off the plane counts as on it with a tolerance, and is kept exactly.
    Poly3 p = {{0, 0, 0}, {1, 0, 0}, {1, 1, 0}, {0.5 + 1e-13, 1, 0}, {0, 1, 0}};
    Poly3 right = ClipPolygonByPlane(p, {0.5, 0, 0}, {1, 0, 0}, 1e-9);
    EXPECT_EQ(right, (Poly3{{0.5, 0, 0}, {1, 0, 0}, {1, 1, 0}, {0.5 + 1e-13, 1, 0}}));
    Poly3 left = ClipPolygonByPlane(p, {0.5, 0, 0}, {-1, 0, 0}, 1e-9);
    EXPECT_EQ(left, (Poly3{{0, 0, 0}, {0.5, 0, 0}, {0.5 + 1e-13, 1, 0}, {0, 1, 0}}));
}

TEST(Polygon, ClipConcaveKeepsArea) {
    // Cutting the U below its notch keeps one piece; above it, both arms in one loop joined
    // along the plane; the area is right either way.
    Poly3 u = Lift(UShape());
    EXPECT_NEAR(PolygonArea(ClipPolygonByPlane(u, {0, 0.5, 0}, {0, -1, 0})), 1.5, 1e-12);
    Poly3 arms = ClipPolygonByPlane(u, {0, 2, 0}, {0, 1, 0});
    EXPECT_NEAR(PolygonArea(arms), 2.0, 1e-12);
    for (size_t i = 0; i < arms.size(); ++i) {
        EXPECT_NE(arms[i], arms[(i + 1) % arms.size()]) << "duplicate vertex";
    }
}

double TotalArea(const std::vector<Poly3> &pieces) {
    double a = 0;
    for (const Poly3 &p : pieces) a += PolygonArea(p);
    return a;
}

TEST(Polygon, SplitConvexIsOnePiece) {
    Poly3 sq = Lift(Square());
    auto pieces = SplitPolygonByPlane(sq, {0.25, 0, 0}, {1, 0, 0});
    ASSERT_EQ(pieces.size(), 1u);
    EXPECT_EQ(pieces[0], ClipPolygonByPlane(sq, {0.25, 0, 0}, {1, 0, 0}));
    EXPECT_EQ(SplitPolygonByPlane(sq, {-1, 0, 0}, {1, 0, 0}), std::vector<Poly3>{sq});
    EXPECT_TRUE(SplitPolygonByPlane(sq, {2, 0, 0}, {1, 0, 0}).empty());
    // The bottom edge on the plane: the whole square above, nothing below.
    EXPECT_EQ(SplitPolygonByPlane(sq, {0, 0, 0}, {0, 1, 0}), std::vector<Poly3>{sq});
    EXPECT_TRUE(SplitPolygonByPlane(sq, {0, 0, 0}, {0, -1, 0}).empty());
}

TEST(Polygon, SplitUAcrossItsArms) {
    for (const Poly2 &base : {UShape(), Reversed(UShape())}) {
        Poly3 u = Place(Lift(base), 25, dvec3(1, 0, 0), dvec3(0));
        // A plane across both arms, y = 2 in the polygon's own frame.
        dvec3 point = Place({{0, 2, 0}}, 25, dvec3(1, 0, 0), dvec3(0))[0];
        dvec3 normal = Place({{0, 1, 0}}, 25, dvec3(1, 0, 0), dvec3(0))[0];
        auto top = SplitPolygonByPlane(u, point, normal);
        ASSERT_EQ(top.size(), 2u);
        for (const Poly3 &piece : top) {
            EXPECT_NEAR(PolygonArea(piece), 1.0, 1e-12);
            EXPECT_EQ(CheckSimplePolygon(piece), PolygonStatus::Ok);
            EXPECT_GT(glm::dot(NewellNormal(piece), NewellNormal(u)), 0);  // winding kept
        }
        auto bottom = SplitPolygonByPlane(u, point, -normal);
        ASSERT_EQ(bottom.size(), 1u);
        EXPECT_NEAR(PolygonArea(bottom[0]), 5.0, 1e-12);
        EXPECT_EQ(CheckSimplePolygon(bottom[0]), PolygonStatus::Ok);
    }
}

TEST(Polygon, SplitCombIntoTeeth) {
    Poly3 comb = Lift(Comb(5));
    auto teeth = SplitPolygonByPlane(comb, {0, 2, 0}, {0, 1, 0});
    ASSERT_EQ(teeth.size(), 5u);
    for (const Poly3 &t : teeth) EXPECT_DOUBLE_EQ(PolygonArea(t), 1.0);
    // Cutting exactly at the gaps' bottoms (y = 1): the plane runs along edges there.
    auto tall = SplitPolygonByPlane(comb, {0, 1, 0}, {0, 1, 0});
    ASSERT_EQ(tall.size(), 5u);
    for (const Poly3 &t : tall) {
        EXPECT_DOUBLE_EQ(PolygonArea(t), 2.0);
        EXPECT_EQ(CheckSimplePolygon(t), PolygonStatus::Ok);
    }
    auto base = SplitPolygonByPlane(comb, {0, 1, 0}, {0, -1, 0});
    ASSERT_EQ(base.size(), 1u);
    EXPECT_DOUBLE_EQ(PolygonArea(base[0]), 9.0);
}

TEST(Polygon, SplitThroughValleyVertices) {
    // A crown whose valleys (1,1) and (3,1) lie on the plane: above it, three separate
    // triangles meeting the plane at those vertices (kept bit for bit), each simple.
    Poly3 crown = Lift({{0, 0}, {4, 0}, {4, 2}, {3, 1}, {2, 2}, {1, 1}, {0, 2}});
    auto above = SplitPolygonByPlane(crown, {0, 1, 0}, {0, 1, 0});
    ASSERT_EQ(above.size(), 3u);
    EXPECT_EQ(above[0], (Poly3{{4, 1, 0}, {4, 2, 0}, {3, 1, 0}}));
    EXPECT_EQ(above[1], (Poly3{{3, 1, 0}, {2, 2, 0}, {1, 1, 0}}));
    EXPECT_EQ(above[2], (Poly3{{1, 1, 0}, {0, 2, 0}, {0, 1, 0}}));
    // Below, one rectangle; the valleys would be straight vertices of its top edge and are
    // left out.
    auto below = SplitPolygonByPlane(crown, {0, 1, 0}, {0, -1, 0});
    ASSERT_EQ(below.size(), 1u);
    EXPECT_EQ(below[0], (Poly3{{0, 0, 0}, {4, 0, 0}, {4, 1, 0}, {0, 1, 0}}));
}

TEST(PolygonProperty, SplitBothSidesAddUp) {
    std::mt19937_64 rng(2718);
    std::uniform_real_distribution<double> u(-1, 1);
    int multi = 0;
    for (int iter = 0; iter < 3000; ++iter) {
        // Jagged star polygons: the cut often yields several pieces.
        int n = std::uniform_int_distribution<int>(3, 40)(rng);
        Poly2 flat;
        for (int i = 0; i < n; ++i) {
            double a = 2 * std::numbers::pi * (i + 0.8 * (0.5 + 0.5 * u(rng))) / n;
            double r = i % 2 ? 0.3 + 0.2 * u(rng) : 1 + 0.3 * u(rng);
            flat.push_back({r * std::cos(a), r * std::sin(a)});
        }
        if (iter % 3 == 0) flat = Reversed(flat);
        Poly3 p = Place(Lift(flat), 180 * u(rng), dvec3(u(rng), u(rng), 1), dvec3(u(rng)));
        // Every fifth cut goes through a vertex.
        dvec3 point = iter % 5 ? dvec3(0.6 * u(rng), 0.6 * u(rng), 0.6 * u(rng)) : p[0];
        dvec3 normal(u(rng), u(rng), u(rng));
        auto a = SplitPolygonByPlane(p, point, normal);
        auto b = SplitPolygonByPlane(p, point, -normal);
        multi += a.size() > 1;
        EXPECT_NEAR(TotalArea(a) + TotalArea(b), PolygonArea(p), 1e-9) << iter;
        dvec3 pn = NewellNormal(p);
        for (const auto *side : {&a, &b}) {
            for (const Poly3 &piece : *side) {
                EXPECT_EQ(CheckSimplePolygon(piece), PolygonStatus::Ok) << iter;
                EXPECT_GT(glm::dot(NewellNormal(piece), pn), 0) << iter;
                EXPECT_EQ(Triangulate(piece).size(), piece.size() - 2) << iter;
            }
        }
    }
    EXPECT_GT(multi, 300);
}

TEST(PolygonProperty, ClipBothSidesAddUp) {
    std::mt19937_64 rng(99);
    std::uniform_real_distribution<double> u(-1, 1);
    for (int iter = 0; iter < 2000; ++iter) {
        Poly2 flat = RandomStarPolygon(rng, std::uniform_int_distribution<int>(3, 30)(rng));
        if (CheckSimplePolygon2D(flat) != PolygonStatus::Ok) continue;
        Poly3 p = Place(Lift(flat), 180 * u(rng), dvec3(u(rng), u(rng), 1), dvec3(u(rng)));
        dvec3 point(0.5 * u(rng), 0.5 * u(rng), 0.5 * u(rng));
        dvec3 normal(u(rng), u(rng), u(rng));
        Poly3 a = ClipPolygonByPlane(p, point, normal);
        Poly3 b = ClipPolygonByPlane(p, point, -normal);
        EXPECT_NEAR(PolygonArea(a) + PolygonArea(b), PolygonArea(p), 1e-9);
        for (const dvec3 &v : a) EXPECT_GE(glm::dot(v - point, normal), -1e-12);
        for (const dvec3 &v : b) EXPECT_LE(glm::dot(v - point, normal), 1e-12);
        for (const Poly3 *side : {&a, &b}) {
            for (size_t i = 0; i < side->size(); ++i) {
                ASSERT_NE((*side)[i], (*side)[(i + 1) % side->size()]);
            }
        }
        // The cut points of the two sides are the same, bit for bit.
        std::set<std::tuple<double, double, double>> av, bv;
        for (const dvec3 &v : a) av.insert({v.x, v.y, v.z});
        for (const dvec3 &v : b) bv.insert({v.x, v.y, v.z});
        std::set<std::tuple<double, double, double>> orig;
        for (const dvec3 &v : p) orig.insert({v.x, v.y, v.z});
        for (const auto &v : av) {
            if (!orig.count(v)) {
                EXPECT_TRUE(bv.count(v)) << iter;
            }
        }
    }
}

}  // namespace
}  // namespace coniectura::geom
