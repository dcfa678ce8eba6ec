#pragma once

// Internal to core/eval: CGA's material.* shape attributes beyond the colour
// channels and opacity (which Shape::color holds): their names, reading them
// (an expression `material.shininess`) and set(material.…, v).

#include <string_view>

#include "core/eval/run.h"

namespace coniectura::eval::detail {

// The key `name` stands for ("material.specular.r", "material.colormap.su"),
// or -1.
[[nodiscard]] int FindMaterialKey(std::string_view name);
// The shape's value of key `key` (a float, bool or string).
[[nodiscard]] Value MaterialValue(const Shape &s, int key);
// set(material.<key>, v): checks the value's type and range (failing at `loc`)
// and gives the shape a material of its own with it; successors inherit it.
void SetMaterialValue(Shape &s, int key, const Value &v, const FileLoc &loc);
// The texture channel (index into geom::kTextureChannels) whose file `key`
// names ("material.colormap"), or -1.
[[nodiscard]] int TextureChannelOfKey(int key);

}  // namespace coniectura::eval::detail
