#pragma once

// What the eval tests share: compiling rule text, and initial shapes.
#include <gtest/gtest.h>

#include <optional>
#include <string>

#include "core/eval/compile.h"
#include "core/eval/interpreter.h"
#include "core/lang/parser.h"

namespace coniectura::eval::testing {

// The program of rule text ("test.cga"); a failure to compile fails the test.
inline Program Compile(const std::string &source) {
    base::DiagnosticSink sink;
    std::optional<lang::Module> m = lang::Parse(source, "test.cga", sink);
    EXPECT_TRUE(m) << sink.ToString();
    std::optional<Program> p = m ? CompileModule(*m, sink) : std::nullopt;
    EXPECT_TRUE(p) << sink.ToString();
    return p ? std::move(*p) : Program{};
}

// A lot w wide (x) and d deep (z), in the ground plane.
inline InitialShape Lot(double w, double d) {
    InitialShape s;
    s.name = "Lot";
    s.scope.size = glm::dvec3(w, 0, d);
    s.geometry = geom::Geometry::MakeRect(1);
    return s;
}

// A mass w wide (x), d deep (z), h high (y).
inline InitialShape Mass(double w, double d, double h) {
    InitialShape s;
    s.name = "Mass";
    s.scope.size = glm::dvec3(w, h, d);
    s.geometry = geom::Geometry::MakeBox();
    return s;
}

// The error of deriving `attr v = expr` on a unit mass: "line:col: message"
// (the derivation must fail).
inline std::string AttrError(const std::string &expr) {
    Program p = Compile("attr v = " + expr + "\nLot --> X.\n");
    DeriveResult r = Interpreter(p).Derive({Mass(1, 1, 1)}, {});
    EXPECT_FALSE(r.ok);
    return std::to_string(r.failure.loc.line) + ":" + std::to_string(r.failure.loc.col) + ": " +
           r.failure.message;
}

}  // namespace coniectura::eval::testing
