// Free-standing expressions compiled against a program: attr overrides
// (CompileExpression), conditions on derived samples (CompileSampleCondition,
// EvaluateOnSample), and the citations the compiler collects.

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include <unistd.h>

#include "core/eval/compile.h"
#include "core/eval/interpreter.h"
#include "core/eval/sample_eval.h"
#include "core/lang/parser.h"
#include "tests/eval/eval_test_util.h"

namespace coniectura::eval {
namespace {

using testing::Compile;
using testing::Mass;

lang::ExprPtr Parse(const std::string &text, base::DiagnosticSink &sink) {
    lang::ExprPtr e = lang::ParseExpression(text, {"--set", 1, 1}, sink);
    EXPECT_TRUE(e) << sink.ToString();
    return e;
}

// Regression: the compiler read the program's attrs after moving the program
// away, so an override naming another attr failed with "unknown name 'w'".
TEST(CompileExpression, AnOverrideMayNameOtherAttrsAndFunctions) {
    Program p = Compile("attr w = 3\nattr h = 1\ntwice(x) = 2 * x\nLot --> s(w, h, 1) X.\n");
    base::DiagnosticSink sink;
    lang::ExprPtr e = Parse("twice(w) + 1", sink);
    std::optional<CExpr> c = CompileExpression(*e, p, {}, sink);
    ASSERT_TRUE(c) << sink.ToString();
    EXPECT_EQ(p.attrs.size(), 2u);  // the program came back whole
    EXPECT_EQ(p.attrByName.at("w"), 0);
    DeriveOptions o;
    o.overrides.push_back({p.attrByName.at("h"), std::move(*c)});
    DeriveResult r = Interpreter(p).Derive({Mass(1, 1, 1)}, o);
    ASSERT_TRUE(r.ok) << r.failure.ToString();
    EXPECT_EQ(std::get<double>(r.attrValues[0][1]), 7.0);
}

TEST(CompileExpression, UnknownNamesAreErrorsAtTheirPlace) {
    Program p = Compile("attr w = 3\nLot --> X.\n");
    base::DiagnosticSink sink;
    lang::ExprPtr e = Parse("w + nope", sink);
    EXPECT_FALSE(CompileExpression(*e, p, {}, sink));
    ASSERT_EQ(sink.ErrorCount(), 1);
    EXPECT_EQ(sink.All()[0].loc, (base::FileLoc{"--set", 1, 5}));
    EXPECT_NE(sink.All()[0].message.find("unknown name 'nope'"), std::string::npos);
}

// Listing 3's tiles: 2 x 4 floors x 6 tiles at the front and back, 2 x 4 x 3 at
// the sides, a window in each.
const char *kFacade = R"(
attr winH = 1.5
attr label = "w"
Building --> comp(f){ front : Facade | side : Facade | top : Roof. }
Facade --> split(y){ { ~3.5 : Floor }* }
Floor --> split(x){ 1 : Wall. | { ~3 : Tile }* | 1 : Wall. }
Tile --> report("tiles", 1) split(x){ ~1 : Wall. | 2 : Sub | ~1 : Wall. }
Sub --> split(y){ ~1 : Wall. | winH : Window. | ~1 : Wall. }
)";

struct Sampled {
    Program program = Compile(kFacade);
    DeriveResult result;
    Sampled() {
        DeriveOptions o;
        o.buildKeys = false;  // as the sampler derives
        o.buildLeaves = false;
        o.buildMeshes = false;
        result = Interpreter(program).Derive({Mass(20, 12, 15)}, o);
        EXPECT_TRUE(result.ok) << result.failure.ToString();
    }
    // The value of `text` on the sample, or the evaluation error's message.
    std::string On(const std::string &text) {
        base::DiagnosticSink sink;
        lang::ExprPtr e = lang::ParseExpression(text, {"--require", 1, 1}, sink);
        std::optional<CExpr> c =
            e ? CompileSampleCondition(*e, program, {"Mass"}, sink) : std::nullopt;
        if (!c) return "compile: " + sink.ToString();
        std::string error;
        std::optional<Value> v = EvaluateOnSample(*c, result, error);
        return v ? ToString(*v) : "error: " + error;
    }
};

TEST(SampleCondition, CountsExistsReportsAndAttrs) {
    Sampled s;
    EXPECT_EQ(s.On("count(\"Window\")"), "72");
    EXPECT_EQ(s.On("count(\"Nothing\")"), "0");
    EXPECT_EQ(s.On("report(\"tiles\")"), "72");
    EXPECT_EQ(s.On("report(\"none\")"), "0");
    EXPECT_EQ(s.On("winH + Mass.winH"), "3");
    // Element keys with ordinals, exactly as ElementKey writes them.
    EXPECT_EQ(s.On("exists(\"Building/Facade/Floor#3/Tile#5/Sub/Window\")"), "true");
    EXPECT_EQ(s.On("exists(\"Building/Facade#3/Floor/Tile/Sub/Window\")"), "true");
    EXPECT_EQ(s.On("exists(\"Building/Facade#4/Floor/Tile/Sub/Window\")"), "false");
    EXPECT_EQ(s.On("exists(\"Building/Facade/Floor#3/Tile#6/Sub/Window\")"), "false");
    EXPECT_EQ(s.On("exists(\"Building/Facade#0/Floor/Tile/Sub/Window\")"), "false");
    EXPECT_EQ(s.On("exists(\"Building/Facade/Floor/Tile/Sub\")"), "false");  // not a leaf
    EXPECT_EQ(s.On("exists(\"Building/Roof\")"), "true");
    EXPECT_EQ(s.On("exists(\"Roof\")"), "false");
}

TEST(SampleCondition, OperatorsAndBuiltinsMeanWhatTheyMeanInRules) {
    Sampled s;
    EXPECT_EQ(s.On("label + count(\"Window\")"), "w72");
    EXPECT_EQ(s.On("label < \"x\""), "true");
    EXPECT_EQ(s.On("max(abs(-2), sqrt(16)) % 3"), "1");
    EXPECT_EQ(s.On("!(winH > 2) && -winH == -1.5"), "true");
    EXPECT_EQ(s.On("1 / (winH - 1.5)"), "error: division by zero");
    EXPECT_EQ(s.On("winH && true"), "error: '&&': expected a bool, found a float");
    EXPECT_EQ(s.On("winH - label"),
              "error: operator: expected two floats, found a float and a string");
}

TEST(SampleCondition, OnlySampleNamesAndDeterministicFunctions) {
    Sampled s;
    EXPECT_NE(s.On("rand() < 0.5").find("1:1: error: unknown function 'rand'"), std::string::npos);
    EXPECT_NE(s.On("scope.sx > 1").find("unknown name 'scope.sx': expected an attr"),
              std::string::npos);
    EXPECT_NE(s.On("count(winH) > 1").find("count() takes one string literal"), std::string::npos);
    EXPECT_NE(s.On("(50%: 1 else: 2) > 1").find("evidence cannot use stochastic"),
              std::string::npos);
    size_t sites = s.program.sites.size();
    EXPECT_NE(s.On("Other.winH")
                  .find("--require:1:1: error: unknown name 'Other.winH': expected an attr"),
              std::string::npos);
    EXPECT_EQ(s.program.sites.size(), sites);
}

// The report's sources: every file's @Source annotations and comments, the
// main file's first, imports included (rules by their name, attrs qualified).
TEST(Citations, ComeFromTheMainFileAndItsImports) {
    namespace fs = std::filesystem;
    fs::path dir = fs::temp_directory_path() / ("coniectura_citations_" + std::to_string(getpid()));
    fs::create_directories(dir);
    std::ofstream(dir / "lib.cga") << "@Source(\"Vitruvius VI.3\")\n"
                                      "attr ratio = 1.5\n"
                                      "// the hall\n"
                                      "Hall -->\n"
                                      "    70%: A. // most often\n"
                                      "    else: B.\n";
    std::ofstream(dir / "main.cga") << "import vit : \"lib.cga\"\n"
                                       "import again : \"lib.cga\"\n"
                                       "@Source(\"survey 2019\")\n"
                                       "attr w =\n"
                                       "    50%: 1 // trench 4\n"
                                       "    else: 2\n"
                                       "Lot --> vit.Hall\n";
    base::DiagnosticSink sink;
    std::optional<Program> p = LoadProgram((dir / "main.cga").string(), sink);
    ASSERT_TRUE(p) << sink.ToString();
    std::vector<std::string> got;
    for (const Citation &c : p->citations) {
        got.push_back(c.subject + " | " + c.text + " | " +
                      fs::path(c.loc.ToString()).filename().string());
    }
    // The file imported twice is one module: cited once, under its first alias.
    std::vector<std::string> want = {
        "w | survey 2019 | main.cga:3:1",           "w | 50%: trench 4 | main.cga:5:5",
        "vit.ratio | Vitruvius VI.3 | lib.cga:1:1", "Hall | the hall | lib.cga:4:1",
        "Hall | 70%: most often | lib.cga:5:5",
    };
    EXPECT_EQ(got, want);
    fs::remove_all(dir);
}

}  // namespace
}  // namespace coniectura::eval
