// The results summary at the top of the report: sentences made from the
// numbers, each linked to its table. A golden summary for the listing-3 study
// (studies/listing3_windows.toml: its rules, shape, seed and N) pins the
// wording and the numbers; CONIECTURA_UPDATE_GOLDEN=1 rewrites it.

#include <gtest/gtest.h>

#include <cstdlib>

#include "core/base/file_util.h"
#include "core/eval/compile.h"
#include "report_fixture.h"
#include "reports/report.h"

namespace coniectura::reports {
namespace {

using testing::Between;
using testing::Count;
using testing::TempDir;

std::string Lines(const std::vector<SummarySentence> &sentences) {
    std::string s;
    for (const SummarySentence &x : sentences) s += x.text + " -> #" + x.anchor + "\n";
    return s;
}

TEST(Summary, GoldenForTheListing3Study) {
    base::DiagnosticSink sink;
    std::optional<eval::Program> p =
        eval::LoadProgram(std::string(CONIECTURA_SOURCE_DIR) + "/rules/paper/listing3.cga", sink);
    ASSERT_TRUE(p) << sink.ToString();
    TempDir dir("summary_listing3");
    eval::InitialShape mass = testing::Mass(20, 12, 15);
    mass.name = "mass";
    testing::WriteStudy(dir.path.string(), *p, 1000, 2026, "", mass, "listing3.cga");
    std::optional<StudyTables> t = ReadStudyTables(dir.path.string(), sink);
    ASSERT_TRUE(t) << sink.ToString();
    ReportInput in;
    in.title = "Listing 3: window heights";
    in.question =
        "Do the sampled buildings honour the declared 60/20/20 % window heights, and "
        "which facade elements are certain?";
    in.tables = std::move(*t);
    std::string got = Lines(SummarizeResults(in));
    const std::string golden =
        std::string(CONIECTURA_SOURCE_DIR) + "/tests/reports/golden/listing3_summary.txt";
    if (std::getenv("CONIECTURA_UPDATE_GOLDEN")) {
        ASSERT_EQ(base::WriteFileAtomic(golden, got), "");
    }
    EXPECT_EQ(got, base::ReadFile(golden).value_or("(no golden file " + golden + ")"));

    // In the page: one list item per sentence, each linking to a section that exists.
    std::string html = RenderReport(in);
    std::string summary = Between(html, "<section id=\"summary\"", "</section>");
    std::vector<SummarySentence> sentences = SummarizeResults(in);
    EXPECT_EQ(Count(summary, "<li>"), sentences.size());
    for (const SummarySentence &s : sentences) {
        EXPECT_NE(summary.find("href=\"#" + s.anchor + "\""), std::string::npos) << s.anchor;
        EXPECT_NE(html.find("<section id=\"" + s.anchor + "\""), std::string::npos) << s.anchor;
    }
    EXPECT_LT(html.find("<section id=\"summary\""), html.find("<section id=\"provenance\""));
}

// With evidence: what it changed, and the prior-versus-posterior plots it links to.
TEST(Summary, SaysWhatTheEvidenceChangedAndWhichTestsFail) {
    TempDir dir("summary_evidence");
    eval::Program p = testing::CompileRules(testing::kRichRules);
    testing::WriteStudy(dir.path.string(), p, 400, 7, "count(\"Door\") >= 1 && storeys >= 2");
    base::DiagnosticSink sink;
    std::optional<StudyTables> t = ReadStudyTables(dir.path.string(), sink);
    ASSERT_TRUE(t) << sink.ToString();
    ReportInput in;
    in.tables = std::move(*t);
    std::string got = Lines(SummarizeResults(in));
    // storeys = 1 is ruled out: declared 50 %, observed 0 %.
    EXPECT_NE(got.find("storeys = 1 from 50 % declared to 0 %"), std::string::npos) << got;
    EXPECT_NE(got.find("-> #prior-posterior"), std::string::npos) << got;
    EXPECT_NE(got.find("goodness-of-fit tests find frequencies that differ"), std::string::npos)
        << got;
    EXPECT_NE(got.find("failed to evaluate"), std::string::npos) << got;
    EXPECT_NE(got.find("division by zero"), std::string::npos) << got;
    std::string html = RenderReport(in);
    std::string section = Between(html, "<section id=\"prior-posterior\"", "</section>");
    ASSERT_FALSE(section.empty());
    // roof and storeys declare probabilities; storeys moved most, so it comes first.
    EXPECT_EQ(Count(section, "<svg class=\"plot prior-posterior\""), 2u);
    EXPECT_LT(section.find("<code>storeys</code>"), section.find("<code>roof</code>"));
    // Three values of storeys, each with a prior marker, the ruled-out one too.
    std::string storeys = Between(section, "<code>storeys</code>", "</svg>");
    EXPECT_EQ(Count(storeys, "<circle class=\"prior\""), 3u + 1u);  // + the legend
    EXPECT_EQ(Count(storeys, "<circle class=\"posterior\""), 3u + 1u);
}

}  // namespace
}  // namespace coniectura::reports
