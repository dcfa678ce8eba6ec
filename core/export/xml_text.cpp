#include "core/export/xml_text.h"

#include <algorithm>

namespace coniectura::exporter {

namespace {

constexpr std::string_view kReplacement = "\xEF\xBF\xBD";  // U+FFFD

// Length of the valid UTF-8 sequence starting at s[i] (a non-ASCII lead byte), or 0 when it
// is malformed, overlong, a surrogate, beyond U+10FFFF, or U+FFFE/U+FFFF (not XML chars).
size_t Utf8Length(std::string_view s, size_t i) {
    auto byte = [&](size_t k) { return static_cast<unsigned char>(s[k]); };
    auto cont = [&](size_t k, unsigned lo = 0x80, unsigned hi = 0xBF) {
        return k < s.size() && byte(k) >= lo && byte(k) <= hi;
    };
    unsigned c = byte(i);
    if (c >= 0xC2 && c <= 0xDF) return cont(i + 1) ? 2 : 0;
    if (c >= 0xE0 && c <= 0xEF) {
        unsigned lo = c == 0xE0 ? 0xA0 : 0x80, hi = c == 0xED ? 0x9F : 0xBF;
        if (!cont(i + 1, lo, hi) || !cont(i + 2)) return 0;
        if (c == 0xEF && byte(i + 1) == 0xBF && byte(i + 2) >= 0xBE) return 0;  // FFFE, FFFF
        return 3;
    }
    if (c >= 0xF0 && c <= 0xF4) {
        unsigned lo = c == 0xF0 ? 0x90 : 0x80, hi = c == 0xF4 ? 0x8F : 0xBF;
        return cont(i + 1, lo, hi) && cont(i + 2) && cont(i + 3) ? 4 : 0;
    }
    return 0;
}

}  // namespace

void AppendXmlText(std::string &out, std::string_view s, char quote) {
    // Coordinate lists, most of an X3D document, need nothing: copied whole.
    if (std::all_of(s.begin(), s.end(), [](char ch) {
            unsigned char c = static_cast<unsigned char>(ch);
            return c >= 0x20 && c < 0x80 && c != '&' && c != '<' && c != '>' && c != '"' &&
                   c != '\'';
        })) {
        out += s;
        return;
    }
    for (size_t i = 0; i < s.size();) {
        unsigned char c = static_cast<unsigned char>(s[i]);
        if (c >= 0x80) {
            size_t len = Utf8Length(s, i);
            if (len == 0) {
                out += kReplacement;
                ++i;
            } else {
                out.append(s, i, len);
                i += len;
            }
            continue;
        }
        switch (c) {
        case '&': out += "&amp;"; break;
        case '<': out += "&lt;"; break;
        case '>': out += "&gt;"; break;
        case '"': out += quote == '\'' ? "\"" : "&quot;"; break;
        case '\'': out += quote == '"' ? "'" : "&apos;"; break;
        case '\t': out += "&#9;"; break;
        case '\n': out += "&#10;"; break;
        case '\r': out += "&#13;"; break;
        default:
            if (c < 0x20) {
                out += kReplacement;  // not an XML 1.0 character, even as a reference
            } else {
                out += static_cast<char>(c);
            }
        }
        ++i;
    }
}

}  // namespace coniectura::exporter
