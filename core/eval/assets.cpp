#include "core/eval/assets.h"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <filesystem>
#include <optional>
#include <sstream>

#include <tiny_gltf.h>
#include <tiny_obj_loader.h>

#include "core/base/file_util.h"
#include "core/geom/primitives.h"

namespace coniectura::eval {

namespace fs = std::filesystem;

static bool Inside(const fs::path &p, const fs::path &root) {
    auto r = root.begin(), q = p.begin();
    for (; r != root.end(); ++r, ++q) {
        if (q == p.end() || *q != *r) return false;
    }
    return true;
}

std::string ResolveAssetPath(const std::string &written, const std::string &ruleDir,
                             const std::vector<std::string> &roots, std::string &error,
                             bool *missing) {
    std::vector<fs::path> bases;
    std::error_code ec;
    bases.push_back(fs::weakly_canonical(ruleDir.empty() ? fs::path(".") : fs::path(ruleDir), ec));
    for (const std::string &r : roots) bases.push_back(fs::weakly_canonical(r, ec));
    bool escaped = false;
    for (const fs::path &base : bases) {
        fs::path candidate = fs::weakly_canonical(base / written, ec);
        if (ec) continue;
        bool inside = false;
        for (const fs::path &root : bases) inside = inside || Inside(candidate, root);
        if (!inside) {
            escaped = true;
            continue;
        }
        if (fs::is_regular_file(candidate, ec)) return candidate.string();
    }
    if (missing) *missing = !escaped;
    if (escaped) {
        error = "asset path '" + written + "' leaves the rule file's folder and the asset roots";
    } else {
        std::string where;
        for (const fs::path &b : bases) where += (where.empty() ? "" : ", ") + b.string();
        error = "asset '" + written + "' not found (looked in " + where + ")";
    }
    return {};
}

namespace {

// Normalises faces given in the asset's own coordinates to its bounding box
// and triangulates them once (every insertion only places vertices).
// Returns false when a vertex is not finite.
bool Normalise(std::vector<std::vector<glm::dvec3>> faces, Asset &asset) {
    glm::dvec3 lo(INFINITY), hi(-INFINITY);
    for (const auto &face : faces) {
        for (const glm::dvec3 &p : face) {
            if (!std::isfinite(p.x) || !std::isfinite(p.y) || !std::isfinite(p.z)) return false;
            lo = glm::min(lo, p);
            hi = glm::max(hi, p);
        }
    }
    asset.origin = lo;
    asset.size = hi - lo;
    for (auto &face : faces) {
        for (glm::dvec3 &p : face) {
            for (int i = 0; i < 3; ++i) {
                p[i] = asset.size[i] > 0 ? (p[i] - lo[i]) / asset.size[i] : 0.0;
            }
        }
    }
    asset.faces.faces = std::move(faces);
    asset.faces.Triangulate();
    return true;
}

// The first material an OBJ names (its MTL's Kd, d and map_Kd).
void ObjMaterial(const std::vector<tinyobj::shape_t> &shapes,
                 const std::vector<tinyobj::material_t> &materials, Asset &asset) {
    for (const tinyobj::shape_t &shape : shapes) {
        for (int id : shape.mesh.material_ids) {
            if (id < 0 || static_cast<size_t>(id) >= materials.size()) continue;
            const tinyobj::material_t &m = materials[id];
            asset.hasColor = true;
            asset.color = glm::vec4(m.diffuse[0], m.diffuse[1], m.diffuse[2], m.dissolve);
            asset.colormap = m.diffuse_texname;
            return;
        }
    }
}

// The files an asset names (an OBJ's MTL, a glTF's buffers and images) are
// read as the asset itself: only inside the rule file's folder and the asset
// roots (`roots`, canonical), only regular files within the input size limit.
// A refused file is an error on the asset, never read.
struct NamedFiles {
    std::vector<fs::path> roots;
    std::string error;  // the first refusal

