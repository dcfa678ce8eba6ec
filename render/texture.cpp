#include "render/texture.h"

#include <algorithm>
#include <cmath>

#include "render/color.h"

namespace coniectura::render {

std::shared_ptr<const Texture> Texture::FromImage(const Image8 &srgb) {
    if (srgb.width <= 0 || srgb.height <= 0 || srgb.channels < 1) return nullptr;
    auto t = std::make_shared<Texture>();
    Level base{srgb.width, srgb.height, std::vector<glm::vec3>(size_t(srgb.width) * srgb.height)};
    float linear[256];
    for (int i = 0; i < 256; ++i) linear[i] = SrgbToLinear(static_cast<float>(i) / 255.0f);
    for (int y = 0; y < srgb.height; ++y) {
        for (int x = 0; x < srgb.width; ++x) {
            const uint8_t *p = srgb.At(x, y);
            glm::vec3 &c = base.texels[size_t(y) * srgb.width + x];
            c = srgb.channels >= 3 ? glm::vec3(linear[p[0]], linear[p[1]], linear[p[2]])
                                   : glm::vec3(linear[p[0]]);
        }
    }
    t->levels_.push_back(std::move(base));
    // Each next level: 2 × 2 box filter (a lone last row or column is kept).
    while (t->levels_.back().width > 1 || t->levels_.back().height > 1) {
        const Level &up = t->levels_.back();
        Level next{std::max(1, up.width / 2), std::max(1, up.height / 2), {}};
        next.texels.resize(size_t(next.width) * next.height);
        for (int y = 0; y < next.height; ++y) {
            for (int x = 0; x < next.width; ++x) {
                int x0 = std::min(2 * x, up.width - 1), x1 = std::min(2 * x + 1, up.width - 1);
                int y0 = std::min(2 * y, up.height - 1), y1 = std::min(2 * y + 1, up.height - 1);
                auto at = [&](int i, int j) { return up.texels[size_t(j) * up.width + i]; };
                next.texels[size_t(y) * next.width + x] =
                    0.25f * (at(x0, y0) + at(x1, y0) + at(x0, y1) + at(x1, y1));
            }
        }
        t->levels_.push_back(std::move(next));
    }
    return t;
}

glm::vec3 Texture::Lookup(const glm::vec2 &uv, float footprint) const {
    int level = 0;
    if (footprint > 1.0f) {
        level = static_cast<int>(std::lround(std::log2(footprint)));
        level = std::clamp(level, 0, static_cast<int>(levels_.size()) - 1);
    }
    const Level &l = levels_[level];
    // Texel centres at half-integers; v up from the bottom row.
    float fx = (uv.x - std::floor(uv.x)) * static_cast<float>(l.width) - 0.5f;
    float fy = (1.0f - (uv.y - std::floor(uv.y))) * static_cast<float>(l.height) - 0.5f;
    float bx = std::floor(fx), by = std::floor(fy);
    float tx = fx - bx, ty = fy - by;
    auto wrap = [](int i, int n) { return ((i % n) + n) % n; };
    int x0 = wrap(static_cast<int>(bx), l.width), x1 = wrap(static_cast<int>(bx) + 1, l.width);
    int y0 = wrap(static_cast<int>(by), l.height), y1 = wrap(static_cast<int>(by) + 1, l.height);
    auto at = [&](int i, int j) { return l.texels[size_t(j) * l.width + i]; };
    glm::vec3 top = at(x0, y0) * (1.0f - tx) + at(x1, y0) * tx;
    glm::vec3 bottom = at(x0, y1) * (1.0f - tx) + at(x1, y1) * tx;
    return top * (1.0f - ty) + bottom * ty;
}

std::shared_ptr<const Texture> TextureLibrary::Get(const std::string &path, std::string *error) {
    std::lock_guard<std::mutex> lock(mu_);
    auto it = entries_.find(path);
    if (it == entries_.end()) {
        Entry e;
        std::optional<Image8> image = ReadImage8(path, &e.error);
        if (image) e.texture = Texture::FromImage(*image);
        if (!e.texture && e.error.empty()) e.error = path + ": empty image";
        it = entries_.emplace(path, std::move(e)).first;
    }
    if (error) *error = it->second.error;
    return it->second.texture;
}

}  // namespace coniectura::render
