// End-to-end tests of what the command refuses to read: inputs that are not
// regular files or exceed the size limit, imports outside the project, files
// an asset names outside the asset roots, imports that nest too deep or
// would expand exponentially (issue 21).
#include <cmath>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <string>

#include <gtest/gtest.h>

#include "core/base/file_util.h"
#include "tests/studies/command.h"

namespace {

namespace fs = std::filesystem;

using coniectura::testing::Coniectura;
using coniectura::testing::Result;
using Bounded = coniectura::testing::ScratchDir;

bool Has(const Result &r, const std::string &text) {
    return r.output.find(text) != std::string::npos;
}

TEST_F(Bounded, RuleFilesMustBeRegularFiles) {
    Result r = Coniectura("check /dev/zero");
    EXPECT_EQ(r.code, 65) << r.output;
    EXPECT_TRUE(Has(r, "cannot read rule file '/dev/zero': is not a regular file")) << r.output;
    r = Coniectura("check " + dir_.string());
    EXPECT_EQ(r.code, 65) << r.output;
    EXPECT_TRUE(Has(r, "is a directory")) << r.output;
    r = Coniectura("fmt /dev/zero");
    EXPECT_EQ(r.code, 65) << r.output;
    EXPECT_TRUE(Has(r, "/dev/zero: error: cannot read file: is not a regular file")) << r.output;
}

TEST_F(Bounded, ImportsStayInsideTheProject) {
    std::string f = Write("z.cga", "import z : \"/dev/zero\"\nLot --> X.\n");
    Result r = Coniectura("check " + f);
    EXPECT_EQ(r.code, 65) << r.output;
    EXPECT_TRUE(Has(r, f + ":1:1: error: cannot read imported file '/dev/zero': looked in "
                           "/dev/zero (outside the importing file's folder"))
        << r.output;
    // A relative path out of the folder: refused, never read (its first
    // bytes never appear in a diagnostic).
    std::string up = "../../../../../../../../etc/passwd";
    std::string g = Write("p.cga", "import p : \"" + up + "\"\nLot --> X.\n");
    r = Coniectura("check " + g);
    EXPECT_EQ(r.code, 65) << r.output;
    EXPECT_TRUE(Has(r, g + ":1:1: error: cannot read imported file '" + up +
                           "': looked in /etc/passwd (outside"))
        << r.output;
    EXPECT_FALSE(Has(r, "root:")) << r.output;
    // An import that is a folder is no file either.
    fs::create_directories(dir_ / "lib.cga");
    std::string h = Write("d.cga", "import d : \"lib.cga\"\nLot --> X.\n");
    r = Coniectura("check " + h);
    EXPECT_EQ(r.code, 65) << r.output;
    EXPECT_TRUE(Has(r, "lib.cga (is a directory)")) << r.output;
}

TEST_F(Bounded, ImportsThatMultiplyHitTheModuleLimit) {
    // 12 files, each importing the next 4 times: 4^11 import instances. Each
    // file is parsed once and the instances stop at the module limit, so the
    // check ends at once with that error.
    for (int i = 1; i <= 12; ++i) {
        std::string text;
        if (i < 12) {
            for (const char *alias : {"a", "b", "c", "d"})
                text +=
                    "import " + std::string(alias) + " : \"f" + std::to_string(i + 1) + ".cga\"\n";
        }
        text += "attr h = " + std::to_string(i) + "\nR" + std::to_string(i) + " --> X.\n";
        Write("f" + std::to_string(i) + ".cga", text);
    }
    Result r = Coniectura("check " + Path("f1.cga"));
    EXPECT_EQ(r.code, 65) << r.output;
    EXPECT_TRUE(Has(r, "the imports expand to more than 1024 modules")) << r.output;
    // The same file under two names is two instances, with attrs of their own.
    std::string two =
        Write("two.cga",
              "import a : \"f12.cga\"\nimport b : \"f12.cga\"\n"
              "Lot --> split(x){ 1 : s(a.h, 0, 1) a.R12 | 1 : s(b.h, 0, 1) b.R12 }\n");
    r = Coniectura("derive " + two + " -o " + Path("two.glb") + " --leaves " + Path("two.json") +
                   " --set a.h=5");
    EXPECT_EQ(r.code, 0) << r.output;
    EXPECT_TRUE(Has(r, "derived 2 leaves")) << r.output;
    std::optional<std::string> leaves = coniectura::base::ReadFile(Path("two.json"));
    ASSERT_TRUE(leaves);
    EXPECT_NE(leaves->find("\"size\":[5.0,0.0,1.0]"), std::string::npos) << *leaves;
    EXPECT_NE(leaves->find("\"size\":[12.0,0.0,1.0]"), std::string::npos) << *leaves;
}

TEST_F(Bounded, ImportDepthIsALimitNotACycle) {
    for (int i = 1; i <= 20; ++i) {
        Write("d" + std::to_string(i) + ".cga",
              "import n : \"d" + std::to_string(i + 1) + ".cga\"\nR --> X.\n");
    }
    Write("d21.cga", "R --> X.\n");
    Result r = Coniectura("check " + Path("d1.cga"));
    EXPECT_EQ(r.code, 65) << r.output;
    EXPECT_TRUE(Has(
        r, Path("d17.cga") + ":1:1: error: import of 'd18.cga' is nested deeper than 16 imports"))
        << r.output;
    EXPECT_FALSE(Has(r, "cycle")) << r.output;
    Write("c1.cga", "import n : \"c2.cga\"\nR --> X.\n");
    Write("c2.cga", "import n : \"c1.cga\"\nR --> X.\n");
    r = Coniectura("check " + Path("c1.cga"));
    EXPECT_EQ(r.code, 65) << r.output;
    EXPECT_TRUE(Has(r, "import of 'c1.cga' forms a cycle")) << r.output;
}

TEST_F(Bounded, AnAssetNamesFilesOnlyInsideTheAssetRoots) {
    fs::create_directories(dir_ / "assets");
    const std::string quad = "v 0 0 0\nv 1 0 0\nv 1 1 0\nv 0 1 0\nf 1 2 3 4\n";
    Write("assets/passwd.obj", "mtllib ../../../../../../../../../etc/passwd\n" + quad);
    Write("assets/zero.obj", "mtllib ../../../../../../../../../dev/zero\n" + quad);
    Write("assets/ok.mtl", "newmtl red\nKd 1 0 0\n");
    Write("assets/ok.obj", "mtllib ok.mtl\nusemtl red\n" + quad);
    for (const char *name : {"passwd", "zero"}) {
        std::string f = Write(std::string(name) + ".cga",
                              "Lot --> i(\"assets/" + std::string(name) + ".obj\")\n");
        Result r = Coniectura("derive " + f + " -o " + Path("x.glb"));
        EXPECT_EQ(r.code, 65) << r.output;
        EXPECT_TRUE(Has(r, "lies outside the rule file's folder and the asset roots")) << r.output;
        EXPECT_FALSE(fs::exists(Path("x.glb")));
    }
    std::string ok = Write("ok.cga", "Lot --> i(\"assets/ok.obj\")\n");
    Result r = Coniectura("derive " + ok + " -o " + Path("ok.glb"));
    EXPECT_EQ(r.code, 0) << r.output;
}

TEST_F(Bounded, ObjFacesOfMoreThan255VerticesAreRefused) {
    fs::create_directories(dir_ / "assets");
    std::string obj, face = "f";
    for (int k = 0; k < 300; ++k) {
        double a = 6.283185307179586 * k / 300;
        obj += "v " + std::to_string(std::cos(a)) + " " + std::to_string(std::sin(a)) + " 0\n";
        face += " " + std::to_string(k + 1);
    }
    Write("assets/disc.obj", obj + face + "\n");
    std::string f = Write("disc.cga", "Lot --> i(\"assets/disc.obj\")\n");
    Result r = Coniectura("derive " + f + " -o " + Path("x.glb"));
    EXPECT_EQ(r.code, 65) << r.output;
    EXPECT_TRUE(Has(r, "disc.obj:line 301: an OBJ face has 300 vertices (at most 255")) << r.output;
}

TEST_F(Bounded, StudyInputsAreCheckedWhereTheStudyNamesThem) {
    Write("r.cga", "Lot --> X.\n");
    std::string s = Write("zero.toml", "[study]\nrules = \"/dev/zero\"\nn = 2\n");
    Result r = Coniectura("study check " + s);
    EXPECT_EQ(r.code, 65) << r.output;
    EXPECT_TRUE(Has(r, s + ":2:9: error: cannot read rule file '/dev/zero': is not a regular"))
        << r.output;
    s = Write("dot.toml", "[study]\nrules = \".\"\nn = 2\n");
    r = Coniectura("study check " + s);
    EXPECT_EQ(r.code, 65) << r.output;
    EXPECT_TRUE(Has(r, s + ":2:9: error: cannot read rule file")) << r.output;
    EXPECT_TRUE(Has(r, "is a directory")) << r.output;
    s = Write("gone.toml",
              "[study]\nrules = \"r.cga\"\nn = 2\n[shapes]\nfootprints = \"nowhere.geojson\"\n");
    r = Coniectura("study check " + s);
    EXPECT_EQ(r.code, 65) << r.output;
    EXPECT_TRUE(Has(r, s + ":5:14: error: cannot read footprint file")) << r.output;
    s = Write("mass.toml", "[study]\nrules = \"r.cga\"\nn = 2\n[shapes]\nmass = \"1x0x2\"\n");
    r = Coniectura("study check " + s);
    EXPECT_EQ(r.code, 65) << r.output;
    EXPECT_TRUE(Has(r, s + ":5:8: error: mass ")) << r.output;
    EXPECT_FALSE(Has(r, "<command line>")) << r.output;
    s = Write("threads.toml", "[study]\nrules = \"r.cga\"\nthreads = 4294967297\n");
    r = Coniectura("study check " + s);
    EXPECT_EQ(r.code, 65) << r.output;
    EXPECT_TRUE(Has(r, s + ":3:11: error: 'threads' must be between 0 and 1024")) << r.output;
    for (const char *name : {"..", ".", "..."}) {
        s = Write("name.toml",
                  "[study]\nrules = \"r.cga\"\nname = \"" + std::string(name) + "\"\n");
        r = Coniectura("study check " + s);
        EXPECT_EQ(r.code, 65) << name << r.output;
        EXPECT_TRUE(Has(r, s + ":3:8: error: 'name' must be a plain folder name")) << r.output;
    }
}

TEST_F(Bounded, EmptyRuleFilesAndUnknownStartRulesAreLocated) {
    Result r = Coniectura("check " + Write("empty.cga", ""));
    EXPECT_EQ(r.code, 65) << r.output;
    EXPECT_TRUE(Has(r, Path("empty.cga") + ":1:1: error: the rule file is empty")) << r.output;
    r = Coniectura("derive " + Write("bom.cga", "\xEF\xBB\xBF\n// only a comment\n") + " -o " +
                   Path("x.glb"));
    EXPECT_EQ(r.code, 65) << r.output;
    EXPECT_TRUE(Has(r, Path("bom.cga") + ":1:1: error: the rule file holds no declaration"))
        << r.output;
    std::string rules = Write("r.cga", "Lot --> X.\n");
    r = Coniectura("derive " + rules + " --start Nope -o " + Path("x.glb"));
    EXPECT_EQ(r.code, 65) << r.output;
    EXPECT_TRUE(Has(r, "--start Nope:1:1: error: start rule 'Nope' is not a rule")) << r.output;
    std::string s = Write("s.toml", "[study]\nrules = \"r.cga\"\nstart = \"Nope\"\n");
    r = Coniectura("study check " + s);
    EXPECT_EQ(r.code, 65) << r.output;
    EXPECT_TRUE(Has(r, s + ":3:9: error: start rule 'Nope'")) << r.output;
    EXPECT_FALSE(fs::exists(Path("x.glb")));
}

TEST_F(Bounded, OptionsOutOfRangeAreUsageErrors) {
    std::string rules = Write("r.cga", "Lot --> X.\n");
    Result r =
        Coniectura("sample " + rules + " --n 2 --seed 99999999999999999999999 -o " + Path("s"));
    EXPECT_EQ(r.code, 64) << r.output;
    EXPECT_TRUE(Has(r, "--seed: Value 99999999999999999999999 not in range")) << r.output;
    r = Coniectura("derive " + rules + " --seed 18446744073709551615 -o " + Path("x.glb"));
    EXPECT_EQ(r.code, 0) << r.output;
    r = Coniectura("render " + rules + " --n 1 --eye 0,0,0 --target 0,0,0 -o " + Path("p"));
    EXPECT_EQ(r.code, 64) << r.output;
    EXPECT_TRUE(Has(r, "--eye/--target: camera eye and target coincide")) << r.output;
    r = Coniectura("render " + rules + " --n 1 --eye 0,10,0 --target 0,0,0 -o " + Path("p"));
    EXPECT_EQ(r.code, 64) << r.output;
    EXPECT_TRUE(Has(r, "parallel to the view direction")) << r.output;
    EXPECT_FALSE(fs::exists(Path("p")));
    r = Coniectura("stats gof --counts 1e30,5 --p .5,.5");
    EXPECT_EQ(r.code, 64) << r.output;
}

TEST_F(Bounded, AnOutputIsNeverAnInput) {
    const std::string text = "Lot --> X.\n";
    std::string rules = Write("r.cga", text);
    Result r = Coniectura("derive " + rules + " -o " + Path("x.glb") + " --leaves " + rules);
    EXPECT_EQ(r.code, 64) << r.output;
    EXPECT_TRUE(Has(r, "the output '" + rules + "' is the rule file")) << r.output;
    std::ifstream in(rules);
    EXPECT_EQ(std::string(std::istreambuf_iterator<char>(in), {}), text);
    Write("lib.cga", "R --> X.\n");
    std::string main = Write("m.cga", "import l : \"lib.cga\"\nLot --> l.R\n");
    r = Coniectura("derive " + main + " -o " + Path("lib.glb") + " --leaves " + Path("lib.cga"));
    EXPECT_EQ(r.code, 64) << r.output;
    EXPECT_TRUE(Has(r, "is an imported file")) << r.output;
    r = Coniectura("derive " + rules + " -o " + Path("x.glb") + " --leaves " + Path("x.glb"));
    EXPECT_EQ(r.code, 64) << r.output;
    EXPECT_TRUE(Has(r, "two outputs are the same file")) << r.output;
    r = Coniectura("derive " + rules + " -o " + Path("x.obj") + " --leaves " + Path("x.mtl"));
    EXPECT_EQ(r.code, 64) << r.output;
    EXPECT_FALSE(fs::exists(Path("x.glb")));
    EXPECT_FALSE(fs::exists(Path("x.obj")));
}

TEST_F(Bounded, TheOutputsOfACommandAppearTogetherOrNotAtAll) {
    std::string rules = Write("r.cga", "Lot --> X.\n");
    // The leaves cannot be written (no such folder): the model is not left.
    Result r =
        Coniectura("derive " + rules + " -o " + Path("x.glb") + " --leaves " + Path("none/y.json"));
    EXPECT_EQ(r.code, 74) << r.output;
    EXPECT_FALSE(fs::exists(Path("x.glb")));
    r = Coniectura("derive " + rules + " -o " + Path("x.obj") + " --leaves " + Path("none/y.json"));
    EXPECT_EQ(r.code, 74) << r.output;
    EXPECT_FALSE(fs::exists(Path("x.obj")));
    EXPECT_FALSE(fs::exists(Path("x.mtl")));
    for (const auto &e : fs::directory_iterator(dir_)) {
        EXPECT_EQ(e.path().string().find(".tmp."), std::string::npos) << e.path();
    }
    r = Coniectura("derive " + rules + " -o " + Path("x.obj") + " --leaves " + Path("y.json"));
    EXPECT_EQ(r.code, 0) << r.output;
    EXPECT_TRUE(fs::exists(Path("x.obj")) && fs::exists(Path("x.mtl")) &&
                fs::exists(Path("y.json")));
}

TEST_F(Bounded, ResumeRemovesStrayTemporaries) {
    Write("r.cga", "attr a = 50%: 1 else: 2\nLot --> X.\n");
    std::string s =
        Write("s.toml", "[study]\nrules = \"r.cga\"\nn = 4\n[render]\nthumbnails = 0\n");
    Result r = Coniectura("study run --quiet " + s + " -o " + Path("out"));
    ASSERT_EQ(r.code, 0) << r.output;
    // What a run killed between write and rename leaves (pid 2^22 + 1 is
    // beyond Linux's pid range, so no process of that number runs).
    Write("out/samples.csv.tmp.4194305", "half");
    Write("out/.chunks/chunk-0.csv.tmp.4194305", "half");
    r = Coniectura("study run --quiet --resume " + s + " -o " + Path("out"));
    EXPECT_EQ(r.code, 0) << r.output;
    EXPECT_FALSE(fs::exists(Path("out/samples.csv.tmp.4194305")));
    EXPECT_FALSE(fs::exists(Path("out/.chunks/chunk-0.csv.tmp.4194305")));
}

TEST_F(Bounded, TheComparisonStudyHonoursTheOutputFolder) {
    Write("r.cga", "attr a = 50%: 1 else: 2\nLot --> X.\n");
    const std::string name = "bounded_compare_" + std::to_string(::getpid());
    Write("b.toml", "[study]\nname = \"" + name +
                        "\"\nrules = \"r.cga\"\nn = 4\n"
                        "[render]\nthumbnails = 0\n");
    std::string a = Write("a.toml",
                          "[study]\nrules = \"r.cga\"\nn = 4\n[render]\nthumbnails = 0\n"
                          "[stats]\ncompare = \"b.toml\"\n");
    Result r = Coniectura("study run --quiet " + a + " -o " + Path("out"));
    EXPECT_EQ(r.code, 0) << r.output;
    EXPECT_TRUE(fs::exists(Path("out/comparison.csv")));
    EXPECT_TRUE(fs::exists(Path("out/compared-" + name + "/samples.csv")));
    EXPECT_FALSE(fs::exists(fs::path("out") / name));
}

}  // namespace