    // The file's bytes, or nothing: missing (`missing` set, no error), or
    // refused (`error` set).
    std::optional<std::string> Read(const fs::path &file, bool *missing = nullptr) {
        std::error_code ec;
        fs::path canonical = fs::weakly_canonical(file, ec);
        bool inside = false;
        for (const fs::path &root : roots) inside = inside || (!ec && Inside(canonical, root));
        if (!inside) {
            Refuse("'" + file.string() +
                   "' lies outside the rule file's folder and the asset roots");
            return std::nullopt;
        }
        if (!fs::exists(canonical, ec) && missing) {
            *missing = true;
            return std::nullopt;
        }
        std::string reason;
        std::optional<std::string> bytes = base::ReadFile(canonical.string(), &reason);
        if (!bytes) Refuse("cannot read '" + file.string() + "': " + reason);
        return bytes;
    }
    void Refuse(const std::string &why) {
        if (error.empty()) error = why;
    }
};

// An OBJ's `mtllib` files, read through NamedFiles beside the OBJ.
class MtlReader : public tinyobj::MaterialReader {
  public:
    MtlReader(fs::path dir, NamedFiles &files) : dir_(std::move(dir)), files_(files) {}
    bool operator()(const std::string &matId, std::vector<tinyobj::material_t> *materials,
                    std::map<std::string, int> *matMap, std::string *warn,
                    std::string *err) override {
        bool missing = false;
        std::optional<std::string> text = files_.Read(dir_ / matId, &missing);
        if (!text) {
            if (missing && warn) *warn += "material file '" + matId + "' not found\n";
            return false;
        }
        std::istringstream in(*text);
        tinyobj::LoadMtl(matMap, materials, &in, warn, err);
        return true;
    }

