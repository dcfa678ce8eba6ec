#pragma once

// Rule programs and initial shapes the sampler tests share.

#include <string>

#include <gtest/gtest.h>

#include "core/eval/compile.h"
#include "core/lang/parser.h"

namespace coniectura::sampler::testing {

inline eval::Program FromSource(const std::string &source) {
    base::DiagnosticSink sink;
    std::optional<lang::Module> m = lang::Parse(source, "test.cga", sink);
    EXPECT_TRUE(m) << sink.ToString();
    std::optional<eval::Program> p = eval::CompileModule(*m, sink);
    EXPECT_TRUE(p) << sink.ToString();
    return std::move(*p);
}

inline eval::Program Listing3() {
    base::DiagnosticSink sink;
    std::optional<eval::Program> p =
        eval::LoadProgram(std::string(CONIECTURA_SOURCE_DIR) + "/rules/paper/listing3.cga", sink);
    EXPECT_TRUE(p) << sink.ToString();
    return std::move(*p);
}

inline eval::InitialShape Mass(double w, double d, double h) {
    eval::InitialShape s;
    s.name = "Mass";
    s.scope.size = glm::dvec3(w, h, d);
    s.geometry = geom::Geometry::MakeBox();
    return s;
}

}  // namespace coniectura::sampler::testing
