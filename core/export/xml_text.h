#pragma once

// Text for XML 1.0 documents (X3D, SVG), written once for every exporter.

#include <string>
#include <string_view>

namespace coniectura::exporter {

// Appends `s` as XML text: `&`, `<`, `>` escaped; the quote that delimits the
// attribute it goes in escaped (`quote` 0: both quotes, good anywhere); tab
// and line breaks as character references (attribute-value normalisation
// would turn raw ones into spaces); every byte that does not start an XML
// character — malformed, overlong or truncated UTF-8, surrogates, code points
// beyond U+10FFFF, U+FFFE, U+FFFF, other controls — as U+FFFD.
void AppendXmlText(std::string &out, std::string_view s, char quote = 0);

inline std::string XmlText(std::string_view s) {
    std::string out;
    out.reserve(s.size());
    AppendXmlText(out, s);
    return out;
}

}  // namespace coniectura::exporter
