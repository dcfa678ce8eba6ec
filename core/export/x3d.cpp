#include "core/export/x3d.h"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <cstdint>
#include <filesystem>
#include <glm/gtc/quaternion.hpp>
#include <map>
#include <string_view>
#include <utility>
#include <variant>
#include <vector>

#include "core/base/file_util.h"
#include "core/export/color.h"
#include "core/export/leaf_geometry.h"
#include "core/export/texture_files.h"
#include "core/export/xml_text.h"

namespace coniectura::exporter {

namespace {

// --- Text ----------------------------------------------------------------------------------

// One X3D MFString value: each string in double quotes, with " and \ backslash-escaped.
std::string MfString(std::initializer_list<std::string_view> strings) {
    std::string out;
    for (std::string_view s : strings) {
        if (!out.empty()) out += ' ';
        out += '"';
        for (char c : s) {
            if (c == '"' || c == '\\') out += '\\';
            out += c;
        }
        out += '"';
    }
    return out;
}

// A DEF name: X3D's ID characters that are also an XML NCName, so [A-Za-z0-9_] after a
// prefix that makes it unique and starts it with a letter.
std::string DefName(const std::string &prefix, size_t index, std::string_view name) {
    std::string out = prefix + std::to_string(index);
    if (name.empty()) return out;
    out += '_';
    for (char c : name) {
        bool ok = (c >= 'A' && c <= 'Z') || (c >= 'a' && c <= 'z') || (c >= '0' && c <= '9');
        out += ok ? c : '_';
    }
    return out;
}

// The file name of an asset path without its directory and extension.
std::string_view AssetStem(std::string_view path) {
    size_t slash = path.find_last_of("/\\");
    if (slash != std::string_view::npos) path.remove_prefix(slash + 1);
    size_t dot = path.rfind('.');
    if (dot != std::string_view::npos && dot > 0) path = path.substr(0, dot);
    return path;
}

// Shortest round-trip text ("0.1", "-2", "1e-07"); -0 is written as 0.
template <typename T>
void AppendNumber(std::string &out, T v) {
    if (v == 0) v = 0;
    char buf[32];
    auto [end, ec] = std::to_chars(buf, buf + sizeof buf, v);
    out.append(buf, ec == std::errc() ? end : buf);
}

template <typename T>
std::string Numbers(std::initializer_list<T> values) {
    std::string out;
    for (T v : values) {
        if (!out.empty()) out += ' ';
        AppendNumber(out, v);
    }
    return out;
}

std::string Vec3Text(const glm::dvec3 &v) {
    return Numbers<double>({v.x, v.y, v.z});
}

// --- XML writer ----------------------------------------------------------------------------

using Attrs = std::vector<std::pair<const char *, std::string>>;

class XmlWriter {
  public:
    void Raw(std::string_view text) { out_ += text; }
    void Open(const char *tag, const Attrs &attrs = {}) {
        Start(tag, attrs);
        out_ += ">\n";
        ++depth_;
    }
    void Empty(const char *tag, const Attrs &attrs = {}) {
        Start(tag, attrs);
        out_ += "/>\n";
    }
    void Close(const char *tag) {
        --depth_;
        Indent();
        out_ += "</";
        out_ += tag;
        out_ += ">\n";
    }
    std::string Take() { return std::move(out_); }
    void Reserve(size_t bytes) { out_.reserve(bytes); }

  private:
    void Indent() { out_.append(2 * static_cast<size_t>(depth_), ' '); }
    void Start(const char *tag, const Attrs &attrs) {
        Indent();
        out_ += '<';
        out_ += tag;
        for (const auto &[name, value] : attrs) {
            // MFString values are full of double quotes: delimit them with single ones.
            char quote = value.find('"') != std::string::npos ? '\'' : '"';
            out_ += ' ';
            out_ += name;
            out_ += '=';
            out_ += quote;
            AppendXmlText(out_, value, quote);
            out_ += quote;
        }
    }

