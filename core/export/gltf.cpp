#include "core/export/gltf.h"

#include <algorithm>
#include <bit>
#include <cstdint>
#include <limits>
#include <nlohmann/json.hpp>
#include <variant>
#include <vector>

#include "core/base/file_util.h"
#include "core/export/color.h"
#include "core/export/leaf_geometry.h"

namespace coniectura::exporter {

namespace {

// Insertion-ordered, so the JSON reads in the order the spec lists its properties.
using Json = nlohmann::ordered_json;

constexpr uint32_t kGlbMagic = 0x46546C67;  // "glTF"
constexpr uint32_t kGlbVersion = 2;
constexpr uint32_t kChunkJson = 0x4E4F534A;  // "JSON"
constexpr uint32_t kChunkBin = 0x004E4942;   // "BIN\0"
constexpr int kFloat = 5126;
constexpr int kUnsignedShort = 5123;
constexpr int kUnsignedInt = 5125;
constexpr int kArrayBuffer = 34962;
constexpr int kElementArrayBuffer = 34963;
// UNSIGNED_SHORT indices may reach 65534: 65535 is the primitive-restart value glTF forbids.
constexpr size_t kMaxShortVertices = 65535;

// Little-endian whatever the host, as GLB requires.
void AppendU32(std::string &out, uint32_t v) {
    for (int k = 0; k < 4; ++k) out += static_cast<char>((v >> (8 * k)) & 0xFF);
}
void AppendU16(std::string &out, uint16_t v) {
    out += static_cast<char>(v & 0xFF);
    out += static_cast<char>(v >> 8);
}
void AppendF32(std::string &out, float v) {
    AppendU32(out, std::bit_cast<uint32_t>(v));
}
void PadTo4(std::string &out, char fill) {
    while (out.size() % 4 != 0) out += fill;
}

Json Vec3(const glm::vec3 &v) {
    return Json::array(
        {static_cast<double>(v.x), static_cast<double>(v.y), static_cast<double>(v.z)});
}

Json AttrValue(const geom::NamedValue &attr) {
    return std::visit([](const auto &v) { return Json(v); }, attr.value);
}

// What glTF has no field for (CGA's Phong terms, shader, texture channels with their
// placement), as the material's extras.
Json MaterialExtras(const geom::Material &mat) {
    auto rgb = [](const glm::dvec3 &c) { return Json::array({c.r, c.g, c.b}); };
    Json x;
    x["shader"] = mat.shader;
    x["ambient"] = rgb(mat.ambient);
    x["specular"] = rgb(mat.specular);
    x["shininess"] = mat.shininess;
    x["reflectivity"] = mat.reflectivity;
    x["bumpValue"] = mat.bumpValue;
    Json maps = Json::object();
    for (size_t i = 0; i < mat.maps.size(); ++i) {
        const geom::TextureMap &t = mat.maps[i];
        if (t.file.empty()) continue;
        maps[std::string(geom::kTextureChannels[i])] = {
            {"file", t.file}, {"su", t.su}, {"sv", t.sv}, {"tu", t.tu}, {"tv", t.tv}, {"rw", t.rw}};
    }
    if (!maps.empty()) x["maps"] = std::move(maps);
    return x;
}

Json Material(const LookTable::Look &look) {
    static const geom::Material kDefaults;
    const glm::vec4 &srgb = look.color;
    const geom::Material &mat = look.material ? *look.material : kDefaults;
    Json pbr;
    pbr["baseColorFactor"] = Json::array({SrgbToLinear(srgb.r), SrgbToLinear(srgb.g),
                                          SrgbToLinear(srgb.b), static_cast<double>(srgb.a)});
    pbr["metallicFactor"] = mat.metallic;
    pbr["roughnessFactor"] = mat.roughness;
    Json m;
    m["name"] = mat.name.empty() ? ColorHex(srgb) : mat.name;
    m["pbrMetallicRoughness"] = std::move(pbr);
    if (mat.emissive != glm::dvec3(0.0)) {
        m["emissiveFactor"] =
            Json::array({SrgbToLinear(mat.emissive.r), SrgbToLinear(mat.emissive.g),
                         SrgbToLinear(mat.emissive.b)});
    }
    if (srgb.a < 1.0f) m["alphaMode"] = "BLEND";
    // Facades, tiles and roofs are single faces: visible from both sides (CGA's default).
    m["doubleSided"] = mat.doubleSided;
    if (look.material) m["extras"] = MaterialExtras(mat);
    return m;
}

// The binary buffer and the JSON arrays that describe it, filled leaf by leaf.
struct GeometryWriter {
    std::string positions, normals, indices;  // the buffer views
    std::string colors;                       // COLOR_0, when the model asks for it
    Json accessors = Json::array();
    Json meshes = Json::array();

