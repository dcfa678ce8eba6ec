#include "core/geom/roof.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <functional>
#include <glm/gtc/matrix_transform.hpp>
#include <limits>
#include <map>
#include <numbers>
#include <random>
#include <set>
#include <string>
#include <vector>

#include "core/geom/polygon.h"

namespace coniectura::geom {
namespace {

using glm::dvec2;
using glm::dvec3;
using Poly2 = std::vector<dvec2>;
using Poly3 = std::vector<dvec3>;

constexpr double kTol = 1e-9;

// A lot on the ground: plan coordinates (x, y) at world (x, 0, -y), so a counter-clockwise
// plan is counter-clockwise seen from above (world y is up).
Poly3 Lot(const Poly2 &plan, double height = 0) {
    Poly3 out;
    for (const dvec2 &p : plan) out.emplace_back(p.x, height, -p.y);
    return out;
}

Poly2 Rect(double w, double d) {
    return {{0, 0}, {w, 0}, {w, d}, {0, d}};
}
Poly2 LShape() {
    return {{0, 0}, {10, 0}, {10, 4}, {4, 4}, {4, 9}, {0, 9}};
}  // area 60
Poly2 UShape() {  // area 20·12 − 8·8 = 176
    return {{0, 0}, {20, 0}, {20, 12}, {14, 12}, {14, 4}, {6, 4}, {6, 12}, {0, 12}};
}
Poly2 TShape() {  // area 5·9 + 13·3 = 84
    return {{4, 0}, {9, 0}, {9, 9}, {13, 9}, {13, 12}, {0, 12}, {0, 9}, {4, 9}};
}
Poly2 Pentagon() {
    return {{0, 0}, {7, -1}, {9, 4}, {4, 8}, {-1, 5}};
}  // convex, irregular

// A regular n-gon of circumradius r.
Poly2 Regular(int n, double r) {
    Poly2 p;
    for (int k = 0; k < n; ++k) {
        double a = 2 * std::numbers::pi * k / n;
        p.push_back({r * std::cos(a), r * std::sin(a)});
    }
    return p;
}

// Moves a footprint into a general position: rotated about `axis`, then translated.
Poly3 Place(const Poly3 &p, double angleDeg, dvec3 axis, dvec3 offset) {
    glm::dmat4 m = glm::translate(glm::dmat4(1), offset) *
                   glm::rotate(glm::dmat4(1), glm::radians(angleDeg), glm::normalize(axis));
    Poly3 out;
    for (const dvec3 &v : p) out.emplace_back(dvec3(m * glm::dvec4(v, 1)));
    return out;
}

// --- Measuring a roof ------------------------------------------------------------------

// The faces with `tag`.
std::vector<Poly3> Tagged(const RoofResult &r, const std::string &tag) {
    std::vector<Poly3> out;
    for (size_t i = 0; i < r.faces.size(); ++i)
        if (r.tags[i] == tag) out.push_back(r.faces[i]);
    return out;
}

// Height of `p` above the footprint's plane.
double Height(const Poly3 &footprint, const dvec3 &p) {
    return glm::dot(p - footprint[0], UnitNormal(footprint));
}

// Pitch of a face in degrees: the angle between its normal and the footprint's.
double PitchDeg(const Poly3 &footprint, const Poly3 &face) {
    double c = std::clamp(glm::dot(UnitNormal(face), UnitNormal(footprint)), -1.0, 1.0);
    return glm::degrees(std::acos(c));
}

// Largest distance of a face's vertex from the plane through its first vertex.
double NonPlanarity(const Poly3 &face) {
    dvec3 n = UnitNormal(face);
    double worst = 0;
    for (const dvec3 &p : face) worst = std::max(worst, std::abs(glm::dot(p - face[0], n)));
    return worst;
}

// Area of the faces projected onto the footprint's plane (signed: up-facing counts +).
double ProjectedArea(const Poly3 &footprint, const std::vector<Poly3> &faces) {
    double sum = 0;
    for (const Poly3 &f : faces) sum += 0.5 * glm::dot(NewellNormal(f), UnitNormal(footprint));
    return sum;
}

// Checks shared by every successful roof: tags match faces, faces are planar, the bottom is
// the footprint reversed, top faces face up, no vertex lies below the eave height `eave`.
// `planar` is the allowed distance of a vertex from its face's plane, per metre of extent.
void ExpectWellFormed(const Poly3 &footprint, const RoofResult &r, double eave = 0,
                      double planar = 1e-9) {
    ASSERT_TRUE(r.Ok()) << r.error;
    ASSERT_EQ(r.faces.size(), r.tags.size());
    ASSERT_FALSE(r.faces.empty());
    double scale = 0;
    for (const dvec3 &p : footprint) scale = std::max(scale, glm::length(p - footprint[0]));
    for (size_t i = 0; i < r.faces.size(); ++i) {
        const Poly3 &f = r.faces[i];
        ASSERT_GE(f.size(), 3u) << "face " << i;
        // The plane of a sliver is ill-determined: vertices `dev` off the true plane tilt
        // the fitted one by up to dev / width, which the checks allow for.
        double diameter = 0;
        for (const dvec3 &p : f)
            for (const dvec3 &q : f) diameter = std::max(diameter, glm::distance(p, q));
        const double width = 2 * PolygonArea(f) / diameter;
        const double dev = planar * std::max(1.0, scale);
        const double normalError = dev / width;
        EXPECT_LT(NonPlanarity(f), dev * (1 + diameter / width)) << "face " << i;
        EXPECT_GT(PolygonArea(f), 0) << "face " << i;
        for (const dvec3 &p : f) EXPECT_GE(Height(footprint, p), eave - 1e-9 * scale);
        if (r.tags[i] == "roof.top") {
            EXPECT_GT(glm::dot(UnitNormal(f), UnitNormal(footprint)), 0) << "face " << i;
        }
        if (r.tags[i] == "roof.side") {
            EXPECT_NEAR(glm::dot(UnitNormal(f), UnitNormal(footprint)), 0, kTol + normalError)
                << "face " << i;
        }
    }
    // The bottom is the footprint reversed, without its repeated vertices.
    EXPECT_EQ(r.tags.back(), "roof.bottom");
    Poly3 bottom = r.faces.back();
    std::reverse(bottom.begin(), bottom.end());
    auto start = std::find(footprint.begin(), footprint.end(), bottom[0]);
    ASSERT_NE(start, footprint.end());
    size_t at = start - footprint.begin(), matched = 0;
    for (size_t k = 0; k < footprint.size() && matched < bottom.size(); ++k)
        if (footprint[(at + k) % footprint.size()] == bottom[matched]) ++matched;
    EXPECT_EQ(matched, bottom.size());
    EXPECT_NEAR(PolygonArea(bottom), PolygonArea(footprint), 1e-8 * scale * scale);
    bool repeats = false;
    for (size_t k = 0; k < footprint.size(); ++k)
        repeats |=
            glm::distance(footprint[k], footprint[(k + 1) % footprint.size()]) < 1e-9 * scale;
    if (!repeats) {
        EXPECT_EQ(bottom, footprint);  // no repeats: exactly the footprint
    }
}

// Every edge of a top face that does not lie on the eave is shared, reversed, by another
// top face: the roof surface has no cracks.
void ExpectClosedSurface(const Poly3 &footprint, const std::vector<Poly3> &top, double eave) {
    std::map<std::pair<size_t, size_t>, int> edges;
    std::vector<dvec3> points;  // vertices identified within tolerance
    auto id = [&](const dvec3 &p) {
        for (size_t i = 0; i < points.size(); ++i)
            if (glm::length(points[i] - p) < 1e-7) return i;
        points.push_back(p);
        return points.size() - 1;
    };
    for (const Poly3 &f : top)
        for (size_t i = 0; i < f.size(); ++i) {
            const dvec3 &a = f[i], &b = f[(i + 1) % f.size()];
            if (std::abs(Height(footprint, a) - eave) < 1e-9 &&
                std::abs(Height(footprint, b) - eave) < 1e-9)
                continue;
            ++edges[{id(a), id(b)}];
        }
    for (const auto &[e, count] : edges) {
        EXPECT_EQ(count, 1);
        auto back = edges.find({e.second, e.first});
        EXPECT_TRUE(back != edges.end() && back->second == 1)
            << "unshared edge " << e.first << "-" << e.second;
    }
}

// --- Hip -------------------------------------------------------------------------------

// A footprint past the skeleton's vertex cap is an error naming the count,
// never minutes of CGAL (a 2,000-vertex star).
TEST(RoofHip, FootprintsPastTheVertexCapAreErrors) {
    Poly2 star;
    for (int i = 0; i < 2000; ++i) {
        double a = 2 * std::numbers::pi * i / 2000, r = i % 2 ? 6 : 10;
        star.emplace_back(r * std::cos(a), r * std::sin(a));
    }
    RoofResult r = RoofHip(Lot(star), 30);
    EXPECT_TRUE(r.faces.empty());
    EXPECT_EQ(r.error,
              "roofHip: straight skeleton: the polygon has 2000 vertices, more than the 1000 a "
              "straight skeleton takes (its cost grows with their square)");
}

TEST(RoofHip, Rectangle10x6At45) {
    Poly3 fp = Lot(Rect(10, 6));
    RoofResult r = RoofHip(fp, 45);
    ExpectWellFormed(fp, r);
    std::vector<Poly3> top = Tagged(r, "roof.top");
    ASSERT_EQ(top.size(), 4u);
    ASSERT_EQ(r.faces.size(), 5u);
    // Face i rises from edge i: the long edges give trapezoids, the short ones triangles.
    EXPECT_EQ(top[0].size(), 4u);
    EXPECT_EQ(top[1].size(), 3u);
    EXPECT_EQ(top[2].size(), 4u);
    EXPECT_EQ(top[3].size(), 3u);
    for (size_t i = 0; i < 4; ++i) {
        EXPECT_EQ(top[i][0], fp[i]) << "face " << i << " starts with its eave";
        EXPECT_EQ(top[i][1], fp[(i + 1) % 4]);
    }
    std::set<std::vector<double>> ridge;
    for (const Poly3 &f : top)
        for (const dvec3 &p : f) {
            double h = Height(fp, p);
            if (std::abs(h) < kTol) {
                // Footprint vertices are copied bit for bit.
                EXPECT_NE(std::find(fp.begin(), fp.end(), p), fp.end());
            } else {
                EXPECT_NEAR(h, 3.0, kTol);
                ridge.insert({std::round(p.x * 1e6), std::round(p.z * 1e6)});
            }
        }
    ASSERT_EQ(ridge.size(), 2u);
    // The ridge runs from (3, 3) to (7, 3) in plan: length 4.
    const Poly3 &south = top[0];
    EXPECT_NEAR(glm::distance(south[2], south[3]), 4.0, kTol);
    EXPECT_NEAR(south[2].x, 7.0, kTol);
    EXPECT_NEAR(south[3].x, 3.0, kTol);
    EXPECT_NEAR(south[2].z, -3.0, kTol);
    for (const Poly3 &f : top) EXPECT_NEAR(PitchDeg(fp, f), 45.0, 1e-9);
    EXPECT_NEAR(ProjectedArea(fp, top), 60.0, 1e-9);
    ExpectClosedSurface(fp, top, 0);
}

TEST(RoofHip, LShapeGivesSixFacesAtOnePitch) {
    Poly3 fp = Lot(LShape());
    RoofResult r = RoofHip(fp, 25);
    ExpectWellFormed(fp, r);
    std::vector<Poly3> top = Tagged(r, "roof.top");
    ASSERT_EQ(top.size(), 6u);
    for (const Poly3 &f : top) EXPECT_NEAR(PitchDeg(fp, f), 25.0, 1e-9);
    EXPECT_NEAR(ProjectedArea(fp, top), 60.0, 1e-9);
    ExpectClosedSurface(fp, top, 0);
    // The highest point is over the centre of the largest inscribed square of an arm:
    // both arms are 4 wide, so the ridge is at 2·tan 25°.
    double highest = 0;
    for (const Poly3 &f : top)
        for (const dvec3 &p : f) highest = std::max(highest, Height(fp, p));
    EXPECT_NEAR(highest, 2 * std::tan(glm::radians(25.0)), 1e-9);
}

TEST(RoofHip, ConcaveAndConvexFootprintsAtTwentyFiveDegrees) {
    struct Case {
        const char *name;
        Poly2 plan;
        double area;
    };
    const Case cases[] = {{"U", UShape(), 176},        {"T", TShape(), 84},
                          {"pentagon", Pentagon(), 0}, {"triangle", {{0, 0}, {8, 0}, {3, 5}}, 20},
                          {"square", Rect(8, 8), 64},  {"octagon", Regular(8, 5), 0}};
    for (const Case &c : cases) {
        SCOPED_TRACE(c.name);
        Poly3 fp = Lot(c.plan);
        RoofResult r = RoofHip(fp, 25);
        ExpectWellFormed(fp, r);
        std::vector<Poly3> top = Tagged(r, "roof.top");
        EXPECT_EQ(top.size(), c.plan.size());
        for (const Poly3 &f : top) EXPECT_NEAR(PitchDeg(fp, f), 25.0, 1e-9);
        double area = c.area > 0 ? c.area : PolygonArea(fp);
        EXPECT_NEAR(ProjectedArea(fp, top), area, 1e-9 * area);
        ExpectClosedSurface(fp, top, 0);
    }
}

TEST(RoofHip, SquareMeetsAtOnePoint) {
    Poly3 fp = Lot(Rect(8, 8));
    RoofResult r = RoofHip(fp, 30);
    ASSERT_TRUE(r.Ok()) << r.error;
    for (const Poly3 &f : Tagged(r, "roof.top")) {
        ASSERT_EQ(f.size(), 3u);  // coincident skeleton nodes are merged
        EXPECT_NEAR(f[2].x, 4, kTol);
        EXPECT_NEAR(f[2].z, -4, kTol);
        EXPECT_NEAR(f[2].y, 4 * std::tan(glm::radians(30.0)), kTol);
    }
}

TEST(RoofHip, StraightVerticesAndRepeatsAreMerged) {
    // The 10x6 rectangle with a vertex in the middle of its first edge, a repeated vertex
    // and a closing vertex equal to the first.
    Poly3 fp = Lot({{0, 0}, {5, 0}, {10, 0}, {10, 0}, {10, 6}, {0, 6}, {0, 0}});
    RoofResult r = RoofHip(fp, 45);
    ASSERT_TRUE(r.Ok()) << r.error;
    EXPECT_EQ(Tagged(r, "roof.top").size(), 4u);
    EXPECT_NEAR(ProjectedArea(Lot(Rect(10, 6)), Tagged(r, "roof.top")), 60, 1e-9);
}

TEST(RoofHip, GeneralPlaneMatchesTheGroundRoof) {
    // The same L lot tilted and moved far away: the roof moves with it.
    Poly3 ground = Lot(LShape());
    const dvec3 axis(0.3, 1, -0.2), offset(5e4, 120, -3e4);
    Poly3 placed = Place(ground, 37, axis, offset);
    RoofResult a = RoofHip(ground, 25), b = RoofHip(placed, 25);
    ASSERT_TRUE(a.Ok() && b.Ok()) << a.error << b.error;
    ExpectWellFormed(placed, b);
    ASSERT_EQ(a.faces.size(), b.faces.size());
    for (size_t i = 0; i < a.faces.size(); ++i) {
        Poly3 moved = Place(a.faces[i], 37, axis, offset);
        ASSERT_EQ(moved.size(), b.faces[i].size());
        for (size_t k = 0; k < moved.size(); ++k)
            EXPECT_LT(glm::distance(moved[k], b.faces[i][k]), 1e-8);
        if (b.tags[i] == "roof.top") {
            EXPECT_NEAR(PitchDeg(placed, b.faces[i]), 25, 1e-7);
        }
    }
}

TEST(RoofHip, OverhangDropsTheEaves) {
    const double angle = 30, overhang = 0.8;
    const double out = overhang * std::cos(glm::radians(angle));
    const double drop = overhang * std::sin(glm::radians(angle));
    for (const Poly2 &plan : {Rect(10, 6), LShape(), UShape()}) {
        Poly3 fp = Lot(plan);
        RoofResult r = RoofHip(fp, angle, overhang);
        ExpectWellFormed(fp, r, -drop);
        std::vector<Poly3> top = Tagged(r, "roof.top");
        ASSERT_EQ(top.size(), plan.size());
        for (size_t i = 0; i < top.size(); ++i) {
            EXPECT_NEAR(PitchDeg(fp, top[i]), angle, 1e-9);
            // The face's plane still passes through its footprint edge...
            dvec3 n = UnitNormal(top[i]);
            EXPECT_NEAR(glm::dot(fp[i] - top[i][0], n), 0, 1e-9);
            EXPECT_NEAR(glm::dot(fp[(i + 1) % fp.size()] - top[i][0], n), 0, 1e-9);
            // ...and its eave lies `drop` below it, `out` outside the edge.
            EXPECT_NEAR(Height(fp, top[i][0]), -drop, 1e-9);
            EXPECT_NEAR(Height(fp, top[i][1]), -drop, 1e-9);
        }
        ExpectClosedSurface(fp, top, -drop);
        if (plan.size() == 4) {
            EXPECT_NEAR(ProjectedArea(fp, top), (10 + 2 * out) * (6 + 2 * out), 1e-9);
        }
    }
}

TEST(RoofHip, OverhangTooLargeForAReflexCornerIsAnError) {
    // A notch 0.2 wide: an outward offset of 1 makes its edges vanish.
    Poly3 fp = Lot({{0, 0}, {4, 0}, {4, 2}, {2.1, 2}, {2.1, 0.5}, {1.9, 0.5}, {1.9, 2}, {0, 2}});
    EXPECT_TRUE(RoofHip(fp, 30).Ok());
    RoofResult r = RoofHip(fp, 30, 1.0);
    EXPECT_FALSE(r.Ok());
    EXPECT_TRUE(r.faces.empty());
    EXPECT_NE(r.error.find("overhang"), std::string::npos) << r.error;
}

// Random star-shaped polygons (angles sorted, radii random): simple, mostly concave. Each
// hip roof must be complete, planar, at one pitch and crack-free. Fixed seed: no flakes.
TEST(RoofHip, RandomStarPolygonsProperty) {
    std::mt19937_64 rng(20240613);
    std::uniform_real_distribution<double> radius(2.0, 10.0), jitter(0.1, 0.9);
    std::uniform_int_distribution<int> count(3, 24);
    int ok = 0;
    for (int trial = 0; trial < 200; ++trial) {
        int n = count(rng);
        Poly2 plan;
        for (int k = 0; k < n; ++k) {
            double a = 2 * std::numbers::pi * (k + jitter(rng)) / n;
            double r = radius(rng);
            plan.push_back({r * std::cos(a), r * std::sin(a)});
        }
        Poly3 fp = Lot(plan);
        RoofResult r = RoofHip(fp, 25);
        SCOPED_TRACE("trial " + std::to_string(trial));
        ASSERT_TRUE(r.Ok()) << r.error;
        ExpectWellFormed(fp, r);
        std::vector<Poly3> top = Tagged(r, "roof.top");
        EXPECT_EQ(top.size(), plan.size());
        for (const Poly3 &f : top) EXPECT_NEAR(PitchDeg(fp, f), 25.0, 1e-7);
        EXPECT_NEAR(ProjectedArea(fp, top), PolygonArea(fp), 1e-9 * PolygonArea(fp));
        ExpectClosedSurface(fp, top, 0);
        ++ok;
    }
    EXPECT_EQ(ok, 200);
}

// --- Gable -----------------------------------------------------------------------------

TEST(RoofGable, Rectangle10x6) {
    for (double angle : {25.0, 45.0, 60.0}) {
        SCOPED_TRACE(angle);
        Poly3 fp = Lot(Rect(10, 6));
        RoofResult r = RoofGable(fp, angle);
        ExpectWellFormed(fp, r);
        ASSERT_EQ(r.faces.size(), 5u);
        EXPECT_EQ(r.tags, (std::vector<std::string>{"roof.top", "roof.top", "roof.side",
                                                    "roof.side", "roof.bottom"}));
        const double ridgeH = 3 * std::tan(glm::radians(angle));
        std::vector<Poly3> top = Tagged(r, "roof.top"), ends = Tagged(r, "roof.side");
        for (const Poly3 &f : top) {
            ASSERT_EQ(f.size(), 4u);
            EXPECT_NEAR(PitchDeg(fp, f), angle, 1e-9);
            EXPECT_NEAR(PolygonArea(f), 10 * 3 / std::cos(glm::radians(angle)), 1e-9);
        }
        // Eave 0 (south) first: its ridge edge runs the full length of 10 at ridgeH.
        EXPECT_EQ(top[0][0], fp[0]);
        EXPECT_EQ(top[0][1], fp[1]);
        EXPECT_NEAR(glm::distance(top[0][2], top[0][3]), 10.0, kTol);
        EXPECT_NEAR(Height(fp, top[0][2]), ridgeH, kTol);
        EXPECT_NEAR(Height(fp, top[0][3]), ridgeH, kTol);
        EXPECT_NEAR(top[0][2].z, -3.0, kTol);
        for (const Poly3 &f : ends) {
            ASSERT_EQ(f.size(), 3u);
            EXPECT_NEAR(PolygonArea(f), 0.5 * 6 * ridgeH, 1e-9);
        }
        EXPECT_NEAR(ProjectedArea(fp, top), 60.0, 1e-9);
    }
}

TEST(RoofGable, RidgeFollowsTheLongerAxis) {
    // 6 wide, 10 deep: the eaves are edges 1 and 3, the ridge runs along plan y.
    Poly3 fp = Lot(Rect(6, 10));
    RoofResult r = RoofGable(fp, 25);
    ExpectWellFormed(fp, r);
    std::vector<Poly3> top = Tagged(r, "roof.top");
    ASSERT_EQ(top.size(), 2u);
    EXPECT_EQ(top[0][0], fp[1]);  // over edge 1
    EXPECT_EQ(top[1][0], fp[3]);  // over edge 3
    std::vector<Poly3> ends = Tagged(r, "roof.side");
    ASSERT_EQ(ends.size(), 2u);
    EXPECT_EQ(ends[0][0], fp[0]);  // over edge 0, in footprint order
    EXPECT_EQ(ends[1][0], fp[2]);
    EXPECT_NEAR(top[0][2].x, 3.0, kTol);
    EXPECT_NEAR(Height(fp, top[0][2]), 3 * std::tan(glm::radians(25.0)), kTol);
}

TEST(RoofGable, GeneralQuadsKeepThePitch) {
    const Poly2 plans[] = {
        {{0, 0}, {12, 0}, {10, 5}, {2, 5}},  // isosceles trapezoid: the ridge rises
        {{0, 0}, {9, 1}, {11, 7}, {1, 5}},   // irregular convex
        {{0, 0}, {10, 0}, {13, 6}, {3, 6}},  // parallelogram: horizontal ridge
    };
    for (const Poly2 &plan : plans) {
        Poly3 fp = Place(Lot(plan), 20, {1, 0, 0.5}, {3, 4, 5});
        RoofResult r = RoofGable(fp, 25);
        ExpectWellFormed(fp, r);
        std::vector<Poly3> top = Tagged(r, "roof.top");
        ASSERT_EQ(top.size(), 2u);
        for (const Poly3 &f : top) EXPECT_NEAR(PitchDeg(fp, f), 25.0, 1e-9);
        EXPECT_NEAR(ProjectedArea(fp, top), PolygonArea(fp), 1e-9);
        for (const Poly3 &f : Tagged(r, "roof.side")) EXPECT_EQ(f.size(), 3u);
    }
}

TEST(RoofGable, OverhangsOnEavesAndEnds) {
    const double angle = 25, ox = 0.6, oy = 0.3;
    const double c = std::cos(glm::radians(angle)), t = std::tan(glm::radians(angle));
    Poly3 fp = Lot(Rect(10, 6));
    RoofResult r = RoofGable(fp, angle, ox, oy);
    ExpectWellFormed(fp, r, -ox * c * t);
    std::vector<Poly3> top = Tagged(r, "roof.top");
    ASSERT_EQ(top.size(), 2u);
    // The eave edge lies ox·cos outside edge 0 and runs oy·cos past each gable end.
    EXPECT_NEAR(top[0][0].x, -oy * c, kTol);
    EXPECT_NEAR(top[0][1].x, 10 + oy * c, kTol);
    EXPECT_NEAR(top[0][0].z, ox * c, kTol);
    EXPECT_NEAR(Height(fp, top[0][0]), -ox * c * t, kTol);
    EXPECT_NEAR(Height(fp, top[0][2]), 3 * t, kTol);  // the ridge does not move
    for (const Poly3 &f : top) {
        EXPECT_NEAR(PitchDeg(fp, f), angle, 1e-9);
        // Measured on the roof plane the overhang is ox: the slope length grows by ox.
        EXPECT_NEAR(glm::distance(f[1], f[2]), 3 / c + ox, 1e-9);
    }
    // Without overhangY it follows overhangX, as in CGA.
    RoofResult same = RoofGable(fp, angle, ox);
    RoofResult both = RoofGable(fp, angle, ox, ox);
    ASSERT_TRUE(same.Ok() && both.Ok());
    EXPECT_EQ(same.faces, both.faces);
}

TEST(RoofGable, RejectsWhatItCannotRoof) {
    const Poly2 plans[] = {LShape(),
                           Pentagon(),
                           {{0, 0}, {4, 0}, {2, 3}},
                           {{0, 0}, {6, 0}, {3, 1}, {3, 5}}};  // the last is a concave quad
    for (const Poly2 &plan : plans) {
        RoofResult r = RoofGable(Lot(plan), 25);
        EXPECT_FALSE(r.Ok());
        EXPECT_TRUE(r.faces.empty());
        EXPECT_NE(r.error.find("roofHip"), std::string::npos) << r.error;
    }
    // A rectangle with a straight vertex on an edge is still a quad.
    EXPECT_TRUE(RoofGable(Lot({{0, 0}, {4, 0}, {10, 0}, {10, 6}, {0, 6}}), 25).Ok());
}

// --- Shed ------------------------------------------------------------------------------

TEST(RoofShed, RectangleRisesFromItsEdge) {
    const double angle = 25, t = std::tan(glm::radians(angle));
    Poly3 fp = Lot(Rect(10, 6));
    for (int edge = 0; edge < 4; ++edge) {
        SCOPED_TRACE(edge);
        RoofResult r = RoofShed(fp, angle, edge);
        ExpectWellFormed(fp, r);
        std::vector<Poly3> top = Tagged(r, "roof.top"), sides = Tagged(r, "roof.side");
        ASSERT_EQ(top.size(), 1u);
        ASSERT_EQ(sides.size(), 3u);  // two triangles and the high wall
        EXPECT_NEAR(PitchDeg(fp, top[0]), angle, 1e-9);
        EXPECT_NEAR(ProjectedArea(fp, top), 60, 1e-9);
        double depth = edge % 2 == 0 ? 6 : 10, width = edge % 2 == 0 ? 10 : 6;
        double highest = 0;
        for (const dvec3 &p : top[0]) highest = std::max(highest, Height(fp, p));
        EXPECT_NEAR(highest, depth * t, 1e-9);
        EXPECT_EQ(sides[0].size(), 3u);
        EXPECT_EQ(sides[1].size(), 4u);
        EXPECT_EQ(sides[2].size(), 3u);
        EXPECT_NEAR(PolygonArea(sides[1]), width * depth * t, 1e-9);
        EXPECT_EQ(top[0][edge], fp[edge]);  // the eave stays on the footprint
        EXPECT_EQ(top[0][(edge + 1) % 4], fp[(edge + 1) % 4]);
    }
}

TEST(RoofShed, LShapeFromItsLongEdge) {
    Poly3 fp = Lot(LShape());
    RoofResult r = RoofShed(fp, 25, 0);
    ExpectWellFormed(fp, r);
    std::vector<Poly3> top = Tagged(r, "roof.top");
    ASSERT_EQ(top.size(), 1u);
    EXPECT_EQ(top[0].size(), 6u);
    EXPECT_NEAR(PitchDeg(fp, top[0]), 25, 1e-9);
    EXPECT_NEAR(ProjectedArea(fp, top), 60, 1e-9);
    EXPECT_EQ(Tagged(r, "roof.side").size(), 5u);
    // Edge 3 (from (4,4) to (4,9)) has vertices behind its line: an error.
    RoofResult behind = RoofShed(fp, 25, 3);
    EXPECT_FALSE(behind.Ok());
    EXPECT_NE(behind.error.find("behind"), std::string::npos) << behind.error;
    // Edge 5 (the west side) works: everything lies east of it.
    RoofResult west = RoofShed(fp, 25, 5);
    ExpectWellFormed(fp, west);
    EXPECT_NEAR(PitchDeg(fp, Tagged(west, "roof.top")[0]), 25, 1e-9);
}

TEST(RoofShed, EdgeIndexCountsTheFootprintAsGiven) {
    // A repeated vertex makes edge 1 zero-length; edge 2 is then the east side.
    Poly3 fp = Lot({{0, 0}, {10, 0}, {10, 0}, {10, 6}, {0, 6}});
    EXPECT_FALSE(RoofShed(fp, 25, 1).Ok());
    RoofResult r = RoofShed(fp, 25, 2);
    ASSERT_TRUE(r.Ok()) << r.error;
    double highest = 0;
    const Poly3 top = Tagged(r, "roof.top")[0];
    for (const dvec3 &p : top) highest = std::max(highest, p.y);
    EXPECT_NEAR(highest, 10 * std::tan(glm::radians(25.0)), 1e-9);
    EXPECT_FALSE(RoofShed(fp, 25, 5).Ok());
    EXPECT_FALSE(RoofShed(fp, 25, -1).Ok());
}

// --- Pyramid ---------------------------------------------------------------------------

TEST(RoofPyramid, ApexAboveTheCentroid) {
    const double angle = 25, t = std::tan(glm::radians(angle));
    {
        Poly3 fp = Lot(Rect(8, 8));
        RoofResult r = RoofPyramid(fp, angle);
        ExpectWellFormed(fp, r);
        std::vector<Poly3> top = Tagged(r, "roof.top");
        ASSERT_EQ(top.size(), 4u);
        for (const Poly3 &f : top) {
            EXPECT_NEAR(PitchDeg(fp, f), angle, 1e-9);
            EXPECT_LT(glm::distance(f[2], dvec3(4, 4 * t, -4)), kTol);
        }
        EXPECT_NEAR(ProjectedArea(fp, top), 64, 1e-9);
    }
    {
        // 10x6: the apex height comes from the nearest edges (3 away); the faces over the
        // short edges are flatter: atan(3 tan a / 5).
        Poly3 fp = Lot(Rect(10, 6));
        RoofResult r = RoofPyramid(fp, angle);
        ExpectWellFormed(fp, r);
        std::vector<Poly3> top = Tagged(r, "roof.top");
        ASSERT_EQ(top.size(), 4u);
        EXPECT_LT(glm::distance(top[0][2], dvec3(5, 3 * t, -3)), kTol);
        EXPECT_NEAR(PitchDeg(fp, top[0]), angle, 1e-9);
        EXPECT_NEAR(PitchDeg(fp, top[2]), angle, 1e-9);
        double flat = glm::degrees(std::atan(3 * t / 5));
        EXPECT_NEAR(PitchDeg(fp, top[1]), flat, 1e-9);
        EXPECT_NEAR(PitchDeg(fp, top[3]), flat, 1e-9);
        EXPECT_NEAR(ProjectedArea(fp, top), 60, 1e-9);
    }
    {
        Poly3 fp = Place(Lot(Regular(6, 4)), 50, {1, 1, 0}, {-7, 2, 9});
        RoofResult r = RoofPyramid(fp, angle);
        ExpectWellFormed(fp, r);
        for (const Poly3 &f : Tagged(r, "roof.top")) EXPECT_NEAR(PitchDeg(fp, f), angle, 1e-9);
        EXPECT_NEAR(ProjectedArea(fp, Tagged(r, "roof.top")), PolygonArea(fp), 1e-9);
    }
}

TEST(RoofPyramid, LShapeIsStarShapedAboutItsCentroid) {
    // This L's centroid (4.29, 3.79) sees every edge from inside: a valid pyramid. (The
    // thinner LShape()'s centroid (4, 3.5) lies on the line of its inner edge x = 4.)
    Poly3 fp = Lot({{0, 0}, {10, 0}, {10, 5}, {5, 5}, {5, 9}, {0, 9}});
    EXPECT_FALSE(RoofPyramid(Lot(LShape()), 25).Ok());
    RoofResult r = RoofPyramid(fp, 25);
    ExpectWellFormed(fp, r);
    std::vector<Poly3> top = Tagged(r, "roof.top");
    ASSERT_EQ(top.size(), 6u);
    double steepest = 0;
    for (const Poly3 &f : top) steepest = std::max(steepest, PitchDeg(fp, f));
    EXPECT_NEAR(steepest, 25, 1e-9);
    EXPECT_NEAR(ProjectedArea(fp, top), 70, 1e-9);
    // The U's centroid lies in its courtyard: an error, not folded faces.
    RoofResult u = RoofPyramid(Lot(UShape()), 25);
    EXPECT_FALSE(u.Ok());
    EXPECT_NE(u.error.find("centroid"), std::string::npos) << u.error;
}

// --- Paper 000: atrium and peristyle roofs ---------------------------------------------

TEST(Roofs, PaperAtriumAndPeristyleAt25Degrees) {
    // One-face roofs over the sides of an atrium and two-face roofs over peristyle
    // porticoes, all at 25° (paper 000, §5.3).
    const Poly3 atriumSide = Lot(Rect(12, 3));
    // The eave is the edge on the atrium's opening (edge 0); the roof rises to the outer wall.
    RoofResult shed = RoofShed(atriumSide, 25, 0);
    ExpectWellFormed(atriumSide, shed);
    EXPECT_NEAR(PitchDeg(atriumSide, Tagged(shed, "roof.top")[0]), 25, 1e-9);
    const Poly3 portico = Lot(Rect(15, 4), 4.5);
    RoofResult gable = RoofGable(portico, 25);
    ExpectWellFormed(portico, gable);
    for (const Poly3 &f : Tagged(gable, "roof.top")) EXPECT_NEAR(PitchDeg(portico, f), 25, 1e-9);
    EXPECT_NEAR(Height(portico, Tagged(gable, "roof.top")[0][2]), 2 * std::tan(glm::radians(25.0)),
                1e-9);
}

// --- Errors ----------------------------------------------------------------------------

TEST(Roofs, BadInputGivesErrorsNotCrashes) {
    using Fn = std::function<RoofResult(const Poly3 &, double)>;
    const std::pair<const char *, Fn> roofs[] = {
        {"roofHip", [](const Poly3 &p, double a) { return RoofHip(p, a); }},
        {"roofGable", [](const Poly3 &p, double a) { return RoofGable(p, a); }},
        {"roofShed", [](const Poly3 &p, double a) { return RoofShed(p, a); }},
        {"roofPyramid", [](const Poly3 &p, double a) { return RoofPyramid(p, a); }},
    };
    const double nan = std::numeric_limits<double>::quiet_NaN();
    const double inf = std::numeric_limits<double>::infinity();
    const Poly3 good = Lot(Rect(10, 6));
    const Poly3 bad[] = {
        {},
        {{0, 0, 0}, {1, 0, 0}},
        Lot({{0, 0}, {1, 0}, {2, 0}, {3, 0}}),           // collinear
        Lot({{0, 0}, {4, 0}, {0, 4}, {4, 4}}),           // bow tie
        Lot({{0, 0}, {4, 0}, {4, 4}, {2, 0}, {0, 4}}),   // touches itself
        {{0, 0, 0}, {4, 0, 0}, {4, 1, -4}, {0, 0, -4}},  // not planar
        {{0, 0, 0}, {4, nan, 0}, {4, 0, -4}},            // NaN
        {{0, 0, 0}, {inf, 0, 0}, {4, 0, -4}},            // infinite
        Lot({{0, 0}, {0, 0}, {0, 0}}),                   // one point
    };
    for (const auto &[name, roof] : roofs) {
        SCOPED_TRACE(name);
        for (double angle : {0.0, 90.0, -10.0, 120.0, nan, inf}) {
            RoofResult r = roof(good, angle);
            EXPECT_FALSE(r.Ok());
            EXPECT_TRUE(r.faces.empty());
            EXPECT_EQ(r.error.rfind(name, 0), 0u) << r.error;
            EXPECT_NE(r.error.find("angle"), std::string::npos) << r.error;
        }
        for (size_t i = 0; i < std::size(bad); ++i) {
            RoofResult r = roof(bad[i], 25);
            EXPECT_FALSE(r.Ok()) << "bad footprint " << i;
            EXPECT_TRUE(r.faces.empty());
            EXPECT_FALSE(r.error.empty());
        }
        EXPECT_TRUE(roof(good, 25).Ok());
        EXPECT_TRUE(roof(good, 89.9).Ok());
        EXPECT_TRUE(roof(good, 0.1).Ok());
    }
    EXPECT_FALSE(RoofHip(good, 25, -1).Ok());
    EXPECT_FALSE(RoofHip(good, 25, nan).Ok());
    EXPECT_FALSE(RoofGable(good, 25, -0.5).Ok());
    EXPECT_FALSE(RoofGable(good, 25, 0.5, inf).Ok());
    // Clockwise seen from above: a valid footprint whose normal points down, so the roof
    // hangs below it (the footprint's normal is the roof's up).
    Poly3 cw(good.rbegin(), good.rend());
    RoofResult down = RoofHip(cw, 45);
    ASSERT_TRUE(down.Ok()) << down.error;
    for (const Poly3 &f : Tagged(down, "roof.top"))
        for (const dvec3 &p : f) EXPECT_LE(p.y, 1e-12);
}

// Random vertex soups (mostly self-intersecting) and near-degenerate stars: every roof
// either succeeds with well-formed faces or returns an error; nothing crashes.
TEST(Roofs, FuzzedFootprintsNeverCrash) {
    std::mt19937_64 rng(99);
    std::uniform_real_distribution<double> coord(-10, 10), unit(0, 1);
    std::uniform_int_distribution<int> count(3, 12);
    int ok = 0, failed = 0;
    for (int trial = 0; trial < 400; ++trial) {
        int n = count(rng);
        Poly2 plan;
        if (trial % 2 == 0) {
            for (int k = 0; k < n; ++k) plan.push_back({coord(rng), coord(rng)});
        } else {
            // A star with some radii nearly zero and some vertices nearly repeated.
            for (int k = 0; k < n; ++k) {
                double a = 2 * std::numbers::pi * k / n;
                double r = unit(rng) < 0.3 ? 1e-9 : 1 + 9 * unit(rng);
                plan.push_back({r * std::cos(a), r * std::sin(a)});
                if (unit(rng) < 0.2) plan.push_back(plan.back() + dvec2(1e-12, 0));
            }
        }
        Poly3 fp = Lot(plan);
        const std::pair<const char *, RoofResult> roofs[] = {{"hip", RoofHip(fp, 25)},
                                                             {"hip overhang", RoofHip(fp, 25, 0.3)},
                                                             {"gable", RoofGable(fp, 25)},
                                                             {"shed", RoofShed(fp, 25, trial % n)},
                                                             {"pyramid", RoofPyramid(fp, 25)}};
        for (const auto &[name, r] : roofs) {
            SCOPED_TRACE(std::string(name) + ", trial " + std::to_string(trial));
            if (r.Ok()) {
                ++ok;
                // Slivers and near-coincident vertices: CGAL's inexact nodes and the 1e-10
                // vertex tolerance leave faces planar to ~1e-8 of the extent.
                ExpectWellFormed(fp, r, -1.0, 1e-8);
            } else {
                ++failed;
                EXPECT_TRUE(r.faces.empty());
                EXPECT_FALSE(r.error.empty());
            }
        }
    }
    EXPECT_GT(ok, 0);
    EXPECT_GT(failed, 0);
}

TEST(StraightSkeleton, RejectsBadPolygonsItself) {
    EXPECT_FALSE(InteriorStraightSkeleton({{0, 0}, {1, 0}}).error.empty());
    EXPECT_FALSE(InteriorStraightSkeleton({{0, 0}, {0, 1}, {1, 1}, {1, 0}}).error.empty());  // CW
    EXPECT_FALSE(InteriorStraightSkeleton({{0, 0}, {2, 2}, {2, 0}, {0, 2}}).error.empty());
    StraightSkeleton s = InteriorStraightSkeleton({{0, 0}, {4, 0}, {4, 2}, {0, 2}});
    ASSERT_TRUE(s.error.empty()) << s.error;
    ASSERT_EQ(s.faces.size(), 4u);
    for (int e = 0; e < 4; ++e) {
        EXPECT_EQ(s.faces[e].edge, e);
        EXPECT_EQ(s.faces[e].contour[0], e);
        EXPECT_EQ(s.faces[e].contour[1], (e + 1) % 4);
    }
}

// CGAL's skeleton time per footprint (a figure, not an assertion; benchmarks live in bench/).
// Run with --gtest_also_run_disabled_tests --gtest_filter='*SkeletonTiming*'.
TEST(StraightSkeleton, DISABLED_SkeletonTiming) {
    struct Case {
        const char *name;
        Poly2 plan;
    };
    const Poly2 u20 = {// a 20-vertex U with a stepped courtyard and a bay
                       {0, 0},  {20, 0}, {20, 12}, {17, 12}, {17, 8}, {15, 8}, {15, 6},
                       {13, 6}, {13, 4}, {7, 4},   {7, 6},   {5, 6},  {5, 8},  {3, 8},
                       {3, 12}, {0, 12}, {0, 9},   {-1, 9},  {-1, 3}, {0, 3}};
    // Regular polygons collapse in one simultaneous event at their centre, which sends
    // CGAL's filtered predicates to exact arithmetic; the jittered 64-gon shows the cost of
    // the vertex count alone.
    Poly2 jittered = Regular(64, 10);
    std::mt19937_64 rng(7);
    std::uniform_real_distribution<double> wobble(-0.05, 0.05);
    for (dvec2 &p : jittered) p += dvec2(wobble(rng), wobble(rng));
    const Case cases[] = {
        {"rectangle (4)", Rect(10, 6)}, {"L (6)", LShape()},         {"U (8)", UShape()},
        {"U stepped (20)", u20},        {"square (4)", Rect(8, 8)},  {"hexagon (6)", Regular(6, 5)},
        {"octagon (8)", Regular(8, 5)}, {"64-gon", Regular(64, 10)}, {"64-gon jittered", jittered}};
    for (const Case &c : cases) {
        ASSERT_TRUE(InteriorStraightSkeleton(c.plan).error.empty()) << c.name;
        const int reps = 200;
        auto t0 = std::chrono::steady_clock::now();
        for (int i = 0; i < reps; ++i) {
            StraightSkeleton s = InteriorStraightSkeleton(c.plan);
            ASSERT_EQ(s.faces.size(), c.plan.size());
        }
        auto t1 = std::chrono::steady_clock::now();
        double us = std::chrono::duration<double, std::micro>(t1 - t0).count() / reps;
        std::printf("skeleton %-16s %8.1f us\n", c.name, us);
        t0 = std::chrono::steady_clock::now();
        for (int i = 0; i < reps; ++i) ASSERT_TRUE(RoofHip(Lot(c.plan), 25).Ok());
        t1 = std::chrono::steady_clock::now();
        us = std::chrono::duration<double, std::micro>(t1 - t0).count() / reps;
        std::printf("roofHip  %-16s %8.1f us\n", c.name, us);
    }
}

}  // namespace
}  // namespace coniectura::geom
