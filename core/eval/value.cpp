#include "core/eval/value.h"

#include <cmath>
#include <cstdio>
#include <cstdlib>

namespace coniectura::eval {

bool Array::operator==(const Array &other) const {
    if (data == other.data) return true;
    return data->rows == other.data->rows && data->columns == other.data->columns &&
           data->items == other.data->items;
}

Array MakeArray(size_t rows, size_t columns, std::vector<Value> items) {
    auto d = std::make_shared<ArrayData>();
    d->rows = rows;
    d->columns = columns;
    d->items = std::move(items);
    return Array{std::move(d)};
}

std::string ToString(const Value &v) {
    switch (v.index()) {
    case 0: {
        double d = std::get<0>(v);
        if (d == 0) return "0";  // also -0
        char buf[32];
        // The shortest of %.15g / %.17g that reads back the same value.
        std::snprintf(buf, sizeof buf, "%.15g", d);
        if (std::strtod(buf, nullptr) != d) std::snprintf(buf, sizeof buf, "%.17g", d);
        return buf;
    }
    case 1: return std::get<1>(v) ? "true" : "false";
    case 2: return std::get<2>(v);
    default: {
        const ArrayData &a = *std::get<3>(v).data;
        std::string out = "[";
        for (size_t i = 0; i < a.items.size(); ++i) {
            if (i > 0) out += i % a.columns == 0 ? ";" : ",";
            out += ToString(a.items[i]);
        }
        return out + "]";
    }
    }
}

}  // namespace coniectura::eval
