// Attr overrides (`--set`, a study's [attrs]) against the rules' annotations,
// string values as CityEngine's inspector takes them, styles and workspaces.

#include <filesystem>
#include <string>

#include <gtest/gtest.h>

#include "core/base/file_util.h"
#include "tests/studies/command.h"

namespace {

using coniectura::testing::Coniectura;
using coniectura::testing::Result;
using Overrides = coniectura::testing::ScratchDir;

std::string Read(const std::string &path) {
    return coniectura::base::ReadFile(path).value_or("");
}

size_t Count(const std::string &text, const std::string &what) {
    size_t n = 0;
    for (size_t at = text.find(what); at != std::string::npos; at = text.find(what, at + 1)) ++n;
    return n;
}

const char *kRules =
    "@Enum(4, 6)\nattr nCols = 4\n"
    "@Range(min=1, max=3)\nattr floors = 2\n"
    "@Range(min=0, max=10, restricted=false)\nattr free = 1\n"
    "@Enum(\"gable\", \"hip\")\nattr roofType = \"gable\"\n"
    "@StartRule\nLot --> split(x){ ~1 : Col }* \n"
    "Col --> case roofType == \"hip\": Hip. else: Gable.\n";

TEST_F(Overrides, RestrictedEnumAndRangeRejectOtherValues) {
    std::string rules = Write("r.cga", kRules);
    std::string base = "derive " + rules + " --lot 12x4 -o " + Path("m.glb") + " --set ";
    Result r = Coniectura(base + "nCols=5");
    EXPECT_EQ(r.code, 65) << r.output;
    EXPECT_NE(r.output.find("--set nCols=5:1:1: error: 5 is not a value of 'nCols': its @Enum (" +
                            rules + ":1:1) allows 4, 6 (restricted=false allows others)"),
              std::string::npos)
        << r.output;
    r = Coniectura(base + "floors=4");
    EXPECT_EQ(r.code, 65) << r.output;
    EXPECT_NE(r.output.find("error: 4 is not in the range of 'floors'"), std::string::npos)
        << r.output;
    r = Coniectura(base + "'floors=50%: 2 else: -1'");  // each alternative is checked
    EXPECT_NE(r.output.find("--set floors=50%: 2 else: -1:1:14: error: -1 is not in the range"),
              std::string::npos)
        << r.output;
    EXPECT_EQ(Coniectura(base + "nCols=6").code, 0);
    EXPECT_EQ(Coniectura(base + "free=20").code, 0);         // restricted=false
    EXPECT_EQ(Coniectura(base + "floors=3").code, 0);        // the bounds are allowed
    EXPECT_EQ(Coniectura(base + "'nCols=floors'").code, 0);  // computed: not checked

    std::string study = Write("s.toml", "[study]\nrules = \"r.cga\"\nn = 4\n[attrs]\nnCols = 5\n");
    r = Coniectura("study check " + study);
    EXPECT_EQ(r.code, 65) << r.output;
    EXPECT_NE(r.output.find(study + ":5:9: error: 5 is not a value of 'nCols'"), std::string::npos)
        << r.output;
}

TEST_F(Overrides, AStringAttrTakesTheTextItself) {
    std::string rules = Write("r.cga", kRules);
    Result r = Coniectura("derive " + rules + " --lot 12x4 --set roofType=hip -o " + Path("m.glb") +
                          " --leaves " + Path("l.json"));
    ASSERT_EQ(r.code, 0) << r.output;
    std::string leaves = Read(Path("l.json"));
    EXPECT_GT(Count(leaves, "\"label\":\"Hip\""), 0u) << leaves;
    EXPECT_EQ(Count(leaves, "\"label\":\"Gable\""), 0u) << leaves;
    // Still checked against the @Enum.
    r = Coniectura("derive " + rules + " --set roofType=flat -o " + Path("m.glb"));
    EXPECT_NE(r.output.find("error: \"flat\" is not a value of 'roofType'"), std::string::npos)
        << r.output;
}

TEST_F(Overrides, StyleOptionAndStudyKeySelectAStyle) {
    std::string rules = Write("st.cga",
                              "attr h = 1\n@StartRule\nLot --> extrude(h) Mass.\n"
                              "style Tall\nattr h = 7\n");
    Result r = Coniectura("derive " + rules + " --lot 4x4 --style Tall -o " + Path("m.glb") +
                          " --leaves " + Path("l.json"));
    ASSERT_EQ(r.code, 0) << r.output;
    EXPECT_NE(Read(Path("l.json")).find("\"size\":[4.0,7.0,4.0]"), std::string::npos)
        << Read(Path("l.json"));
    r = Coniectura("check " + rules + " --style Low");
    EXPECT_EQ(r.code, 65);
    EXPECT_NE(r.output.find("error: no style 'Low' in " + rules + " (styles: Tall)"),
              std::string::npos)
        << r.output;
    std::string study = Write("s.toml", "[study]\nrules = \"st.cga\"\nstyle = \"Low\"\nn = 4\n");
    r = Coniectura("study check " + study);
    EXPECT_EQ(r.code, 65) << r.output;
    EXPECT_NE(r.output.find("no style 'Low'"), std::string::npos) << r.output;
}

TEST_F(Overrides, ImportsResolveInTheProjectAndTheWorkspace) {
    namespace fs = std::filesystem;
    fs::create_directories(dir_ / "ws/Proj/rules/sub");
    fs::create_directories(dir_ / "ws/Lib/rules");
    Write("ws/Proj/.project", "");
    Write("ws/Lib/rules/lib.cga", "Hall --> Room.\n");
    Write("ws/Proj/rules/walls.cga", "Wall --> Stone.\n");
    std::string main = Write("ws/Proj/rules/sub/main.cga",
                             "import lib : \"/Lib/rules/lib.cga\"\n"   // workspace-absolute
                             "import w : \"rules/walls.cga\"\n"        // project-relative
                             "import w2 : \"Proj/rules/walls.cga\"\n"  // in the workspace
                             "Lot --> lib.Hall w.Wall w2.Wall\n");
    Result r = Coniectura("check " + main);
    EXPECT_EQ(r.code, 0) << r.output;
    r = Coniectura("check " + main + " --workspace " + Path("elsewhere"));
    EXPECT_EQ(r.code, 65) << r.output;
    EXPECT_NE(r.output.find(main +
                            ":1:1: error: cannot read imported file '/Lib/rules/lib.cga': "
                            "looked in " +
                            Path("elsewhere/Lib/rules/lib.cga") +
                            " (No such file or directory); /Lib/rules/lib.cga (No such file or "
                            "directory)"),
              std::string::npos)
        << r.output;
    r = Coniectura("check " + Path("nope.cga"));
    EXPECT_NE(r.output.find("error: cannot read rule file '" + Path("nope.cga") +
                            "': No such file or directory"),
              std::string::npos)
        << r.output;
}

}  // namespace