    Json Accessor(int view, size_t offset, int componentType, size_t count, const char *type) {
        Json a;
        a["bufferView"] = view;
        a["byteOffset"] = offset;
        a["componentType"] = componentType;
        a["count"] = count;
        a["type"] = type;
        return a;
    }

    // Appends the leaf's data and its mesh; returns the mesh index.
    int AddMesh(const std::string &name, const LeafGeometry &g, int material,
                const glm::vec4 *vertexColor = nullptr) {
        size_t n = g.positions.size();
        glm::vec3 lo(std::numeric_limits<float>::max()), hi(-std::numeric_limits<float>::max());
        Json position = Accessor(0, positions.size(), kFloat, n, "VEC3");
        for (const glm::vec3 &p : g.positions) {
            lo = glm::min(lo, p);
            hi = glm::max(hi, p);
            for (int k = 0; k < 3; ++k) AppendF32(positions, p[k]);
        }
        position["min"] = Vec3(lo);
        position["max"] = Vec3(hi);
        Json normal = Accessor(1, normals.size(), kFloat, n, "VEC3");
        for (const glm::vec3 &v : g.normals)
            for (int k = 0; k < 3; ++k) AppendF32(normals, v[k]);
        bool shortIndices = n <= kMaxShortVertices;
        Json index = Accessor(2, indices.size(), shortIndices ? kUnsignedShort : kUnsignedInt,
                              g.indices.size(), "SCALAR");
        for (uint32_t i : g.indices) {
            if (shortIndices)
                AppendU16(indices, static_cast<uint16_t>(i));
            else
                AppendU32(indices, i);
        }
        PadTo4(indices, '\0');  // keeps the next accessor aligned for UNSIGNED_INT

        int first = static_cast<int>(accessors.size());
        accessors.push_back(std::move(position));
        accessors.push_back(std::move(normal));
        accessors.push_back(std::move(index));
        Json primitive;
        primitive["attributes"] = {{"POSITION", first}, {"NORMAL", first + 1}};
        primitive["indices"] = first + 2;
        if (vertexColor) {
            Json color = Accessor(3, colors.size(), kFloat, n, "VEC3");
            glm::vec4 c = ClampColor(*vertexColor);
            for (size_t v = 0; v < n; ++v)
                for (int k = 0; k < 3; ++k)
                    AppendF32(colors, static_cast<float>(SrgbToLinear(c[k])));
            accessors.push_back(std::move(color));
            primitive["attributes"]["COLOR_0"] = first + 3;
        }
        primitive["material"] = material;
        Json mesh;
        mesh["name"] = name;
        mesh["primitives"] = Json::array({std::move(primitive)});
        meshes.push_back(std::move(mesh));
        return static_cast<int>(meshes.size()) - 1;
    }

