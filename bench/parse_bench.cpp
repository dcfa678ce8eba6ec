// Parsing and compiling a large rule file: a generated street library of
// about 200 KB (many facade styles, each with its attrs, functions and rules,
// the way CityEngine libraries are written). Target: parse + compile ≤ 20 ms.

#include <benchmark/benchmark.h>

#include <cstdio>
#include <cstdlib>
#include <string>

#include "core/eval/compile.h"
#include "core/lang/parser.h"

namespace {

using namespace coniectura;

// One building type of the library: annotated attrs, functions with and
// without parameters, and rules using splits, comps, stochastic and case
// blocks. `i` makes every name unique.
void AppendBuildingType(std::string &out, int i) {
    std::string n = std::to_string(i);
    out += "// ---- building type " + n + " (street library)\n";
    out += "@Group(\"Type " + n + "\", " + n + ") @Order(1)\n@Range(min=2, max=12, stepsize=1)\n";
    out += "attr floors" + n + " = 40%: 3 35%: 4 else: 5\n";
    out += "@Enum(\"stucco\", \"brick\", \"stone\")\n@Description(\"wall finish of type " + n +
           "\")\n";
    out += "attr finish" + n + " = 50%: \"stucco\" 30%: \"brick\" else: \"stone\"\n";
    out += "@Distance @Range(min=0.8, max=2.4)\nattr winW" + n + " = 1.2 + " + n + " % 7 * 0.1\n";
    out += "@Color\nattr tint" + n + " = case finish" + n +
           " == \"brick\": \"#a0522d\" else: \"#e8dcc0\"\n";
    out += "const ground" + n + " = 4.2\n";
    out += "floorH" + n + " = 50%: 3.2 else: 3.4\n";
    out += "tileW" + n + "(w) = w / rint(w / (winW" + n + " + 1.1))\n";
    out += "ledge" + n + "(k, d) = case k > 2: d * 1.5 else: d\n";
    out += "Lot" + n + " --> extrude(ground" + n + " + floors" + n + " * floorH" + n +
           ")\n    Mass" + n + "\n";
    out += "Mass" + n + " --> comp(f){ front : Facade" + n + " | side : Side" + n +
           " | top : Roof" + n + " }\n";
    out += "Facade" + n + " --> split(y){ ground" + n + " : Ground" + n + " | { ~floorH" + n +
           " : Floor" + n + "(split.index) }* }\n";
    out += "Side" + n + " --> split(y){ { ~floorH" + n + " : Wall" + n + " }* }\n";
    out += "Floor" + n + "(k) --> split(x){ ~1 : Wall" + n + " | { ~tileW" + n +
           "(scope.sx) : Tile" + n + "(k) }* | ~1 : Wall" + n + " }\n";
    out += "Tile" + n + "(k) -->\n    case k == 0: split(x){ ~1 : Wall" + n + " | winW" + n +
           " : Door" + n + " | ~1 : Wall" + n + " }\n";
    out += "    else: split(x){ ~1 : Wall" + n + " | winW" + n + " : Window" + n +
           "(k) | ~1 : Wall" + n + " }\n";
    out += "Window" + n + "(k) --> split(y){ ~1 : Wall" + n + " | 1.6 : Glass" + n + " | ledge" +
           n + "(k, 0.3) : Sill" + n + " }\n";
    out += "Ground" + n + " --> 30%: split(x){ { ~4 : Shop" + n +
           " }* }\n    else: split(x){ { ~3 : Arch" + n + " }* }\n";
    out += "Shop" + n + " --> split(x){ 0.4 : Wall" + n + " | ~1 : Shopfront" + n +
           " | 0.4 : Wall" + n + " }\n";
    out += "Arch" + n + " --> s('1, '0.9, '1) center(x) Opening" + n + "\n";
    out += "Roof" + n + " --> case finish" + n + " == \"stone\": roofHip(30) RoofTiles" + n +
           "\n    else: roofGable(25) RoofTiles" + n + "\n";
    out += "Wall" + n + " --> color(tint" + n + ") Plaster" + n + ".\n";
    out += "Glass" + n + " --> color(\"#445566\") Pane" + n + ".\n";
    out += "Sill" + n + " --> t(0, 0, 0.1) Ledge" + n + ".\n";
    out += "Door" + n + " --> Portal" + n + ".\n\n";
}

const std::string &Library() {
    static const std::string text = [] {
        std::string s = "version \"2024.0\"\n// A generated street library.\n\n";
        for (int i = 0; s.size() < 200 * 1024; ++i) AppendBuildingType(s, i);
        return s;
    }();
    return text;
}

void BM_Parse(benchmark::State &state) {
    const std::string &text = Library();
    for (auto _ : state) {
        base::DiagnosticSink sink;
        std::optional<lang::Module> m = lang::Parse(text, "street_library.cga", sink);
        if (!m) {
            std::fprintf(stderr, "%s", sink.ToString().c_str());
            std::abort();
        }
        benchmark::DoNotOptimize(m);
    }
    state.SetBytesProcessed(static_cast<int64_t>(state.iterations() * text.size()));
    state.counters["KB"] = static_cast<double>(text.size()) / 1024.0;
}
BENCHMARK(BM_Parse)->Unit(benchmark::kMillisecond);

void BM_ParseAndCompile(benchmark::State &state) {
    const std::string &text = Library();
    size_t rules = 0;
    for (auto _ : state) {
        base::DiagnosticSink sink;
        std::optional<lang::Module> m = lang::Parse(text, "street_library.cga", sink);
        std::optional<eval::Program> p;
        if (m) p = eval::CompileModule(*m, sink);
        if (!p) {
            std::fprintf(stderr, "%s", sink.ToString().c_str());
            std::abort();
        }
        rules = p->rules.size();
        benchmark::DoNotOptimize(p);
    }
    state.SetBytesProcessed(static_cast<int64_t>(state.iterations() * text.size()));
    state.counters["KB"] = static_cast<double>(text.size()) / 1024.0;
    state.counters["rules"] = static_cast<double>(rules);
}
BENCHMARK(BM_ParseAndCompile)->Unit(benchmark::kMillisecond);

}  // namespace

BENCHMARK_MAIN();
