// The built-in functions on strings, string lists and colours (CGA's string
// functions and the utility library of the CGA reference): pure functions of
// their evaluated arguments, but listRandom, which draws from the shape's
// stream.

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <string>
#include <string_view>
#include <vector>

#include "core/eval/expr_semantics.h"

namespace coniectura::eval::detail {

namespace {

// The arguments of one call, read with the checks every function needs.
struct Args {
    const CExpr &e;
    const std::vector<Value> &v;
    const char *name;

    [[noreturn]] void Wrong(size_t i, const char *expected) const {
        Fail(e.kids[i].loc, std::string(name) + "(): argument " + std::to_string(i + 1) +
                                ": expected a " + expected + ", found a " + TypeName(v[i]));
    }
    const std::string &Str(size_t i) const {
        if (const std::string *s = std::get_if<std::string>(&v[i])) return *s;
        Wrong(i, "string");
    }
    double Num(size_t i) const {
        if (const double *d = std::get_if<double>(&v[i])) return *d;
        Wrong(i, "float");
    }
    // A float argument used as an index or count: truncated toward zero, as CGA does.
    long Int(size_t i) const {
        double d = Num(i);
        if (!std::isfinite(d)) Fail(e.kids[i].loc, std::string(name) + "(): index is not finite");
        return static_cast<long>(std::clamp(std::trunc(d), -1e15, 1e15));
    }
};

// ---------------------------------------------------------------------------
// Strings

// Start of the n-th (0-based) non-overlapping occurrence of `m` in `s`, or npos.
size_t FindNth(const std::string &s, const std::string &m, long n) {
    if (m.empty() || n < 0) return std::string::npos;
    size_t at = s.find(m);
    for (; at != std::string::npos && n > 0; --n) at = s.find(m, at + m.size());
    return at;
}

double Index(size_t at) {
    return at == std::string::npos ? -1.0 : static_cast<double>(at);
}

double Count(const std::string &s, const std::string &m) {
    if (m.empty()) return 0;
    double n = 0;
    for (size_t at = s.find(m); at != std::string::npos; at = s.find(m, at + m.size())) ++n;
    return n;
}

std::string Replace(const std::string &s, const std::string &from, const std::string &to) {
    if (from.empty()) return s;
    std::string out;
    size_t start = 0;
    for (size_t at = s.find(from); at != std::string::npos; at = s.find(from, start)) {
        out.append(s, start, at - start);
        out += to;
        start = at + from.size();
    }
    out.append(s, start, std::string::npos);
    return out;
}

// substring(s, start, end): end excluded, both clamped to the string.
std::string Substring(const std::string &s, long start, long end) {
    long n = static_cast<long>(s.size());
    start = std::clamp(start, 0L, n);
    end = std::clamp(end, 0L, n);
    if (start >= end) return "";
    return s.substr(static_cast<size_t>(start), static_cast<size_t>(end - start));
}

// getRange(s, prefix, suffix): what lies between the first `prefix` and the
// last `suffix` after it; "" when either is missing.
std::string GetRange(const std::string &s, const std::string &prefix, const std::string &suffix) {
    size_t from = s.find(prefix);
    if (from == std::string::npos) return "";
    from += prefix.size();
    size_t to = suffix.empty() ? s.size() : s.rfind(suffix);
    if (to == std::string::npos || to < from) return "";
    return s.substr(from, to - from);
}

// ---------------------------------------------------------------------------
// String lists: items each followed by ';' ("a;b;c;"); a last item without
// its ';' counts too.

std::vector<std::string> Items(const std::string &list) {
    std::vector<std::string> items;
    size_t start = 0;
    while (start < list.size()) {
        size_t end = list.find(';', start);
        if (end == std::string::npos) end = list.size();
        items.push_back(list.substr(start, end - start));
        start = end + 1;
    }
    return items;
}

std::string Join(const std::vector<std::string> &items) {
    std::string out;
    for (const std::string &i : items) out += i + ";";
    return out;
}

// An item matches a search string exactly, or with a leading and/or trailing
// '*' as wildcard ("*_2", "floor*", "*u*").
bool Matches(const std::string &item, std::string_view pattern) {
    bool head = !pattern.empty() && pattern.front() == '*';
    if (head) pattern.remove_prefix(1);
    bool tail = !pattern.empty() && pattern.back() == '*';
    if (tail) pattern.remove_suffix(1);
    std::string_view it(item);
    if (head && tail) return it.find(pattern) != std::string_view::npos;
    if (head) return it.size() >= pattern.size() && it.ends_with(pattern);
    if (tail) return it.starts_with(pattern);
    return it == pattern;
}

Value ListFunction(BuiltinId id, const Args &a, base::RandomStream *rng) {
    std::vector<std::string> items = Items(a.Str(0));
    long n = static_cast<long>(items.size());
    auto at = [&](long i) { return i >= 0 && i < n ? items[i] : std::string(); };
    auto keep = [&](bool matching, bool once) {
        std::vector<std::string> out;
        bool removed = false;
        for (const std::string &i : items) {
            bool m = Matches(i, a.Str(1));
            if (matching ? m : (!m || (once && removed))) out.push_back(i);
            removed = removed || m;
        }
        return Join(out);
    };
    switch (id) {
    case BuiltinId::ListItem: return at(a.Int(1));
    case BuiltinId::ListSize: return static_cast<double>(n);
    case BuiltinId::ListFirst: return at(0);
    case BuiltinId::ListLast: return at(n - 1);
    case BuiltinId::ListRandom: {
        if (!rng) Fail(a.e.loc, "listRandom() needs a shape's random stream");
        double u = rng->Uniform();  // drawn even from an empty list: streams stay aligned
        return n == 0 ? std::string() : items[std::min<long>(n - 1, static_cast<long>(u * n))];
    }
    case BuiltinId::ListIndex:
        for (long i = 0; i < n; ++i) {
            if (Matches(items[i], a.Str(1))) return static_cast<double>(i);
        }
        return -1.0;
    case BuiltinId::ListCount: {
        double c = 0;
        for (const std::string &i : items) c += Matches(i, a.Str(1));
        return c;
    }
    case BuiltinId::ListRange: {
        long from = std::clamp(a.Int(1), 0L, n), to = std::clamp(a.Int(2), 0L, n);
        if (from >= to) return std::string();
        return Join(std::vector<std::string>(items.begin() + from, items.begin() + to));
    }
    case BuiltinId::ListClean: std::erase(items, std::string()); return Join(items);
    case BuiltinId::ListTerminate: return Join(items);
    case BuiltinId::ListAdd: {
        for (std::string &i : Items(a.Str(1))) items.push_back(std::move(i));
        return Join(items);
    }
    case BuiltinId::ListRemove: return keep(false, true);
    case BuiltinId::ListRemoveAll: return keep(false, false);
    case BuiltinId::ListRetainAll: return keep(true, false);
    default: break;
    }
    Fail(a.e.loc, "internal error: unknown list function");
}

// ---------------------------------------------------------------------------
// Colours: "#rrggbb" (or the short "#rgb"), components in [0, 1], hue in degrees.

std::string Hex(glm::dvec3 c) {
    char buf[8];
    auto byte = [](double v) {
        return static_cast<int>(std::lround(std::clamp(v, 0.0, 1.0) * 255));
    };
    std::snprintf(buf, sizeof buf, "#%02x%02x%02x", byte(c.r), byte(c.g), byte(c.b));
    return buf;
}

glm::dvec3 ParseHex(const Args &a, size_t i) {
    const std::string &s = a.Str(i);
    auto digit = [](char c) {
        if (c >= '0' && c <= '9') return c - '0';
        if (c >= 'a' && c <= 'f') return c - 'a' + 10;
        if (c >= 'A' && c <= 'F') return c - 'A' + 10;
        return -1;
    };
    bool ok = s.size() == 7 || s.size() == 4;
    for (size_t k = 1; ok && k < s.size(); ++k) ok = digit(s[k]) >= 0;
    if (!ok || s[0] != '#') {
        Fail(a.e.kids[i].loc,
             std::string(a.name) + "(): expected \"#rrggbb\" or \"#rgb\", found '" + s + "'");
    }
    glm::dvec3 c;
    for (int k = 0; k < 3; ++k) {
        int v =
            s.size() == 4 ? digit(s[1 + k]) * 17 : digit(s[1 + 2 * k]) * 16 + digit(s[2 + 2 * k]);
        c[k] = v / 255.0;
    }
    return c;
}

glm::dvec3 FromHsv(double h, double s, double v) {
    h = std::fmod(h, 360.0);
    if (h < 0) h += 360.0;
    s = std::clamp(s, 0.0, 1.0), v = std::clamp(v, 0.0, 1.0);
    auto f = [&](double n) {
        double k = std::fmod(n + h / 60.0, 6.0);
        return v - v * s * std::max(0.0, std::min({k, 4.0 - k, 1.0}));
    };
    return {f(5), f(3), f(1)};
}

// Hue (degrees), saturation and value of an RGB colour.
glm::dvec3 ToHsv(glm::dvec3 c) {
    double hi = std::max({c.r, c.g, c.b}), lo = std::min({c.r, c.g, c.b}), d = hi - lo;
    double h = 0;
    if (d > 0) {
        if (hi == c.r)
            h = 60 * std::fmod((c.g - c.b) / d + 6, 6.0);
        else if (hi == c.g)
            h = 60 * ((c.b - c.r) / d + 2);
        else
            h = 60 * ((c.r - c.g) / d + 4);
    }
    return {h, hi > 0 ? d / hi : 0.0, hi};
}

// colorRamp's presets, by the colours at 0, 1/2 and 1 (linear between them);
// "spectrum" runs through the hues from red (0) to blue (1).
struct Ramp {
    std::string_view name;
    glm::dvec3 stops[3];
};
constexpr Ramp kRamps[] = {
    {"whiteToBlack", {{1, 1, 1}, {0.5, 0.5, 0.5}, {0, 0, 0}}},
    {"greenToRed", {{0, 1, 0}, {1, 1, 0}, {1, 0, 0}}},
    {"yellowToRed", {{1, 1, 0}, {1, 0.5, 0}, {1, 0, 0}}},
    {"redToBlue", {{1, 0, 0}, {1, 1, 1}, {0, 0, 1}}},
    {"orangeToBlue", {{1, 0.5, 0}, {1, 1, 1}, {0, 0, 1}}},
    {"brownToBlue", {{0.6, 0.4, 0.2}, {1, 1, 1}, {0, 0, 1}}},
};

std::string ColorRamp(const Args &a) {
    const std::string &name = a.Str(0);
    double t = std::clamp(a.Num(1), 0.0, 1.0);
    if (name == "spectrum") return Hex(FromHsv(240 * t, 1, 1));
    for (const Ramp &r : kRamps) {
        if (r.name != name) continue;
        double u = t < 0.5 ? t * 2 : t * 2 - 1;
        const glm::dvec3 &p = r.stops[t < 0.5 ? 0 : 1], &q = r.stops[t < 0.5 ? 1 : 2];
        return Hex(p + (q - p) * u);
    }
    std::string list;
    for (const Ramp &r : kRamps) list += std::string(r.name) + ", ";
    Fail(a.e.kids[0].loc,
         "colorRamp(): unknown ramp '" + name + "' (expected " + list + "spectrum)");
}

}  // namespace

Value LibraryBuiltin(const CExpr &e, const std::vector<Value> &v, base::RandomStream *rng) {
    auto id = static_cast<BuiltinId>(e.sub);
    if (id >= BuiltinId::Size || (id == BuiltinId::FindFirst && v.size() == 1)) {
        return ArrayBuiltin(id, e, v);
    }
    Args a{e, v, BuiltinName(id)};
    switch (id) {
    case BuiltinId::Find: return Index(FindNth(a.Str(0), a.Str(1), a.Int(2)));
    case BuiltinId::FindFirst: return Index(FindNth(a.Str(0), a.Str(1), 0));
    case BuiltinId::FindLast: return a.Str(1).empty() ? -1.0 : Index(a.Str(0).rfind(a.Str(1)));
    case BuiltinId::Count: return Count(a.Str(0), a.Str(1));
    case BuiltinId::Replace: return Replace(a.Str(0), a.Str(1), a.Str(2));
    case BuiltinId::Substring: return Substring(a.Str(0), a.Int(1), a.Int(2));
    case BuiltinId::GetPrefix: {
        size_t at = FindNth(a.Str(0), a.Str(1), 0);
        return at == std::string::npos ? std::string() : a.Str(0).substr(0, at);
    }
    case BuiltinId::GetSuffix: {
        size_t at = a.Str(1).empty() ? std::string::npos : a.Str(0).rfind(a.Str(1));
        return at == std::string::npos ? std::string() : a.Str(0).substr(at + a.Str(1).size());
    }
    case BuiltinId::GetRange: return GetRange(a.Str(0), a.Str(1), a.Str(2));
    case BuiltinId::Print: return v[0];
    case BuiltinId::IsInf: return std::isinf(a.Num(0));
    case BuiltinId::ColorRGBToHex: return Hex({a.Num(0), a.Num(1), a.Num(2)});
    case BuiltinId::ColorHSVToHex: return Hex(FromHsv(a.Num(0), a.Num(1), a.Num(2)));
    case BuiltinId::ColorHexToH: return ToHsv(ParseHex(a, 0)).x;
    case BuiltinId::ColorHexToS: return ToHsv(ParseHex(a, 0)).y;
    case BuiltinId::ColorHexToV: return ToHsv(ParseHex(a, 0)).z;
    case BuiltinId::ColorRamp: return ColorRamp(a);
    default: return ListFunction(id, a, rng);
    }
}

}  // namespace coniectura::eval::detail