    std::string out_;
    int depth_ = 0;
};

// --- Cloning -------------------------------------------------------------------------------

constexpr size_t kMaxPrototypesPerAsset = 8;

// How a leaf's scope places normalised geometry, as the X3D Transform will: the rotation
// is rebuilt from the axis-angle that is written, so the match check tests what a browser
// shows.
struct Placement {
    bool ok = false;  // a proper rotation with positive (or zero) sizes, all finite
    glm::dvec3 translation{0.0}, axis{0, 0, 1}, scale{1.0};
    double angle = 0;
    glm::dmat3 rotation{1.0};
};

Placement PlacementOf(const geom::Scope &scope) {
    Placement p;
    const glm::dmat3 &a = scope.axes;
    for (int i = 0; i < 3; ++i)
        for (int k = 0; k < 3; ++k)
            if (!std::isfinite(a[i][k])) return p;
    for (int k = 0; k < 3; ++k)
        if (!std::isfinite(scope.origin[k]) || !std::isfinite(scope.size[k])) return p;
    for (int i = 0; i < 3; ++i)
        for (int k = 0; k < 3; ++k)
            if (std::abs(glm::dot(a[i], a[k]) - (i == k ? 1.0 : 0.0)) > 1e-6) return p;
    if (glm::determinant(a) <= 0) return p;
    for (int k = 0; k < 3; ++k) {
        if (scope.size[k] < -1e-12) return p;  // a mirrored scope: no rotation places it
        p.scale[k] = scope.size[k] > 1e-12 ? scope.size[k] : 1.0;
    }
    glm::dquat q = glm::normalize(glm::quat_cast(a));
    if (q.w < 0) q = -q;  // one of the two quaternions, always the same
    glm::dvec3 v(q.x, q.y, q.z);
    double s = glm::length(v);
    if (s > 1e-15) {
        p.axis = v / s;
        p.angle = 2 * std::atan2(s, q.w);
    }
    p.rotation = glm::mat3_cast(glm::angleAxis(p.angle, p.axis));
    p.translation = scope.origin;
    p.ok = true;
    return p;
}

// An asset's geometry in its normalised frame, and the leaves that show it.
struct Prototype {
    std::string asset;
    int color = 0;
    std::vector<glm::dvec3> positions, normals;
    std::vector<uint32_t> indices;
    std::vector<size_t> leaves;  // in emission order
    std::string def;             // set when written with DEF/USE (two leaves or more)
};

Prototype MakePrototype(const geom::Leaf &leaf, int color, const LeafGeometry &g,
                        const Placement &p) {
    Prototype proto;
    proto.asset = leaf.asset;
    proto.color = color;
    glm::dmat3 inverse = glm::transpose(p.rotation);
    for (size_t i = 0; i < g.positions.size(); ++i) {
        proto.positions.push_back(inverse * (glm::dvec3(g.positions[i]) - p.translation) / p.scale);
        // Normals transform with the inverse transpose: n_u ∝ S Rᵀ n.
        proto.normals.push_back(glm::normalize(p.scale * (inverse * glm::dvec3(g.normals[i]))));
    }
    proto.indices = g.indices;
    return proto;
}

// True when `proto` placed by `p` reproduces the leaf's geometry `g`.
bool Matches(const Prototype &proto, const LeafGeometry &g, const Placement &p) {
    if (g.positions.size() != proto.positions.size() || g.indices != proto.indices) return false;
    double magnitude = 1.0;
    for (const glm::vec3 &v : g.positions)
        magnitude = std::max(
            {magnitude, std::abs(double(v.x)), std::abs(double(v.y)), std::abs(double(v.z))});
    const double tol = 1e-6 * magnitude;
    for (size_t i = 0; i < g.positions.size(); ++i) {
        glm::dvec3 world = p.translation + p.rotation * (p.scale * proto.positions[i]);
        if (!(glm::length(world - glm::dvec3(g.positions[i])) <= tol)) return false;
        glm::dvec3 n = glm::normalize(p.rotation * (proto.normals[i] / p.scale));
        if (!(glm::length(n - glm::dvec3(g.normals[i])) <= 1e-4)) return false;
    }
    return true;
}

// --- Document ------------------------------------------------------------------------------

enum class LeafMode : uint8_t { Full, Def, Use };

struct LeafPlan {
    LeafMode mode = LeafMode::Full;
    int prototype = -1;
    Placement placement;
};

class X3dWriter {
  public:
    explicit X3dWriter(const geom::Model &model) : model_(model) {}

