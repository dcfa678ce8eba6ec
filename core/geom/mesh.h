#pragma once

#include <array>
#include <cstdint>
#include <string>
#include <variant>
#include <vector>

#include <glm/glm.hpp>

#include <memory>

#include "core/geom/material.h"
#include "core/geom/scope.h"

namespace coniectura::geom {

// A triangle mesh in world coordinates with flat per-vertex normals. Leaves do
// not share vertices, so a leaf is a contiguous range of vertices and indices.
struct Mesh {
    std::vector<glm::vec3> positions;
    std::vector<glm::vec3> normals;
    std::vector<uint32_t> indices;  // three per triangle
    // Texture coordinates by CGA uv set (0..9): uvs[i] is empty when no leaf
    // has set i, else it covers at least the vertex range of every leaf that
    // has it (Leaf::uvSets); the entries of other vertices are (0, 0).
    std::array<std::vector<glm::vec2>, 10> uvs;

    size_t TriangleCount() const { return indices.size() / 3; }
};

// A named value written into exports (attr values of an initial shape).
struct NamedValue {
    std::string name;
    std::variant<double, bool, std::string> value;
};

// One leaf shape of a derived model: its identity, appearance and geometry.
struct Leaf {
    std::string key;        // element key, e.g. "Lot/Building/Front/Tile#2/Window"
    std::string label;      // rule name of the leaf
    std::string ruleLoc;    // "file:line:col" of the rule (or successor) that made it
    glm::vec4 color{1.0f};  // RGBA in [0,1], sRGB-encoded as written in the rules ("#rrggbb")
    std::string asset;      // inserted asset path, empty for built geometry
    // Its material beyond colour and opacity (set(material.…)); null: the defaults.
    std::shared_ptr<const Material> material;
    Scope scope;
    int initialShape = 0;  // index into Model::initialShapes
    uint32_t firstVertex = 0, vertexCount = 0;
    uint32_t firstIndex = 0, indexCount = 0;  // indices are absolute into Mesh::positions
    uint16_t uvSets = 0;                      // bit i: the leaf has uv set i (Mesh::uvs[i])
    // More values exports attach to the leaf (a study's frequency of the
    // element and its interval, for instance).
    std::vector<NamedValue> extras;
};

struct InitialShapeInfo {
    std::string name;
    uint64_t seed = 0;
    std::vector<NamedValue> attrs;  // in declaration order
};

// A derived model: every leaf of every initial shape, in derivation order.
struct Model {
    Mesh mesh;
    std::vector<Leaf> leaves;
    std::vector<InitialShapeInfo> initialShapes;
    // Exports write each leaf's colour as a per-vertex colour too (glTF
    // COLOR_0), for viewers that colour by vertex (a frequency colouring).
    bool vertexColors = false;
};

}  // namespace coniectura::geom
