#include "core/export/obj.h"

#include <charconv>
#include <filesystem>

#include "core/base/file_util.h"
#include "core/export/color.h"
#include "core/export/leaf_geometry.h"
#include "core/export/texture_files.h"

namespace coniectura::exporter {

namespace {

// Shortest round-trip text of a float ("0.1", "-2", "1e-07"): exact and deterministic.
void AppendFloat(std::string &out, float v) {
    char buf[32];
    auto [end, ec] = std::to_chars(buf, buf + sizeof buf, v);
    out.append(buf, ec == std::errc() ? end : buf);
}

void AppendVec3(std::string &out, const char *tag, const glm::vec3 &v) {
    out += tag;
    for (int k = 0; k < 3; ++k) {
        out += ' ';
        AppendFloat(out, v[k]);
    }
    out += '\n';
}

// OBJ names end at whitespace; an empty name would leave a bare `o`.
std::string ObjName(const std::string &name) {
    if (name.empty()) return "_";
    std::string out = name;
    for (char &c : out)
        if (static_cast<unsigned char>(c) <= ' ' || c == 0x7F) c = '_';
    return out;
}

std::string MaterialName(int index, const glm::vec4 &color) {
    // Appended piecewise: GCC 12 warns falsely (-Wrestrict) on "m" + std::string at -O3.
    std::string name = "m";
    name += std::to_string(index);
    name += '_';
    name += ColorHex(color).substr(1);
    return name;
}

// A material's MTL statements: the Phong terms, the PBR extension (Pr, Pm, Ke) and the
// texture channels MTL has (map_Kd, bump, map_Ks, map_d, norm, map_Ke, map_Pr, map_Pm) with
// their scale (-s) and offset (-o); dirt and occlusion maps have none.
void AppendMaterial(std::string &mtl, const glm::vec4 &c, const geom::Material &m,
                    TextureFiles &images) {
    AppendVec3(mtl, "Ka", glm::vec3(m.ambient));
    AppendVec3(mtl, "Kd", glm::vec3(c));
    AppendVec3(mtl, "Ks", glm::vec3(m.specular));
    AppendVec3(mtl, "Ke", glm::vec3(m.emissive));
    auto scalar = [&](const char *tag, double v) {
        mtl += tag;
        mtl += ' ';
        AppendFloat(mtl, static_cast<float>(v));
        mtl += '\n';
    };
    scalar("Ns", m.shininess);
    scalar("d", c.a);
    scalar("Pr", m.roughness);
    scalar("Pm", m.metallic);
    mtl += m.specular == glm::dvec3(0.0) ? "illum 1\n" : "illum 2\n";
    static constexpr const char *kTags[] = {"map_Kd", "bump",   "", "map_Ks", "map_d",
                                            "norm",   "map_Ke", "", "map_Pr", "map_Pm"};
    for (size_t i = 0; i < m.maps.size(); ++i) {
        const geom::TextureMap &t = m.maps[i];
        if (t.file.empty() || !*kTags[i]) continue;
        mtl += kTags[i];
        mtl += " -s ";
        AppendFloat(mtl, static_cast<float>(t.su));
        mtl += ' ';
        AppendFloat(mtl, static_cast<float>(t.sv));
        mtl += " 1 -o ";
        AppendFloat(mtl, static_cast<float>(t.tu));
        mtl += ' ';
        AppendFloat(mtl, static_cast<float>(t.tv));
        // A file found on disk is copied beside the OBJ; another keeps its name as written.
        mtl += " 0 " + (t.path.empty() ? t.file : images.NameFor(t.path)) + "\n";
    }
}

}  // namespace

ObjFiles WriteObj(const geom::Model &model, const std::string &mtlName) {
    ObjFiles files;
    std::string &obj = files.obj;
    obj += "# Coniectura\n";
    obj += "mtllib " + mtlName + "\n";
    LookTable looks;
    uint64_t nextVertex = 1, nextUV = 1;  // OBJ counts from 1, over the whole file
    for (const geom::Leaf &leaf : model.leaves) {
        std::string name = ObjName(leaf.key);
        obj += "o " + name + "\n";
        obj += "g " + name + "\n";
        LeafGeometry g = GetLeafGeometry(model.mesh, leaf);
        if (g.Empty()) continue;
        int material = looks.Add(leaf.color, leaf.material.get());
        obj += "usemtl " + MaterialName(material, looks.Looks()[material].color) + "\n";
        for (const glm::vec3 &p : g.positions) AppendVec3(obj, "v", p);
        for (const glm::vec3 &n : g.normals) AppendVec3(obj, "vn", n);
        // OBJ has one uv set: CGA's set 0 (the colour map's).
        const bool uvs = !g.uvs.empty() && !g.uvs[0].empty();
        for (size_t v = 0; uvs && v < g.uvs[0].size(); ++v) {
            obj += "vt ";
            AppendFloat(obj, g.uvs[0][v].x);
            obj += ' ';
            AppendFloat(obj, g.uvs[0][v].y);
            obj += '\n';
        }
        for (size_t t = 0; t < g.indices.size(); t += 3) {
            obj += 'f';
            for (int k = 0; k < 3; ++k) {
                std::string i = std::to_string(nextVertex + g.indices[t + k]);
                obj += ' ';
                obj += i;
                obj += '/';
                if (uvs) obj += std::to_string(nextUV + g.indices[t + k]);
                obj += '/';
                obj += i;
            }
            obj += '\n';
        }
        nextVertex += g.positions.size();
        if (uvs) nextUV += g.positions.size();
    }

    std::string &mtl = files.mtl;
    mtl += "# Coniectura\n";
    TextureFiles images;
    for (size_t m = 0; m < looks.Looks().size(); ++m) {
        const LookTable::Look &look = looks.Looks()[m];
        const glm::vec4 &c = look.color;
        mtl += "\nnewmtl " + MaterialName(static_cast<int>(m), c) + "\n";
        if (look.material) {
            AppendMaterial(mtl, c, *look.material, images);
            continue;
        }
        mtl += "Ka 0 0 0\n";
        AppendVec3(mtl, "Kd", glm::vec3(c));
        mtl += "Ks 0 0 0\n";
        mtl += "d ";
        AppendFloat(mtl, c.a);
        mtl += "\nillum 1\n";
    }
    files.images = images.Files();
    return files;
}

std::string MtlPathFor(const std::string &objPath) {
    return std::filesystem::path(objPath).replace_extension(".mtl").string();
}

std::string ExportObj(const geom::Model &model, const std::string &objPath,
                      base::AtomicFiles &out) {
    if (std::string problem = CheckModel(model); !problem.empty())
        return "cannot export '" + objPath + "': " + problem;
    std::string mtlPath = MtlPathFor(objPath);
    if (mtlPath == objPath)
        return "cannot export '" + objPath + "': the OBJ path must not end in .mtl";
    ObjFiles files = WriteObj(model, std::filesystem::path(mtlPath).filename().string());
    std::string dir = std::filesystem::path(objPath).parent_path().string();
    if (std::string error = CopyTextures(files.images, dir, out); !error.empty()) return error;
    if (std::string error = out.Add(mtlPath, files.mtl); !error.empty()) return error;
    return out.Add(objPath, files.obj);
}

std::string ExportObj(const geom::Model &model, const std::string &objPath) {
    base::AtomicFiles files;
    std::string err = ExportObj(model, objPath, files);
    return err.empty() ? files.Commit() : err;
}

}  // namespace coniectura::exporter