    const std::vector<std::pair<std::string, std::string>> &Textures() const {
        return textures_.Files();
    }

    std::string Write() {
        const size_t shapeCount = model_.initialShapes.size();
        // About 30 bytes a vertex (coordinates and normals as shortest text)
        // and 400 a leaf (Transform, Shape, metadata): one allocation, no
        // regrowth copies for a house's ~400 KB.
        xml_.Reserve(model_.mesh.positions.size() * 30 + model_.leaves.size() * 400 + 4096);
        geometry_.reserve(model_.leaves.size());
        for (const geom::Leaf &leaf : model_.leaves)
            geometry_.push_back(GetLeafGeometry(model_.mesh, leaf));

        // Emission order: each initial shape's leaves in derivation order, then the leaves
        // of no known initial shape. DEFs must precede their USEs in this order.
        std::vector<std::vector<size_t>> byShape(shapeCount);
        std::vector<size_t> orphans;
        for (size_t i = 0; i < model_.leaves.size(); ++i) {
            int s = model_.leaves[i].initialShape;
            if (s >= 0 && static_cast<size_t>(s) < shapeCount)
                byShape[s].push_back(i);
            else
                orphans.push_back(i);
        }
        std::vector<size_t> order;
        for (const auto &leaves : byShape) order.insert(order.end(), leaves.begin(), leaves.end());
        order.insert(order.end(), orphans.begin(), orphans.end());
        PlanClones(order);

        xml_.Raw("<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n");
        xml_.Raw(
            "<!DOCTYPE X3D PUBLIC \"ISO//Web3D//DTD X3D 3.3//EN\" "
            "\"http://www.web3d.org/specifications/x3d-3.3.dtd\">\n");
        xml_.Open("X3D", {{"profile", "Interchange"},
                          {"version", "3.3"},
                          {"xmlns:xsd", "http://www.w3.org/2001/XMLSchema-instance"},
                          {"xsd:noNamespaceSchemaLocation",
                           "http://www.web3d.org/specifications/x3d-3.3.xsd"}});
        xml_.Open("head");
        xml_.Empty("meta", {{"name", "generator"}, {"content", "Coniectura " CONIECTURA_VERSION}});
        xml_.Close("head");
        xml_.Open("Scene");
        xml_.Empty("Background", {{"skyColor", "0.85 0.9 0.95"}});
        xml_.Empty("NavigationInfo", {{"type", MfString({"EXAMINE", "ANY"})}});
        WriteViewpoint();
        for (size_t s = 0; s < shapeCount; ++s) {
            const geom::InitialShapeInfo &shape = model_.initialShapes[s];
            xml_.Open("Transform", {{"DEF", DefName("S", s, shape.name)}});
            WriteShapeMetadata(shape);
            for (size_t i : byShape[s]) WriteLeaf(i);
            xml_.Close("Transform");
        }
        for (size_t i : orphans) WriteLeaf(i);
        xml_.Close("Scene");
        xml_.Close("X3D");
        return xml_.Take();
    }

