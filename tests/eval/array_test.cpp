// CGA's arrays (builtins_array.cpp): literals and matrices, the colon
// operator, indexing and slicing, comparisons, element-wise operators and the
// array functions, against the reference's examples; errors located.

#include <gtest/gtest.h>

#include <string>

#include "tests/eval/eval_test_util.h"

namespace coniectura::eval {
namespace {

using testing::AttrError;
using testing::Compile;
using testing::Mass;

// The value of `expr` (as an attr), in CGA's textual form ("[1,2;3,4]").
std::string V(const std::string &expr, const std::string &decls = "") {
    Program p = Compile(decls + "attr v = " + expr + "\nLot --> X.\n");
    DeriveResult r = Interpreter(p).Derive({Mass(1, 1, 1)}, {});
    EXPECT_TRUE(r.ok) << r.failure.ToString();
    if (!r.ok) return "<failed>";
    return ToString(r.attrValues[0][p.attrByName.at("v")]);
}

TEST(Arrays, LiteralsAndMatrices) {
    EXPECT_EQ(V("[1, 2, 3]"), "[1,2,3]");
    EXPECT_EQ(V("[1, 2; 3, 4]"), "[1,2;3,4]");
    EXPECT_EQ(V("[\"a\"; \"b\"]"), "[a;b]");
    EXPECT_EQ(V("[true, 1 > 2]"), "[true,false]");
    EXPECT_EQ(V("[]"), "[]");
    EXPECT_EQ(V("size([1, 2; 3, 4; 5, 6])"), "6");
    EXPECT_EQ(V("nRows([1, 2, 3; 4, 5, 6])"), "2");
    EXPECT_EQ(V("nColumns([1, 2, 3; 4, 5, 6])"), "3");
    EXPECT_EQ(V("nRows([1, 2, 3])"), "1");
    EXPECT_EQ(V("nColumns([1; 2; 3])"), "1");
    EXPECT_EQ(V("size([])"), "0");
    EXPECT_EQ(V("transpose([1, 2, 3; 4, 5, 6])"), "[1,4;2,5;3,6]");
    EXPECT_EQ(V("transpose([1, 2])"), "[1;2]");
}

TEST(Arrays, ColonOperator) {
    EXPECT_EQ(V("[1:5]"), "[1,2,3,4,5]");
    EXPECT_EQ(V("[1:2:5]"), "[1,3,5]");
    EXPECT_EQ(V("[0:0.5:2]"), "[0,0.5,1,1.5,2]");
    EXPECT_EQ(V("[3:1]"), "[]");
    EXPECT_EQ(AttrError("[1:0:5]"),
              "1:11: colon operator: the step must be above 0 and the ends finite");
}

TEST(Arrays, IndexingAndSlicing) {
    EXPECT_EQ(V("[1, 2, 3][1]"), "2");
    EXPECT_EQ(V("[1, 2; 3, 4][1, 0]"), "3");
    EXPECT_EQ(V("[1, 2; 3, 4][3]"), "4");  // one index: row-major
    EXPECT_EQ(V("a[0:1, 1]", "const a = [1, 2, 3; 4, 5, 6; 7, 8, 9]\n"), "[2;5]");
    EXPECT_EQ(V("a[0:n - 1, 1]", "const a = [1, 2, 3; 4, 5, 6; 7, 8, 9]\nconst n = 3\n"),
              "[2;5;8]");
    EXPECT_EQ(V("a[1, 0:2]", "const a = [1, 2, 3; 4, 5, 6]\n"), "[4,5,6]");
    EXPECT_EQ(V("a[[0, 2]]", "const a = [10, 20, 30]\n"), "[10,30]");
    EXPECT_EQ(V("a[[true, false, true]]", "const a = [10, 20, 30]\n"), "[10,30]");
    EXPECT_EQ(V("a[[1, 2]]", "const a = [10; 20; 30]\n"), "[20;30]");  // a column stays one
    EXPECT_EQ(V("[1.7, 2.2][1.9]"), "2.2");                            // truncated
    EXPECT_EQ(AttrError("[1, 2, 3][3]"), "1:20: index 3 is out of range (size 3)");
    EXPECT_EQ(AttrError("[1, 2; 3, 4][0, -1]"), "1:26: index -1 is out of range (size 2)");
    EXPECT_EQ(AttrError("[1, 2][[true]]"), "1:17: index: a bool[] index has 1 elements for 2");
    EXPECT_EQ(AttrError("5[0]"), "1:10: index: expected an array, found a float");
}

TEST(Arrays, EqualityAndRelationalOperators) {
    EXPECT_EQ(V("[1, 2] == [1, 2]"), "true");
    EXPECT_EQ(V("[\"a\", \"b\"] == [\"a\"; \"b\"]"), "false");
    EXPECT_EQ(V("[true, false] == [true, true]"), "false");
    EXPECT_EQ(V("[1, 2] != [1; 2]"), "true");
    EXPECT_EQ(V("[1, 2] < [1, 3]"), "true");
    EXPECT_EQ(V("[\"a\", \"b\"] < [\"a\"; \"b\"]"), "false");
    EXPECT_EQ(V("[1, 2] <= [1, 2]"), "true");
    EXPECT_EQ(V("[\"a\"; \"b\"] <= [\"a\"]"), "false");
    EXPECT_EQ(V("[1, 3] > [1, 2]"), "true");
    EXPECT_EQ(V("[\"a\"; \"b\"] > [\"a\"]"), "true");
    EXPECT_EQ(V("[1, 2, 3] >= [1, 2]"), "true");
    EXPECT_EQ(V("\"v\" + [1, 2]"), "v[1,2]");
    EXPECT_EQ(AttrError("[1, 2] + 1"),
              "1:10: operator: expected two floats, found a float[] and a float (element-wise "
              "operators on arrays have a leading dot: .+ .- .* ./)");
}

TEST(Arrays, ElementwiseOperators) {
    EXPECT_EQ(V("[1, 2; 3, 4] .+ [10, 20; 30, 40]"), "[11,22;33,44]");
    EXPECT_EQ(V("[1, 2, 3] .* 2"), "[2,4,6]");
    EXPECT_EQ(V("12 ./ [1, 2, 3]"), "[12,6,4]");
    EXPECT_EQ(V("[5, 7] .% 3"), "[2,1]");
    EXPECT_EQ(V("[5, 7] .- [1, 1]"), "[4,6]");
    EXPECT_EQ(V(".-[1, -2]"), "[-1,2]");
    EXPECT_EQ(V("[1, 2, 3] .== [1, 0, 3]"), "[true,false,true]");
    EXPECT_EQ(V("[1, 2, 3] .> 1"), "[false,true,true]");
    EXPECT_EQ(V(".![true, false]"), "[false,true]");
    EXPECT_EQ(V("[true, true] .&& [true, false]"), "[true,false]");
    EXPECT_EQ(V("[false, false] .|| [true, false]"), "[true,false]");
    EXPECT_EQ(V("[\"a\", \"b\"] .+ \"x\""), "[ax,bx]");
    EXPECT_EQ(V("findFirst([1, 5, 7] .> 4)"), "1");
    EXPECT_EQ(V("findFirst([1, 2] .> 4)"), "-1");
    EXPECT_EQ(AttrError("[1, 2] .+ [1, 2, 3]"),
              "1:10: element-wise operator: arrays of 1x2 and 1x3 elements");
    EXPECT_EQ(AttrError("[1, 2] ./ [1, 0]"), "1:10: division by zero");
}

TEST(Arrays, Functions) {
    EXPECT_EQ(V("sum([1, 2; 3, 4])"), "10");
    EXPECT_EQ(V("floatArray([\"1.5\", \"x\"])[0]"), "1.5");
    EXPECT_EQ(V("isnan(floatArray([\"1.5\", \"x\"])[1])"), "true");
    EXPECT_EQ(V("boolArray([0, 2])"), "[false,true]");
    EXPECT_EQ(V("stringArray([1.5, 2])"), "[1.5,2]");
    EXPECT_EQ(V("floatArray(3)"), "[3]");
    EXPECT_EQ(V("splitString(\"a;b;;c\", \";\")"), "[a,b,,c]");
    EXPECT_EQ(V("size(splitString(\"abc\", \"\"))"), "1");
    EXPECT_EQ(AttrError("size(3)"), "1:15: size(): expected an array, found a float");
    EXPECT_EQ(AttrError("[1, \"a\"]"),
              "1:14: array elements are of one type: a float, then a string");
}

// An array attr takes part in set() and in a rule's parameters like any value.
TEST(Arrays, AsAttrsAndParameters) {
    Program p = Compile(
        "attr widths = [1, 2, 3]\n"
        "Lot --> Bay(widths .* 2)\n"
        "Bay(w) --> report(\"n\", size(w)) report(\"last\", w[size(w) - 1]) X.\n");
    DeriveResult r = Interpreter(p).Derive({Mass(1, 1, 1)}, {});
    ASSERT_TRUE(r.ok) << r.failure.ToString();
    ASSERT_EQ(r.reports.size(), 2u);
    EXPECT_EQ(std::get<double>(r.reports[0].value), 3);
    EXPECT_EQ(std::get<double>(r.reports[1].value), 6);
    EXPECT_EQ(ToString(r.attrValues[0][0]), "[1,2,3]");
}

}  // namespace
}  // namespace coniectura::eval
