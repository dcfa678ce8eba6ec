#include "core/export/color.h"

#include <bit>
#include <cmath>

namespace coniectura::exporter {

namespace {

float ClampChannel(float v) {
    if (!(v > 0.0f)) return 0.0f;  // NaN, negatives and -0
    return v < 1.0f ? v : 1.0f;
}

int Level(float v) {
    return static_cast<int>(std::lround(static_cast<double>(v) * 255.0));
}

}  // namespace

glm::vec4 ClampColor(const glm::vec4 &c) {
    return {ClampChannel(c.r), ClampChannel(c.g), ClampChannel(c.b), ClampChannel(c.a)};
}

double SrgbToLinear(double encoded) {
    if (encoded <= 0.04045) return encoded / 12.92;
    return std::pow((encoded + 0.055) / 1.055, 2.4);
}

std::string ColorHex(const glm::vec4 &c) {
    static constexpr char kDigits[] = "0123456789abcdef";
    glm::vec4 k = ClampColor(c);
    std::string hex = "#";
    auto put = [&](int level) {
        hex += kDigits[level >> 4];
        hex += kDigits[level & 15];
    };
    put(Level(k.r));
    put(Level(k.g));
    put(Level(k.b));
    if (Level(k.a) < 255) put(Level(k.a));
    return hex;
}

int ColorTable::Add(const glm::vec4 &c) {
    glm::vec4 k = ClampColor(c);
    std::array<uint32_t, 4> bits = {std::bit_cast<uint32_t>(k.r), std::bit_cast<uint32_t>(k.g),
                                    std::bit_cast<uint32_t>(k.b), std::bit_cast<uint32_t>(k.a)};
    auto [it, added] = index_.try_emplace(bits, static_cast<int>(colors_.size()));
    if (added) colors_.push_back(k);
    return it->second;
}

int LookTable::Add(const glm::vec4 &c, const geom::Material *m) {
    static const geom::Material kDefaults;
    int color = colors_.Add(c);
    int material = -1;
    if (m && !(*m == kDefaults)) {
        for (size_t i = 0; i < materials_.size() && material < 0; ++i) {
            if (*materials_[i] == *m) material = static_cast<int>(i);
        }
        if (material < 0) {
            material = static_cast<int>(materials_.size());
            materials_.push_back(m);
        }
    }
    auto [it, added] = index_.try_emplace({color, material}, static_cast<int>(looks_.size()));
    if (added)
        looks_.push_back({colors_.Colors()[color], material < 0 ? nullptr : materials_[material]});
    return it->second;
}

}  // namespace coniectura::exporter
