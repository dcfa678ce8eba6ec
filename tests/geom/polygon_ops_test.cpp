#include "core/geom/polygon_ops.h"

#include <gtest/gtest.h>

#include <cmath>

#include "core/geom/polygon.h"

namespace coniectura::geom {
namespace {

using glm::dvec2;

double TotalArea(const std::vector<Loop2> &loops) {
    double a = 0;
    for (const Loop2 &l : loops) a += SignedArea2D(l);
    return a;
}

Loop2 Rect(double x0, double y0, double x1, double y1) {
    return {{x0, y0}, {x1, y0}, {x1, y1}, {x0, y1}};
}

// An L: 10 x 10 with the 5 x 5 top-right quarter missing (one reflex vertex).
Loop2 LShape() {
    return {{0, 0}, {10, 0}, {10, 5}, {5, 5}, {5, 10}, {0, 10}};
}

Loop2 Reversed(Loop2 l) {
    std::reverse(l.begin(), l.end());
    return l;
}

TEST(OffsetPolygon, RegionsPastTheSkeletonVertexCapAreErrors) {
    Loop2 circle;
    for (int i = 0; i < 1001; ++i) {
        double a = 2 * 3.14159265358979323846 * i / 1001;
        circle.emplace_back(10 * std::cos(a), 10 * std::sin(a));
    }
    const std::string error =
        "the polygon has 1001 vertices, more than the 1000 a straight skeleton takes (its cost "
        "grows with their square)";
    EXPECT_EQ(OffsetPolygon({circle, {}}, -1).error, error);
    EXPECT_EQ(OffsetPolygon({circle, {}}, 1).error, error);
    EXPECT_EQ(OffsetPolygon({circle, {}}, 0).error, "");  // no skeleton
    EXPECT_EQ(SetbackPolygon({circle, {}}, std::vector<double>(1001, 1.0)).error, error);
}

TEST(OffsetPolygon, ShrinksARectangleIntoInsideAndOneBorderStripPerEdge) {
    OffsetResult r = OffsetPolygon({Rect(0, 0, 10, 6), {}}, -1);
    ASSERT_EQ(r.error, "");
    ASSERT_EQ(r.inside.size(), 1u);
    EXPECT_EQ(r.inside[0].size(), 4u);
    EXPECT_NEAR(TotalArea(r.inside), 8 * 4, 1e-9);
    ASSERT_EQ(r.border.size(), 4u);
    for (const Loop2 &b : r.border) {
        EXPECT_EQ(b.size(), 4u);
        EXPECT_GT(SignedArea2D(b), 0);  // counter-clockwise
    }
    EXPECT_NEAR(TotalArea(r.border), 60 - 32, 1e-9);
}

TEST(OffsetPolygon, ConcaveMitresItsReflexCorner) {
    OffsetResult r = OffsetPolygon({LShape(), {}}, -1);
    ASSERT_EQ(r.error, "");
    ASSERT_EQ(r.inside.size(), 1u);
    EXPECT_EQ(r.inside[0].size(), 6u);
    // The inner L: 8 x 8 minus its 5 x 5 quarter (the reflex corner moves to (4, 4)).
    EXPECT_NEAR(TotalArea(r.inside), 64 - 25, 1e-9);
    EXPECT_EQ(r.border.size(), 6u);
    EXPECT_NEAR(TotalArea(r.border), 75 - 39, 1e-9);
}

TEST(OffsetPolygon, HoledRegionComesAsHoleFreePieces) {
    PolygonWithHoles2 p{Rect(0, 0, 10, 10), {Reversed(Rect(4, 4, 6, 6))}};
    OffsetResult r = OffsetPolygon(p, -1);
    ASSERT_EQ(r.error, "");
    // Inside: 8 x 8 minus the hole grown to 4 x 4, cut through the hole into two pieces.
    EXPECT_EQ(r.inside.size(), 2u);
    EXPECT_NEAR(TotalArea(r.inside), 64 - 16, 1e-9);
    for (const Loop2 &l : r.inside) EXPECT_EQ(CheckSimplePolygon2D(l), PolygonStatus::Ok);
    EXPECT_EQ(r.border.size(), 8u);  // four outer edges, four hole edges
    EXPECT_NEAR(TotalArea(r.border), 96 - 48, 1e-9);
}

TEST(OffsetPolygon, DistanceBeyondTheInradiusLeavesAllBorder) {
    OffsetResult r = OffsetPolygon({Rect(0, 0, 10, 4), {}}, -3);
    ASSERT_EQ(r.error, "");
    EXPECT_TRUE(r.inside.empty());
    EXPECT_EQ(r.border.size(), 4u);
    EXPECT_NEAR(TotalArea(r.border), 40, 1e-9);
}

TEST(OffsetPolygon, GrowsWithAClockwiseBorder) {
    OffsetResult r = OffsetPolygon({Rect(0, 0, 10, 6), {}}, 1);
    ASSERT_EQ(r.error, "");
    ASSERT_EQ(r.inside.size(), 1u);
    EXPECT_NEAR(TotalArea(r.inside), 12 * 8, 1e-9);
    // inside + border = the original, border wound clockwise.
    EXPECT_NEAR(TotalArea(r.inside) + TotalArea(r.border), 60, 1e-9);
    for (const Loop2 &b : r.border) EXPECT_LT(SignedArea2D(b), 0);
}

TEST(OffsetPolygon, GrowingShrinksHoles) {
    PolygonWithHoles2 p{Rect(0, 0, 10, 10), {Reversed(Rect(3, 3, 7, 7))}};
    OffsetResult r = OffsetPolygon(p, 1);
    ASSERT_EQ(r.error, "");
    EXPECT_NEAR(TotalArea(r.inside), 144 - 4, 1e-9);
}

TEST(OffsetPolygon, DegenerateInputIsAnError) {
    EXPECT_NE(OffsetPolygon({{{0, 0}, {1, 0}, {2, 0}}, {}}, -1).error, "");
    EXPECT_NE(OffsetPolygon({Rect(0, 0, 1, 1), {}}, NAN).error, "");
    OffsetResult zero = OffsetPolygon({Rect(0, 0, 2, 3), {}}, 0);
    EXPECT_NEAR(TotalArea(zero.inside), 6, 1e-12);
    EXPECT_TRUE(zero.border.empty());
}

TEST(SetbackPolygon, FrontEdgeOnlyGivesAFullWidthStrip) {
    std::vector<double> d = {2, 0, 0, 0};
    SetbackResult r = SetbackPolygon({Rect(0, 0, 10, 6), {}}, d);
    ASSERT_EQ(r.error, "");
    ASSERT_EQ(r.strips[0].size(), 1u);
    EXPECT_NEAR(SignedArea2D(r.strips[0][0]), 20, 1e-9);
    EXPECT_TRUE(r.strips[1].empty());
    EXPECT_NEAR(TotalArea(r.remainder), 40, 1e-9);
}

TEST(SetbackPolygon, TwoEdgesMeetOnTheBisector) {
    std::vector<double> d = {2, 0, 0, 2};  // bottom and left of the rectangle
    SetbackResult r = SetbackPolygon({Rect(0, 0, 10, 6), {}}, d);
    ASSERT_EQ(r.error, "");
    // Bottom: 10 x 2 less the corner triangle (2); left: 6 x 2 less its corner triangle.
    EXPECT_NEAR(TotalArea(r.strips[0]), 20 - 2, 1e-9);
    EXPECT_NEAR(TotalArea(r.strips[3]), 12 - 2, 1e-9);
    EXPECT_NEAR(TotalArea(r.remainder), 8 * 4, 1e-9);
}

TEST(SetbackPolygon, ConcaveWithHoleAndLargeDistance) {
    PolygonWithHoles2 p{LShape(), {Reversed(Rect(1, 1, 2, 2))}};
    std::vector<double> d(EdgeCount(p), 0.0);
    d[0] = 1;  // the bottom edge
    SetbackResult r = SetbackPolygon(p, d);
    ASSERT_EQ(r.error, "");
    EXPECT_NEAR(TotalArea(r.strips[0]), 10, 1e-9);
    EXPECT_NEAR(TotalArea(r.remainder), 75 - 1 - 10, 1e-9);
    // Everything set back by more than the shape: all strips, no remainder.
    std::vector<double> all(4, 50.0);
    SetbackResult big = SetbackPolygon({Rect(0, 0, 10, 6), {}}, all);
    ASSERT_EQ(big.error, "");
    EXPECT_TRUE(big.remainder.empty());
    double sum = 0;
    for (const auto &s : big.strips) sum += TotalArea(s);
    EXPECT_NEAR(sum, 60, 1e-9);
}

TEST(CleanLoop, DropsDuplicatesAndStraightVertices) {
    std::vector<size_t> kept;
    Loop2 l = CleanLoop({{0, 0}, {5, 0}, {10, 0}, {10, 0}, {10, 6}, {0, 6}, {0, 0}}, &kept);
    EXPECT_EQ(l.size(), 4u);
    EXPECT_EQ(kept, (std::vector<size_t>{0, 2, 4, 5}));
}

TEST(HoleFreePieces, CutsThroughEveryHole) {
    PolygonWithHoles2 p{Rect(0, 0, 20, 10),
                        {Reversed(Rect(2, 2, 4, 4)), Reversed(Rect(12, 5, 15, 8))}};
    std::vector<Loop2> pieces = HoleFreePieces(p);
    EXPECT_NEAR(TotalArea(pieces), 200 - 4 - 9, 1e-9);
    for (const Loop2 &l : pieces) EXPECT_EQ(CheckSimplePolygon2D(l), PolygonStatus::Ok);
}

}  // namespace
}  // namespace coniectura::geom