  private:
    fs::path dir_;
    NamedFiles &files_;
};

// Where an OBJ has a face of more than 255 vertices (tinyobj keeps a face's
// vertex count in a byte): "line N: …", or "" when there is none.
std::string LongObjFace(const std::string &text) {
    std::istringstream in(text);
    std::string line;
    for (int n = 1; std::getline(in, line); ++n) {
        if (line.size() < 2 || line[0] != 'f' || (line[1] != ' ' && line[1] != '\t')) continue;
        std::istringstream words(line.substr(1));
        size_t count = 0;
        for (std::string w; words >> w;) ++count;
        if (count > 255) {
            return "line " + std::to_string(n) + ": an OBJ face has " + std::to_string(count) +
                   " vertices (at most 255 are supported: split the face)";
        }
    }
    return {};
}

std::shared_ptr<const Asset> LoadObj(const std::string &path, const std::string &name,
                                     NamedFiles &files, std::string &error) {
    std::optional<std::string> text = files.Read(path);
    if (!text) {
        error = path + ": cannot read OBJ asset: " + files.error;
        return nullptr;
    }
    if (std::string longFace = LongObjFace(*text); !longFace.empty()) {
        error = path + ":" + longFace;
        return nullptr;
    }
    tinyobj::attrib_t attrib;
    std::vector<tinyobj::shape_t> shapes;
    std::vector<tinyobj::material_t> materials;
    std::string warn, err;
    std::istringstream in(*text);
    MtlReader mtl(fs::path(path).parent_path(), files);
    bool ok = tinyobj::LoadObj(&attrib, &shapes, &materials, &warn, &err, &in, &mtl,
                               /*triangulate=*/false, /*default_vcols_fallback=*/false);
    if (!files.error.empty()) {
        error = path + ": OBJ asset: " + files.error;
        return nullptr;
    }
    if (!ok) {
        error = path + ": cannot read OBJ asset: " + err;
        while (!error.empty() && (error.back() == '\n' || error.back() == '\r')) error.pop_back();
        return nullptr;
    }
    std::vector<std::vector<glm::dvec3>> faces;
    for (const tinyobj::shape_t &shape : shapes) {
        size_t offset = 0;
        for (unsigned char fv : shape.mesh.num_face_vertices) {
            std::vector<glm::dvec3> face;
            for (size_t k = 0; k < fv; ++k) {
                int vi = shape.mesh.indices[offset + k].vertex_index;
                if (vi < 0 || 3 * static_cast<size_t>(vi) + 2 >= attrib.vertices.size()) {
                    error = path + ": OBJ face refers to a missing vertex";
                    return nullptr;
                }
                face.emplace_back(attrib.vertices[3 * vi], attrib.vertices[3 * vi + 1],
                                  attrib.vertices[3 * vi + 2]);
            }
            offset += fv;
            if (face.size() >= 3) faces.push_back(std::move(face));
        }
    }
    if (faces.empty()) {
        error = path + ": OBJ asset has no faces";
        return nullptr;
    }
    auto asset = std::make_shared<Asset>();
    asset->path = path;
    asset->name = name;
    if (!Normalise(std::move(faces), *asset)) {
        error = path + ": OBJ vertex is not a finite number";
        return nullptr;
    }
    ObjMaterial(shapes, materials, *asset);
    return asset;
}

// ---------------------------------------------------------------------------
// glTF 2.0

// A node's local transform (matrix, or translation * rotation * scale).
glm::dmat4 NodeMatrix(const tinygltf::Node &n) {
    if (n.matrix.size() == 16) {
        glm::dmat4 m;
        for (int c = 0; c < 4; ++c) {
            for (int r = 0; r < 4; ++r) m[c][r] = n.matrix[4 * c + r];
        }
        return m;
    }
    glm::dmat4 t(1.0), r(1.0), s(1.0);
    if (n.translation.size() == 3) {
        t[3] = glm::dvec4(n.translation[0], n.translation[1], n.translation[2], 1);
    }
    if (n.rotation.size() == 4) {
        double x = n.rotation[0], y = n.rotation[1], z = n.rotation[2], w = n.rotation[3];
        r = glm::dmat4(glm::dmat3(1 - 2 * (y * y + z * z), 2 * (x * y + z * w), 2 * (x * z - y * w),
                                  2 * (x * y - z * w), 1 - 2 * (x * x + z * z), 2 * (y * z + x * w),
                                  2 * (x * z + y * w), 2 * (y * z - x * w),
                                  1 - 2 * (x * x + y * y)));
    }
    if (n.scale.size() == 3)
        s = glm::dmat4(glm::dmat3(glm::dvec3(n.scale[0], 0, 0), glm::dvec3(0, n.scale[1], 0),
                                  glm::dvec3(0, 0, n.scale[2])));
    return t * r * s;
}

// Reads element `i` of an accessor as doubles (float or integer components).
class AccessorReader {
  public:
    AccessorReader(const tinygltf::Model &m, int index, std::string &error) {
        if (index < 0 || static_cast<size_t>(index) >= m.accessors.size()) {
            error = "an accessor index is out of range";
            return;
        }
        a_ = &m.accessors[index];
        if (a_->sparse.isSparse) {
            error = "sparse accessors are not supported";
            return;
        }
        if (a_->bufferView < 0 || static_cast<size_t>(a_->bufferView) >= m.bufferViews.size()) {
            error = "an accessor has no buffer view";
            return;
        }
        const tinygltf::BufferView &v = m.bufferViews[a_->bufferView];
        if (v.buffer < 0 || static_cast<size_t>(v.buffer) >= m.buffers.size()) {
            error = "a buffer view refers to a missing buffer";
            return;
        }
        const std::vector<unsigned char> &data = m.buffers[v.buffer].data;
        components_ = tinygltf::GetNumComponentsInType(a_->type);
        size_ = tinygltf::GetComponentSizeInBytes(a_->componentType);
        if (components_ <= 0 || size_ <= 0) {
            error = "an accessor has an unknown type";
            return;
        }
        stride_ = v.byteStride ? v.byteStride : static_cast<size_t>(components_ * size_);
        size_t begin = v.byteOffset + a_->byteOffset;
        size_t need = a_->count ? begin + stride_ * (a_->count - 1) + components_ * size_ : begin;
        if (need > data.size() || v.byteOffset + v.byteLength > data.size() ||
            need > v.byteOffset + v.byteLength) {
            error = "an accessor reads past the end of its buffer";
            return;
        }
        base_ = data.data() + begin;
        ok_ = true;
    }
    bool ok() const { return ok_; }
    size_t count() const { return a_->count; }
    int components() const { return components_; }
    double Get(size_t i, int c) const {
        const unsigned char *p = base_ + i * stride_ + c * size_;
        switch (a_->componentType) {
        case TINYGLTF_COMPONENT_TYPE_FLOAT: return Read<float>(p);
        case TINYGLTF_COMPONENT_TYPE_UNSIGNED_INT: return Read<uint32_t>(p);
        case TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT: return Read<uint16_t>(p);
        case TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE: return *p;
        case TINYGLTF_COMPONENT_TYPE_SHORT: return Read<int16_t>(p);
        case TINYGLTF_COMPONENT_TYPE_BYTE: return static_cast<int8_t>(*p);
        default: return 0;
        }
    }

