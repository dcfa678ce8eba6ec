// Texture coordinates: setupProjection, projectUV and the uv operations,
// checked against the values the CGA reference defines, on leaf vertices.
#include <gtest/gtest.h>

#include <vector>

#include "core/eval/interpreter.h"
#include "tests/eval/eval_test_util.h"

namespace coniectura::eval {
namespace {

using testing::Compile;

// A facade 4 m wide (x) and 3 m high (y), facing +z.
InitialShape Facade() {
    InitialShape s;
    s.name = "Facade";
    s.scope.size = glm::dvec3(4, 3, 0);
    s.geometry = geom::Geometry::MakeRect(2);
    return s;
}

DeriveResult Derive(const std::string &rules, InitialShape shape = Facade()) {
    Program p = Compile(rules);
    return Interpreter(p).Derive({shape}, DeriveOptions{});
}

// The uvs of set `set` of leaf `leaf`, vertex by vertex.
std::vector<glm::vec2> UVs(const DeriveResult &r, size_t leaf, int set = 0) {
    const geom::Leaf &l = r.model.leaves.at(leaf);
    EXPECT_TRUE(l.uvSets & (1u << set)) << "leaf " << leaf << " has no uv set " << set;
    if (!(l.uvSets & (1u << set))) return {};
    const std::vector<glm::vec2> &all = r.model.mesh.uvs[set];
    return {all.begin() + l.firstVertex, all.begin() + l.firstVertex + l.vertexCount};
}

// A rectangle's four corners, in the order meshing writes them: (0,0),
// (x,0), (x,y), (0,y) of its scope.
void ExpectCorners(const std::vector<glm::vec2> &uv, glm::vec2 lo, glm::vec2 hi) {
    ASSERT_EQ(uv.size(), 4u);
    const glm::vec2 want[] = {lo, {hi.x, lo.y}, hi, {lo.x, hi.y}};
    for (int k = 0; k < 4; ++k) {
        EXPECT_FLOAT_EQ(uv[k].x, want[k].x) << "corner " << k;
        EXPECT_FLOAT_EQ(uv[k].y, want[k].y) << "corner " << k;
    }
}

TEST(UV, SetupProjectionScopeXyOnAFacade) {
    DeriveResult r = Derive("Facade --> setupProjection(0, scope.xy, 1.5, 1) projectUV(0) X.\n");
    ASSERT_TRUE(r.ok) << r.failure.ToString();
    ExpectCorners(UVs(r, 0), {0, 0}, {4 / 1.5f, 3});
    EXPECT_EQ(r.model.leaves[0].uvSets, 1u);
}

TEST(UV, WithoutProjectUVALeafHasNoCoordinates) {
    DeriveResult r = Derive("Facade --> setupProjection(0, scope.xy, 1.5, 1) X.\n");
    ASSERT_TRUE(r.ok);
    EXPECT_EQ(r.model.leaves[0].uvSets, 0u);
    EXPECT_TRUE(r.model.mesh.uvs[0].empty());
}

TEST(UV, AProjectionSetUpOnTheFacadeRunsOnAcrossItsTiles) {
    DeriveResult r = Derive(R"(
Facade --> setupProjection(0, scope.xy, 1.5, 1) split(x){ 1 : Tile }*
Tile --> projectUV(0) X.
)");
    ASSERT_TRUE(r.ok) << r.failure.ToString();
    ASSERT_EQ(r.model.leaves.size(), 4u);
    ExpectCorners(UVs(r, 2), {2 / 1.5f, 0}, {3 / 1.5f, 3});
}

TEST(UV, OffsetsAndUwFactor) {
    DeriveResult r = Derive(
        "Facade --> setupProjection(2, scope.xy, 2, 1, 0.5, 0.25) "
        "projectUV(2) X.\n");
    ASSERT_TRUE(r.ok) << r.failure.ToString();
    ExpectCorners(UVs(r, 0, 2), {0.25f, 0.25f}, {2.25f, 3.25f});
    EXPECT_EQ(r.model.leaves[0].uvSets, 1u << 2);
    // uwFactor: the scope's z feeds u; a box's back (z = 2) moves by 2 · 1 / 2.
    InitialShape mass = testing::Mass(4, 2, 3);
    DeriveResult box = Derive(R"(
Mass --> setupProjection(0, scope.xy, 2, 1, 0, 0, 1) projectUV(0) comp(f){ back : B. }
)",
                              mass);
    ASSERT_TRUE(box.ok) << box.failure.ToString();
    for (size_t v = 0; v < 4; ++v) {
        glm::vec3 p = box.model.mesh.positions[box.model.leaves[0].firstVertex + v];
        glm::vec2 uv = UVs(box, 0)[v];
        EXPECT_FLOAT_EQ(uv.x, (p.x + p.z) / 2) << v;
        EXPECT_FLOAT_EQ(uv.y, p.y) << v;
    }
}

TEST(UV, RelativeAndFloatingSizes) {
    // ~1.5 over 4 m: three tiles of 4/3 m; '0.5 of 3 m: 1.5 m.
    DeriveResult r =
        Derive("Facade --> setupProjection(0, scope.xy, ~1.5, '0.5) projectUV(0) X.\n");
    ASSERT_TRUE(r.ok) << r.failure.ToString();
    ExpectCorners(UVs(r, 0), {0, 0}, {3, 2});
}

TEST(UV, WorldAxesOnALot) {
    InitialShape lot = testing::Lot(10, 6);
    lot.scope.origin = glm::dvec3(2, 0, 1);
    DeriveResult r = Derive("Lot --> setupProjection(0, world.xz, 2, 3) projectUV(0) X.\n", lot);
    ASSERT_TRUE(r.ok) << r.failure.ToString();
    const geom::Leaf &l = r.model.leaves[0];
    std::vector<glm::vec2> uv = UVs(r, 0);
    for (size_t v = 0; v < uv.size(); ++v) {
        glm::vec3 p = r.model.mesh.positions[l.firstVertex + v];
        EXPECT_FLOAT_EQ(uv[v].x, p.x / 2);
        EXPECT_FLOAT_EQ(uv[v].y, p.z / 3);
    }
}

TEST(UV, ScaleTranslateRotate) {
    DeriveResult r = Derive(R"(
Facade --> setupProjection(0, scope.xy, 1, 1) projectUV(0)
           scaleUV(0, 2, 3) translateUV(0, 0.5, 0.25) rotateUV(0, 90) X.
)");
    ASSERT_TRUE(r.ok) << r.failure.ToString();
    std::vector<glm::vec2> uv = UVs(r, 0);
    ASSERT_EQ(uv.size(), 4u);
    // (4, 3) → (8, 9) → (8.5, 9.25) → turned a quarter: (−9.25, 8.5).
    EXPECT_NEAR(uv[2].x, -9.25f, 1e-5);
    EXPECT_NEAR(uv[2].y, 8.5f, 1e-5);
    EXPECT_NEAR(uv[0].x, -0.25f, 1e-6);
    EXPECT_NEAR(uv[0].y, 0.5f, 1e-6);
}

TEST(UV, NormalizeModes) {
    const char *rules = R"(
Facade --> setupProjection(0, scope.xy, 0.5, 0.5, 1, 1) projectUV(0)
           [ normalizeUV(0, uv, collectiveAllFaces) A. ]
           [ normalizeUV(0, uvUniform, separatePerFace) B. ]
           [ normalizeUV(0, v, collectiveAllFaces) C. ]
)";
    DeriveResult r = Derive(rules);
    ASSERT_TRUE(r.ok) << r.failure.ToString();
    ExpectCorners(UVs(r, 0), {0, 0}, {1, 1});
    ExpectCorners(UVs(r, 1), {0, 0}, {1, 0.75f});
    ExpectCorners(UVs(r, 2), {2, 0}, {10, 1});
}