namespace coniectura::geom {
namespace {

TEST(InnerRectangle, RectilinearRegionsAreExact) {
    InnerRectangleResult r = InnerRectangle({Rect(0, 0, 10, 6), {}}, false);
    ASSERT_EQ(r.error, "");
    EXPECT_NEAR(SignedArea2D(r.rectangle), 60, 1e-9);
    EXPECT_TRUE(r.remainder.empty());
    // An L of 10 x 10 less its 5 x 5 quarter: a 10 x 5 rectangle, a 5 x 5 remainder.
    InnerRectangleResult l = InnerRectangle({LShape(), {}}, false);
    EXPECT_NEAR(SignedArea2D(l.rectangle), 50, 1e-9);
    EXPECT_NEAR(TotalArea(l.remainder), 25, 1e-9);
    // An edge strictly inside a strip blocks it: the best of this L is its 10 x 2 band.
    InnerRectangleResult band =
        InnerRectangle({{{0, 0}, {3, 0}, {3, 4}, {10, 4}, {10, 6}, {0, 6}}, {}}, false);
    EXPECT_NEAR(SignedArea2D(band.rectangle), 20, 1e-9);
    EXPECT_NEAR(TotalArea(band.remainder), 12, 1e-9);
    // A hole in the middle of a 10 x 10 square: the widest band beside it.
    PolygonWithHoles2 holed{Rect(0, 0, 10, 10), {Reversed(Rect(4, 3, 6, 5))}};
    InnerRectangleResult h = InnerRectangle(holed, false);
    EXPECT_NEAR(SignedArea2D(h.rectangle), 50, 1e-9);
    EXPECT_NEAR(TotalArea(h.remainder), 100 - 4 - 50, 1e-9);
}

TEST(InnerRectangle, EdgeAlignedFollowsATurnedFace) {
    // A 6 x 2 rectangle turned by 30 degrees: edge alignment finds all of it.
    const double c = std::cos(M_PI / 6), s = std::sin(M_PI / 6);
    Loop2 turned;
    for (const dvec2 &v : Rect(0, 0, 6, 2))
        turned.emplace_back(c * v.x - s * v.y, s * v.x + c * v.y);
    InnerRectangleResult e = InnerRectangle({turned, {}}, true);
    ASSERT_EQ(e.error, "");
    EXPECT_NEAR(SignedArea2D(e.rectangle), 12, 1e-9);
    // Axis-aligned, the rectangle is smaller.
    EXPECT_LT(SignedArea2D(InnerRectangle({turned, {}}, false).rectangle), 12 - 1);
}

TEST(InnerRectangle, TriangleIsWithinTheGrid) {
    // A right triangle of legs 10 and 10: the best inner rectangle is 5 x 5.
    InnerRectangleResult r = InnerRectangle({{{0, 0}, {10, 0}, {0, 10}}, {}}, false);
    EXPECT_NEAR(SignedArea2D(r.rectangle), 25, 0.5);
    EXPECT_NEAR(SignedArea2D(r.rectangle) + TotalArea(r.remainder), 50, 1e-9);
}

}  // namespace
}  // namespace coniectura::geom
