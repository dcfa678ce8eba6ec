#include <gtest/gtest.h>

#include <cmath>

#include "core/eval/compile.h"
#include "core/eval/interpreter.h"
#include "core/lang/parser.h"
#include "tests/eval/eval_test_util.h"

namespace coniectura::eval {
namespace {

using testing::Compile;
using testing::Lot;
using testing::Mass;

DeriveResult Derive(const Program &p, uint64_t seed, bool choices = false) {
    Interpreter interp(p);
    DeriveOptions o;
    o.seed = seed;
    o.recordChoices = choices;
    return interp.Derive({Mass(20, 12, 15)}, o);
}

const char *kListing3 = R"(
attr winH = 60%: 1.5 20%: 1.6 else: 1.7
Building --> comp(f){ front : Facade | side : Facade | top : Roof. }
Facade --> split(y){ { ~3.5 : Floor }* }
Floor --> split(x){ 1 : Wall. | { ~3 : Tile }* | 1 : Wall. }
Tile --> split(x){ ~1 : Wall. | 2 : Sub | ~1 : Wall. }
Sub --> split(y){ ~1 : Wall. | winH : Window. | ~1 : Wall. }
)";

TEST(Interpreter, Listing3BuildingHasTheExpectedLeaves) {
    Program p = Compile(kListing3);
    DeriveResult r = Derive(p, 7);
    ASSERT_TRUE(r.ok) << r.failure.ToString();
    // Front and back: 4 floors of 6 tiles; sides: 4 floors of 3 tiles.
    size_t windows = 0;
    for (const auto &l : r.model.leaves) windows += l.label == "Window";
    EXPECT_EQ(windows, 2u * 4 * 6 + 2u * 4 * 3);
    EXPECT_EQ(r.model.leaves.size(), 2u * 4 * (6 * 5 + 2) + 2u * 4 * (3 * 5 + 2) + 1);
    // Every window of one building has the building's frozen winH.
    double h = std::get<double>(r.attrValues[0][0]);
    for (const auto &l : r.model.leaves) {
        if (l.label == "Window") {
            EXPECT_DOUBLE_EQ(l.scope.size.y, h);
        }
    }
}

TEST(Interpreter, SameSeedSameModelDifferentSeedsVary) {
    Program p = Compile(kListing3);
    DeriveResult a = Derive(p, 11), b = Derive(p, 11);
    ASSERT_EQ(a.model.leaves.size(), b.model.leaves.size());
    for (size_t i = 0; i < a.model.leaves.size(); ++i) {
        EXPECT_EQ(a.model.leaves[i].key, b.model.leaves[i].key);
        EXPECT_EQ(a.model.leaves[i].scope.size, b.model.leaves[i].scope.size);
    }
    EXPECT_EQ(a.model.mesh.positions, b.model.mesh.positions);
    std::set<double> heights;
    for (uint64_t s = 0; s < 64; ++s)
        heights.insert(std::get<double>(Derive(p, s).attrValues[0][0]));
    EXPECT_EQ(heights, (std::set<double>{1.5, 1.6, 1.7}));
}

TEST(Interpreter, ElementKeysNameThePathOfRules) {
    Program p = Compile(kListing3);
    DeriveResult r = Derive(p, 1);
    ASSERT_TRUE(r.ok);
    std::set<std::string> keys;
    for (const auto &l : r.model.leaves) keys.insert(l.key);
    EXPECT_TRUE(keys.count("Building/Facade/Floor/Tile/Sub/Window"));
    EXPECT_TRUE(keys.count("Building/Facade#3/Floor#3/Tile#2/Sub/Window"));
    EXPECT_TRUE(keys.count("Building/Facade/Floor/Wall#1"));
    EXPECT_TRUE(keys.count("Building/Roof"));
    EXPECT_EQ(keys.size(), r.model.leaves.size()) << "keys are unique";
}

// Common random numbers: choices are keyed by the shape's identity, so editing
// an unrelated rule leaves every other shape's draws unchanged.
TEST(Interpreter, EditingAnUnrelatedRuleKeepsOtherChoices) {
    const std::string base = R"(
Building --> comp(f){ front : Facade | side : Side | top : Roof. }
Facade --> split(x){ { ~2 : Bay }* }
Bay --> 50%: Window. else: Niche.
Side --> split(x){ { ~2 : Panel }* }
)";
    Program a = Compile(base + "Panel --> 30%: Door. else: Wall.\n");
    Program b = Compile(base + "Panel --> 90%: Door. else: Wall.\n");
    for (uint64_t seed = 0; seed < 20; ++seed) {
        DeriveResult ra = Derive(a, seed), rb = Derive(b, seed);
        std::map<std::string, std::string> la, lb;
        for (const auto &l : ra.model.leaves) la[l.key] = l.label;
        for (const auto &l : rb.model.leaves) lb[l.key] = l.label;
        size_t facadeLeaves = 0;
        for (const auto &[k, v] : la) {
            if (k.rfind("Building/Facade", 0) != 0) continue;
            ++facadeLeaves;
            EXPECT_EQ(v, lb[k]) << "seed " << seed << " key " << k;
        }
        EXPECT_EQ(facadeLeaves, 10u);
    }
}