    Json BufferViews() const {
        Json views = Json::array();
        size_t offset = 0;
        auto add = [&](const std::string &data, int target, bool strided) {
            Json v;
            v["buffer"] = 0;
            v["byteOffset"] = offset;
            v["byteLength"] = data.size();
            if (strided) v["byteStride"] = 12;  // required: several accessors share the view
            v["target"] = target;
            views.push_back(std::move(v));
            offset += data.size();
        };
        add(positions, kArrayBuffer, true);
        add(normals, kArrayBuffer, true);
        add(indices, kElementArrayBuffer, false);
        if (!colors.empty()) add(colors, kArrayBuffer, true);
        return views;
    }
};

std::string Dump(const Json &j) {
    // Invalid UTF-8 in a key or label is replaced rather than thrown on.
    return j.dump(-1, ' ', false, Json::error_handler_t::replace);
}

}  // namespace

std::string WriteGlb(const geom::Model &model) {
    const size_t shapeCount = model.initialShapes.size();
    Json nodes = Json::array();
    std::vector<Json> roots(shapeCount);
    std::vector<Json> attrsByShape(shapeCount, Json::object());
    for (size_t s = 0; s < shapeCount; ++s) {
        const geom::InitialShapeInfo &shape = model.initialShapes[s];
        roots[s]["name"] = shape.name;
        roots[s]["children"] = Json::array();
        roots[s]["extras"] = {{"initialShape", shape.name}, {"seed", std::to_string(shape.seed)}};
        for (const geom::NamedValue &attr : shape.attrs)
            attrsByShape[s][attr.name] = AttrValue(attr);
    }

    // Roots take the first node indices, leaves follow in derivation order.
    GeometryWriter writer;
    LookTable looks;
    Json sceneNodes = Json::array();
    for (size_t s = 0; s < shapeCount; ++s) sceneNodes.push_back(s);
    std::vector<Json> leafNodes;
    leafNodes.reserve(model.leaves.size());
    for (const geom::Leaf &leaf : model.leaves) {
        size_t nodeIndex = shapeCount + leafNodes.size();
        bool validShape = leaf.initialShape >= 0 && size_t(leaf.initialShape) < shapeCount;
        Json node;
        node["name"] = leaf.key;
        LeafGeometry g = GetLeafGeometry(model.mesh, leaf);
        if (!g.Empty()) {
            // With vertex colours the material is white: glTF multiplies the two.
            int material =
                looks.Add(model.vertexColors ? glm::vec4(1.0f) : leaf.color, leaf.material.get());
            node["mesh"] =
                writer.AddMesh(leaf.key, g, material, model.vertexColors ? &leaf.color : nullptr);
        }
        Json extras;
        extras["key"] = leaf.key;
        extras["label"] = leaf.label;
        extras["ruleLoc"] = leaf.ruleLoc;
        if (!leaf.asset.empty()) extras["asset"] = leaf.asset;
        extras["initialShape"] = InitialShapeName(model, leaf);
        extras["attrs"] = validShape ? attrsByShape[leaf.initialShape] : Json::object();
        for (const geom::NamedValue &extra : leaf.extras) extras[extra.name] = AttrValue(extra);
        node["extras"] = std::move(extras);
        leafNodes.push_back(std::move(node));
        // A leaf of no known initial shape still appears, at the top of the scene.
        if (validShape)
            roots[leaf.initialShape]["children"].push_back(nodeIndex);
        else
            sceneNodes.push_back(nodeIndex);
    }
    for (Json &root : roots) {
        if (root["children"].empty()) root.erase("children");  // glTF forbids empty arrays
        nodes.push_back(std::move(root));
    }
    for (Json &node : leafNodes) nodes.push_back(std::move(node));

    Json doc;
    doc["asset"] = {{"version", "2.0"}, {"generator", "Coniectura"}};
    doc["scene"] = 0;
    Json scene = Json::object();
    if (!sceneNodes.empty()) scene["nodes"] = std::move(sceneNodes);
    doc["scenes"] = Json::array({std::move(scene)});
    if (!nodes.empty()) doc["nodes"] = std::move(nodes);
    if (!writer.meshes.empty()) {
        Json materials = Json::array();
        for (const LookTable::Look &look : looks.Looks()) materials.push_back(Material(look));
        doc["materials"] = std::move(materials);
        doc["meshes"] = std::move(writer.meshes);
        doc["accessors"] = std::move(writer.accessors);
        doc["bufferViews"] = writer.BufferViews();
        size_t binLength = writer.positions.size() + writer.normals.size() + writer.indices.size() +
                           writer.colors.size();
        Json buffer;
        buffer["byteLength"] = binLength;
        doc["buffers"] = Json::array({std::move(buffer)});
    }

    std::string json = Dump(doc);
    PadTo4(json, ' ');
    std::string bin;
    if (!writer.positions.empty()) {
        bin.reserve(writer.positions.size() + writer.normals.size() + writer.indices.size() +
                    writer.colors.size());
        bin += writer.positions;
        bin += writer.normals;
        bin += writer.indices;
        bin += writer.colors;
        PadTo4(bin, '\0');
    }
    uint64_t total = 12 + 8 + uint64_t(json.size()) + (bin.empty() ? 0 : 8 + bin.size());
    if (total > std::numeric_limits<uint32_t>::max()) return {};

    std::string out;
    out.reserve(total);
    AppendU32(out, kGlbMagic);
    AppendU32(out, kGlbVersion);
    AppendU32(out, static_cast<uint32_t>(total));
    AppendU32(out, static_cast<uint32_t>(json.size()));
    AppendU32(out, kChunkJson);
    out += json;
    if (!bin.empty()) {
        AppendU32(out, static_cast<uint32_t>(bin.size()));
        AppendU32(out, kChunkBin);
        out += bin;
    }
    return out;
}

std::string ExportGlb(const geom::Model &model, const std::string &path, base::AtomicFiles &files) {
    if (std::string problem = CheckModel(model); !problem.empty())
        return "cannot export '" + path + "': " + problem;
    std::string bytes = WriteGlb(model);
    if (bytes.empty()) return "cannot export '" + path + "': the model exceeds the 4 GiB of GLB";
    return files.Add(path, bytes);
}

std::string ExportGlb(const geom::Model &model, const std::string &path) {
    base::AtomicFiles files;
    std::string err = ExportGlb(model, path, files);
    return err.empty() ? files.Commit() : err;
}

}  // namespace coniectura::exporter
