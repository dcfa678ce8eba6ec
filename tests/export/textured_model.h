#pragma once

// A derived model with textures, for the exporters' texture tests.
#include <gtest/gtest.h>

#include <optional>
#include <string>

#include "core/eval/compile.h"
#include "core/eval/interpreter.h"
#include "core/lang/parser.h"

namespace coniectura::exporter::testing {

// A facade 4.5 × 3 m of two textured 2 m parts (the library's brick, uv set 0 at
// 1.5 × 1 m) and an untextured strip; `placement` goes before the halves' leaf.
// Texture paths resolve from the working directory: the repository root.
inline geom::Model TexturedFacade(const std::string &placement = "") {
    std::string rules = R"(
Facade --> setupProjection(0, scope.xy, 1.5, 1) split(x){ 2 : Half | 2 : Half | 0.5 : Plain }
Half --> texture("assets/textures/brick.png") projectUV(0) )" +
                        placement + R"( H.
Plain --> P.
)";
    base::DiagnosticSink sink;
    std::optional<lang::Module> m = lang::Parse(rules, "test.cga", sink);
    std::optional<eval::Program> p = m ? eval::CompileModule(*m, sink) : std::nullopt;
    EXPECT_TRUE(p) << sink.ToString();
    if (!p) return {};
    eval::InitialShape s;
    s.name = "Facade";
    s.scope.size = glm::dvec3(4.5, 3, 0);
    s.geometry = geom::Geometry::MakeRect(2);
    eval::DeriveResult r = eval::Interpreter(*p).Derive({s}, eval::DeriveOptions{});
    EXPECT_TRUE(r.ok) << r.failure.ToString();
    return std::move(r.model);
}

}  // namespace coniectura::exporter::testing