TEST(Interpreter, StochasticSuccessorsFollowTheirProbabilities) {
    Program p = Compile(R"(
Building --> split(x){ { 1 : Bay }* }
Bay --> 25%: A. 25%: B. else: C.
)");
    Interpreter interp(p);
    DeriveOptions o;
    std::map<std::string, int> n;
    InitialShape s = Mass(1000, 1, 1);
    for (uint64_t seed = 0; seed < 20; ++seed) {
        o.seed = seed;
        for (const auto &l : interp.Derive({s}, o).model.leaves) ++n[l.label];
    }
    // 20,000 draws; each bound is > 6 standard deviations wide (false-failure
    // rate below 1e-8).
    EXPECT_NEAR(n["A"], 5000, 6 * 61.3);
    EXPECT_NEAR(n["B"], 5000, 6 * 61.3);
    EXPECT_NEAR(n["C"], 10000, 6 * 70.8);
}

TEST(Interpreter, AttrsAreFrozenPerInitialShapeAndSetIsInherited) {
    Program p = Compile(R"(
attr h = rand(1, 2)
attr tag = 0
Building --> split(x){ { 1 : Bay }* } set(tag, 5) Marker
Bay --> s('1, h, '1) Piece.
Marker --> report("tag", tag) report("h", h)
)");
    DeriveResult r = Derive(p, 3);
    ASSERT_TRUE(r.ok) << r.failure.ToString();
    double h = std::get<double>(r.attrValues[0][0]);
    EXPECT_GE(h, 1);
    EXPECT_LE(h, 2);
    for (const auto &l : r.model.leaves) {
        if (l.label == "Piece") {
            EXPECT_DOUBLE_EQ(l.scope.size.y, h);
        }
    }
    ASSERT_EQ(r.reports.size(), 2u);
    EXPECT_EQ(std::get<double>(r.reports[0].value), 5.0);
    EXPECT_EQ(std::get<double>(r.reports[1].value), h);
}

TEST(Interpreter, EvaluationErrorsFailTheSampleWithALocation) {
    Program p = Compile("attr d = 0\nBuilding --> s(1 / d, 1, 1) X.\n");
    DeriveResult r = Derive(p, 1);
    ASSERT_FALSE(r.ok);
    EXPECT_EQ(r.failure.loc.line, 2);
    EXPECT_EQ(r.failure.loc.col, 16);
    EXPECT_NE(r.failure.message.find("division by zero"), std::string::npos);
    EXPECT_TRUE(r.model.leaves.empty());
}

TEST(Interpreter, ChoicesAreRecordedBySite) {
    Program p = Compile("Building --> 30%: A. else: case scope.sx > 5: B. else: C.\n");
    ASSERT_EQ(p.sites.size(), 2u);
    EXPECT_EQ(p.sites[0].probabilities, (std::vector<double>{0.3, 0.7}));
    DeriveResult r = Derive(p, 5, true);
    ASSERT_FALSE(r.choices.empty());
    EXPECT_EQ(r.choices[0].site, 0);
    if (r.choices[0].branch == 1) {
        ASSERT_EQ(r.choices.size(), 2u);
        EXPECT_EQ(r.choices[1].site, 1);
        EXPECT_EQ(r.choices[1].branch, 0);  // the mass is 20 wide
    }
}

