#include "core/export/gltf.h"

#include <algorithm>
#include <bit>
#include <cctype>
#include <cstdint>
#include <filesystem>
#include <functional>
#include <limits>
#include <map>
#include <nlohmann/json.hpp>
#include <optional>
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

// glTF's texture slots for CGA's channels (the others stay in the extras).
struct TextureSlot {
    size_t channel;  // index into geom::kTextureChannels; its uv set has the same number
    const char *field;
};
constexpr TextureSlot kTextureSlots[] = {
    {0, "baseColorTexture"}, {5, "normalTexture"}, {6, "emissiveTexture"}, {7, "occlusionTexture"}};

// A textureInfo of texture `texture` read through uv set `set` (TEXCOORD_<set>), with the
// CGA placement (material.<map>.su/sv/tu/tv/rw) as KHR_texture_transform when it is not
// the identity. CGA's v runs up, glTF's down: v_gltf = 1 - v_cga, so a CGA scale and offset
// (uv' = s * uv + t) become scale (su, sv) and offset (tu, 1 - sv - tv).
Json TextureInfo(int texture, size_t set, const geom::TextureMap &t, bool &transformUsed) {
    Json info;
    info["index"] = texture;
    info["texCoord"] = set;
    if (t.su != 1 || t.sv != 1 || t.tu != 0 || t.tv != 0 || t.rw != 0) {
        Json x;
        x["offset"] = Json::array({t.tu, 1 - t.sv - t.tv});
        if (t.rw != 0) x["rotation"] = -t.rw * 3.14159265358979323846 / 180;
        x["scale"] = Json::array({t.su, t.sv});
        info["extensions"]["KHR_texture_transform"] = std::move(x);
        transformUsed = true;
    }
    return info;
}

// What Material() needs to reference images: the texture index of a map's file (-1 when it
// cannot be embedded), and the uv sets the primitive has.
struct TextureRefs {
    std::function<int(const geom::TextureMap &)> texture;
    uint16_t uvSets = 0;
    bool transformUsed = false;
};

