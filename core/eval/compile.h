#pragma once

#include <optional>
#include <string>
#include <vector>

#include "core/base/diagnostics.h"
#include "core/eval/program.h"
#include "core/lang/ast.h"

namespace coniectura::eval {

struct CompileOptions {
    // Folders assets may be read from, besides the rule file's own folder. An
    // asset path resolving outside all of them is an error.
    std::vector<std::string> assetRoots;
    // Only parse (and resolve imports): `coniectura check --syntax`.
    bool syntaxOnly = false;
    // The style of the main file to evaluate (`style Name` sections); "" or
    // "Default" for the default style. An unknown name is an error.
    std::string style;
    // CityEngine's workspace: `/Project/rules/x.cga` imports resolve in it,
    // and so do relative ones found neither beside the importing file nor in
    // its project. "" guesses it: the folder holding the project (the nearest
    // folder above the rule file with a `.project` file, else the parent of
    // the `rules` folder the file is in).
    std::string workspace;
};

// Reads, parses and compiles the rule file at `path` with its imports. Every
// error and warning goes to `sink` with its file:line:col; returns the program,
// or nothing when there were errors. For `syntaxOnly` options it parses the
// file and its imports and returns nothing; the sink tells whether they were clean.
std::optional<Program> LoadProgram(const std::string &path, base::DiagnosticSink &sink,
                                   const CompileOptions &options = {});

// Compiles an already parsed module (imports are read relative to `path`).
[[nodiscard]] std::optional<Program> CompileModule(const lang::Module &module,
                                                   base::DiagnosticSink &sink,
                                                   const CompileOptions &options = {});

// Compiles a free-standing expression (an attr redistribution from the command
// line or a study) against a program's attrs and functions, as the main file's
// rules see them (imported attrs by their qualified names, "vit.pitch"); choice
// sites it contains are added to `program`. Names beyond those resolve through
// `extraNames` (index order) to ExprOp::Param with that index. Returns nothing
// with the errors in `sink` (which must hold no errors before the call).
[[nodiscard]] std::optional<CExpr> CompileExpression(const lang::Expr &expr, Program &program,
                                                     const std::vector<std::string> &extraNames,
                                                     base::DiagnosticSink &sink);

// Compiles a condition on a derived sample (evidence: `--require`, a study's
// [evidence]) for EvaluateOnSample (sample_eval.h). Its names are attrs: of the
// first initial shape ("winH"), or of the initial shape named in `shapeNames`
// ("Mass.winH", for the first 65,536 shapes); its functions count("Label"),
// exists("Element/Key#2") and report("key") (one string literal each) and the
// built-in functions but rand and p; no stochastic, case or array expressions.
// The result holds no reference to `program` and adds nothing to it. Returns
// nothing with the errors in `sink` (which must hold no errors before the call).
[[nodiscard]] std::optional<CExpr> CompileSampleCondition(
    const lang::Expr &expr, const Program &program, const std::vector<std::string> &shapeNames,
    base::DiagnosticSink &sink);

}  // namespace coniectura::eval
