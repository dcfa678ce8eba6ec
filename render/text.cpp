#include "render/text.h"

#include "render/codec.h"

namespace coniectura::render {

std::string DrawText(Image8 &image, int x, int y, std::string_view text, const TextStyle &style,
                     TextAlign align) {
    if (text.empty() || image.width <= 0 || image.height <= 0) return {};
    std::string err;
    const codec::Api *api = codec::Load(&err);
    if (!api) return "cannot draw text: " + err;
    return api->drawText(image, x, y, text, style, align);
}

glm::ivec2 TextSize(std::string_view text, const TextStyle &style) {
    if (text.empty()) return {0, 0};
    const codec::Api *api = codec::Load(nullptr);
    if (!api) return {-1, -1};
    return api->textSize(text, style);
}

std::string FitText(std::string_view text, int maxWidth, const TextStyle &style) {
    if (TextSize(text, style).x <= maxWidth) return std::string(text);
    // Character boundaries: bytes that are not UTF-8 continuation bytes.
    // ASCII dots, not U+2026: OIIO 2.4's render_text keeps only the low byte of
    // code points above U+00FF (U+2026 comes out as '&').
    std::string best = "...";
    size_t lo = 0, hi = text.size();
    while (lo < hi) {  // longest prefix (in bytes, snapped to a boundary) that fits
        size_t mid = (lo + hi + 1) / 2;
        while (mid > 0 && mid < text.size() &&
               (static_cast<unsigned char>(text[mid]) & 0xC0) == 0x80) {
            --mid;
        }
        if (mid <= lo) break;
        std::string candidate = std::string(text.substr(0, mid)) + "...";
        if (TextSize(candidate, style).x <= maxWidth) {
            best = candidate;
            lo = mid;
        } else {
            hi = mid - 1;
        }
    }
    return best;
}

}  // namespace coniectura::render
