#pragma once

// The geometry of one leaf as every exporter writes it, and the consistency check of a
// model's leaf ranges. Exporters read leaves through GetLeafGeometry only, so a GLB, an OBJ
// and a leaves file of the same model always agree on what each leaf contains.

#include <cstdint>
#include <glm/glm.hpp>
#include <string>
#include <vector>

#include "core/geom/mesh.h"

namespace coniectura::exporter {

// A leaf's own vertices and triangles, copied out of the shared mesh and made writable.
struct LeafGeometry {
    std::vector<glm::vec3> positions;  // the leaf's vertex range; non-finite coordinates -> 0
    std::vector<glm::vec3> normals;    // one per position, unit length (see GetLeafGeometry)
    std::vector<uint32_t> indices;     // three per triangle, rebased: 0 is the first position
    // By uv set (0..9): one per position when the leaf has the set (non-finite -> 0), else
    // empty. Sized to the leaf's highest set + 1 (empty when it has none).
    std::vector<std::vector<glm::vec2>> uvs;

    size_t TriangleCount() const { return indices.size() / 3; }
    bool Empty() const { return indices.empty(); }
};

// The writable geometry of `leaf`. Its vertex range is clipped to the mesh, and triangles
// with an index outside that range (or a trailing partial triangle) are dropped, so any
// model gives valid output; CheckModel reports such models. A normal that is missing,
// non-finite or near zero is replaced by the normal of a triangle using the vertex, else
// by +y; the others are renormalised. Leaves without triangles give Empty() geometry.
// A uv set the leaf claims (Leaf::uvSets) but the mesh does not cover is left out.
LeafGeometry GetLeafGeometry(const geom::Mesh &mesh, const geom::Leaf &leaf);

// The number of triangles GetLeafGeometry(mesh, leaf) keeps, without copying anything.
size_t LeafTriangleCount(const geom::Mesh &mesh, const geom::Leaf &leaf);

// An empty string when the mesh has one normal per position and every leaf's ranges lie
// inside the mesh, its index count is a multiple of three, its indices point into its own
// vertex range and its initial shape exists; otherwise a message naming the first problem.
[[nodiscard]] std::string CheckModel(const geom::Model &model);

// The initial shape's name of `leaf`, or "" when its index is out of range.
const std::string &InitialShapeName(const geom::Model &model, const geom::Leaf &leaf);

}  // namespace coniectura::exporter