  private:
    template <typename T>
    static double Read(const unsigned char *p) {
        T v;
        std::memcpy(&v, p, sizeof v);
        return static_cast<double>(v);
    }
    const tinygltf::Accessor *a_ = nullptr;
    const unsigned char *base_ = nullptr;
    size_t stride_ = 0;
    int components_ = 0, size_ = 0;
    bool ok_ = false;
};

// The triangles of one primitive (mode triangles, strip or fan), placed by `m`.
bool AppendPrimitive(const tinygltf::Model &model, const tinygltf::Primitive &prim,
                     const glm::dmat4 &m, std::vector<std::vector<glm::dvec3>> &faces,
                     std::string &error) {
    int mode = prim.mode < 0 ? TINYGLTF_MODE_TRIANGLES : prim.mode;
    if (mode != TINYGLTF_MODE_TRIANGLES && mode != TINYGLTF_MODE_TRIANGLE_STRIP &&
        mode != TINYGLTF_MODE_TRIANGLE_FAN) {
        return true;  // points and lines have no faces
    }
    auto pos = prim.attributes.find("POSITION");
    if (pos == prim.attributes.end()) return true;
    AccessorReader p(model, pos->second, error);
    if (!p.ok()) return false;
    if (p.components() != 3) return error = "POSITION is not a VEC3", false;
    std::vector<size_t> idx;
    if (prim.indices >= 0) {
        AccessorReader ir(model, prim.indices, error);
        if (!ir.ok()) return false;
        for (size_t i = 0; i < ir.count(); ++i) idx.push_back(static_cast<size_t>(ir.Get(i, 0)));
    } else {
        for (size_t i = 0; i < p.count(); ++i) idx.push_back(i);
    }
    auto vertex = [&](size_t i) {
        return glm::dvec3(m * glm::dvec4(p.Get(idx[i], 0), p.Get(idx[i], 1), p.Get(idx[i], 2), 1));
    };
    for (size_t i : idx) {
        if (i >= p.count()) return error = "an index refers to a missing vertex", false;
    }
    size_t n = idx.size();
    for (size_t t = 0; t + 2 < n;) {
        if (mode == TINYGLTF_MODE_TRIANGLES) {
            faces.push_back({vertex(t), vertex(t + 1), vertex(t + 2)});
            t += 3;
        } else if (mode == TINYGLTF_MODE_TRIANGLE_STRIP) {
            if (t % 2 == 0)
                faces.push_back({vertex(t), vertex(t + 1), vertex(t + 2)});
            else
                faces.push_back({vertex(t + 1), vertex(t), vertex(t + 2)});
            ++t;
        } else {
            faces.push_back({vertex(0), vertex(t + 1), vertex(t + 2)});
            ++t;
        }
    }
    return true;
}

bool AppendNode(const tinygltf::Model &model, int node, const glm::dmat4 &parent, int depth,
                std::vector<std::vector<glm::dvec3>> &faces, std::string &error) {
    if (node < 0 || static_cast<size_t>(node) >= model.nodes.size() || depth > 64) {
        return error = "a node index is out of range (or the node tree is a cycle)", false;
    }
    const tinygltf::Node &n = model.nodes[node];
    glm::dmat4 m = parent * NodeMatrix(n);
    if (n.mesh >= 0) {
        if (static_cast<size_t>(n.mesh) >= model.meshes.size()) {
            return error = "a node refers to a missing mesh", false;
        }
        for (const tinygltf::Primitive &prim : model.meshes[n.mesh].primitives) {
            if (!AppendPrimitive(model, prim, m, faces, error)) return false;
        }
    }
    for (int c : n.children) {
        if (!AppendNode(model, c, m, depth + 1, faces, error)) return false;
    }
    return true;
}

// The base colour of the first material a primitive uses.
void GltfMaterial(const tinygltf::Model &model, Asset &asset) {
    for (const tinygltf::Mesh &mesh : model.meshes) {
        for (const tinygltf::Primitive &prim : mesh.primitives) {
            if (prim.material < 0 || static_cast<size_t>(prim.material) >= model.materials.size())
                continue;
            const tinygltf::PbrMetallicRoughness &pbr =
                model.materials[prim.material].pbrMetallicRoughness;
            const std::vector<double> &f = pbr.baseColorFactor;
            if (f.size() == 4) asset.color = glm::vec4(f[0], f[1], f[2], f[3]);
            asset.hasColor = true;
            int tex = pbr.baseColorTexture.index;
            if (tex >= 0 && static_cast<size_t>(tex) < model.textures.size()) {
                int src = model.textures[tex].source;
                if (src >= 0 && static_cast<size_t>(src) < model.images.size()) {
                    asset.colormap = model.images[src].uri;
                }
            }
            return;
        }
    }
}

// Images are not decoded: only geometry and material factors are read.
bool SkipImage(tinygltf::Image *, const int, std::string *, std::string *, int, int,
               const unsigned char *, int, void *) {
    return true;
}

// tinygltf's file access, through NamedFiles (user data).
bool GltfFileExists(const std::string &file, void *) {
    std::error_code ec;
    return fs::exists(file, ec);  // ReadFile then refuses what it must not read
}
// Paths are taken as written: no `~` or $VAR expansion.
std::string GltfExpandPath(const std::string &file, void *) {
    return file;
}
bool GltfReadFile(std::vector<unsigned char> *out, std::string *err, const std::string &file,
                  void *files) {
    std::optional<std::string> bytes = static_cast<NamedFiles *>(files)->Read(file);
    if (!bytes) {
        if (err) *err += static_cast<NamedFiles *>(files)->error + "\n";
        return false;
    }
    out->assign(bytes->begin(), bytes->end());
    return true;
}
bool GltfWriteFile(std::string *err, const std::string &, const std::vector<unsigned char> &,
                   void *) {
    if (err) *err += "assets are never written\n";
    return false;
}

std::shared_ptr<const Asset> LoadGltf(const std::string &path, const std::string &name, bool binary,
                                      NamedFiles &files, std::string &error) {
    tinygltf::TinyGLTF loader;
    loader.SetImageLoader(SkipImage, nullptr);
    loader.SetFsCallbacks({GltfFileExists, GltfExpandPath, GltfReadFile, GltfWriteFile, &files});
    tinygltf::Model model;
    std::string err, warn;
    bool ok = binary ? loader.LoadBinaryFromFile(&model, &err, &warn, path)
                     : loader.LoadASCIIFromFile(&model, &err, &warn, path);
    if (!files.error.empty()) {
        error = path + ": glTF asset: " + files.error;
        return nullptr;
    }
    if (!ok) {
        while (!err.empty() && (err.back() == '\n' || err.back() == '\r')) err.pop_back();
        error = path + ": cannot read glTF asset: " + (err.empty() ? "malformed file" : err);
        return nullptr;
    }
    std::vector<std::vector<glm::dvec3>> faces;
    std::vector<int> roots;
    if (!model.scenes.empty()) {
        size_t s = model.defaultScene >= 0 ? static_cast<size_t>(model.defaultScene) : 0;
        if (s < model.scenes.size()) roots = model.scenes[s].nodes;
    } else {
        for (size_t i = 0; i < model.nodes.size(); ++i) roots.push_back(static_cast<int>(i));
    }
    for (int r : roots) {
        if (!AppendNode(model, r, glm::dmat4(1.0), 0, faces, error)) {
            error = path + ": glTF asset: " + error;
            return nullptr;
        }
    }
    if (faces.empty()) {
        error = path + ": glTF asset has no triangles";
        return nullptr;
    }
    auto asset = std::make_shared<Asset>();
    asset->path = path;
    asset->name = name;
    if (!Normalise(std::move(faces), *asset)) {
        error = path + ": glTF vertex is not a finite number";
        return nullptr;
    }
    GltfMaterial(model, *asset);
    return asset;
}

std::string Lower(std::string s) {
    for (char &c : s) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
    return s;
}

}  // namespace

std::shared_ptr<const Asset> LoadAssetFile(const std::string &path, const std::string &name,
                                           const std::vector<std::string> &roots,
                                           std::string &error) {
    NamedFiles files;
    std::error_code ec;
    for (const std::string &r : roots) files.roots.push_back(fs::weakly_canonical(r, ec));
    std::string ext = Lower(fs::path(path).extension().string());
    if (ext == ".glb" || ext == ".gltf") return LoadGltf(path, name, ext == ".glb", files, error);
    if (ext == ".obj") return LoadObj(path, name, files, error);
    error = path + ": '" + ext +
            "' assets are not supported yet (CGA reference: i() reads OBJ, glTF, COLLADA, FBX, "
            "USD, DWG; Coniectura reads .obj, .glb and .gltf)";
    return nullptr;
}

std::shared_ptr<const Asset> BuiltinAsset(const std::string &name) {
    if (name != "builtin:cube" && name != "builtin:cube:notex") return nullptr;
    auto asset = std::make_shared<Asset>();
    asset->path = name;
    asset->name = name;
    asset->size = glm::dvec3(1.0);
    geom::Scope unit;
    unit.size = glm::dvec3(1.0);
    asset->faces.faces = geom::WorldFaces(unit, geom::Geometry::MakeBox());
    asset->faces.Triangulate();
    return asset;
}

bool WildcardMatch(const std::string &pattern, const std::string &text) {
    // Greedy matching with one backtrack point: linear in practice.
    size_t p = 0, t = 0, star = std::string::npos, mark = 0;
    while (t < text.size()) {
        if (p < pattern.size() && (pattern[p] == '?' || pattern[p] == text[t])) {
            ++p, ++t;
        } else if (p < pattern.size() && pattern[p] == '*') {
            star = p++;
            mark = t;
        } else if (star != std::string::npos) {
            p = star + 1;
            t = ++mark;
        } else {
            return false;
        }
    }
    while (p < pattern.size() && pattern[p] == '*') ++p;
    return p == pattern.size();
}

// ---------------------------------------------------------------------------
// AssetLibrary

AssetLibrary::AssetLibrary(std::vector<std::string> roots, std::string objectDatabase)
    : roots_(std::move(roots)), objectDatabase_(std::move(objectDatabase)) {}

std::string AssetLibrary::Resolve(const std::string &written, const std::string &ruleDir,
                                  std::string &error, bool &missing) const {
    std::vector<std::string> roots = roots_;
    if (!objectDatabase_.empty()) roots.push_back(objectDatabase_);
    return ResolveAssetPath(written, ruleDir, roots, error, &missing);
}

AssetLibrary::Lookup AssetLibrary::Get(const std::string &written,
                                       const std::string &ruleDir) const {
    std::lock_guard<std::mutex> lock(mu_);
    std::string key = ruleDir + '\n' + written;
    auto it = assets_.find(key);
    if (it != assets_.end()) return it->second;
    Lookup out;
    if (written.rfind("builtin:", 0) == 0) {
        out.asset = BuiltinAsset(written);
        if (!out.asset)
            out.error = "unknown built-in asset '" + written + "' (expected builtin:cube)";
    } else {
        std::string resolved = Resolve(written, ruleDir, out.error, out.missing);
        if (!resolved.empty()) {
            // One file read once, whichever rule folder named it.
            for (const auto &[k, l] : assets_) {
                if (l.asset && l.asset->path == resolved) out.asset = l.asset;
            }
            std::vector<std::string> bases = roots_;
            if (!objectDatabase_.empty()) bases.push_back(objectDatabase_);
            bases.insert(bases.begin(), ruleDir.empty() ? "." : ruleDir);
            if (!out.asset) out.asset = LoadAssetFile(resolved, written, bases, out.error);
        }
    }
    return assets_.emplace(key, std::move(out)).first->second;
}

const std::vector<std::string> &AssetLibrary::Listing(const std::string &base,
                                                      const std::string &prefix) const {
    std::string key = base + '\n' + prefix;
    auto it = listings_.find(key);
    if (it != listings_.end()) return it->second;
    std::vector<std::string> files;
    std::error_code ec;
    fs::path root = fs::weakly_canonical(base.empty() ? fs::path(".") : fs::path(base), ec);
    constexpr size_t kMaxFiles = 100000;  // a bound on a search of a vast folder
    fs::recursive_directory_iterator walk(root / prefix, ec), end;
    for (; !ec && walk != end && files.size() < kMaxFiles; walk.increment(ec)) {
        const fs::path &p = walk->path();
        std::string leaf = p.filename().string();
        if (!leaf.empty() && leaf[0] == '.') {  // hidden files and folders (.git)
            if (walk->is_directory(ec)) walk.disable_recursion_pending();
            continue;
        }
        if (walk->is_regular_file(ec)) files.push_back(p.lexically_relative(root).generic_string());
    }
    std::sort(files.begin(), files.end());
    return listings_.emplace(key, std::move(files)).first->second;
}

const std::vector<std::string> &AssetLibrary::Search(const std::string &query,
                                                     const std::string &ruleDir) const {
    std::lock_guard<std::mutex> lock(mu_);
    std::string key = ruleDir + '\n' + query;
    auto it = searches_.find(key);
    if (it != searches_.end()) return it->second;
    std::vector<std::string> words;
    std::istringstream in(query);
    for (std::string w; in >> w;) {
        // "/x/*.obj": a path from the top of a search folder.
        words.push_back(w[0] == '/' ? w.substr(1) : w);
    }
    std::vector<const std::vector<std::string> *> lists = {&Listing(ruleDir, "")};
    for (const std::string &r : roots_) lists.push_back(&Listing(r, ""));
    if (!objectDatabase_.empty()) lists.push_back(&Listing(objectDatabase_, "assets"));
    std::vector<std::string> found;
    for (const std::vector<std::string> *list : lists) {
        for (const std::string &f : *list) {
            bool all = !words.empty();
            for (const std::string &w : words) all = all && WildcardMatch(w, f);
            if (all) found.push_back(f);
        }
    }
    std::sort(found.begin(), found.end());
    found.erase(std::unique(found.begin(), found.end()), found.end());
    return searches_.emplace(key, std::move(found)).first->second;
}

}  // namespace coniectura::eval
