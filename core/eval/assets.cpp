#include "core/eval/assets.h"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <filesystem>
#include <sstream>

#include <tiny_gltf.h>
#include <tiny_obj_loader.h>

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
void ObjMaterial(const tinyobj::ObjReader &reader, Asset &asset) {
    const std::vector<tinyobj::material_t> &materials = reader.GetMaterials();
    for (const tinyobj::shape_t &shape : reader.GetShapes()) {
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

std::shared_ptr<const Asset> LoadObj(const std::string &path, const std::string &name,
                                     std::string &error) {
    tinyobj::ObjReaderConfig config;
    config.triangulate = false;
    config.vertex_color = false;
    config.mtl_search_path = fs::path(path).parent_path().string();
    tinyobj::ObjReader reader;
    if (!reader.ParseFromFile(path, config)) {
        error = path + ": cannot read OBJ asset: " + reader.Error();
        while (!error.empty() && (error.back() == '\n' || error.back() == '\r')) error.pop_back();
        return nullptr;
    }
    const tinyobj::attrib_t &attrib = reader.GetAttrib();
    std::vector<std::vector<glm::dvec3>> faces;
    for (const tinyobj::shape_t &shape : reader.GetShapes()) {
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
    ObjMaterial(reader, *asset);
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

std::shared_ptr<const Asset> LoadGltf(const std::string &path, const std::string &name, bool binary,
                                      std::string &error) {
    tinygltf::TinyGLTF loader;
    loader.SetImageLoader(SkipImage, nullptr);
    tinygltf::Model model;
    std::string err, warn;
    bool ok = binary ? loader.LoadBinaryFromFile(&model, &err, &warn, path)
                     : loader.LoadASCIIFromFile(&model, &err, &warn, path);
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
                                           std::string &error) {
    std::string ext = Lower(fs::path(path).extension().string());
    if (ext == ".glb" || ext == ".gltf") return LoadGltf(path, name, ext == ".glb", error);
    if (ext == ".obj") return LoadObj(path, name, error);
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
            if (!out.asset) out.asset = LoadAssetFile(resolved, written, out.error);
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
