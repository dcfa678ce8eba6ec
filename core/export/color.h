#pragma once

// Colours as exports write them. Leaf colours are sRGB-encoded RGBA in [0,1], as the rules
// write them ("#rrggbb"); glTF wants linear factors, OBJ/MTL and the leaves file keep sRGB.

#include <array>
#include <cstdint>
#include <glm/glm.hpp>
#include <map>
#include <string>
#include <vector>

#include "core/geom/material.h"

namespace coniectura::exporter {

// `c` with every channel clamped to [0,1]; NaN becomes 0 and -0 becomes +0, so equal
// colours compare (and hash) equal bit for bit.
glm::vec4 ClampColor(const glm::vec4 &c);

// The sRGB transfer function inverted (IEC 61966-2-1): an sRGB-encoded channel in [0,1] to
// linear light in [0,1].
double SrgbToLinear(double encoded);

// "#rrggbb", or "#rrggbbaa" when the alpha rounds below 255, lower-case; of the clamped
// colour, each channel rounded to the nearest of 256 levels.
std::string ColorHex(const glm::vec4 &c);

// Distinct colours in first-use order: the material table of an export. Colours are
// clamped first (ClampColor) and then compared exactly.
class ColorTable {
  public:
    // The index of `c` in the table, adding it when new.
    int Add(const glm::vec4 &c);
    // Clamped colours, by index.
    const std::vector<glm::vec4> &Colors() const { return colors_; }

  private:
    std::vector<glm::vec4> colors_;
    std::map<std::array<uint32_t, 4>, int> index_;
};

// Distinct looks (a colour and a material) in first-use order: the material table of an
// export. A null material, or one equal to the defaults, is the defaults (nullptr in
// Looks()), so models that set no material export as before.
class LookTable {
  public:
    struct Look {
        glm::vec4 color;                 // clamped
        const geom::Material *material;  // null: the defaults; owned by the model
    };
    int Add(const glm::vec4 &c, const geom::Material *m);
    const std::vector<Look> &Looks() const { return looks_; }

  private:
    ColorTable colors_;
    std::vector<const geom::Material *> materials_;  // distinct by value
    std::map<std::pair<int, int>, int> index_;       // (colour, material) -> look
    std::vector<Look> looks_;
};

}  // namespace coniectura::exporter
