// The report in a real browser: headless Chromium (Debian's `chromium`),
// driven by tools/node/report-check.mjs through playwright-core, loads
// report.html with no console errors, no network requests, a loaded contact
// sheet, a working table script, a layout that reads at 1400 and 800 px and a
// non-blank screenshot; an embedded report copied alone to an empty folder
// still shows every image; and Chromium prints it to a PDF
// (scripts/report-pdf.sh) with pages and the report's text. Skips, saying
// why, when node, Chromium or playwright-core is not installed (the PDF's text
// check when pdftotext is not).

#include <gtest/gtest.h>

#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <iostream>
#include <nlohmann/json.hpp>

#include "core/base/file_util.h"
#include "node_check.h"
#include "report_fixture.h"
#include "reports/report.h"
#include "sampler/compare.h"

namespace coniectura::reports {
namespace {

namespace fs = std::filesystem;
using testing::TempDir;

using testing::Chromium;
using Check = testing::NodeCheck;

std::string MissingTool() {
    return testing::MissingNodeTool();
}

// The page objects of a PDF: "/Type /Page" (with or without the space) not
// followed by "s" (the page tree is /Pages).
size_t PageObjects(const std::string &pdf) {
    size_t n = 0;
    for (const char *needle : {"/Type /Page", "/Type/Page"}) {
        std::string nd = needle;
        for (size_t at = pdf.find(nd); at != std::string::npos; at = pdf.find(nd, at + 1)) {
            n += at + nd.size() >= pdf.size() || pdf[at + nd.size()] != 's';
        }
    }
    return n;
}

Check RunCheck(const std::string &report, const std::string &screenshot,
               const std::string &fullPage, const std::string &extra = "") {
    return testing::RunNodeCheck(
        "report-check.mjs", report,
        "--screenshot '" + screenshot + "' --full-page '" + fullPage + "' " + extra,
        screenshot + ".stderr");
}

// A report of the rich study with a contact sheet, two frequency maps and a
// chosen hypothesis, in both image modes.
class BrowserTest : public ::testing::TestWithParam<ImageMode> {};

TEST_P(BrowserTest, ReportLoadsWithoutErrorsAndShowsTheContactSheet) {
    std::string missing = MissingTool();
    if (!missing.empty()) GTEST_SKIP() << missing;

    bool embed = GetParam() == ImageMode::Embed;
    TempDir dir(embed ? "browser_embed" : "browser_link");
    std::string tables = dir / "tables";
    fs::create_directories(tables);
    testing::WriteStudy(tables, testing::CompileRules(testing::kRichRules), 300, 11,
                        "count(\"Door\") >= 1");
    base::DiagnosticSink sink;
    std::optional<StudyTables> t = ReadStudyTables(tables, sink);
    ASSERT_TRUE(t) << sink.ToString();

    ASSERT_EQ(base::WriteFileAtomic(dir / "contact_sheet.png", testing::MakePng(720, 300)), "");
    ASSERT_EQ(base::WriteFileAtomic(dir / "freq_Window.png", testing::MakePng(320, 240)), "");
    ASSERT_EQ(base::WriteFileAtomic(dir / "variability.png", testing::MakePng(320, 240)), "");
    ReportInput in;
    in.title = "Atrium house: window and door hypotheses";
    in.question = "Which bays held windows, and how deep was the atrium?";
    in.tables = std::move(*t);
    in.images.contactSheet = ReportImage{dir / "contact_sheet.png", "12 of 300 hypotheses", ""};
    in.images.frequencyMaps = {{dir / "freq_Window.png", "P(Window), 0–1", ""},
                               {dir / "variability.png", "Variability", ""}};
    in.imageMode = GetParam();
    in.reportDir = dir.path.string();
    in.citations = {{"Bay", "arch. source", "rich.cga:13:22"},
                    {"storeys", "excavation report 1978, trench B", "rich.cga:4:1"},
                    {"depth", "Vitruvius VI.3: atrium depth", "rich.cga:2:1"}};
    in.provenance.started = "2026-01-01T10:00:00Z";
    in.provenance.finished = "2026-01-01T10:00:02Z";
    in.files = {{"tables/elements.csv", "every element"}};
    // A comparison with a study of other branch probabilities: its table must
    // read at 800 px too.
    std::string rules = testing::kRichRules;
    rules.replace(rules.find("40%: Window"), 11, "60%: Window");
    rules.replace(rules.find("30%: Door"), 9, "10%: Door");
    fs::create_directories(dir / "other");
    testing::WriteStudy(dir / "other", testing::CompileRules(rules), 300, 12,
                        "count(\"Door\") >= 1");
    std::string error;
    std::vector<sampler::ComparisonRow> rows =
        sampler::CompareStudies(tables, dir / "other", error);
    ASSERT_EQ(error, "");
    in.comparison = Comparison{"window study", "fewer doors", rows};
    ASSERT_EQ(WriteReport(in, dir / "report.html"), "");

    // Embedded: the report alone, copied to an empty folder, is the whole report.
    std::string report = dir / "report.html";
    if (embed) {
        fs::create_directories(dir / "alone");
        fs::copy_file(report, dir / "alone/report.html");
        report = dir / "alone/report.html";
    }
    fs::create_directories(dir / "shots");
    Check c =
        RunCheck(report, dir / "screenshot.png", dir / "full_page.png",
                 "--layout-shots '" + (dir / "shots") + "'" + (embed ? " --self-contained" : ""));
    ASSERT_FALSE(c.result.is_discarded()) << "report-check printed no JSON:\n" << c.output;
    const nlohmann::json &r = c.result;
    EXPECT_EQ(c.status, 0) << c.output;
    EXPECT_TRUE(r["consoleErrors"].empty()) << r["consoleErrors"].dump(2);
    EXPECT_TRUE(r["pageErrors"].empty()) << r["pageErrors"].dump(2);
    EXPECT_TRUE(r["blockedRequests"].empty()) << r["blockedRequests"].dump(2);
    EXPECT_TRUE(r["contactSheet"]["loaded"].get<bool>()) << r["contactSheet"].dump();
    EXPECT_EQ(r["contactSheet"]["naturalWidth"], 720);
    EXPECT_EQ(r["images"]["total"], 3);
    EXPECT_EQ(r["images"]["loaded"], 3);
    if (embed) {
        EXPECT_TRUE(r["images"]["notEmbedded"].empty()) << r["images"].dump();
    }
    EXPECT_GT(r["screenshot"]["foregroundFraction"].get<double>(), 0.02);
    EXPECT_GE(r["screenshot"]["colours"].get<int>(), 8);
    for (const char *k :
         {"sortAscending", "sortDescending", "filterHidesAll", "filterClearedShowsAll",
          "certainCollapsed", "showCertain", "hideCertain"}) {
        EXPECT_TRUE(r["interactions"].value(k, false)) << k << ": " << r["interactions"].dump();
    }
    // Tables that read at both widths: every cell measured, none over three
    // lines, nothing scrolled off, no horizontal scroll on the page.
    for (const char *width : {"1400", "800"}) {
        const nlohmann::json &l = r["layout"][width];
        ASSERT_TRUE(l.is_object()) << width << ": " << r["layout"].dump();
        EXPECT_GT(l["cellsMeasured"].get<int>(), 500) << width;
        EXPECT_TRUE(l["tallCells"].empty()) << width << ": " << l["tallCells"].dump(2);
        EXPECT_TRUE(l["overflowingTables"].empty()) << width << ": " << l.dump(2);
        EXPECT_LE(l["pageScrollWidth"].get<int>(), l["clientWidth"].get<int>()) << width;
        EXPECT_TRUE(fs::exists(dir / ("shots/layout-" + std::string(width) + ".png")));
    }
    EXPECT_TRUE(fs::exists(dir / "screenshot.png"));
    if (!embed) return;

    // Printed by headless Chromium: a PDF with pages and the report's text.
    std::string pdf = dir / "report.pdf";
    std::string cmd = "CHROMIUM='" + Chromium() + "' '" + CONIECTURA_SOURCE_DIR +
                      "/scripts/report-pdf.sh' '" + report + "' '" + pdf + "' >'" +
                      (dir / "pdf.log") + "' 2>&1";
    ASSERT_EQ(std::system(cmd.c_str()), 0) << base::ReadFile(dir / "pdf.log").value_or("");
    std::string bytes = base::ReadFile(pdf).value_or("");
    ASSERT_EQ(bytes.rfind("%PDF-", 0), 0u) << "not a PDF";
    size_t pages = PageObjects(bytes);
    EXPECT_GT(pages, 1u) << "the report fits on one page?";
    if (std::system("command -v pdftotext >/dev/null 2>&1") != 0) {
        std::cout << "[  SKIPPED ] the PDF's text: pdftotext not found (Debian's poppler-utils)\n";
        return;
    }
    std::string text = dir / "report.txt";
    ASSERT_EQ(std::system(("pdftotext -layout '" + pdf + "' '" + text + "'").c_str()), 0);
    std::string words = base::ReadFile(text).value_or("");
    EXPECT_NE(words.find("Atrium house: window and door hypotheses"), std::string::npos)
        << words.substr(0, 2000);
    EXPECT_NE(words.find("Results in brief"), std::string::npos);
    EXPECT_NE(words.find("Goodness of fit"), std::string::npos);
    EXPECT_NE(words.find("excavation report 1978, trench B"), std::string::npos);
}

// The check is not vacuous: a script error, a network request and a broken
// contact sheet each fail it.
TEST(BrowserCheck, FailsOnScriptErrorsRequestsAndBrokenImages) {
    std::string missing = MissingTool();
    if (!missing.empty()) GTEST_SKIP() << missing;
    TempDir dir("browser_broken");
    ASSERT_EQ(base::WriteFileAtomic(
                  dir / "report.html",
                  "<!DOCTYPE html><html lang=\"en\"><head><meta charset=\"utf-8\"><title>x</title>"
                  "<link rel=\"icon\" href=\"data:,\"></head><body><h1>Broken</h1>"
                  "<figure class=\"contact-sheet\"><img src=\"missing.png\" alt=\"sheet\"></figure>"
                  "<img src=\"http://example.invalid/x.png\" alt=\"remote\">"
                  "<script>undefinedFunction();</script></body></html>\n"),
              "");
    Check c = RunCheck(dir / "report.html", dir / "screenshot.png", dir / "full_page.png");
    ASSERT_FALSE(c.result.is_discarded()) << c.output;
    EXPECT_EQ(c.status, 1) << c.output;
    EXPECT_FALSE(c.result["ok"].get<bool>());
    EXPECT_FALSE(c.result["pageErrors"].empty()) << c.output;
    EXPECT_FALSE(c.result["blockedRequests"].empty()) << c.output;
    EXPECT_FALSE(c.result["contactSheet"]["loaded"].get<bool>()) << c.output;
}

INSTANTIATE_TEST_SUITE_P(ImageModes, BrowserTest,
                         ::testing::Values(ImageMode::Embed, ImageMode::Link),
                         [](const auto &info) {
                             return info.param == ImageMode::Embed ? "Embedded" : "Linked";
                         });

}  // namespace
}  // namespace coniectura::reports