TEST(UV, TileUV) {
    DeriveResult r = Derive(R"(
Facade --> setupProjection(0, scope.xy, 1, 1) projectUV(0)
           [ tileUV(0, 2, 0) A. ] [ tileUV(0, ~1.5, '0.5) B. ]
)");
    ASSERT_TRUE(r.ok) << r.failure.ToString();
    ExpectCorners(UVs(r, 0), {0, 0}, {2, 3});
    ExpectCorners(UVs(r, 1), {0, 0}, {3, 2});
}

TEST(UV, DeleteUV) {
    DeriveResult r = Derive(
        "Facade --> setupProjection(0, scope.xy, 1, 1) projectUV(0) "
        "setupProjection(1, scope.yx, 1, 1) projectUV(1) deleteUV(0) X.\n");
    ASSERT_TRUE(r.ok) << r.failure.ToString();
    EXPECT_EQ(r.model.leaves[0].uvSets, 1u << 1);
    // u along the scope's y, v along its x.
    std::vector<glm::vec2> uv = UVs(r, 0, 1);
    ASSERT_EQ(uv.size(), 4u);
    EXPECT_EQ(uv[1], glm::vec2(0, 4));
    EXPECT_EQ(uv[2], glm::vec2(3, 4));
    EXPECT_EQ(uv[3], glm::vec2(3, 0));
}

TEST(UV, BakedCoordinatesStayOnTheGeometryWhenItMoves) {
    DeriveResult r = Derive(R"(
Facade --> setupProjection(0, scope.xy, 1, 1) projectUV(0)
           [ t(1, 0, 0) A. ] [ s(8, 3, 0) B. ] [ r(scopeCenter, 0, 0, 90) C. ]
           [ t(1, 0, 0) setupProjection(1, scope.xy, 1, 1) projectUV(1) D. ]
)");
    ASSERT_TRUE(r.ok) << r.failure.ToString();
    ExpectCorners(UVs(r, 0), {0, 0}, {4, 3});
    EXPECT_FLOAT_EQ(r.model.mesh.positions[r.model.leaves[0].firstVertex].x, 1);
    ExpectCorners(UVs(r, 1), {0, 0}, {4, 3});
    EXPECT_FLOAT_EQ(r.model.mesh.positions[r.model.leaves[1].firstVertex + 1].x, 8);
    std::vector<glm::vec2> turned = UVs(r, 2);
    ASSERT_EQ(turned.size(), 4u);
    EXPECT_NEAR(turned[2].x, 4, 1e-5);
    EXPECT_NEAR(turned[2].y, 3, 1e-5);
    ExpectCorners(UVs(r, 3, 1), {0, 0}, {4, 3});  // set up after the move: its own scope
}

TEST(UV, UVSetOutOfRangeFailsTheSample) {
    DeriveResult r = Derive("Facade --> projectUV(10) X.\n");
    ASSERT_FALSE(r.ok);
    EXPECT_EQ(r.failure.loc.line, 1);
    EXPECT_EQ(r.failure.message, "projectUV(): uvSet is an integer in [0, 9], found 10");
}

TEST(UV, PerFaceNormalizeOfABoxIsNotSupportedYet) {
    DeriveResult r = Derive(
        "Mass --> setupProjection(0, scope.xy, 1, 1) projectUV(0) "
        "normalizeUV(0, uv, separatePerFace) X.\n",
        testing::Mass(1, 1, 1));
    ASSERT_FALSE(r.ok);
    EXPECT_NE(r.failure.message.find("not supported yet"), std::string::npos);
}

}  // namespace
}  // namespace coniectura::eval
