#include "core/export/leaf_geometry.h"

#include <algorithm>
#include <cmath>

namespace coniectura::exporter {

namespace {

// [begin, end) of a range clipped to `size`, computed without overflow.
struct Range {
    size_t begin = 0, end = 0;
};

Range Clip(uint32_t first, uint32_t count, size_t size) {
    size_t begin = std::min<size_t>(first, size);
    size_t end = std::min<size_t>(static_cast<size_t>(first) + count, size);
    return {begin, end};
}

bool Finite(const glm::vec3 &v) {
    return std::isfinite(v.x) && std::isfinite(v.y) && std::isfinite(v.z);
}

// The unit vector along `v`, or nothing when v is non-finite or too short to normalise.
bool TryNormalize(const glm::vec3 &v, glm::vec3 *out) {
    if (!Finite(v)) return false;
    double len = std::sqrt(double(v.x) * v.x + double(v.y) * v.y + double(v.z) * v.z);
    if (!(len > 1e-12)) return false;
    *out = glm::vec3(glm::dvec3(v) / len);
    return true;
}

// Calls f(a, b, c) with the rebased indices of every triangle of `leaf` that lies inside
// its clipped vertex range.
template <typename F>
void ForEachTriangle(const geom::Mesh &mesh, const geom::Leaf &leaf, F f) {
    Range v = Clip(leaf.firstVertex, leaf.vertexCount, mesh.positions.size());
    Range ix = Clip(leaf.firstIndex, leaf.indexCount, mesh.indices.size());
    for (size_t i = ix.begin; i + 3 <= ix.end; i += 3) {
        uint32_t t[3];
        bool inside = true;
        for (int k = 0; k < 3; ++k) {
            uint32_t index = mesh.indices[i + k];
            inside = inside && index >= v.begin && index < v.end;
            t[k] = static_cast<uint32_t>(index - v.begin);
        }
        if (inside) f(t[0], t[1], t[2]);
    }
}

}  // namespace

LeafGeometry GetLeafGeometry(const geom::Mesh &mesh, const geom::Leaf &leaf) {
    LeafGeometry g;
    ForEachTriangle(mesh, leaf, [&](uint32_t a, uint32_t b, uint32_t c) {
        g.indices.insert(g.indices.end(), {a, b, c});
    });
    if (g.indices.empty()) return g;

    Range v = Clip(leaf.firstVertex, leaf.vertexCount, mesh.positions.size());
    size_t n = v.end - v.begin;
    g.positions.resize(n);
    g.normals.resize(n);
    std::vector<bool> good(n, false);
    for (size_t i = 0; i < n; ++i) {
        glm::vec3 p = mesh.positions[v.begin + i];
        for (int k = 0; k < 3; ++k) p[k] = std::isfinite(p[k]) ? p[k] : 0.0f;
        g.positions[i] = p;
        if (v.begin + i < mesh.normals.size())
            good[i] = TryNormalize(mesh.normals[v.begin + i], &g.normals[i]);
    }
    // Vertices are not shared between leaves and normals are flat, so the normal of any
    // triangle through a vertex is the right repair.
    for (size_t t = 0; t < g.indices.size(); t += 3) {
        const uint32_t *tri = &g.indices[t];
        if (good[tri[0]] && good[tri[1]] && good[tri[2]]) continue;
        glm::dvec3 p0(g.positions[tri[0]]), p1(g.positions[tri[1]]), p2(g.positions[tri[2]]);
        glm::vec3 faceNormal;
        if (!TryNormalize(glm::vec3(glm::cross(p1 - p0, p2 - p0)), &faceNormal)) continue;
        for (int k = 0; k < 3; ++k) {
            if (good[tri[k]]) continue;
            g.normals[tri[k]] = faceNormal;
            good[tri[k]] = true;
        }
    }
    for (size_t i = 0; i < n; ++i)
        if (!good[i]) g.normals[i] = glm::vec3(0.0f, 1.0f, 0.0f);
    for (size_t set = 0; set < mesh.uvs.size(); ++set) {
        const std::vector<glm::vec2> &uvs = mesh.uvs[set];
        if (!(leaf.uvSets & (1u << set)) || uvs.size() < v.end) continue;
        g.uvs.resize(set + 1);
        g.uvs[set].resize(n);
        for (size_t i = 0; i < n; ++i) {
            glm::vec2 uv = uvs[v.begin + i];
            for (int k = 0; k < 2; ++k) uv[k] = std::isfinite(uv[k]) ? uv[k] : 0.0f;
            g.uvs[set][i] = uv;
        }
    }
    return g;
}

size_t LeafTriangleCount(const geom::Mesh &mesh, const geom::Leaf &leaf) {
    size_t count = 0;
    ForEachTriangle(mesh, leaf, [&](uint32_t, uint32_t, uint32_t) { ++count; });
    return count;
}

std::string CheckModel(const geom::Model &model) {
    const geom::Mesh &mesh = model.mesh;
    if (mesh.normals.size() != mesh.positions.size())
        return "mesh has " + std::to_string(mesh.normals.size()) + " normals for " +
               std::to_string(mesh.positions.size()) + " positions";
    for (size_t l = 0; l < model.leaves.size(); ++l) {
        const geom::Leaf &leaf = model.leaves[l];
        std::string where = "leaf " + std::to_string(l) + " '" + leaf.key + "': ";
        uint64_t vertexEnd = uint64_t(leaf.firstVertex) + leaf.vertexCount;
        uint64_t indexEnd = uint64_t(leaf.firstIndex) + leaf.indexCount;
        if (vertexEnd > mesh.positions.size())
            return where + "vertex range ends at " + std::to_string(vertexEnd) +
                   ", past the mesh's " + std::to_string(mesh.positions.size()) + " vertices";
        if (indexEnd > mesh.indices.size())
            return where + "index range ends at " + std::to_string(indexEnd) +
                   ", past the mesh's " + std::to_string(mesh.indices.size()) + " indices";
        if (leaf.indexCount % 3 != 0)
            return where + "index count " + std::to_string(leaf.indexCount) +
                   " is not a multiple of 3";
        for (uint64_t i = leaf.firstIndex; i < indexEnd; ++i) {
            uint32_t index = mesh.indices[i];
            if (index < leaf.firstVertex || index >= vertexEnd)
                return where + "index " + std::to_string(index) + " lies outside its vertex " +
                       "range [" + std::to_string(leaf.firstVertex) + ", " +
                       std::to_string(vertexEnd) + ")";
        }
        if (leaf.initialShape < 0 || size_t(leaf.initialShape) >= model.initialShapes.size())
            return where + "initial shape " + std::to_string(leaf.initialShape) +
                   " does not exist (" + std::to_string(model.initialShapes.size()) +
                   " initial shapes)";
    }
    return {};
}

const std::string &InitialShapeName(const geom::Model &model, const geom::Leaf &leaf) {
    static const std::string kNone;
    if (leaf.initialShape < 0 || size_t(leaf.initialShape) >= model.initialShapes.size())
        return kNone;
    return model.initialShapes[leaf.initialShape].name;
}

}  // namespace coniectura::exporter
