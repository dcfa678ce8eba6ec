// Materials from the rules to the exports: glTF PBR fields and extras, MTL statements.
#include <gtest/gtest.h>

#include <cstring>

#include <nlohmann/json.hpp>

#include "core/eval/compile.h"
#include "core/eval/interpreter.h"
#include "core/export/gltf.h"
#include "core/export/obj.h"
#include "core/lang/parser.h"

namespace coniectura::exporter {
namespace {

geom::Model Derive(const std::string &rules) {
    base::DiagnosticSink sink;
    std::optional<lang::Module> m = lang::Parse(rules, "test.cga", sink);
    EXPECT_TRUE(m) << sink.ToString();
    std::optional<eval::Program> p = eval::CompileModule(*m, sink);
    EXPECT_TRUE(p) << sink.ToString();
    eval::InitialShape s;
    s.name = "Mass";
    s.scope.size = glm::dvec3(2);
    s.geometry = geom::Geometry::MakeBox();
    eval::Interpreter interp(*p);
    eval::DeriveResult r = interp.Derive({s}, eval::DeriveOptions{});
    EXPECT_TRUE(r.ok) << r.failure.ToString();
    return std::move(r.model);
}

const char *kRules = R"(
Mass --> split(x){ 1 : Metal | 1 : Plain }
Metal --> color("#808080") set(material.metallic, 0.75) set(material.roughness, 0.25)
          set(material.emissive.r, 1) set(material.doubleSided, false)
          set(material.specular.g, 0.5) set(material.shininess, 32)
          texture("tex/steel.jpg") set(material.colormap.su, 2) set(material.name, "steel")
          Leaf.
Plain --> color("#808080") Leaf.
)";

TEST(MaterialExport, GltfHasPbrFieldsAndExtras) {
    geom::Model model = Derive(kRules);
    std::string glb = WriteGlb(model);
    uint32_t jsonLength = 0;
    std::memcpy(&jsonLength, glb.data() + 12, 4);
    nlohmann::json doc = nlohmann::json::parse(glb.substr(20, jsonLength));
    ASSERT_EQ(doc["materials"].size(), 2u);  // same colour, two looks
    const nlohmann::json &steel = doc["materials"][0];
    EXPECT_EQ(steel["name"], "steel");
    EXPECT_EQ(steel["pbrMetallicRoughness"]["metallicFactor"], 0.75);
    EXPECT_EQ(steel["pbrMetallicRoughness"]["roughnessFactor"], 0.25);
    EXPECT_EQ(steel["emissiveFactor"], nlohmann::json::array({1.0, 0.0, 0.0}));
    EXPECT_EQ(steel["doubleSided"], false);
    EXPECT_EQ(steel["extras"]["shininess"], 32);
    EXPECT_EQ(steel["extras"]["specular"], nlohmann::json::array({0.0, 0.5, 0.0}));
    EXPECT_EQ(steel["extras"]["maps"]["colormap"]["file"], "tex/steel.jpg");
    EXPECT_EQ(steel["extras"]["maps"]["colormap"]["su"], 2);
    const nlohmann::json &plain = doc["materials"][1];
    EXPECT_EQ(plain["name"], "#808080");
    EXPECT_EQ(plain["pbrMetallicRoughness"]["metallicFactor"], 0.0);
    EXPECT_FALSE(plain.contains("extras"));
    EXPECT_FALSE(plain.contains("emissiveFactor"));
}

TEST(MaterialExport, MtlHasPhongPbrAndMaps) {
    geom::Model model = Derive(kRules);
    ObjFiles files = WriteObj(model, "model.mtl");
    const std::string &mtl = files.mtl;
    size_t first = mtl.find("newmtl m0_808080"), second = mtl.find("newmtl m1_808080");
    ASSERT_NE(first, std::string::npos) << mtl;
    ASSERT_NE(second, std::string::npos) << mtl;
    std::string steel = mtl.substr(first, second - first);
    for (const char *line : {"Ks 0 0.5 0\n", "Ke 1 0 0\n", "Ns 32\n", "Pr 0.25\n", "Pm 0.75\n",
                             "illum 2\n", "map_Kd -s 2 1 1 -o 0 0 0 tex/steel.jpg\n"}) {
        EXPECT_NE(steel.find(line), std::string::npos) << line << " in\n" << steel;
    }
    std::string plain = mtl.substr(second);
    EXPECT_NE(plain.find("Ks 0 0 0\nd 1\nillum 1\n"), std::string::npos) << plain;
}

}  // namespace
}  // namespace coniectura::exporter
