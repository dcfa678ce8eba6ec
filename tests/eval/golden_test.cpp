// Runs every rule file under tests/golden/ and checks the expectations written
// inline in its comments:
//   // shape: lot WxD | mass WxDxH          the initial shape (default lot 10x10)
//   // seed: N                               the sample seed (default 1)
//   // expect leaves: N                      number of leaves
//   // expect label NAME: N                  leaves with that label
//   // expect leaf KEY size X Y Z            exact scope size of the leaf with KEY
//   // expect leaf KEY origin X Y Z          exact scope origin
//   // expect diagnostic L:C: KIND: TEXT     a compile diagnostic (KIND error|warning)
//   // expect failure L:C: TEXT              the derivation fails there
//   // style: NAME                           compile the rule file's style NAME
// Numbers compare to 1e-9.
#include <filesystem>
#include <fstream>
#include <regex>
#include <sstream>

#include <gtest/gtest.h>

#include "core/base/file_util.h"
#include "core/eval/compile.h"
#include "core/eval/interpreter.h"

namespace coniectura::eval {
namespace {

namespace fs = std::filesystem;

std::vector<std::string> GoldenFiles() {
    std::vector<std::string> files;
    fs::path dir = fs::path(CONIECTURA_SOURCE_DIR) / "tests" / "golden";
    for (const auto &e : fs::directory_iterator(dir)) {
        if (e.path().extension() == ".cga") files.push_back(e.path().string());
    }
    std::sort(files.begin(), files.end());
    return files;
}

InitialShape Shape(const std::string &spec) {
    InitialShape s;
    std::istringstream in(spec);
    std::string kind, dims;
    in >> kind >> dims;
    std::vector<double> d;
    std::stringstream ds(dims);
    for (std::string part; std::getline(ds, part, 'x');) d.push_back(std::stod(part));
    if (kind == "mass") {
        s.name = "Mass";
        s.scope.size = glm::dvec3(d.at(0), d.at(2), d.at(1));
        s.geometry = geom::Geometry::MakeBox();
    } else {
        s.name = "Lot";
        s.scope.size = glm::dvec3(d.at(0), 0, d.at(1));
        s.geometry = geom::Geometry::MakeRect(1);
    }
    return s;
}

class Golden : public testing::TestWithParam<std::string> {};

TEST_P(Golden, MeetsItsExpectations) {
    const std::string path = GetParam();
    std::string text = *base::ReadFile(path);
    std::string shape = "lot 10x10";
    uint64_t seed = 1;
    CompileOptions options;
    std::vector<std::string> expectations;
    std::istringstream lines(text);
    for (std::string line; std::getline(lines, line);) {
        size_t c = line.find("// ");
        if (c == std::string::npos) continue;
        std::string body = line.substr(c + 3);
        if (body.rfind("shape: ", 0) == 0)
            shape = body.substr(7);
        else if (body.rfind("seed: ", 0) == 0)
            seed = std::stoull(body.substr(6));
        else if (body.rfind("style: ", 0) == 0)
            options.style = body.substr(7);
        else if (body.rfind("expect ", 0) == 0)
            expectations.push_back(body.substr(7));
    }
    ASSERT_FALSE(expectations.empty()) << path << " states no expectations";

    base::DiagnosticSink sink;
    std::optional<Program> program = LoadProgram(path, sink, options);
    std::vector<std::string> diags;
    for (const base::Diagnostic &d : sink.Sorted()) {
        diags.push_back(std::to_string(d.loc.line) + ":" + std::to_string(d.loc.col) + ": " +
                        (d.severity == base::Severity::Error ? "error" : "warning") + ": " +
                        d.message);
    }
    std::vector<std::string> expectedDiags;
    for (const std::string &e : expectations) {
        if (e.rfind("diagnostic ", 0) == 0) expectedDiags.push_back(e.substr(11));
    }
    // Every expected diagnostic is present (as a prefix match on location and
    // kind, a fragment match on the text), and no unexpected error is.
    for (const std::string &want : expectedDiags) {
        size_t sep = want.find(": ", want.find(": ") + 2);
        std::string head = want.substr(0, sep), fragment = want.substr(sep + 2);
        bool found = false;
        for (const std::string &got : diags) {
            found = found ||
                    (got.rfind(head + ": ", 0) == 0 && got.find(fragment) != std::string::npos);
        }
        EXPECT_TRUE(found) << path << ": expected diagnostic '" << want << "'\n" << sink.ToString();
    }
    if (!program) {
        for (const std::string &got : diags) {
            bool expected = false;
            for (const std::string &want : expectedDiags) {
                expected = expected ||
                           got.rfind(want.substr(0, want.find(": ", want.find(": ") + 2)), 0) == 0;
            }
            EXPECT_TRUE(expected || got.find(": error: ") == std::string::npos)
                << path << ": unexpected " << got;
        }
        return;
    }
    EXPECT_FALSE(sink.HasErrors());

    DeriveOptions opts;
    opts.seed = seed;
    Interpreter interp(*program);
    DeriveResult r = interp.Derive({Shape(shape)}, opts);
    for (const std::string &e : expectations) {
        std::smatch m;
        if (std::regex_match(e, m, std::regex(R"(failure (\d+):(\d+): (.*))"))) {
            ASSERT_FALSE(r.ok) << path << ": expected the derivation to fail";
            EXPECT_EQ(r.failure.loc.line, std::stoi(m[1])) << r.failure.ToString();
            EXPECT_EQ(r.failure.loc.col, std::stoi(m[2])) << r.failure.ToString();
            EXPECT_NE(r.failure.message.find(m[3]), std::string::npos) << r.failure.ToString();
            continue;
        }
        if (e.rfind("diagnostic ", 0) == 0) continue;
        ASSERT_TRUE(r.ok) << path << ": " << r.failure.ToString();
        if (std::regex_match(e, m, std::regex(R"(leaves: (\d+))"))) {
            EXPECT_EQ(r.model.leaves.size(), std::stoul(m[1])) << path;
        } else if (std::regex_match(e, m, std::regex(R"(label (\S+): (\d+))"))) {
            size_t n = 0;
            for (const auto &l : r.model.leaves) n += l.label == m[1].str();
            EXPECT_EQ(n, std::stoul(m[2])) << path << ": label " << m[1];
        } else if (std::regex_match(e, m,
                                    std::regex(R"(leaf (\S+) (size|origin) (\S+) (\S+) (\S+))"))) {
            const geom::Leaf *leaf = nullptr;
            for (const auto &l : r.model.leaves) {
                if (l.key == m[1].str()) leaf = &l;
            }
            if (!leaf) {
                std::string keys;
                for (const auto &l : r.model.leaves) keys += "  " + l.key + "\n";
                ADD_FAILURE() << path << ": no leaf " << m[1] << "; leaves are:\n" << keys;
                continue;
            }
            glm::dvec3 v = m[2] == "size" ? leaf->scope.size : leaf->scope.origin;
            for (int i = 0; i < 3; ++i) {
                EXPECT_NEAR(v[i], std::stod(m[3 + i]), 1e-9) << path << ": " << e;
            }
        } else {
            ADD_FAILURE() << path << ": unknown expectation '" << e << "'";
        }
    }
}

INSTANTIATE_TEST_SUITE_P(Files, Golden, testing::ValuesIn(GoldenFiles()),
                         [](const testing::TestParamInfo<std::string> &info) {
                             std::string n = fs::path(info.param).stem().string();
                             for (char &c : n) {
                                 if (!isalnum(static_cast<unsigned char>(c))) c = '_';
                             }
                             return n;
                         });

}  // namespace
}  // namespace coniectura::eval
