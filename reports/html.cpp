#include "reports/html.h"

#include <cctype>
#include <cmath>
#include <cstdio>

#include "sampler/stats/apa.h"

namespace coniectura::reports {

std::string Escape(std::string_view text) {
    std::string out;
    out.reserve(text.size());
    for (char c : text) {
        switch (c) {
        case '&': out += "&amp;"; break;
        case '<': out += "&lt;"; break;
        case '>': out += "&gt;"; break;
        case '"': out += "&quot;"; break;
        case '\'': out += "&#39;"; break;
        default: out += c;
        }
    }
    return out;
}

std::string Base64(std::string_view bytes) {
    static constexpr char kDigits[] =
        "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/";
    std::string out;
    out.reserve((bytes.size() + 2) / 3 * 4);
    size_t i = 0;
    auto at = [&](size_t k) { return static_cast<uint32_t>(static_cast<unsigned char>(bytes[k])); };
    for (; i + 3 <= bytes.size(); i += 3) {
        uint32_t v = at(i) << 16 | at(i + 1) << 8 | at(i + 2);
        out += kDigits[v >> 18 & 63];
        out += kDigits[v >> 12 & 63];
        out += kDigits[v >> 6 & 63];
        out += kDigits[v & 63];
    }
    size_t rest = bytes.size() - i;
    if (rest > 0) {
        uint32_t v = at(i) << 16 | (rest == 2 ? at(i + 1) << 8 : 0);
        out += kDigits[v >> 18 & 63];
        out += kDigits[v >> 12 & 63];
        out += rest == 2 ? kDigits[v >> 6 & 63] : '=';
        out += '=';
    }
    return out;
}

std::string Proportion(double x, int decimals) {
    if (std::isnan(x)) return "–";
    return sampler::stats::FormatUnit(x, decimals);
}

std::string Number(double x, int significant) {
    if (std::isnan(x)) return "–";
    if (std::isinf(x)) return x > 0 ? "∞" : "−∞";
    char buf[64];
    std::snprintf(buf, sizeof buf, "%.*g", significant, x);
    std::string s = buf;
    // %g may print 1e+06 for big numbers; print those plainly when integral.
    if (s.find('e') != std::string::npos && std::fabs(x) < 1e15 && x == std::floor(x)) {
        std::snprintf(buf, sizeof buf, "%.0f", x);
        s = buf;
    }
    if (s == "-0") s = "0";
    return s;
}

std::string PCell(double p) {
    if (std::isnan(p)) return "n/a";  // no test (a subject not compared)
    std::string s = sampler::stats::FormatPValue(p);
    if (s.rfind("p = ", 0) == 0) return s.substr(4);
    if (s.rfind("p ", 0) == 0) return s.substr(2);
    return s;
}

std::string UrlPath(std::string_view path) {
    static const char kHex[] = "0123456789ABCDEF";
    std::string out;
    for (unsigned char c : path) {
        if (std::isalnum(c) || c == '-' || c == '.' || c == '_' || c == '~' || c == '/') {
            out += static_cast<char>(c);
        } else {
            out += '%';
            out += kHex[c >> 4];
            out += kHex[c & 15];
        }
    }
    return out;
}

}  // namespace coniectura::reports
