// The geometry functions and shape attributes (builtins_shape.cpp,
// compile_shape.cpp): exact areas, counts and angles on boxes, rectangles and
// polygons, and the attributes of scope, comp and the initial shape.

#include <gtest/gtest.h>

#include <map>
#include <string>

#include "tests/eval/eval_test_util.h"

namespace coniectura::eval {
namespace {

using testing::Compile;
using testing::Lot;
using testing::Mass;

// The reports of deriving `rules` on `shape`: key -> value (the last one).
std::map<std::string, Value> Reports(const std::string &rules, const InitialShape &shape) {
    Program p = Compile(rules);
    DeriveResult r = Interpreter(p).Derive({shape}, {});
    EXPECT_TRUE(r.ok) << r.failure.ToString();
    std::map<std::string, Value> out;
    for (const ReportValue &v : r.reports) out[v.key] = v.value;
    return out;
}

double Num(const std::string &expr, const InitialShape &shape) {
    std::map<std::string, Value> r = Reports("S --> report(\"v\", " + expr + ")\n", shape);
    EXPECT_TRUE(r.count("v") && std::holds_alternative<double>(r["v"])) << expr;
    return r.count("v") && std::holds_alternative<double>(r["v"]) ? std::get<double>(r["v"]) : -1;
}

bool Bool(const std::string &expr, const InitialShape &shape) {
    std::map<std::string, Value> r = Reports("S --> report(\"v\", " + expr + ")\n", shape);
    EXPECT_TRUE(r.count("v") && std::holds_alternative<bool>(r["v"])) << expr;
    return r.count("v") && std::holds_alternative<bool>(r["v"]) && std::get<bool>(r["v"]);
}

// An L-shaped lot, 3 x 3 with a 2 x 2 corner cut away (area 5): concave.
InitialShape LShape() {
    InitialShape s;
    s.name = "L";
    s.scope.size = glm::dvec3(3, 0, 3);
    const double t = 1.0 / 3;
    geom::FaceSet f;
    // Counter-clockwise seen from above: the face looks up (+y).
    f.faces.push_back({{0, 0, 0}, {0, 0, 1}, {t, 0, 1}, {t, 0, t}, {1, 0, t}, {1, 0, 0}});
    s.geometry = geom::Geometry::MakeFaces(std::move(f));
    return s;
}

TEST(GeometryFunctions, AreaWithAndWithoutASelector) {
    InitialShape box = Mass(4, 6, 8);  // x 4, z 6, y 8
    EXPECT_EQ(Num("geometry.area", box), 208);
    EXPECT_EQ(Num("geometry.area()", box), 208);
    EXPECT_EQ(Num("geometry.area(all)", box), 208);
    EXPECT_EQ(Num("geometry.area(surface)", box), 208);
    EXPECT_EQ(Num("geometry.area(top)", box), 24);
    EXPECT_EQ(Num("geometry.area(bottom)", box), 24);
    EXPECT_EQ(Num("geometry.area(front)", box), 32);
    EXPECT_EQ(Num("geometry.area(back)", box), 32);
    EXPECT_EQ(Num("geometry.area(left)", box), 48);
    EXPECT_EQ(Num("geometry.area(right)", box), 48);
    EXPECT_EQ(Num("geometry.area(side)", box), 160);
    EXPECT_EQ(Num("geometry.area(vertical)", box), 160);
    EXPECT_EQ(Num("geometry.area(horizontal)", box), 48);
    EXPECT_NEAR(Num("geometry.area()", LShape()), 5, 1e-12);
    EXPECT_NEAR(Num("geometry.area(top)", LShape()), 5, 1e-12);
}

TEST(GeometryFunctions, CountsOfABoxARectangleAndAPolygon) {
    InitialShape box = Mass(4, 6, 8);
    EXPECT_EQ(Num("geometry.nVertices()", box), 8);
    EXPECT_EQ(Num("geometry.nEdges()", box), 12);
    EXPECT_EQ(Num("geometry.nFaces()", box), 6);
    EXPECT_EQ(Num("geometry.nHoles()", box), 0);
    EXPECT_EQ(Num("geometry.nFaces", box), 6);  // the parentheses may be dropped
    EXPECT_TRUE(Bool("geometry.isClosedSurface()", box));
    EXPECT_EQ(Num("geometry.volume()", box), 192);
    EXPECT_EQ(Num("geometry.height()", box), 8);
    EXPECT_EQ(Num("geometry.boundaryLength()", box), 0);
    InitialShape lot = Lot(4, 6);
    EXPECT_EQ(Num("geometry.nVertices()", lot), 4);
    EXPECT_EQ(Num("geometry.nEdges()", lot), 4);
    EXPECT_EQ(Num("geometry.nFaces()", lot), 1);
    EXPECT_FALSE(Bool("geometry.isClosedSurface()", lot));
    EXPECT_EQ(Num("geometry.volume()", lot), 0);
    EXPECT_EQ(Num("geometry.height()", lot), 0);
    EXPECT_EQ(Num("geometry.boundaryLength()", lot), 20);
    EXPECT_EQ(Num("geometry.nVertices()", LShape()), 6);
    EXPECT_NEAR(Num("geometry.boundaryLength()", LShape()), 12, 1e-12);
    // An extruded L: 12 corners, 18 edges, 8 faces, closed, 5 x 2 m^3.
    std::map<std::string, Value> r = Reports(
        "S --> extrude(2) report(\"v\", geometry.nVertices()) report(\"e\", geometry.nEdges())"
        " report(\"f\", geometry.nFaces()) report(\"c\", geometry.isClosedSurface())"
        " report(\"vol\", geometry.volume())\n",
        LShape());
    EXPECT_EQ(std::get<double>(r["v"]), 12);
    EXPECT_EQ(std::get<double>(r["e"]), 18);
    EXPECT_EQ(std::get<double>(r["f"]), 8);
    EXPECT_EQ(std::get<bool>(r["c"]), true);
    EXPECT_NEAR(std::get<double>(r["vol"]), 10, 1e-9);
}

TEST(GeometryFunctions, ShapePredicates) {
    EXPECT_TRUE(Bool("geometry.isRectangular()", Lot(4, 6)));
    EXPECT_TRUE(Bool("geometry.isRectangular(0)", Lot(4, 6)));
    EXPECT_FALSE(Bool("geometry.isRectangular()", LShape()));
    EXPECT_FALSE(Bool("geometry.isRectangular()", Mass(1, 1, 1)));
    EXPECT_TRUE(Bool("geometry.isPlanar()", Lot(4, 6)));
    EXPECT_TRUE(Bool("geometry.isPlanar()", LShape()));
    EXPECT_FALSE(Bool("geometry.isPlanar()", Mass(1, 1, 1)));
    EXPECT_FALSE(Bool("geometry.isPlanar(89)", Mass(1, 1, 1)));
    EXPECT_TRUE(Bool("geometry.isPlanar(91)", Lot(1, 1)));
    EXPECT_TRUE(Bool("geometry.isConcave()", LShape()));
    EXPECT_FALSE(Bool("geometry.isConcave()", Lot(4, 6)));
    EXPECT_FALSE(Bool("geometry.isConcave()", Mass(1, 1, 1)));
}

TEST(GeometryFunctions, AnglesOfAFlatATiltedAndAVerticalShape) {
    EXPECT_EQ(Num("geometry.angle(maxSlope)", Lot(4, 6)), 0);
    EXPECT_EQ(Num("geometry.angle(zenith)", Lot(4, 6)), 90);
    EXPECT_EQ(Num("geometry.angle(azimuth)", Lot(4, 6)), 0);
    EXPECT_EQ(Num("geometry.angle(maxSlope)", Mass(4, 6, 8)), 90);
    EXPECT_EQ(Num("geometry.angle(zenith)", Mass(4, 6, 8)), 0);
    // The lot tilted 30 degrees about x: its slope is 30 and it falls toward +z (south).
    std::map<std::string, Value> r = Reports(
        "S --> r(30, 0, 0) report(\"s\", geometry.angle(maxSlope))"
        " report(\"a\", geometry.angle(azimuth)) report(\"z\", geometry.angle(zenith))\n",
        Lot(4, 6));
    EXPECT_NEAR(std::get<double>(r["s"]), 30, 1e-9);
    EXPECT_NEAR(std::get<double>(r["z"]), 60, 1e-9);
    EXPECT_NEAR(std::get<double>(r["a"]), 180, 1e-9);
    r = Reports("S --> r(0, 90, 0) r(30, 0, 0) report(\"a\", geometry.angle(azimuth))\n",
                Lot(4, 6));
    EXPECT_NEAR(std::get<double>(r["a"]), 90, 1e-9);  // turned to fall toward +x (east)
}

TEST(ShapeAttributes, ScopeInitialShapeAndComp) {
    InitialShape lot = Lot(4, 6);
    lot.scope.origin = glm::dvec3(2, 1.5, 5);
    std::map<std::string, Value> r = Reports(
        "S --> report(\"start\", initialShape.startRule) report(\"name\", initialShape.name)"
        " report(\"px\", initialShape.origin.px) report(\"py\", initialShape.origin.py)"
        " report(\"pz\", initialShape.origin.pz) report(\"oy\", initialShape.origin.oy)"
        " t(0, 2, 0) report(\"elev\", scope.elevation) report(\"ty\", scope.ty)"
        " extrude(3) comp(f){ front: report(\"sel\", comp.sel) report(\"idx\", comp.index) X."
        " | side = report(\"side\", comp.sel) report(\"tot\", comp.total) Y. }\n",
        lot);
    EXPECT_EQ(std::get<std::string>(r["start"]), "S");
    EXPECT_EQ(std::get<std::string>(r["name"]), "Lot");
    EXPECT_EQ(std::get<double>(r["px"]), 2);
    EXPECT_EQ(std::get<double>(r["py"]), 1.5);
    EXPECT_EQ(std::get<double>(r["pz"]), 5);
    EXPECT_EQ(std::get<double>(r["oy"]), 0);
    EXPECT_EQ(std::get<double>(r["elev"]), 3.5);
    EXPECT_EQ(std::get<double>(r["ty"]), 3.5);
    EXPECT_EQ(std::get<std::string>(r["sel"]), "front");
    EXPECT_EQ(std::get<double>(r["idx"]), 0);
    EXPECT_EQ(std::get<std::string>(r["side"]), "side");
    EXPECT_EQ(std::get<double>(r["tot"]), 1);  // merged with '='
    // Outside a comp, comp.sel is empty.
    EXPECT_EQ(std::get<std::string>(Reports("S --> report(\"v\", comp.sel)\n", lot)["v"]), "");
}

// The compiler's diagnostics: "line:col: message".
std::vector<std::string> Diagnostics(const std::string &source) {
    base::DiagnosticSink sink;
    std::optional<lang::Module> m = lang::Parse(source, "test.cga", sink);
    EXPECT_TRUE(m) << sink.ToString();
    if (m) {
        EXPECT_FALSE(CompileModule(*m, sink));
    }
    std::vector<std::string> out;
    for (const base::Diagnostic &d : sink.All()) {
        out.push_back(std::to_string(d.loc.line) + ":" + std::to_string(d.loc.col) + ": " +
                      d.message);
    }
    return out;
}

TEST(GeometryFunctions, WrongSelectorsAndArityAreLocatedErrors) {
    EXPECT_EQ(Diagnostics("S --> report(\"v\", geometry.area(up))\n"),
              std::vector<std::string>{
                  "1:33: geometry.area(): expected a selector (all, surface, front, back, left, "
                  "right, top, bottom, side, vertical, horizontal)"});
    EXPECT_EQ(Diagnostics("S --> report(\"v\", geometry.angle())\n"),
              std::vector<std::string>{"1:19: geometry.angle() takes 1 argument "
                                       "(geometry.angle(maxSlope|azimuth|zenith)), found 0"});
    EXPECT_EQ(Diagnostics("S --> report(\"v\", geometry.nFaces(1))\n"),
              std::vector<std::string>{
                  "1:19: geometry.nFaces() takes 0 arguments (geometry.nFaces()), found 1"});
    EXPECT_EQ(Diagnostics("S --> report(\"v\", geometry.du(0, uvSpace))\n"),
              std::vector<std::string>{
                  "1:19: geometry.du() is not supported yet (CGA reference: geometry functions): "
                  "shapes carry no texture coordinates, groups, materials or tags"});
}

}  // namespace
}  // namespace coniectura::eval