  private:
    // Groups asset leaves into prototypes; see the header for the rules.
    void PlanClones(const std::vector<size_t> &order) {
        plans_.assign(model_.leaves.size(), {});
        std::map<std::pair<std::string, int>, std::vector<int>> byAsset;
        for (size_t i : order) {
            const geom::Leaf &leaf = model_.leaves[i];
            const LeafGeometry &g = geometry_[i];
            if (g.Empty()) continue;
            int color = colors_.Add(leaf.color);  // first-use order of the written materials
            if (leaf.asset.empty()) continue;
            Placement p = PlacementOf(leaf.scope);
            if (!p.ok) continue;
            std::vector<int> &candidates = byAsset[{leaf.asset, color}];
            int found = -1;
            for (int k : candidates)
                if (Matches(prototypes_[k], g, p)) {
                    found = k;
                    break;
                }
            if (found < 0 && candidates.size() < kMaxPrototypesPerAsset) {
                Prototype proto = MakePrototype(leaf, color, g, p);
                if (Matches(proto, g, p)) {  // false only for ill-conditioned scopes
                    found = static_cast<int>(prototypes_.size());
                    prototypes_.push_back(std::move(proto));
                    candidates.push_back(found);
                }
            }
            if (found < 0) continue;
            prototypes_[found].leaves.push_back(i);
            plans_[i].prototype = found;
            plans_[i].placement = p;
        }
        size_t defs = 0;
        for (Prototype &proto : prototypes_) {
            if (proto.leaves.size() < 2) {
                plans_[proto.leaves[0]].prototype = -1;  // a single use: written in full
                continue;
            }
            proto.def = DefName("A", defs++, AssetStem(proto.asset));
            plans_[proto.leaves[0]].mode = LeafMode::Def;
            for (size_t j = 1; j < proto.leaves.size(); ++j)
                plans_[proto.leaves[j]].mode = LeafMode::Use;
        }
    }

    void WriteViewpoint() {
        glm::dvec3 lo(INFINITY), hi(-INFINITY);
        for (const LeafGeometry &g : geometry_)
            for (const glm::vec3 &v : g.positions) {
                lo = glm::min(lo, glm::dvec3(v));
                hi = glm::max(hi, glm::dvec3(v));
            }
        glm::dvec3 center(0.0);
        double radius = 5.0;
        if (lo.x <= hi.x) {
            center = 0.5 * (lo + hi);
            radius = std::max(0.5 * glm::length(hi - lo), 1e-3);
        }
        // The default field of view is π/4: a sphere of `radius` fits at radius / sin(π/8).
        glm::dvec3 position = center + glm::dvec3(0, 0, radius / std::sin(0.3926990816987241));
        xml_.Empty("Viewpoint",
                   {{"description", "Overview"},
                    {"position",
                     Numbers<float>({float(position.x), float(position.y), float(position.z)})},
                    {"centerOfRotation",
                     Numbers<float>({float(center.x), float(center.y), float(center.z)})}});
    }

    static const char *MetaTag(const geom::NamedValue &v) {
        if (std::holds_alternative<double>(v.value)) return "MetadataDouble";
        if (std::holds_alternative<bool>(v.value)) return "MetadataBoolean";
        return "MetadataString";
    }

    void MetaString(const char *name, std::string_view value) {
        xml_.Empty("MetadataString",
                   {{"containerField", "value"}, {"name", name}, {"value", MfString({value})}});
    }

    void WriteShapeMetadata(const geom::InitialShapeInfo &shape) {
        xml_.Open("MetadataSet", {{"containerField", "metadata"}, {"name", "coniectura"}});
        MetaString("initialShape", shape.name);
        MetaString("seed", std::to_string(shape.seed));  // 64 bits: no X3D number holds it
        for (const geom::NamedValue &attr : shape.attrs) {
            std::string value;
            if (const double *d = std::get_if<double>(&attr.value))
                AppendNumber(value, *d);
            else if (const bool *b = std::get_if<bool>(&attr.value))
                value = *b ? "true" : "false";
            else
                value = MfString({std::get<std::string>(attr.value)});
            xml_.Empty(MetaTag(attr),
                       {{"containerField", "value"}, {"name", attr.name}, {"value", value}});
        }
        xml_.Close("MetadataSet");
    }

    void WriteLeafMetadata(const geom::Leaf &leaf) {
        xml_.Open("MetadataSet", {{"containerField", "metadata"}, {"name", "coniectura"}});
        MetaString("key", leaf.key);
        MetaString("label", leaf.label);
        MetaString("ruleLoc", leaf.ruleLoc);
        if (!leaf.asset.empty()) MetaString("asset", leaf.asset);
        xml_.Close("MetadataSet");
    }

