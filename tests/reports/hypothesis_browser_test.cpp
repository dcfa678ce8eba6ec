// The report's hypothesis browser (reports/browser.h): its data as the page
// carries it (quantised meshes, runs of element indices, frequencies and
// sources per key, attr values from samples.csv), the note in its place when
// three.js is not installed, and in headless Chromium with WebGL through
// SwiftShader (tools/node/browser-check.mjs): no console errors, no network,
// a canvas that is not blank, "next" changes the picture, a click on an
// element shows its key. The browser checks skip, saying why, when node,
// Chromium, playwright-core or the three.js bundle is missing.

#include <gtest/gtest.h>

#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <nlohmann/json.hpp>

#include "core/base/file_util.h"
#include "core/eval/interpreter.h"
#include "node_check.h"
#include "report_fixture.h"
#include "reports/browser.h"
#include "reports/html.h"
#include "reports/report.h"

namespace coniectura::reports {
namespace {

namespace fs = std::filesystem;
using testing::TempDir;

// Sets an environment variable for one scope.
struct ScopedEnv {
    std::string name, old;
    bool had = false;
    ScopedEnv(const std::string &n, const std::string &value) : name(n) {
        const char *v = std::getenv(n.c_str());
        had = v != nullptr;
        if (had) old = v;
        ::setenv(n.c_str(), value.c_str(), 1);
    }
    ~ScopedEnv() {
        if (had)
            ::setenv(name.c_str(), old.c_str(), 1);
        else
            ::unsetenv(name.c_str());
    }
};

// The rich study's tables (300 samples, 11 as seed) in `dir`/tables.
StudyTables RichTables(const TempDir &dir) {
    std::string tables = dir / "tables";
    fs::create_directories(tables);
    testing::WriteStudy(tables, testing::CompileRules(testing::kRichRules), 300, 11);
    base::DiagnosticSink sink;
    std::optional<StudyTables> t = ReadStudyTables(tables, sink);
    EXPECT_TRUE(t) << sink.ToString();
    return t ? std::move(*t) : StudyTables{};
}

nlohmann::json BrowserJson(const std::string &html) {
    const std::string open = "<script type=\"application/json\" id=\"hb-data\">";
    std::string s = testing::Between(html, open, "</script>");
    if (s.empty()) return nlohmann::json();
    return nlohmann::json::parse(s.substr(open.size()), nullptr, false);
}

std::string Le16(std::initializer_list<uint16_t> values) {
    std::string s;
    for (uint16_t v : values) s += static_cast<char>(v & 0xff), s += static_cast<char>(v >> 8);
    return s;
}

TEST(HypothesisBrowser, SaysSoInPlaceOfTheBrowserWhenThreeIsNotInstalled) {
    TempDir dir("hb_missing");
    ScopedEnv env("CONIECTURA_THREE_BUNDLE", dir / "no-such-bundle.js");
    ReportInput in;
    in.tables = RichTables(dir);
    auto data = std::make_shared<HypothesisBrowserData>();
    data->meshes.push_back({{0, 0, 0, 1, 0, 0, 0, 1, 0}, {0, 1, 2}});
    data->elements.push_back({"Lot/Body", "Body", "rich.cga:9:1", 0xffffff, 0});
    data->hypotheses.push_back({in.tables.samples.rows[0].index, 0, {}, {0}});
    in.browser = data;
    std::string html = RenderReport(in);
    std::string section = testing::Between(html, "<section id=\"browser\"", "</section>");
    EXPECT_NE(section.find("needs three.js, which is not installed"), std::string::npos) << section;
    EXPECT_NE(section.find("scripts/node-tools.sh"), std::string::npos);
    EXPECT_EQ(html.find("hb-data"), std::string::npos);
    EXPECT_NE(html.find("href=\"#browser\""), std::string::npos);  // in the contents

    in.browser.reset();  // no data: no section at all
    html = RenderReport(in);
    EXPECT_EQ(html.find("id=\"browser\""), std::string::npos);
    EXPECT_EQ(html.find("href=\"#browser\""), std::string::npos);
}

TEST(HypothesisBrowser, CarriesQuantisedMeshesElementRunsFrequenciesSourcesAndAttrs) {
    TempDir dir("hb_data");
    ASSERT_EQ(base::WriteFileAtomic(dir / "three.js", "var CONIECTURA_THREE = {};\n"), "");
    ScopedEnv env("CONIECTURA_THREE_BUNDLE", dir / "three.js");
    ReportInput in;
    in.tables = RichTables(dir);
    const ElementRow *bay = nullptr;
    for (const ElementRow &e : in.tables.elements) {
        if (!bay && e.key.find("Bay") != std::string::npos) bay = &e;
    }
    ASSERT_NE(bay, nullptr);
    in.citations = {{"Bay", "arch. source", "rich.cga:13:22"},
                    {"depth", "Vitruvius", "rich.cga:2:1"}};
    auto data = std::make_shared<HypothesisBrowserData>();
    // Bounds (0, 0, 0)–(10, 5, 2): both corners are exact, the middle rounds.
    data->meshes.push_back({{0, 0, 0, 10, 5, 2, 5, 2.5f, 1}, {0, 1, 2}});
    data->meshes.push_back({{10, 5, 2, 0, 0, 0, 10, 0, 0}, {2, 1, 0}});
    data->elements.push_back({bay->key, bay->label, "rich.cga:13:9", 0x336699, 0});
    data->elements.push_back({"Lot/Nowhere", "Nowhere", "rich.cga:1:1", 0xffffff, 1});
    data->elements.push_back({bay->key, bay->label, "rich.cga:13:9", 0x336699, 1});
    // The second hypothesis has the roof "hip <&\">", which needs escaping.
    const SampleRow &s0 = in.tables.samples.rows[0];
    auto hip = std::find_if(
        in.tables.samples.rows.begin() + 1, in.tables.samples.rows.end(), [](const SampleRow &r) {
            return std::find(r.cells.begin(), r.cells.end(), "hip <&\">") != r.cells.end();
        });
    ASSERT_NE(hip, in.tables.samples.rows.end());
    const SampleRow &s1 = *hip;
    data->hypotheses.push_back({s0.index, -3.5, {"most typical"}, {0, 1, 2}});
    data->hypotheses.push_back({s1.index, NAN, {}, {2, 0, 1}});
    data->sortAttr = "depth";
    in.browser = data;
    std::string html = RenderReport(in);
    nlohmann::json j = BrowserJson(html);
    ASSERT_TRUE(j.is_object()) << testing::Between(html, "<section id=\"browser\"", "</script>");

    EXPECT_EQ(j["positions"], Base64(Le16({0, 0, 0, 65535, 65535, 65535, 32768, 32768, 32768, 65535,
                                           65535, 65535, 0, 0, 0, 65535, 0, 0})));
    EXPECT_EQ(j["indexBytes"], 2);
    EXPECT_EQ(j["indices"], Base64(Le16({0, 1, 2, 2, 1, 0})));
    EXPECT_EQ(j["meshes"], nlohmann::json({0, 3, 0, 3, 3, 3, 3, 3}));
    EXPECT_EQ(j["origin"], nlohmann::json({0.0, 0.0, 0.0}));
    EXPECT_DOUBLE_EQ(j["scale"][0].get<double>(), 10.0 / 65535);
    EXPECT_EQ(j["triangles"], 2);

    // Keys, labels and rules once each; frequencies per key from elements.csv.
    EXPECT_EQ(j["keys"], nlohmann::json({bay->key, "Lot/Nowhere"}));
    EXPECT_EQ(j["elements"]["key"], nlohmann::json({0, 1, 0}));
    EXPECT_EQ(j["elements"]["mesh"], nlohmann::json({0, 1, 1}));
    EXPECT_EQ(j["elements"]["color"], nlohmann::json({0x336699, 0xffffff, 0x336699}));
    EXPECT_EQ(j["rules"], nlohmann::json({"rich.cga:13:9", "rich.cga:1:1"}));
    const nlohmann::json &info = j["keyInfo"][0];
    EXPECT_EQ(info["f"].get<double>(), bay->frequency);
    EXPECT_EQ(info["lo"].get<double>(), bay->wilsonLo);
    EXPECT_EQ(info["hi"].get<double>(), bay->wilsonHi);
    EXPECT_EQ(info["k"], bay->samples);
    EXPECT_EQ(info["cites"], nlohmann::json({0}));
    EXPECT_FALSE(j["keyInfo"][1].contains("f"));  // not in elements.csv
    EXPECT_EQ(j["citations"],
              nlohmann::json::parse(R"([{"text":"arch. source","loc":"rich.cga:13:22","id":1}])"));

    // Hypotheses: runs of element indices, attr values and seeds from samples.csv.
    EXPECT_EQ(j["hypotheses"][0]["runs"], nlohmann::json({0, 3}));
    EXPECT_EQ(j["hypotheses"][1]["runs"], nlohmann::json({2, 1, 0, 2}));
    EXPECT_EQ(j["hypotheses"][0]["sample"], s0.index);
    EXPECT_EQ(j["hypotheses"][0]["logp"], -3.5);
    EXPECT_TRUE(j["hypotheses"][1]["logp"].is_null());
    EXPECT_EQ(j["hypotheses"][0]["roles"], nlohmann::json({"most typical"}));
    EXPECT_EQ(j["hypotheses"][1]["values"], s1.cells);
    char seed[24];
    std::snprintf(seed, sizeof seed, "%016llx", static_cast<unsigned long long>(s0.seed));
    EXPECT_EQ(j["hypotheses"][0]["seed"], seed);
    EXPECT_EQ(j["columns"], in.tables.samples.columns);
    EXPECT_EQ(j["sort"], "depth");
    EXPECT_EQ(j["n"], in.tables.summary.accepted);

    // The roof value "hip <&\">" cannot close the data's <script>.
    std::string section = testing::Between(html, "id=\"hb-data\">", "</script>");
    EXPECT_EQ(section.find('<', 1), std::string::npos);
    EXPECT_NE(section.find("\\u003c&"), std::string::npos);
    EXPECT_NE(html.find("var CONIECTURA_THREE = {};"), std::string::npos);  // the bundle, inline
    EXPECT_NE(html.find("window.coniecturaBrowser"), std::string::npos);    // the script
}

// ---- in headless Chromium ----

using Check = testing::NodeCheck;

std::string MissingTool() {
    if (std::string missing = testing::MissingNodeTool(); !missing.empty()) return missing;
    if (!fs::exists(ThreeBundlePath()))
        return "no three.js bundle at " + ThreeBundlePath() + ": run scripts/node-tools.sh";
    return "";
}

Check RunBrowserCheck(const std::string &report, const std::string &screenshot) {
    return testing::RunNodeCheck("browser-check.mjs", report, "--screenshot '" + screenshot + "'",
                                 screenshot + ".stderr");
}

// The first `count` accepted hypotheses of the rich study, re-derived from
// their seeds, each leaf its own mesh (no sharing: the report need not know).
std::shared_ptr<HypothesisBrowserData> Derived(const StudyTables &t, size_t count) {
    eval::Program program = testing::CompileRules(testing::kRichRules);
    std::vector<eval::InitialShape> shapes = {testing::Mass(12, 8, 10)};
    auto data = std::make_shared<HypothesisBrowserData>();
    for (const SampleRow &row : t.samples.rows) {
        if (row.status != SampleStatus::Ok || data->hypotheses.size() == count) continue;
        eval::Interpreter interp(program);
        eval::DeriveOptions o;
        o.seed = row.seed;
        eval::DeriveResult r = interp.Derive(shapes, o);
        EXPECT_TRUE(r.ok) << r.failure.ToString();
        BrowserHypothesis h{row.index, -static_cast<double>(data->hypotheses.size()), {}, {}};
        for (const geom::Leaf &leaf : r.model.leaves) {
            BrowserMesh m;
            for (uint32_t v = leaf.firstVertex; v < leaf.firstVertex + leaf.vertexCount; ++v) {
                const glm::vec3 &p = r.model.mesh.positions[v];
                m.positions.insert(m.positions.end(), {p.x, p.y, p.z});
            }
            for (uint32_t i = leaf.firstIndex; i < leaf.firstIndex + leaf.indexCount; ++i)
                m.indices.push_back(r.model.mesh.indices[i] - leaf.firstVertex);
            h.elements.push_back(static_cast<uint32_t>(data->elements.size()));
            data->elements.push_back({leaf.key, leaf.label, leaf.ruleLoc, 0xcccccc,
                                      static_cast<uint32_t>(data->meshes.size())});
            data->meshes.push_back(std::move(m));
        }
        data->hypotheses.push_back(std::move(h));
    }
    return data;
}

TEST(HypothesisBrowserInChromium, OrbitsStepsColoursFiltersAndShowsTheClickedKey) {
    std::string missing = MissingTool();
    if (!missing.empty()) GTEST_SKIP() << missing;
    TempDir dir("hb_chromium");
    ReportInput in;
    in.title = "Atrium house: the hypothesis browser";
    in.tables = RichTables(dir);
    in.citations = {{"Bay", "arch. source", "rich.cga:13:22"}};
    in.browser = Derived(in.tables, 8);
    ASSERT_EQ(in.browser->hypotheses.size(), 8u);
    ASSERT_EQ(WriteReport(in, dir / "report.html"), "");

    Check c = RunBrowserCheck(dir / "report.html", dir / "canvas.png");
    ASSERT_FALSE(c.result.is_discarded()) << "browser-check printed no JSON:\n" << c.output;
    const nlohmann::json &r = c.result;
    EXPECT_EQ(c.status, 0) << c.output;
    EXPECT_TRUE(r["consoleErrors"].empty()) << r["consoleErrors"].dump(2);
    EXPECT_TRUE(r["pageErrors"].empty()) << r["pageErrors"].dump(2);
    EXPECT_TRUE(r["blockedRequests"].empty()) << r["blockedRequests"].dump(2);
    EXPECT_GT(r["canvas"]["foregroundFraction"].get<double>(), 0.02) << r["canvas"].dump();
    EXPECT_GE(r["canvas"]["colours"].get<int>(), 8) << r["canvas"].dump();
    // The first shown is the first in sample order; next is the second.
    EXPECT_EQ(r["next"]["before"], in.browser->hypotheses[0].sample);
    EXPECT_EQ(r["next"]["after"], in.browser->hypotheses[1].sample);
    EXPECT_GT(r["next"]["differingFraction"].get<double>(), 0.005) << r["next"].dump();
    EXPECT_FALSE(r["click"]["expected"].is_null()) << r["click"].dump();
    EXPECT_EQ(r["click"]["shown"], r["click"]["expected"]) << r["click"].dump();
    EXPECT_GT(r["frequency"]["differingFraction"].get<double>(), 0.005);
    EXPECT_EQ(r["filter"]["total"], 8) << r["filter"].dump();
    EXPECT_LT(r["filter"]["shown"].get<int>(), 8) << r["filter"].dump();
    EXPECT_EQ(r["filter"]["cleared"], 8);
}

// The check is not vacuous: a bundle that throws fails it.
TEST(HypothesisBrowserInChromium, CheckFailsWhenTheScriptsFail) {
    std::string missing = MissingTool();
    if (!missing.empty()) GTEST_SKIP() << missing;
    TempDir dir("hb_broken");
    ASSERT_EQ(base::WriteFileAtomic(dir / "three.js", "throw new Error('broken bundle');\n"), "");
    ScopedEnv env("CONIECTURA_THREE_BUNDLE", dir / "three.js");
    ReportInput in;
    in.tables = RichTables(dir);
    in.browser = Derived(in.tables, 2);
    ASSERT_EQ(WriteReport(in, dir / "report.html"), "");
    Check c = RunBrowserCheck(dir / "report.html", dir / "canvas.png");
    ASSERT_FALSE(c.result.is_discarded()) << c.output;
    EXPECT_EQ(c.status, 1) << c.output;
    EXPECT_FALSE(c.result["pageErrors"].empty()) << c.output;
    EXPECT_FALSE(c.result["started"].get<bool>()) << c.output;
}

}  // namespace
}  // namespace coniectura::reports