TEST(Interpreter, InsertedAssetsTakeTheMeanScaleOnOneZeroScopeAxis) {
    base::DiagnosticSink sink;
    std::optional<Program> p =
        LoadProgram(std::string(CONIECTURA_SOURCE_DIR) + "/rules/paper/listing2.cga", sink);
    ASSERT_TRUE(p) << sink.ToString();
    Interpreter interp(*p);
    DeriveOptions o;
    DeriveResult r = interp.Derive({Mass(30, 20, 25)}, o);
    ASSERT_TRUE(r.ok) << r.failure.ToString();
    size_t windows = 0, doors = 0;
    for (const auto &l : r.model.leaves) {
        if (l.label == "Window") {
            ++windows;
            EXPECT_DOUBLE_EQ(l.scope.size.x, 2);
            EXPECT_DOUBLE_EQ(l.scope.size.y, 1.5);
            // The asset is 1.2 x 1.5 x 0.12: the zero depth takes the mean
            // scale of width and height (CGA reference, i()): (2/1.2 + 1.5/1.5)/2 * 0.12.
            EXPECT_NEAR(l.scope.size.z, (2 / 1.2 + 1.0) / 2 * 0.12, 1e-6);
            EXPECT_FALSE(l.asset.empty());
        }
        doors += l.label == "Door";
    }
    EXPECT_EQ(doors, 1u);
    EXPECT_GT(windows, 0u);
}

}  // namespace
}  // namespace coniectura::eval

namespace coniectura::eval {
namespace {

// split's default `adjust` fits each part's scope to its geometry; noAdjust
// keeps the slab. A right triangle of legs 4 split at x = 2: the right part
// holds a 2 x 2 triangle.
TEST(Interpreter, SplitAdjustFitsPartScopesToTheirGeometry) {
    InitialShape tri;
    tri.name = "Lot";
    tri.scope.size = glm::dvec3(4, 0, 4);
    geom::FaceSet set;
    set.faces.push_back({{0, 0, 0}, {0, 0, 1}, {1, 0, 0}});  // counter-clockwise from above
    tri.geometry = geom::Geometry::MakeFaces(std::move(set));
    for (bool adjust : {true, false}) {
        Program p = Compile(std::string("Lot --> split(x") + (adjust ? "" : ", noAdjust") +
                            "){ 2 : A. | 2 : B. }\n");
        Interpreter interp(p);
        DeriveResult r = interp.Derive({tri}, DeriveOptions{});
        ASSERT_TRUE(r.ok) << r.failure.ToString();
        ASSERT_EQ(r.model.leaves.size(), 2u);
        const geom::Leaf &a = r.model.leaves[0], &b = r.model.leaves[1];
        EXPECT_NEAR(a.scope.size.z, 4, 1e-12);
        EXPECT_NEAR(b.scope.size.x, 2, 1e-12);
        EXPECT_NEAR(b.scope.size.z, adjust ? 2 : 4, 1e-12) << (adjust ? "adjust" : "noAdjust");
    }
}

// rotateScope turns the scope's axes and fits the scope to the geometry,
// which stays where it is in the world (CityEngine's CGA reference).
TEST(Interpreter, RotateScopeTurnsTheScopeNotTheGeometry) {
    Program p = Compile("Mass --> rotateScope(0, 0, 45) report(\"rz\", scope.rz) Turned.\n");
    Interpreter interp(p);
    DeriveResult r = interp.Derive({Mass(2, 2, 2)}, DeriveOptions{});
    ASSERT_TRUE(r.ok) << r.failure.ToString();
    ASSERT_EQ(r.model.leaves.size(), 1u);
    ASSERT_EQ(r.reports.size(), 1u);
    EXPECT_NEAR(std::get<double>(r.reports[0].value), 45, 1e-12);
    const geom::Scope &scope = r.model.leaves[0].scope;
    const double h = std::sqrt(0.5);
    EXPECT_NEAR(scope.axes[0].x, h, 1e-15);
    EXPECT_NEAR(scope.axes[0].y, h, 1e-15);
    EXPECT_NEAR(scope.axes[1].x, -h, 1e-15);
    // The mesh is the 2 m cube it was: every vertex on the cube's corners.
    ASSERT_FALSE(r.model.mesh.positions.empty());
    glm::vec3 lo(1e9f), hi(-1e9f);
    for (const glm::vec3 &v : r.model.mesh.positions) {
        lo = glm::min(lo, v);
        hi = glm::max(hi, v);
        for (int a = 0; a < 3; ++a) {
            EXPECT_TRUE(std::abs(v[a]) < 1e-6 || std::abs(v[a] - 2) < 1e-6) << v[a];
        }
    }
    EXPECT_NEAR(lo.x, 0, 1e-6);
    EXPECT_NEAR(hi.y, 2, 1e-6);
    EXPECT_NEAR(hi.z, 2, 1e-6);
}

}  // namespace
}  // namespace coniectura::eval