    void WriteAppearance(int color) {
        if (static_cast<size_t>(color) < materialWritten_.size() && materialWritten_[color]) {
            xml_.Empty("Appearance", {{"USE", MaterialDef(color)}});
            return;
        }
        if (materialWritten_.size() <= static_cast<size_t>(color))
            materialWritten_.resize(color + 1, false);
        materialWritten_[color] = true;
        const glm::vec4 &c = colors_.Colors()[color];
        xml_.Open("Appearance", {{"DEF", MaterialDef(color)}});
        Attrs attrs = {{"diffuseColor", Numbers<float>({c.r, c.g, c.b})}};
        if (c.a < 1.0f) attrs.push_back({"transparency", Numbers<float>({1.0f - c.a})});
        xml_.Empty("Material", attrs);
        xml_.Close("Appearance");
    }

    std::string MaterialDef(int color) const {
        return DefName("M", color, ColorHex(colors_.Colors()[color]).substr(1));
    }

    // The colour map of a leaf that has uv set 0 and a colour map found on disk, or null.
    static const geom::TextureMap *ColorMap(const geom::Leaf &leaf, const LeafGeometry &g) {
        if (!leaf.material || g.uvs.empty() || g.uvs[0].empty()) return nullptr;
        const geom::TextureMap &t = leaf.material->maps[0];
        return t.path.empty() ? nullptr : &t;
    }

    // A textured leaf's own Appearance: its Material, the ImageTexture (DEF'd at the
    // image's first use, USE'd after) and a TextureTransform for CGA's placement (uv' =
    // s · uv + t) when it is not the identity.
    void WriteTexturedAppearance(const glm::vec4 &c, const geom::TextureMap &t) {
        xml_.Open("Appearance");
        Attrs attrs = {{"diffuseColor", Numbers<float>({c.r, c.g, c.b})}};
        if (c.a < 1.0f) attrs.push_back({"transparency", Numbers<float>({1.0f - c.a})});
        xml_.Empty("Material", attrs);
        const std::string name = textures_.NameFor(t.path);
        size_t k = 0;
        while (k < textureDefs_.size() && textureDefs_[k] != name) ++k;
        const std::string def =
            DefName("T", static_cast<int>(k), std::filesystem::path(name).stem().string());
        if (k < textureDefs_.size()) {
            xml_.Empty("ImageTexture", {{"USE", def}});
        } else {
            textureDefs_.push_back(name);
            xml_.Empty("ImageTexture", {{"DEF", def}, {"url", MfString({name})}});
        }
        if (t.su != 1 || t.sv != 1 || t.tu != 0 || t.tv != 0 || t.rw != 0) {
            // X3D applies Tc' = −C × S × R × C × T × Tc: with the centre at 0, T then R then S.
            xml_.Empty("TextureTransform",
                       {{"scale", Numbers<double>({t.su, t.sv})},
                        {"rotation", Numbers<double>({t.rw * 3.14159265358979323846 / 180})},
                        {"translation", Numbers<double>({t.su != 0 ? t.tu / t.su : t.tu,
                                                         t.sv != 0 ? t.tv / t.sv : t.tv})}});
        }
        xml_.Close("Appearance");
    }

    template <typename Vec>
    void WriteFaceSet(const std::vector<Vec> &positions, const std::vector<Vec> &normals,
                      const std::vector<uint32_t> &indices,
                      const std::vector<glm::vec2> *uvs = nullptr) {
        std::string coordIndex, points, vectors;
        for (size_t t = 0; t + 3 <= indices.size(); t += 3) {
            for (int k = 0; k < 3; ++k) {
                AppendNumber(coordIndex, indices[t + k]);
                coordIndex += ' ';
            }
            coordIndex += "-1";
            if (t + 3 < indices.size()) coordIndex += ' ';
        }
        auto list = [](const std::vector<Vec> &vs, std::string &out) {
            for (size_t i = 0; i < vs.size(); ++i) {
                if (i > 0) out += ' ';
                for (int k = 0; k < 3; ++k) {
                    if (k > 0) out += ' ';
                    AppendNumber(out, static_cast<float>(vs[i][k]));
                }
            }
        };
        list(positions, points);
        list(normals, vectors);
        xml_.Open("IndexedFaceSet", {{"solid", "false"}, {"coordIndex", coordIndex}});
        xml_.Empty("Coordinate", {{"point", points}});
        xml_.Empty("Normal", {{"vector", vectors}});
        if (uvs) {
            std::string point;
            for (size_t i = 0; i < uvs->size(); ++i) {
                if (i > 0) point += ' ';
                AppendNumber(point, (*uvs)[i].x);
                point += ' ';
                AppendNumber(point, (*uvs)[i].y);
            }
            xml_.Empty("TextureCoordinate", {{"point", point}});
        }
        xml_.Close("IndexedFaceSet");
    }

