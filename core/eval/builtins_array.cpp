// CGA's arrays (2019+): literals, the colon operator, indexing, the
// comparisons and element-wise operators of the reference's "array type
// operators", and the array functions (size, nRows, nColumns, transpose…).

#include <algorithm>
#include <cmath>
#include <string>
#include <vector>

#include "core/eval/expr_semantics.h"

namespace coniectura::eval::detail {

namespace {

const ArrayData *AsArray(const Value &v) {
    const Array *a = std::get_if<Array>(&v);
    return a ? a->data.get() : nullptr;
}

const ArrayData &ArrayArg(const Value &v, const FileLoc &loc, const std::string &what) {
    if (const ArrayData *a = AsArray(v)) return *a;
    Fail(loc, what + ": expected an array, found a " + TypeName(v));
}

// The positions an index selects among `n`: a float (truncated toward
// zero), a float[] of positions, or a bool[] of n flags.
std::vector<size_t> Positions(const Value &v, size_t n, const FileLoc &loc, bool &scalar) {
    std::vector<size_t> out;
    auto at = [&](double d) {
        if (!std::isfinite(d) || d < 0 || std::trunc(d) >= static_cast<double>(n)) {
            Fail(loc, "index " + ToString(d) + " is out of range (size " + std::to_string(n) + ")");
        }
        out.push_back(static_cast<size_t>(d));
    };
    scalar = v.index() == 0;
    if (scalar) {
        at(std::get<double>(v));
        return out;
    }
    const ArrayData *a = AsArray(v);
    if (!a) Fail(loc, std::string("index: expected a float or an array, found a ") + TypeName(v));
    bool flags = !a->items.empty() && a->items[0].index() == 1;
    if (flags && a->items.size() != n) {
        Fail(loc, "index: a bool[] index has " + std::to_string(a->items.size()) +
                      " elements for " + std::to_string(n));
    }
    for (size_t i = 0; i < a->items.size(); ++i) {
        if (flags) {
            if (std::get<bool>(a->items[i])) out.push_back(i);
        } else if (const double *d = std::get_if<double>(&a->items[i])) {
            at(*d);
        } else {
            Fail(loc, std::string("index: expected float[] or bool[], found ") + TypeName(v));
        }
    }
    return out;
}

// Lexicographic, row by row (the reference's relational operators on arrays).
int Compare(const ArrayData &a, const ArrayData &b, const FileLoc &loc) {
    size_t rows = std::min(a.rows, b.rows);
    for (size_t r = 0; r < rows; ++r) {
        size_t cols = std::min(a.columns, b.columns);
        for (size_t c = 0; c < cols; ++c) {
            const Value &x = a.items[r * a.columns + c], &y = b.items[r * b.columns + c];
            if (x.index() != y.index() || x.index() == 1) {
                Fail(loc, std::string("comparison: expected two float[] or string[], found a ") +
                              TypeName(x) + " and a " + TypeName(y));
            }
            if (x.index() == 0) {
                double p = std::get<double>(x), q = std::get<double>(y);
                if (p != q) return p < q ? -1 : 1;
            } else if (int k = std::get<std::string>(x).compare(std::get<std::string>(y))) {
                return k < 0 ? -1 : 1;
            }
        }
        if (a.columns != b.columns) return a.columns < b.columns ? -1 : 1;
    }
    if (a.rows != b.rows) return a.rows < b.rows ? -1 : 1;
    return 0;
}

}  // namespace

Value ArrayLiteral(const CExpr &e, std::vector<Value> elements) {
    // Within one row, rows of elements join it: [1:3, 7] is [1, 2, 3, 7].
    std::vector<Value> items;
    std::vector<size_t> from;  // the element each item came from
    for (size_t i = 0; i < elements.size(); ++i) {
        const ArrayData *a = AsArray(elements[i]);
        if (!a) {
            items.push_back(std::move(elements[i])), from.push_back(i);
            continue;
        }
        if (e.index > 0 || a->rows > 1) {
            Fail(e.kids[i].loc,
                 "array elements are floats, bools, strings or (in a one-row "
                 "array) rows of them");
        }
        for (const Value &v : a->items) items.push_back(v), from.push_back(i);
    }
    for (size_t i = 0; i < items.size(); ++i) {
        if (items[i].index() != items[0].index()) {
            Fail(e.kids[from[i]].loc, std::string("array elements are of one type: a ") +
                                          TypeName(items[0]) + ", then a " + TypeName(items[i]));
        }
    }
    size_t columns = e.index > 0 ? static_cast<size_t>(e.index) : items.size();
    size_t rows = columns == 0 ? 0 : items.size() / columns;
    return MakeArray(rows, columns, std::move(items));
}

Value RangeArray(const CExpr &e, double from, double step, double to) {
    if (!(step > 0) || !std::isfinite(from) || !std::isfinite(to)) {
        Fail(e.loc, "colon operator: the step must be above 0 and the ends finite");
    }
    std::vector<Value> items;
    for (double k = 0;; ++k) {
        double v = from + k * step;
        if (v > to + 1e-9 * std::max(1.0, std::abs(to))) break;
        if (items.size() >= 1000000) Fail(e.loc, "colon operator: more than 1,000,000 elements");
        items.emplace_back(v);
    }
    size_t n = items.size();
    return MakeArray(n ? 1 : 0, n, std::move(items));
}

Value IndexArray(const CExpr &e, const Value &array, const std::vector<Value> &index) {
    const ArrayData &a = ArrayArg(array, e.kids[0].loc, "index");
    bool scalarRow = false, scalarColumn = false;
    std::vector<Value> items;
    if (index.size() == 1) {
        std::vector<size_t> at = Positions(index[0], a.items.size(), e.kids[1].loc, scalarRow);
        if (scalarRow) return a.items[at[0]];
        for (size_t i : at) items.push_back(a.items[i]);
        size_t n = items.size();
        if (a.columns == 1 && a.rows > 1) return MakeArray(n, n ? 1 : 0, std::move(items));
        return MakeArray(n ? 1 : 0, n, std::move(items));
    }
    std::vector<size_t> rows = Positions(index[0], a.rows, e.kids[1].loc, scalarRow);
    std::vector<size_t> cols = Positions(index[1], a.columns, e.kids[2].loc, scalarColumn);
    if (scalarRow && scalarColumn) return a.items[rows[0] * a.columns + cols[0]];
    for (size_t r : rows) {
        for (size_t c : cols) items.push_back(a.items[r * a.columns + c]);
    }
    size_t columns = rows.empty() ? 0 : cols.size();
    return MakeArray(columns ? rows.size() : 0, columns, std::move(items));
}

Value ArrayComparison(const CExpr &e, const Value &a, const Value &b) {
    const ArrayData *x = AsArray(a), *y = AsArray(b);
    if (!x || !y) {
        Fail(e.loc, std::string("comparison: expected two arrays, found a ") + TypeName(a) +
                        " and a " + TypeName(b));
    }
    int c = Compare(*x, *y, e.loc);
    switch (e.op) {
    case ExprOp::Lt: return c < 0;
    case ExprOp::Le: return c <= 0;
    case ExprOp::Gt: return c > 0;
    default: return c >= 0;
    }
}

Value Elementwise(const CExpr &e, const Value &a, const Value *b) {
    const ArrayData *x = AsArray(a), *y = b ? AsArray(*b) : nullptr;
    if (!x && !y) {
        Fail(e.loc, std::string("element-wise operator: expected an array, found a ") +
                        TypeName(a) + (b ? std::string(" and a ") + TypeName(*b) : ""));
    }
    if (x && y && (x->rows != y->rows || x->columns != y->columns)) {
        Fail(e.loc, "element-wise operator: arrays of " + std::to_string(x->rows) + "x" +
                        std::to_string(x->columns) + " and " + std::to_string(y->rows) + "x" +
                        std::to_string(y->columns) + " elements");
    }
    const ArrayData &shape = x ? *x : *y;
    CExpr op;  // the scalar operator, located at the element-wise one
    op.op = static_cast<ExprOp>(e.sub);
    op.loc = e.loc;
    std::vector<Value> items;
    items.reserve(shape.items.size());
    for (size_t i = 0; i < shape.items.size(); ++i) {
        const Value &p = x ? x->items[i] : a;
        if (!b) {
            if (op.op == ExprOp::Not)
                items.emplace_back(!AsBool(p, e.loc, "'.!'"));
            else
                items.emplace_back(AsNumber(p, e.loc, "element-wise sign") *
                                   (op.op == ExprOp::Neg ? -1 : 1));
            continue;
        }
        const Value &q = y ? y->items[i] : *b;
        if (op.op == ExprOp::And || op.op == ExprOp::Or) {
            bool l = AsBool(p, e.loc, "element-wise logic"),
                 r = AsBool(q, e.loc, "element-wise logic");
            items.emplace_back(op.op == ExprOp::And ? l && r : l || r);
            continue;
        }
        items.push_back(BinaryOperator(op, p, q));
    }
    return MakeArray(shape.rows, shape.columns, std::move(items));
}

Value ArrayBuiltin(BuiltinId id, const CExpr &e, const std::vector<Value> &v) {
    const char *name = BuiltinName(id);
    auto array = [&]() -> const ArrayData & {
        return ArrayArg(v[0], e.kids[0].loc, std::string(name) + "()");
    };
    auto convert = [&](auto scalar) -> Value {
        const ArrayData *a = AsArray(v[0]);
        if (!a) return MakeArray(1, 1, {scalar(v[0])});
        std::vector<Value> items;
        for (const Value &i : a->items) items.push_back(scalar(i));
        return MakeArray(a->rows, a->columns, std::move(items));
    };
    switch (id) {
    case BuiltinId::Size: return static_cast<double>(array().items.size());
    case BuiltinId::NRows: return static_cast<double>(array().rows);
    case BuiltinId::NColumns: return static_cast<double>(array().columns);
    case BuiltinId::Transpose: {
        const ArrayData &a = array();
        std::vector<Value> items;
        for (size_t c = 0; c < a.columns; ++c) {
            for (size_t r = 0; r < a.rows; ++r) items.push_back(a.items[r * a.columns + c]);
        }
        return MakeArray(a.columns, a.rows, std::move(items));
    }
    case BuiltinId::Sum: {
        double s = 0;
        for (const Value &i : array().items) s += AsNumber(i, e.kids[0].loc, "sum()");
        return s;
    }
    case BuiltinId::FindFirst: {
        const std::vector<Value> &items = array().items;
        for (size_t i = 0; i < items.size(); ++i) {
            if (AsBool(items[i], e.kids[0].loc, "findFirst()")) return static_cast<double>(i);
        }
        return -1.0;
    }
    case BuiltinId::FloatArray:
        return convert([&](const Value &i) -> Value {
            if (i.index() == 2) {
                char *end = nullptr;
                const std::string &s = std::get<std::string>(i);
                double d = std::strtod(s.c_str(), &end);
                return end == s.c_str() || *end ? std::nan("") : d;
            }
            return i.index() == 1 ? (std::get<bool>(i) ? 1.0 : 0.0) : i;
        });
    case BuiltinId::BoolArray:
        return convert([&](const Value &i) -> Value {
            if (i.index() == 0) return std::get<double>(i) != 0;
            if (i.index() == 2)
                return std::get<std::string>(i) == "true" || std::get<std::string>(i) == "1";
            return i;
        });
    case BuiltinId::StringArray:
        return convert([](const Value &i) -> Value { return ToString(i); });
    case BuiltinId::SplitString: {
        auto str = [&](size_t i) -> const std::string & {
            if (const std::string *s = std::get_if<std::string>(&v[i])) return *s;
            Fail(e.kids[i].loc,
                 std::string("splitString(): expected a string, found a ") + TypeName(v[i]));
        };
        const std::string &s = str(0), &sep = str(1);
        std::vector<Value> items;
        size_t start = 0;
        for (size_t at; !sep.empty() && (at = s.find(sep, start)) != std::string::npos;) {
            items.emplace_back(s.substr(start, at - start));
            start = at + sep.size();
        }
        items.emplace_back(s.substr(start));
        size_t n = items.size();
        return MakeArray(1, n, std::move(items));
    }
    default: break;
    }
    Fail(e.loc, "internal error: unknown array function");
}

}  // namespace coniectura::eval::detail
