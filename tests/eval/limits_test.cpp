// The limits of one derivation (docs/language.md, "Limits"): nesting (rules,
// parts, calls, attrs) fails at DeriveOptions::maxDepth or at the stack budget
// (base::kDerivationStack) with a located diagnostic, never a stack overflow,
// for every depth the command line accepts; non-finite numbers fail where
// they are written.
#include <thread>

#include "tests/eval/eval_test_util.h"

namespace coniectura::eval {
namespace {

using testing::Compile;
using testing::Mass;

// The largest --max-depth the command line and study files accept.
constexpr int kMaxAcceptedDepth = 100000;

std::string Failure(const std::string &source, int maxDepth = 1024) {
    Program p = Compile(source);
    DeriveOptions o;
    o.maxDepth = maxDepth;
    DeriveResult r = Interpreter(p).Derive({Mass(10, 10, 10)}, o);
    EXPECT_FALSE(r.ok);
    return std::to_string(r.failure.loc.line) + ":" + std::to_string(r.failure.loc.col) + ": " +
           r.failure.message;
}

const char *const kDepth = "levels of rules, parts, calls and attrs (runaway recursion in";
const char *const kStack = "derivation nested too deeply for its 6 MB stack (runaway recursion";

// Recursions of every kind of nesting the interpreter has.
const char *const kRecursions[] = {
    "A --> A\n",
    "A --> split(x){ ~1 : A }\n",
    "A --> split(x){ ~1 : split(z){ ~1 : split(y){ ~1 : split(x){ ~1 : A } } } }\n",
    "A --> comp(f){ all : A }\n",
    "A --> [ [ [ [ [ [ [ [ A ] ] ] ] ] ] ] ]\n",
    "A --> 50%: [ A ] else: A\n",
    "A --> case 1 > 0: [ A ] else: B\n",
    "f(x) = f(x + 1)\nA --> t(f(1), 0, 0)\n",
    "f(x) = case x > 0: f(x - 1) + 1 else: 0\nA --> t(f(1e6), 0, 0)\n",
    "A --> B(1)\nB(n) --> split(x){ ~1 : B(n + 1) }\n",
    "Lot --> pack(x) { P | Lot }\nP --> size(1, 0, 1)\n",
};

TEST(Limits, DefaultDepthStopsEveryRecursion) {
    for (const char *src : kRecursions) {
        std::string f = Failure(src);
        EXPECT_NE(f.find(kDepth), std::string::npos) << src << f;
    }
}

// At the largest depth accepted, the stack budget stops them: on the main
// thread and on a thread of its own alike.
TEST(Limits, LargestAcceptedDepthNeverOverflows) {
    for (const char *src : kRecursions) {
        std::string f = Failure(src, kMaxAcceptedDepth);
        EXPECT_NE(f.find(kStack), std::string::npos) << src << f;
        std::string g;
        std::thread([&] { g = Failure(src, kMaxAcceptedDepth); }).join();
        EXPECT_EQ(f, g) << src;
    }
}

std::string Chain(const char *kind, int n) {
    std::string s;
    for (int i = 0; i < n; ++i)
        s += std::string(kind) + " a" + std::to_string(i) + " = a" + std::to_string(i + 1) +
             " + 1\n";
    s += std::string(kind) + " a" + std::to_string(n) + " = 1\nA --> report(\"v\", a0) X.\n";
    return s;
}

TEST(Limits, AttrChainsAreNestingToo) {
    for (const char *kind : {"attr", "const"}) {
        EXPECT_EQ(Failure(Chain(kind, 100000)),
                  "1025:1: attr 'a1024': attrs needing one another nest deeper than 1024 levels");
        std::string f = Failure(Chain(kind, 100000), kMaxAcceptedDepth);
        EXPECT_NE(f.find(kStack), std::string::npos) << f;
        // A chain within the limit is evaluated.
        Program p = Compile(Chain(kind, 1000));
        DeriveResult r = Interpreter(p).Derive({Mass(1, 1, 1)}, {});
        ASSERT_TRUE(r.ok) << r.failure.message;
        ASSERT_EQ(r.reports.size(), 1u);
        EXPECT_EQ(std::get<double>(r.reports[0].value), 1001.0);
    }
}

TEST(Limits, NonFiniteNumbersFailWhereWritten) {
    EXPECT_EQ(Failure("A --> t(float(\"nan\"), 0, 0) X.\n"),
              "1:9: t(): expected a finite number, found nan");
    EXPECT_EQ(Failure("A --> r(0, float(\"inf\"), 0) X.\n"),
              "1:12: r(): expected a finite number, found inf");
    EXPECT_EQ(Failure("A --> split(x){ float(\"nan\") : B | ~1 : C }\n"),
              "1:17: split size: expected a finite number, found nan");
    EXPECT_EQ(Failure("A --> report(\"k\", float(\"nan\")) X.\n"),
              "1:19: report(): expected a finite number, found nan");
    EXPECT_EQ(Failure("A --> t(1e308 * 10 - 1e308 * 10, 0, 0) X.\n"),
              "1:9: arithmetic overflow: 1e+308 and 10 give inf");
    EXPECT_EQ(Failure("A --> s(exp(1000), 1, 1) X.\n"), "1:9: result is not a finite number");
    EXPECT_EQ(Failure("A --> t(1e308, 0, 0) t(1e308, 0, 0) X.\n"),
              "1:37: the scope of 'X' is not finite (an operation overflowed)");
    // nan as a value is CGA's: tested, it does not fail the sample.
    Program p = Compile("attr v = isnan(float(\"nan\") + 1)\nA --> report(\"v\", v) X.\n");
    DeriveResult r = Interpreter(p).Derive({Mass(1, 1, 1)}, {});
    ASSERT_TRUE(r.ok) << r.failure.message;
    EXPECT_EQ(std::get<bool>(r.reports[0].value), true);
}

}  // namespace
}  // namespace coniectura::eval
