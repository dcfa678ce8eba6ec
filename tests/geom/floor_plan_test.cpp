#include "core/geom/floor_plan.h"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <string>
#include <vector>

#include "core/geom/polygon.h"

namespace coniectura::geom {
namespace {

using glm::dvec2;
using glm::dvec3;
using Poly3 = std::vector<dvec3>;

constexpr double kTol = 1e-9;
constexpr int kOut = -1;

PlanRoom Room(double u0, double v0, double u1, double v1, double height = 3.0) {
    PlanRoom r;
    r.min = {u0, v0};
    r.max = {u1, v1};
    r.height = height;
    return r;
}

PlanConnection Connect(int a, int b, double width = 0.9, double height = 2.1) {
    PlanConnection c;
    c.a = a;
    c.b = b;
    c.width = width;
    c.height = height;
    return c;
}

PlanWindow Window(int room, int side, double width = 1.0, double height = 1.0, double sill = 1.0) {
    PlanWindow w;
    w.room = room;
    w.side = side;
    w.width = width;
    w.height = height;
    w.sill = sill;
    return w;
}

FloorPlan Plan(std::vector<PlanRoom> rooms) {
    FloorPlan p;
    p.rooms = std::move(rooms);
    return p;
}

struct Expected {
    dvec2 a, b;
    int left, right;
};

void ExpectWalls(const FloorPlan &plan, const std::vector<Expected> &want) {
    ASSERT_EQ(plan.walls.size(), want.size());
    for (size_t i = 0; i < want.size(); ++i) {
        SCOPED_TRACE(testing::Message() << "wall " << i);
        const WallSegment &w = plan.walls[i];
        EXPECT_EQ(w.a, want[i].a);
        EXPECT_EQ(w.b, want[i].b);
        EXPECT_EQ(w.left, want[i].left);
        EXPECT_EQ(w.right, want[i].right);
        EXPECT_EQ(w.thickness, plan.wallThickness);
    }
}

// The index of the wall from a to b, or -1.
int WallIndex(const FloorPlan &plan, dvec2 a, dvec2 b) {
    for (size_t i = 0; i < plan.walls.size(); ++i)
        if (plan.walls[i].a == a && plan.walls[i].b == b) return static_cast<int>(i);
    return -1;
}

// Two rooms side by side: A (0..4) and B (4..7), both 3 deep; B is taller.
FloorPlan SideBySide() {
    return Plan({Room(0, 0, 4, 3, 3.0), Room(4, 0, 7, 3, 3.5)});
}

// --- Unique wall segments -----------------------------------------------------------------

TEST(FloorPlan, OpeningKindNames) {
    EXPECT_STREQ(OpeningKindName(OpeningKind::Door), "door");
    EXPECT_STREQ(OpeningKindName(OpeningKind::Passage), "passage");
    EXPECT_STREQ(OpeningKindName(OpeningKind::Curtain), "curtain");
    EXPECT_STREQ(OpeningKindName(OpeningKind::Wide), "wide");
    EXPECT_STREQ(RoomKindName(RoomKind::Any), "room");
    EXPECT_STREQ(RoomKindName(RoomKind::Reception), "reception");
    EXPECT_STREQ(RoomKindName(RoomKind::Shop), "shop");
}

TEST(FloorPlan, TwoRoomsSideBySideShareOneWall) {
    FloorPlan plan = SideBySide();
    BuildWalls(plan);
    ExpectWalls(plan, {{{0, 0}, {0, 3}, kOut, 0},
                       {{0, 0}, {4, 0}, 0, kOut},
                       {{0, 3}, {4, 3}, kOut, 0},
                       {{4, 0}, {4, 3}, 0, 1},
                       {{4, 0}, {7, 0}, 1, kOut},
                       {{4, 3}, {7, 3}, kOut, 1},
                       {{7, 0}, {7, 3}, 1, kOut}});
    EXPECT_EQ(plan.walls[3].height, 3.5);  // the taller of the two rooms
    EXPECT_EQ(plan.walls[0].height, 3.0);
    EXPECT_EQ(plan.walls[6].height, 3.5);
}

TEST(FloorPlan, LongEdgeSplitAtTwoRoomsCorners) {
    // A long room with B and C above it: A's top edge is split at 4 (B's and C's corner) and
    // at 7 (C's corner).
    FloorPlan plan = Plan({Room(0, 0, 10, 3), Room(0, 3, 4, 6), Room(4, 3, 7, 6)});
    BuildWalls(plan);
    ExpectWalls(plan, {{{0, 0}, {0, 3}, kOut, 0},
                       {{0, 0}, {10, 0}, 0, kOut},
                       {{0, 3}, {0, 6}, kOut, 1},
                       {{0, 3}, {4, 3}, 1, 0},
                       {{0, 6}, {4, 6}, kOut, 1},
                       {{4, 3}, {4, 6}, 1, 2},
                       {{4, 3}, {7, 3}, 2, 0},
                       {{4, 6}, {7, 6}, kOut, 2},
                       {{7, 3}, {7, 6}, 2, kOut},
                       {{7, 3}, {10, 3}, kOut, 0},
                       {{10, 0}, {10, 3}, 0, kOut}});
}

TEST(FloorPlan, TArrangementSplitsBothLongEdges) {
    // B sits on the middle of A's top edge and C in the middle of its bottom edge: each long
    // edge of A becomes three segments.
    FloorPlan plan = Plan({Room(0, 0, 9, 3), Room(3, 3, 6, 6), Room(2, -2, 5, 0)});
    BuildWalls(plan);
    EXPECT_EQ(plan.walls.size(), 2u + 2 * 3 + 3 + 3);  // A: ends and two split edges; B, C
    EXPECT_GE(WallIndex(plan, {0, 0}, {2, 0}), 0);
    int shared = WallIndex(plan, {2, 0}, {5, 0});
    ASSERT_GE(shared, 0);
    EXPECT_EQ(plan.walls[shared].left, 0);
    EXPECT_EQ(plan.walls[shared].right, 2);
    EXPECT_GE(WallIndex(plan, {5, 0}, {9, 0}), 0);
    EXPECT_GE(WallIndex(plan, {0, 3}, {3, 3}), 0);
    EXPECT_GE(WallIndex(plan, {3, 3}, {6, 3}), 0);
    EXPECT_GE(WallIndex(plan, {6, 3}, {9, 3}), 0);
}

TEST(FloorPlan, CoordinatesWithinEpsilonAreOne) {
    // B starts 0.5 nm right of A's end: still one shared wall, on A's coordinate (the
    // smaller of the cluster).
    FloorPlan plan = Plan({Room(0, 0, 4, 3), Room(4 + 5e-10, 0, 7, 3)});
    BuildWalls(plan);
    ASSERT_EQ(plan.walls.size(), 7u);
    int shared = WallIndex(plan, {4, 0}, {4, 3});
    ASSERT_GE(shared, 0);
    EXPECT_EQ(plan.walls[shared].left, 0);
    EXPECT_EQ(plan.walls[shared].right, 1);
}

TEST(FloorPlan, RoomsWithoutAreaGetNoWalls) {
    FloorPlan plan = Plan({Room(0, 0, 4, 3), Room(4, 0, 4, 3), Room(5, 5, NAN, 6)});
    BuildWalls(plan);
    EXPECT_EQ(plan.walls.size(), 4u);
}

// --- Connections --------------------------------------------------------------------------

TEST(FloorPlan, ConnectionDoorIsCentredOnTheSharedWall) {
    FloorPlan plan = SideBySide();
    plan.connections = {Connect(0, 1, 1.0, 2.1), Connect(1, 0, 0.9, 2.1)};
    plan.connections[1].kind = OpeningKind::Passage;
    plan.walls = {WallSegment{}};  // replaced
    BuildWalls(plan);
    int shared = WallIndex(plan, {4, 0}, {4, 3});
    ASSERT_GE(shared, 0);
    // The wall (3 m) takes only one of them: the second cannot keep 0.1 m from the first.
    EXPECT_TRUE(plan.connections[0].met);
    EXPECT_EQ(plan.connections[0].wall, shared);
    EXPECT_FALSE(plan.connections[1].met);
    EXPECT_EQ(plan.connections[1].wall, -1);
    ASSERT_EQ(plan.walls[shared].openings.size(), 1u);
    const WallOpening &o = plan.walls[shared].openings[0];
    EXPECT_EQ(o.from, 1.0);
    EXPECT_EQ(o.to, 2.0);
    EXPECT_EQ(o.bottom, 0.0);
    EXPECT_EQ(o.top, 2.1);
    EXPECT_EQ(o.connection, 0);
    EXPECT_EQ(o.window, -1);
    EXPECT_FALSE(o.exterior);
    EXPECT_EQ(o.kind, OpeningKind::Door);
}

TEST(FloorPlan, DoorWithOddWidthIsCentred) {
    FloorPlan plan = SideBySide();
    plan.connections = {Connect(1, 0, 0.9, 2.1)};
    plan.connections[0].kind = OpeningKind::Curtain;
    BuildWalls(plan);
    ASSERT_TRUE(plan.connections[0].met);
    const WallOpening &o = plan.walls[plan.connections[0].wall].openings.at(0);
    EXPECT_NEAR((o.from + o.to) / 2, 1.5, 1e-12);
    EXPECT_NEAR(o.to - o.from, 0.9, 1e-12);
    EXPECT_EQ(o.kind, OpeningKind::Curtain);
}

TEST(FloorPlan, DoorTopKeepsWallAbove) {
    FloorPlan plan = Plan({Room(0, 0, 4, 3, 2.0), Room(4, 0, 7, 3, 2.0)});
    plan.connections = {Connect(0, 1, 0.9, 2.1)};
    BuildWalls(plan);
    ASSERT_TRUE(plan.connections[0].met);
    EXPECT_DOUBLE_EQ(plan.walls[plan.connections[0].wall].openings.at(0).top, 1.9);
}

TEST(FloorPlan, ConnectionUnmetWhenSharedWallTooShort) {
    // The rooms share 1.5 m of wall. The walls meeting its ends take half their 0.45 m
    // each, and 0.1 m of wall stays beside the opening: a 0.9 m door needs 1.55 m, a
    // 0.8 m one fits, in the middle.
    FloorPlan plan = Plan({Room(0, 0, 4, 3), Room(4, 1.5, 7, 5)});
    plan.connections = {Connect(0, 1, 0.9), Connect(0, 1, 0.8)};
    BuildWalls(plan);
    EXPECT_FALSE(plan.connections[0].met);
    EXPECT_EQ(plan.connections[0].wall, -1);
    ASSERT_TRUE(plan.connections[1].met);
    const WallSegment &w = plan.walls[plan.connections[1].wall];
    EXPECT_EQ(w.a, dvec2(4, 1.5));
    EXPECT_EQ(w.b, dvec2(4, 3));
    ASSERT_EQ(w.openings.size(), 1u);
    EXPECT_NEAR(w.openings[0].from, 0.35, 1e-12);
    EXPECT_NEAR(w.openings[0].to, 1.15, 1e-12);
}

TEST(FloorPlan, ConnectionBetweenRoomsThatDoNotTouchIsUnmet) {
    FloorPlan plan = Plan({Room(0, 0, 4, 3), Room(5, 0, 7, 3)});
    plan.connections = {Connect(0, 1), Connect(0, 0), Connect(0, 7), Connect(-3, 1)};
    BuildWalls(plan);
    for (const PlanConnection &c : plan.connections) EXPECT_FALSE(c.met);
}

TEST(FloorPlan, OpeningsShiftToTheNearestFreePlace) {
    // A 5 m shared wall and three 1 m doors: the first in the middle, the second moves to
    // keep 0.1 m from it (both sides are as near: towards a wins), the third to the other side.
    FloorPlan plan = Plan({Room(0, 0, 4, 5), Room(4, 0, 8, 5)});
    plan.connections = {Connect(0, 1, 1.0), Connect(0, 1, 1.0), Connect(1, 0, 1.0),
                        Connect(0, 1, 1.0)};
    BuildWalls(plan);
    int shared = WallIndex(plan, {4, 0}, {4, 5});
    ASSERT_GE(shared, 0);
    const std::vector<WallOpening> &os = plan.walls[shared].openings;
    ASSERT_EQ(os.size(), 3u);
    EXPECT_FALSE(plan.connections[3].met);  // no place left with 0.1 m to spare
    EXPECT_NEAR(os[0].from, 0.9, 1e-12);
    EXPECT_EQ(os[0].connection, 1);
    EXPECT_NEAR(os[1].from, 2.0, 1e-12);
    EXPECT_EQ(os[1].connection, 0);
    EXPECT_NEAR(os[2].from, 3.1, 1e-12);
    EXPECT_EQ(os[2].connection, 2);
    for (size_t i = 1; i < os.size(); ++i) EXPECT_GE(os[i].from - os[i - 1].to, 0.1 - kTol);
}

TEST(FloorPlan, StreetDoorGoesOnTheFront) {
    // A narrow, deep room: its front (3 m, the v = max side) is shorter than its sides (8 m)
    // but long enough; its back (v = min) is as long as the front and does not get the door.
    FloorPlan plan = Plan({Room(0, 0, 3, 8)});
    plan.connections = {Connect(0, PlanConnection::kStreet, 1.0)};
    BuildWalls(plan);
    ASSERT_TRUE(plan.connections[0].met);
    const WallSegment &w = plan.walls[plan.connections[0].wall];
    EXPECT_EQ(w.a, dvec2(0, 8));
    EXPECT_EQ(w.b, dvec2(3, 8));
    EXPECT_EQ(w.left, kOut);  // the street beyond it, the room on its right (towards −v)
    EXPECT_EQ(w.right, 0);
    ASSERT_EQ(w.openings.size(), 1u);
    EXPECT_TRUE(w.openings[0].exterior);
    EXPECT_EQ(w.openings[0].from, 1.0);
    EXPECT_EQ(w.openings[0].to, 2.0);
}

TEST(FloorPlan, StreetDoorFallsBackToLongestOutsideWall) {
    // Room 0's front (v = 10, the house's front) is 1 m, too short for the door: the longest
    // outside wall takes it (the two sides are equally long: the first in wall order). Room
    // 1, behind room 0, is not on the front at all and gets its door on its longest outside
    // wall (the back, v = 0).
    FloorPlan plan = Plan({Room(0, 2, 1, 10), Room(-6, 0, 6, 2)});
    plan.connections = {Connect(0, PlanConnection::kStreet, 1.0),
                        Connect(1, PlanConnection::kStreet, 1.0)};
    BuildWalls(plan);
    ASSERT_TRUE(plan.connections[0].met);
    EXPECT_EQ(plan.connections[0].wall, WallIndex(plan, {0, 2}, {0, 10}));
    ASSERT_TRUE(plan.connections[1].met);
    EXPECT_EQ(plan.connections[1].wall, WallIndex(plan, {-6, 0}, {6, 0}));
}

// --- Windows ------------------------------------------------------------------------------

TEST(FloorPlan, WindowGoesInTheMiddleOfItsSide) {
    FloorPlan plan = Plan({Room(0, 0, 5, 3)});
    plan.windows = {Window(0, 1, 1.0, 1.2, 1.0)};
    BuildWalls(plan);
    const PlanWindow &win = plan.windows[0];
    ASSERT_TRUE(win.placed);
    EXPECT_EQ(win.wall, WallIndex(plan, {5, 0}, {5, 3}));
    EXPECT_EQ(win.centre, dvec2(5, 1.5));
    const WallOpening &o = plan.walls[win.wall].openings.at(0);
    EXPECT_EQ(o.window, 0);
    EXPECT_EQ(o.connection, -1);
    EXPECT_EQ(o.from, 1.0);
    EXPECT_EQ(o.to, 2.0);
    EXPECT_EQ(o.bottom, 1.0);
    EXPECT_DOUBLE_EQ(o.top, 2.2);
}

TEST(FloorPlan, WindowUsesTheLongestOutsidePieceOfItsSide) {
    // B covers the left 2 m of A's back side (v = min): the window goes in the middle of
    // the rest.
    FloorPlan plan = Plan({Room(0, 0, 6, 3), Room(0, -2, 2, 0)});
    plan.windows = {Window(0, 2, 1.0, 5.0, 1.0), Window(0, 3), Window(1, 0),
                    Window(0, 0, 1, 1, 2.9)};
    BuildWalls(plan);
    const PlanWindow &back = plan.windows[0];
    ASSERT_TRUE(back.placed);
    EXPECT_EQ(back.wall, WallIndex(plan, {2, 0}, {6, 0}));
    EXPECT_EQ(back.centre, dvec2(4, 0));
    EXPECT_DOUBLE_EQ(plan.walls[back.wall].openings.at(0).top, 2.9);  // clamped to the wall
    EXPECT_TRUE(plan.windows[1].placed);                              // A's left side
    EXPECT_FALSE(plan.windows[2].placed);  // B's front (v = 0) is A's back: no outside wall
    EXPECT_EQ(plan.windows[2].wall, -1);
    EXPECT_FALSE(plan.windows[3].placed);  // A's front, v = 3: sill at the clamped top
}

TEST(FloorPlan, WindowMakesWayForADoor) {
    FloorPlan plan = Plan({Room(0, 0, 6, 3)});
    plan.connections = {Connect(0, PlanConnection::kStreet, 1.0)};
    plan.windows = {Window(0, 0, 1.0)};
    BuildWalls(plan);
    ASSERT_TRUE(plan.connections[0].met);
    ASSERT_TRUE(plan.windows[0].placed);
    const WallSegment &w = plan.walls[plan.windows[0].wall];
    ASSERT_EQ(w.openings.size(), 2u);
    EXPECT_EQ(w.openings[0].window, 0);
    EXPECT_NEAR(w.openings[0].from, 1.4, 1e-12);
    EXPECT_EQ(w.openings[1].connection, 0);
    EXPECT_NEAR(plan.windows[0].centre.x, 1.9, 1e-12);
}

// --- Traversability -----------------------------------------------------------------------

TEST(FloorPlan, RoomBehindANarrowOpeningIsUnreachable) {
    // Street → A → B through 0.9 m doors; C only through a 0.7 m opening from A.
    FloorPlan plan = Plan({Room(0, 0, 4, 3), Room(4, 0, 8, 3), Room(0, 3, 4, 6)});
    plan.connections = {Connect(0, PlanConnection::kStreet), Connect(0, 1), Connect(2, 0, 0.7)};
    BuildWalls(plan);
    for (const PlanConnection &c : plan.connections) ASSERT_TRUE(c.met);
    EXPECT_EQ(UnreachableRooms(plan), std::vector<int>{2});
    EXPECT_EQ(UnreachableRooms(plan, 0.7), std::vector<int>{});
}

TEST(FloorPlan, ClampedDoorHeightCounts) {
    // 2.0 m rooms: a 2.1 m door is cut 1.9 m high, too low for the default 2.0 m.
    FloorPlan plan = Plan({Room(0, 0, 4, 3, 2.0), Room(4, 0, 8, 3, 2.5)});
    plan.connections = {Connect(1, PlanConnection::kStreet), Connect(0, 1)};
    BuildWalls(plan);
    EXPECT_EQ(UnreachableRooms(plan), std::vector<int>{});  // the shared wall is 2.5 m high
    plan.rooms[1].height = 2.0;
    BuildWalls(plan);
    EXPECT_EQ(UnreachableRooms(plan), (std::vector<int>{0, 1}));
    EXPECT_EQ(UnreachableRooms(plan, 0.8, 1.9), std::vector<int>{});
}

TEST(FloorPlan, NoStreetReachesNothing) {
    FloorPlan plan = SideBySide();
    plan.connections = {Connect(0, 1)};
    BuildWalls(plan);
    EXPECT_EQ(UnreachableRooms(plan), (std::vector<int>{0, 1}));
    plan.connections.push_back(Connect(1, PlanConnection::kStreet, 0.7));  // too narrow
    BuildWalls(plan);
    EXPECT_EQ(UnreachableRooms(plan), (std::vector<int>{0, 1}));
    EXPECT_EQ(UnreachableRooms(FloorPlan{}), std::vector<int>{});
}

// --- Wall solids --------------------------------------------------------------------------

// A frame turned 30° about the up axis and moved, so that the tests see World() at work.
PlanFrame TurnedFrame() {
    PlanFrame f;
    double c = std::cos(std::numbers::pi / 6), s = std::sin(std::numbers::pi / 6);
    f.axes = glm::dmat3(dvec3(c, 0, -s), dvec3(0, 1, 0), dvec3(s, 0, c));
    f.origin = dvec3(10, 1, -5);
    return f;
}

// Wall coordinates (s, h, t) of a world point.
dvec3 WallLocal(const FloorPlan &plan, const WallSegment &w, const dvec3 &p) {
    dvec3 l = glm::transpose(plan.frame.axes) * (p - plan.frame.origin);  // (u, h, v)
    dvec2 d = glm::normalize(w.b - w.a), q = dvec2(l.x, l.z) - w.a;
    return {glm::dot(q, d), l.y, glm::dot(q, dvec2(-d.y, d.x))};
}

// Whether wall coordinates lie inside the wall's material.
bool InWall(const WallSegment &w, const dvec3 &l) {
    double len = glm::distance(w.a, w.b);
    if (l.x <= -w.extendA || l.x >= len + w.extendB || l.y <= 0 || l.y >= w.height ||
        std::abs(l.z) >= w.thickness / 2)
        return false;
    for (const WallOpening &o : w.openings)
        if (l.x > o.from && l.x < o.to && l.y > o.bottom && l.y < o.top) return false;
    return true;
}

// Every polygon planar, simple, convex, with area, and facing out of the wall's material:
// just behind its centroid is wall, just in front is not.
void ExpectSoundSolid(const FloorPlan &plan, int wall, const std::vector<Poly3> &faces) {
    const WallSegment &w = plan.walls[wall];
    for (size_t i = 0; i < faces.size(); ++i) {
        SCOPED_TRACE(testing::Message() << "polygon " << i);
        const Poly3 &f = faces[i];
        ASSERT_GE(f.size(), 3u);
        EXPECT_GT(PolygonArea(f), 1e-6);
        EXPECT_EQ(CheckSimplePolygon(f), PolygonStatus::Ok);
        EXPECT_TRUE(IsConvex(f));
        dvec3 n = UnitNormal(f), c(0);
        for (const dvec3 &p : f) {
            EXPECT_NEAR(glm::dot(p - f[0], n), 0.0, 1e-12);
            c += p / static_cast<double>(f.size());
        }
        EXPECT_TRUE(InWall(w, WallLocal(plan, w, c - n * 1e-3)));
        EXPECT_FALSE(InWall(w, WallLocal(plan, w, c + n * 1e-3)));
    }
}

double TotalArea(const std::vector<Poly3> &faces) {
    double sum = 0;
    for (const Poly3 &f : faces) sum += PolygonArea(f);
    return sum;
}

TEST(FloorPlan, PlainWallIsABoxWithoutBottom) {
    FloorPlan plan = SideBySide();
    plan.frame = TurnedFrame();
    BuildWalls(plan);
    int shared = WallIndex(plan, {4, 0}, {4, 3});
    std::vector<Poly3> faces = WallFaces(plan, shared);
    ASSERT_EQ(faces.size(), 5u);  // two faces, top, two ends
    // The shared wall is the stem of a T at both ends: it runs on into the
    // front and back walls by half their thickness, closing the junction.
    EXPECT_EQ(plan.walls[shared].extendA, 0.225);
    EXPECT_EQ(plan.walls[shared].extendB, 0.225);
    const double l = 3 + 0.45, h = 3.5, t = 0.45;
    EXPECT_NEAR(TotalArea(faces), 2 * l * h + l * t + 2 * h * t, kTol);
    ExpectSoundSolid(plan, shared, faces);
    // The first face is the left one: it faces room A (u < 4), towards −u in plan.
    dvec3 towardsA = plan.frame.World(3, 1.5) - plan.frame.World(4, 1.5);
    EXPECT_NEAR(glm::dot(UnitNormal(faces[0]), glm::normalize(towardsA)), 1.0, 1e-12);
    EXPECT_NEAR(glm::dot(UnitNormal(faces[1]), glm::normalize(towardsA)), -1.0, 1e-12);
    // The faces stand on the floor plane of the frame.
    double lowest = INFINITY;
    for (const dvec3 &p : faces[0]) lowest = std::min(lowest, p.y);
    EXPECT_NEAR(lowest, plan.frame.origin.y, 1e-12);
}

TEST(FloorPlan, WallFacesAreaWithDoorAndWindow) {
    FloorPlan plan = Plan({Room(0, 0, 6, 3)});
    plan.frame = TurnedFrame();
    plan.connections = {Connect(0, PlanConnection::kStreet, 1.0, 2.1)};
    plan.windows = {Window(0, 0, 1.0, 1.0, 1.0)};
    BuildWalls(plan);
    int front = plan.connections[0].wall;
    ASSERT_EQ(front, plan.windows[0].wall);
    std::vector<Poly3> faces = WallFaces(plan, front);
    // Per face: the column left of the window, below and above it, the pier between window
    // and door, above the door, the column right of it; then top, ends, 3 + 4 reveals.
    EXPECT_EQ(faces.size(), 2u * 6 + 3 + 3 + 4);
    // A corner at each end: the wall runs on by half its thickness at both.
    const double l = 6 + 0.45, h = 3, t = 0.45, door = 1.0 * 2.1, window = 1.0 * 1.0;
    double reveals = (2 * 2.1 + 1.0) * t + (2 * 1.0 + 1.0 + 1.0) * t;
    EXPECT_NEAR(TotalArea(faces), 2 * (l * h - door - window) + l * t + 2 * h * t + reveals, kTol);
    ExpectSoundSolid(plan, front, faces);
}

TEST(FloorPlan, WindowHoleBecomesHoleFreePieces) {
    FloorPlan plan = Plan({Room(0, 0, 5, 3)});
    plan.wallThickness = 0.6;
    plan.windows = {Window(0, 2, 1.5, 1.25, 0.75)};
    BuildWalls(plan);
    int back = plan.windows[0].wall;
    ASSERT_GE(back, 0);
    std::vector<Poly3> faces = WallFaces(plan, back);
    EXPECT_EQ(faces.size(), 2u * 4 + 3 + 4);  // left, below, above, right; shell; reveals
    const double l = 5 + 0.6, h = 3, t = 0.6, ww = 1.5, wh = 1.25;
    EXPECT_NEAR(TotalArea(faces), 2 * (l * h - ww * wh) + l * t + 2 * h * t + 2 * (ww + wh) * t,
                kTol);
    ExpectSoundSolid(plan, back, faces);
}

TEST(FloorPlan, ManyOpeningsKeepTheAreaBalance) {
    // A 12 m wall between two rooms with five doors of different sizes (they shift apart).
    FloorPlan plan = Plan({Room(0, 0, 12, 4, 3.2), Room(0, 4, 12, 8, 2.8)});
    plan.frame = TurnedFrame();
    for (double width : {0.9, 1.2, 0.8, 2.0, 1.1})
        plan.connections.push_back(Connect(0, 1, width, 2.0 + width / 10));
    BuildWalls(plan);
    int shared = WallIndex(plan, {0, 4}, {12, 4});
    ASSERT_GE(shared, 0);
    const WallSegment &w = plan.walls[shared];
    ASSERT_EQ(w.openings.size(), 5u);
    double holes = 0, reveals = 0;
    for (const WallOpening &o : w.openings) {
        holes += (o.to - o.from) * (o.top - o.bottom);
        reveals += (2 * (o.top - o.bottom) + (o.to - o.from)) * w.thickness;
    }
    std::vector<Poly3> faces = WallFaces(plan, shared);
    const double l = 12 + w.extendA + w.extendB, h = 3.2, t = w.thickness;
    EXPECT_EQ(w.extendA, t / 2);  // the stem of a T at both ends
    EXPECT_EQ(w.extendB, t / 2);
    EXPECT_NEAR(TotalArea(faces), 2 * (l * h - holes) + l * t + 2 * h * t + reveals, kTol);
    ExpectSoundSolid(plan, shared, faces);
}

TEST(FloorPlan, WallFacesOfNoWallAreEmpty) {
    FloorPlan plan = SideBySide();
    BuildWalls(plan);
    EXPECT_TRUE(WallFaces(plan, -1).empty());
    EXPECT_TRUE(WallFaces(plan, static_cast<int>(plan.walls.size())).empty());
}

// --- Determinism --------------------------------------------------------------------------

FloorPlan Courtyard() {
    FloorPlan plan =
        Plan({Room(0, 0, 3, 4), Room(3, 0, 7, 2), Room(7, 0, 10, 4), Room(3, 2, 7, 6, 4.0),
              Room(0, 4, 3, 8), Room(7, 4, 10, 8), Room(0, 8, 10, 11)});
    plan.frame = TurnedFrame();
    plan.connections = {Connect(1, PlanConnection::kStreet),
                        Connect(1, 3),
                        Connect(3, 0),
                        Connect(3, 2),
                        Connect(0, 4),
                        Connect(2, 5),
                        Connect(4, 6),
                        Connect(6, 5, 1.5)};
    plan.windows = {Window(0, 3), Window(2, 1), Window(6, 2, 2.0), Window(4, 3)};
    return plan;
}

void ExpectSameWalls(const FloorPlan &x, const FloorPlan &y) {
    ASSERT_EQ(x.walls.size(), y.walls.size());
    for (size_t i = 0; i < x.walls.size(); ++i) {
        const WallSegment &p = x.walls[i], &q = y.walls[i];
        EXPECT_TRUE(p.a == q.a && p.b == q.b && p.left == q.left && p.right == q.right &&
                    p.thickness == q.thickness && p.height == q.height);
        ASSERT_EQ(p.openings.size(), q.openings.size());
        for (size_t k = 0; k < p.openings.size(); ++k) {
            const WallOpening &o = p.openings[k], &r = q.openings[k];
            EXPECT_TRUE(o.from == r.from && o.to == r.to && o.bottom == r.bottom &&
                        o.top == r.top && o.connection == r.connection && o.window == r.window);
        }
        EXPECT_EQ(WallFaces(x, static_cast<int>(i)), WallFaces(y, static_cast<int>(i)));
    }
}

TEST(FloorPlan, SameInputGivesIdenticalOutput) {
    FloorPlan first = Courtyard(), second = Courtyard();
    BuildWalls(first);
    BuildWalls(second);
    ExpectSameWalls(first, second);
    BuildWalls(second);  // running again replaces everything with the same
    ExpectSameWalls(first, second);
    for (size_t i = 0; i < first.connections.size(); ++i) {
        EXPECT_EQ(first.connections[i].met, second.connections[i].met);
        EXPECT_EQ(first.connections[i].wall, second.connections[i].wall);
    }
    EXPECT_EQ(UnreachableRooms(first), UnreachableRooms(second));
}

TEST(FloorPlan, CourtyardHouseIsTraversableAndSound) {
    FloorPlan plan = Courtyard();
    BuildWalls(plan);
    for (const PlanConnection &c : plan.connections) EXPECT_TRUE(c.met);
    for (const PlanWindow &w : plan.windows) EXPECT_TRUE(w.placed);
    EXPECT_EQ(UnreachableRooms(plan), std::vector<int>{});
    // Every wall appears once: no two segments overlap on a line.
    for (size_t i = 0; i < plan.walls.size(); ++i) {
        SCOPED_TRACE(testing::Message() << "wall " << i);
        ExpectSoundSolid(plan, static_cast<int>(i), WallFaces(plan, static_cast<int>(i)));
        for (size_t k = i + 1; k < plan.walls.size(); ++k) {
            const WallSegment &p = plan.walls[i], &q = plan.walls[k];
            bool horizontal = p.a.y == p.b.y && q.a.y == q.b.y && p.a.y == q.a.y;
            bool vertical = p.a.x == p.b.x && q.a.x == q.b.x && p.a.x == q.a.x;
            EXPECT_TRUE(!horizontal || p.b.x <= q.a.x || q.b.x <= p.a.x);
            EXPECT_TRUE(!vertical || p.b.y <= q.a.y || q.b.y <= p.a.y);
        }
    }
}

}  // namespace
}  // namespace coniectura::geom

namespace coniectura::geom {
namespace {

// Walls close their corners: an end no segment continues straight on runs
// on by half the thickness; an end another segment continues does not.
TEST(FloorPlan, WallEndsCloseCornersAndRunStraightOn) {
    FloorPlan plan = SideBySide();
    BuildWalls(plan);
    const double t = plan.wallThickness;
    int frontA = WallIndex(plan, {0, 0}, {4, 0}), frontB = WallIndex(plan, {4, 0}, {7, 0});
    ASSERT_GE(frontA, 0);
    ASSERT_GE(frontB, 0);
    EXPECT_EQ(plan.walls[frontA].extendA, t / 2);  // the house's corner
    EXPECT_EQ(plan.walls[frontA].extendB, 0.0);    // goes on as B's front wall
    EXPECT_EQ(plan.walls[frontB].extendA, 0.0);
    EXPECT_EQ(plan.walls[frontB].extendB, t / 2);
}

}  // namespace
}  // namespace coniectura::geom
