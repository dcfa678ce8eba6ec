#pragma once

// The inputs shared by `derive`, `sample` and `study run`: initial shapes and
// attr overrides, checked against the program with located diagnostics.

#include <optional>
#include <string>
#include <vector>

#include "core/base/diagnostics.h"
#include "core/eval/interpreter.h"

namespace coniectura::studies {

struct ShapeSpec {
    std::string lot, mass, footprints;  // at most one; none: a 20x12 lot
    base::FileLoc loc;                  // where the spec was written (study files)
};

std::optional<std::vector<eval::InitialShape>> MakeInitialShapes(const ShapeSpec &spec,
                                                                 base::DiagnosticSink &sink);

// `name = expression`: a fixed value or a new distribution for an attr.
struct AttrSpec {
    std::string name;
    std::string expression;
    // Where the value is written in a study file (its opening quote: the text
    // starts one column later); diagnostics inside it are placed there.
    // Invalid: the command line (`--set name=expression`).
    base::FileLoc loc;
    bool quoted = true;  // false: loc is the value itself (a bare TOML number)
};

// Compiles each spec against `program` (a value or a distribution; it may name
// the rules' attrs and functions: `h = "w * 2"`), adding the choice sites of
// distributions to it. Returns the overrides, or nothing with every error in `sink`.
[[nodiscard]] std::optional<std::vector<eval::AttrOverride>> CompileOverrides(
    const std::vector<AttrSpec> &specs, eval::Program &program, base::DiagnosticSink &sink);

// Warns about footprint properties that name no attr of the rules.
void WarnUnknownProperties(const std::vector<eval::InitialShape> &shapes,
                           const eval::Program &program, const std::string &footprints,
                           base::DiagnosticSink &sink);

}  // namespace coniectura::studies