    void WriteLeaf(size_t i) {
        const geom::Leaf &leaf = model_.leaves[i];
        const LeafGeometry &g = geometry_[i];
        const LeafPlan &plan = plans_[i];
        if (plan.prototype < 0 || plan.mode == LeafMode::Full) {
            xml_.Open("Shape");
            WriteLeafMetadata(leaf);
            if (const geom::TextureMap *t = g.Empty() ? nullptr : ColorMap(leaf, g)) {
                WriteTexturedAppearance(ClampColor(leaf.color), *t);
                WriteFaceSet(g.positions, g.normals, g.indices, &g.uvs[0]);
            } else if (!g.Empty()) {
                WriteAppearance(colors_.Add(leaf.color));
                WriteFaceSet(g.positions, g.normals, g.indices);
            }
            xml_.Close("Shape");
            return;
        }
        const Prototype &proto = prototypes_[plan.prototype];
        const Placement &p = plan.placement;
        xml_.Open("Transform",
                  {{"translation", Vec3Text(p.translation)},
                   {"rotation", Numbers<double>({p.axis.x, p.axis.y, p.axis.z, p.angle})},
                   {"scale", Vec3Text(p.scale)}});
        WriteLeafMetadata(leaf);
        if (plan.mode == LeafMode::Use) {
            xml_.Empty("Shape", {{"USE", proto.def}});
        } else {
            xml_.Open("Shape", {{"DEF", proto.def}});
            xml_.Open("MetadataSet", {{"containerField", "metadata"}, {"name", "coniectura"}});
            MetaString("asset", proto.asset);
            xml_.Close("MetadataSet");
            WriteAppearance(proto.color);
            WriteFaceSet(proto.positions, proto.normals, proto.indices);
            xml_.Close("Shape");
        }
        xml_.Close("Transform");
    }

    const geom::Model &model_;
    XmlWriter xml_;
    ColorTable colors_;
    std::vector<bool> materialWritten_;
    TextureFiles textures_;
    std::vector<std::string> textureDefs_;  // image names in DEF order
    std::vector<LeafGeometry> geometry_;
    std::vector<LeafPlan> plans_;
    std::vector<Prototype> prototypes_;
};

}  // namespace

std::string WriteX3d(const geom::Model &model,
                     std::vector<std::pair<std::string, std::string>> *textures) {
    X3dWriter writer(model);
    std::string text = writer.Write();
    if (textures) *textures = writer.Textures();
    return text;
}

std::string ExportX3d(const geom::Model &model, const std::string &path, base::AtomicFiles &files) {
    if (std::string problem = CheckModel(model); !problem.empty())
        return "cannot export '" + path + "': " + problem;
    std::vector<std::pair<std::string, std::string>> textures;
    std::string text = WriteX3d(model, &textures);
    std::string dir = std::filesystem::path(path).parent_path().string();
    if (std::string error = CopyTextures(textures, dir, files); !error.empty()) return error;
    return files.Add(path, text);
}

std::string ExportX3d(const geom::Model &model, const std::string &path) {
    base::AtomicFiles files;
    std::string err = ExportX3d(model, path, files);
    return err.empty() ? files.Commit() : err;
}

}  // namespace coniectura::exporter