Json Material(const LookTable::Look &look, TextureRefs *refs = nullptr) {
    static const geom::Material kDefaults;
    const glm::vec4 &srgb = look.color;
    const geom::Material &mat = look.material ? *look.material : kDefaults;
    Json pbr;
    pbr["baseColorFactor"] = Json::array({SrgbToLinear(srgb.r), SrgbToLinear(srgb.g),
                                          SrgbToLinear(srgb.b), static_cast<double>(srgb.a)});
    pbr["metallicFactor"] = mat.metallic;
    pbr["roughnessFactor"] = mat.roughness;
    Json textures = Json::object();
    for (const TextureSlot &slot : kTextureSlots) {
        const geom::TextureMap &t = mat.maps[slot.channel];
        if (!refs || !(refs->uvSets & (1u << slot.channel))) continue;
        int texture = refs->texture(t);
        if (texture < 0) continue;
        Json info = TextureInfo(texture, slot.channel, t, refs->transformUsed);
        if (slot.channel == 0)
            pbr[slot.field] = std::move(info);
        else
            textures[slot.field] = std::move(info);
    }
    Json m;
    m["name"] = mat.name.empty() ? ColorHex(srgb) : mat.name;
    m["pbrMetallicRoughness"] = std::move(pbr);
    for (auto &[field, info] : textures.items()) m[field] = info;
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

// Buffer views by role; images follow from kImageView on, one view each. Views without
// data are left out of the file (BufferViews renumbers).
enum View : int { kPositionView, kNormalView, kIndexView, kColorView, kUVView, kImageView };

// The images a model's materials name, embedded once each (PNG and JPEG: what glTF
// carries), in first-use order.
struct ImageTable {
    struct Image {
        std::string mime;
        size_t offset = 0, length = 0;  // in `bytes`
    };
    std::map<std::string, int> byPath;  // the texture index of a file, -1: not embeddable
    std::vector<Image> images;
    std::string bytes;

    int Texture(const geom::TextureMap &t) {
        if (t.path.empty()) return -1;
        auto [it, fresh] = byPath.emplace(t.path, -1);
        if (!fresh) return it->second;
        std::string ext = std::filesystem::path(t.path).extension().string();
        std::transform(ext.begin(), ext.end(), ext.begin(),
                       [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
        const char *mime = ext == ".png"                     ? "image/png"
                           : ext == ".jpg" || ext == ".jpeg" ? "image/jpeg"
                                                             : nullptr;
        std::optional<std::string> data = mime ? base::ReadFile(t.path) : std::nullopt;
        if (!data || data->empty()) return -1;
        images.push_back({mime, bytes.size(), data->size()});
        bytes += *data;
        PadTo4(bytes, '\0');
        it->second = static_cast<int>(images.size()) - 1;
        return it->second;
    }
};

// The binary buffer and the JSON arrays that describe it, filled leaf by leaf.
struct GeometryWriter {
    std::string positions, normals, indices;  // the buffer views
    std::string colors;                       // COLOR_0, when the model asks for it
    std::string uvs;                          // TEXCOORD_n
    ImageTable images;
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

    // TEXCOORD_0 … TEXCOORD_<highest set>: glTF numbers them without gaps, so a set the
    // leaf lacks below its highest is written as zeros. v is flipped (glTF's runs down).
    void AddTexCoords(const LeafGeometry &g, Json &attributes) {
        const size_t n = g.positions.size();
        for (size_t set = 0; set < g.uvs.size(); ++set) {
            attributes["TEXCOORD_" + std::to_string(set)] = accessors.size();
            accessors.push_back(Accessor(kUVView, uvs.size(), kFloat, n, "VEC2"));
            for (size_t v = 0; v < n; ++v) {
                glm::vec2 uv = g.uvs[set].empty() ? glm::vec2(0.0f) : g.uvs[set][v];
                AppendF32(uvs, uv.x);
                AppendF32(uvs, 1.0f - uv.y);
            }
        }
    }

    // Appends the leaf's data and its mesh; returns the mesh index.
    int AddMesh(const std::string &name, const LeafGeometry &g, int material,
                const glm::vec4 *vertexColor = nullptr) {
        size_t n = g.positions.size();
        glm::vec3 lo(std::numeric_limits<float>::max()), hi(-std::numeric_limits<float>::max());
        Json position = Accessor(kPositionView, positions.size(), kFloat, n, "VEC3");
        for (const glm::vec3 &p : g.positions) {
            lo = glm::min(lo, p);
            hi = glm::max(hi, p);
            for (int k = 0; k < 3; ++k) AppendF32(positions, p[k]);
        }
        position["min"] = Vec3(lo);
        position["max"] = Vec3(hi);
        Json normal = Accessor(kNormalView, normals.size(), kFloat, n, "VEC3");
        for (const glm::vec3 &v : g.normals)
            for (int k = 0; k < 3; ++k) AppendF32(normals, v[k]);
        bool shortIndices = n <= kMaxShortVertices;
        Json index =
            Accessor(kIndexView, indices.size(), shortIndices ? kUnsignedShort : kUnsignedInt,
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
            Json color = Accessor(kColorView, colors.size(), kFloat, n, "VEC3");
            glm::vec4 c = ClampColor(*vertexColor);
            for (size_t v = 0; v < n; ++v)
                for (int k = 0; k < 3; ++k)
                    AppendF32(colors, static_cast<float>(SrgbToLinear(c[k])));
            primitive["attributes"]["COLOR_0"] = accessors.size();
            accessors.push_back(std::move(color));
        }
        AddTexCoords(g, primitive["attributes"]);
        primitive["material"] = material;
        Json mesh;
        mesh["name"] = name;
        mesh["primitives"] = Json::array({std::move(primitive)});
        meshes.push_back(std::move(mesh));
        return static_cast<int>(meshes.size()) - 1;
    }

    // The buffer views in buffer order; renumbers the accessors' views (and fills
    // `imagesJson`) for the views that have data.
    Json BufferViews(Json &imagesJson) {
        Json views = Json::array();
        std::map<int, int> number;
        size_t offset = 0;
        auto add = [&](int role, size_t length, int target, int stride) {
            if (length == 0) return;
            Json v;
            v["buffer"] = 0;
            v["byteOffset"] = offset;
            v["byteLength"] = length;
            if (stride) v["byteStride"] = stride;  // required: several accessors share the view
            if (target) v["target"] = target;
            number[role] = static_cast<int>(views.size());
            views.push_back(std::move(v));
            offset += length;
        };
        add(kPositionView, positions.size(), kArrayBuffer, 12);
        add(kNormalView, normals.size(), kArrayBuffer, 12);
        add(kIndexView, indices.size(), kElementArrayBuffer, 0);
        add(kColorView, colors.size(), kArrayBuffer, 12);
        add(kUVView, uvs.size(), kArrayBuffer, 8);
        for (size_t i = 0; i < images.images.size(); ++i) {
            const ImageTable::Image &image = images.images[i];
            offset = positions.size() + normals.size() + indices.size() + colors.size() +
                     uvs.size() + image.offset;
            add(kImageView + static_cast<int>(i), image.length, 0, 0);
            imagesJson.push_back({{"bufferView", number[kImageView + static_cast<int>(i)]},
                                  {"mimeType", image.mime}});
        }
        for (Json &a : accessors) a["bufferView"] = number[a["bufferView"].get<int>()];
        return views;
    }

    std::string Binary() const {
        return positions + normals + indices + colors + uvs + images.bytes;
    }
};

// The glTF materials: one per look and set of usable textured channels (a texture needs
// its uv set on the primitive), in first-use order.
struct MaterialTable {
    LookTable looks;
    std::map<std::pair<int, uint16_t>, int> index;
    std::vector<std::pair<int, uint16_t>> order;
    bool transformUsed = false;

    int Add(const glm::vec4 &color, const geom::Material *material, uint16_t leafUVSets) {
        int look = looks.Add(color, material);
        uint16_t sets = 0;
        if (const geom::Material *m = looks.Looks()[look].material) {
            for (const TextureSlot &slot : kTextureSlots) {
                if (!m->maps[slot.channel].path.empty() && (leafUVSets & (1u << slot.channel)))
                    sets = static_cast<uint16_t>(sets | (1u << slot.channel));
            }
        }
        auto [it, fresh] = index.emplace(std::make_pair(look, sets), int(order.size()));
        if (fresh) order.emplace_back(look, sets);
        return it->second;
    }

    Json Write(ImageTable &images) {
        Json materials = Json::array();
        TextureRefs refs;
        refs.texture = [&](const geom::TextureMap &t) { return images.Texture(t); };
        for (auto [look, sets] : order) {
            refs.uvSets = sets;
            materials.push_back(Material(looks.Looks()[look], &refs));
        }
        transformUsed = refs.transformUsed;
        return materials;
    }
};

// The images, textures and sampler of the embedded images, and the extensions used.
void WriteTextures(Json &doc, Json images, size_t count, bool transformUsed) {
    if (transformUsed) doc["extensionsUsed"] = Json::array({"KHR_texture_transform"});
    if (count == 0) return;
    Json textures = Json::array();
    for (size_t i = 0; i < count; ++i) textures.push_back({{"sampler", 0}, {"source", i}});
    // Linear, mip-mapped and repeating: tiled masonry.
    doc["samplers"] = Json::array(
        {{{"magFilter", 9729}, {"minFilter", 9987}, {"wrapS", 10497}, {"wrapT", 10497}}});
    doc["images"] = std::move(images);
    doc["textures"] = std::move(textures);
}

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
    MaterialTable materials;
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
            int material = materials.Add(model.vertexColors ? glm::vec4(1.0f) : leaf.color,
                                         leaf.material.get(), leaf.uvSets);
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
    std::string bin;
    if (!writer.meshes.empty()) {
        doc["materials"] = materials.Write(writer.images);
        Json images = Json::array();
        doc["meshes"] = std::move(writer.meshes);
        Json views = writer.BufferViews(images);
        doc["accessors"] = std::move(writer.accessors);
        doc["bufferViews"] = std::move(views);
        bin = writer.Binary();
        Json buffer;
        buffer["byteLength"] = bin.size();
        doc["buffers"] = Json::array({std::move(buffer)});
        WriteTextures(doc, std::move(images), writer.images.images.size(), materials.transformUsed);
        PadTo4(bin, '\0');
    }

    std::string json = Dump(doc);
    PadTo4(json, ' ');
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
