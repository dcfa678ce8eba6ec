#include "core/eval/expr_semantics.h"

#include <cmath>

namespace coniectura::eval::detail {

Value BinaryOperator(const CExpr &e, const Value &a, const Value &b) {
    const double *x = std::get_if<double>(&a);
    const double *y = std::get_if<double>(&b);
    if (e.op == ExprOp::Add && (!x || !y)) {
        if (std::holds_alternative<std::string>(a) || std::holds_alternative<std::string>(b)) {
            return ToString(a) + ToString(b);
        }
    }
    if (e.op == ExprOp::Eq) return a == b;
    if (e.op == ExprOp::Ne) return a != b;
    if (a.index() == 3 || b.index() == 3) {
        if (e.op >= ExprOp::Lt && e.op <= ExprOp::Ge) return ArrayComparison(e, a, b);
        Fail(e.loc, std::string("operator: expected two floats, found a ") + TypeName(a) +
                        " and a " + TypeName(b) +
                        " (element-wise operators on arrays have a leading dot: .+ .- .* ./)");
    }
    if (!x || !y) {
        if (a.index() == 2 && b.index() == 2) {
            const std::string &p = std::get<2>(a), &q = std::get<2>(b);
            switch (e.op) {
            case ExprOp::Lt: return p < q;
            case ExprOp::Le: return p <= q;
            case ExprOp::Gt: return p > q;
            case ExprOp::Ge: return p >= q;
            default: break;
            }
        }
        Fail(e.loc, std::string("operator: expected two floats, found a ") + TypeName(a) +
                        " and a " + TypeName(b));
    }
    // Finite operands give a finite result, or the sample fails here (nan
    // and inf from elsewhere, float("x"), pass through as in CGA).
    auto finite = [&](double r) {
        if (!std::isfinite(r) && std::isfinite(*x) && std::isfinite(*y))
            Fail(e.loc, "arithmetic overflow: " + ToString(Value(*x)) + " and " +
                            ToString(Value(*y)) + " give " + ToString(Value(r)));
        return r;
    };
    switch (e.op) {
    case ExprOp::Add: return finite(*x + *y);
    case ExprOp::Sub: return finite(*x - *y);
    case ExprOp::Mul: return finite(*x * *y);
    case ExprOp::Div:
        if (*y == 0) Fail(e.loc, "division by zero");
        return finite(*x / *y);
    case ExprOp::Mod:
        if (*y == 0) Fail(e.loc, "modulo by zero");
        return std::fmod(*x, *y);
    case ExprOp::Lt: return *x < *y;
    case ExprOp::Le: return *x <= *y;
    case ExprOp::Gt: return *x > *y;
    case ExprOp::Ge: return *x >= *y;
    default: break;
    }
    Fail(e.loc, "internal error: unknown operator");
}

}  // namespace coniectura::eval::detail
