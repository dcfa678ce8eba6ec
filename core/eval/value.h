#pragma once

#include <cstddef>
#include <memory>
#include <string>
#include <variant>
#include <vector>

namespace coniectura::eval {

struct ArrayData;

// A CGA array (float[], bool[] or string[]): rows x columns of one element
// type, immutable and shared. `[1, 2, 3]` is one row of three, `[1; 2]` one
// column of two. Equal when dimensions and elements are.
struct Array {
    std::shared_ptr<const ArrayData> data;

    bool operator==(const Array &other) const;
};

// A CGA value: float, bool, string or array.
using Value = std::variant<double, bool, std::string, Array>;

struct ArrayData {
    size_t rows = 0, columns = 0;
    std::vector<Value> items;  // row-major, floats, bools or strings (never arrays)
};

// An array of `rows` x `columns` items (row-major).
Array MakeArray(size_t rows, size_t columns, std::vector<Value> items);

inline const char *TypeName(const Value &v) {
    switch (v.index()) {
    case 0: return "float";
    case 1: return "bool";
    case 2: return "string";
    default: {
        const ArrayData &a = *std::get<3>(v).data;
        if (a.items.empty() || a.items[0].index() == 0) return "float[]";
        return a.items[0].index() == 1 ? "bool[]" : "string[]";
    }
    }
}

// CGA's textual form: floats without trailing zeros ("1.5", "2"), true/false,
// arrays as written ("[1,2;3,4]").
std::string ToString(const Value &v);

}  // namespace coniectura::eval
