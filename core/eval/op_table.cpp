#include "core/eval/op_table.h"

#include <vector>

namespace coniectura::eval {

// The operations, each defined in its family file beside its compile and run
// steps.
extern const OpSignature kSplitOp, kCompOp;                        // ops_split.cpp
extern const OpSignature kExtrudeOp, kTOp, kSOp, kROp, kCenterOp,  // ops_transform.cpp
    kAlignScopeToAxesOp, kRotateScopeOp;
extern const OpSignature kRoofHipOp, kRoofGableOp, kRoofShedOp, kRoofPyramidOp;    // ops_roof.cpp
extern const OpSignature kColorOp, kSetOp, kReportOp, kPrintOp;                    // ops_attr.cpp
extern const OpSignature kTextureOp, kSetupProjectionOp, kProjectUVOp, kTileUVOp,  // ops_attr.cpp
    kScaleUVOp, kTranslateUVOp, kRotateUVOp, kNormalizeUVOp, kDeleteUVOp, kSetNormalsOp,
    kSoftenNormalsOp, kResetMaterialOp, kLabelOp;
extern const OpSignature kInsertOp, kPrimitiveCubeOp, kPrimitiveQuadOp,  // ops_insert.cpp
    kPrimitiveCylinderOp, kPrimitiveDiskOp, kPrimitiveSphereOp, kPrimitiveConeOp;
extern const OpSignature kPackOp;                                                 // ops_pack.cpp
extern const OpSignature kSizeOp, kRoomOp, kConnectOp, kWindowOp, kAlongEdgesOp;  // ops_house.cpp

namespace {

// The one registration of the operation table (STYLE.md rule 9).
std::vector<const OpSignature *> RegisterOps() {
    // clang-format off
    return {
        &kSplitOp, &kCompOp,
        &kExtrudeOp, &kTOp, &kSOp, &kROp, &kCenterOp, &kAlignScopeToAxesOp, &kRotateScopeOp,
        &kPrimitiveCubeOp, &kPrimitiveQuadOp, &kPrimitiveCylinderOp, &kInsertOp,
        &kPrimitiveDiskOp, &kPrimitiveSphereOp, &kPrimitiveConeOp,
        &kColorOp, &kSetOp, &kReportOp, &kPrintOp,
        &kRoofHipOp, &kRoofGableOp, &kRoofShedOp, &kRoofPyramidOp,
        // The house layout (paper 000): containers, size requests, rooms,
        // connections, windows in the outside walls, copies along a shape's edges.
        &kPackOp, &kSizeOp, &kRoomOp, &kConnectOp, &kWindowOp, &kAlongEdgesOp,
        // Texturing changes no geometry; Coniectura renders colours only.
        &kTextureOp, &kSetupProjectionOp, &kProjectUVOp, &kTileUVOp, &kScaleUVOp,
        &kTranslateUVOp, &kRotateUVOp, &kNormalizeUVOp, &kDeleteUVOp, &kSetNormalsOp,
        &kSoftenNormalsOp, &kResetMaterialOp, &kLabelOp,
    };
    // clang-format on
}

constexpr std::string_view kUnsupported[] = {
    "offset",
    "setback",
    "setbackPerEdge",
    "setbackToArea",
    "roofRidge",
    "envelope",
    "insertAlongUV",
    "scatter",
    "splitArea",
    "splitAndSetbackPerimeter",
    "shapeL",
    "shapeU",
    "shapeO",
    "innerRectangle",
    "trim",
    "taper",
    "mirror",
    "mirrorScope",
    "rotate",
    "translate",
    "alignScopeToGeometry",
    "alignScopeToGeometryBBox",
    "setPivot",
    "convexify",
    "cleanupGeometry",
    "deleteHoles",
    "reverseNormals",
    "reduceGeometry",
    "resetGeometry",
    "rectify",
    "modify",
    "footprint",
    "inline",
    "union",
    "subtract",
    "intersect",
    "tag",
    "deleteTags",
    "setTagsFromEdgeAttrs",
    "copyUV",
    "setMaterial",
};

constexpr BuiltinSignature kBuiltins[] = {
    {"rand", BuiltinId::Rand, 0, 2, "rand([min,] max)"},
    {"p", BuiltinId::P, 1, 1, "p(probability)"},
    {"sin", BuiltinId::Sin, 1, 1, "sin(degrees)"},
    {"cos", BuiltinId::Cos, 1, 1, "cos(degrees)"},
    {"tan", BuiltinId::Tan, 1, 1, "tan(degrees)"},
    {"asin", BuiltinId::Asin, 1, 1, "asin(x), in degrees"},
    {"acos", BuiltinId::Acos, 1, 1, "acos(x), in degrees"},
    {"atan", BuiltinId::Atan, 1, 1, "atan(x), in degrees"},
    {"atan2", BuiltinId::Atan2, 2, 2, "atan2(y, x), in degrees"},
    {"sqrt", BuiltinId::Sqrt, 1, 1, "sqrt(x)"},
    {"pow", BuiltinId::Pow, 2, 2, "pow(x, y)"},
    {"exp", BuiltinId::Exp, 1, 1, "exp(x)"},
    {"ln", BuiltinId::Ln, 1, 1, "ln(x)"},
    {"log10", BuiltinId::Log10, 1, 1, "log10(x)"},
    {"abs", BuiltinId::Abs, 1, 1, "abs(x)"},
    {"floor", BuiltinId::Floor, 1, 1, "floor(x)"},
    {"ceil", BuiltinId::Ceil, 1, 1, "ceil(x)"},
    {"rint", BuiltinId::Rint, 1, 1, "rint(x)"},
    {"min", BuiltinId::Min, 2, 2, "min(a, b)"},
    {"max", BuiltinId::Max, 2, 2, "max(a, b)"},
    {"float", BuiltinId::Float, 1, 1, "float(value)"},
    {"str", BuiltinId::Str, 1, 1, "str(value)"},
    {"bool", BuiltinId::Bool, 1, 1, "bool(value)"},
    {"len", BuiltinId::Len, 1, 1, "len(string)"},
    {"isnan", BuiltinId::IsNan, 1, 1, "isnan(x)"},
    {"fract", BuiltinId::Fract, 1, 1, "fract(x)"},
    {"sign", BuiltinId::Sign, 1, 1, "sign(x)"},
    {"clamp", BuiltinId::Clamp, 3, 3, "clamp(x, lo, hi)"},
};

struct ShapeAttrName {
    std::string_view name;
    ShapeAttrId id;
};

constexpr ShapeAttrName kShapeAttrs[] = {
    {"scope.sx", ShapeAttrId::ScopeSx},        {"scope.sy", ShapeAttrId::ScopeSy},
    {"scope.sz", ShapeAttrId::ScopeSz},        {"scope.tx", ShapeAttrId::ScopeTx},
    {"scope.ty", ShapeAttrId::ScopeTy},        {"scope.tz", ShapeAttrId::ScopeTz},
    {"scope.rx", ShapeAttrId::ScopeRx},        {"scope.ry", ShapeAttrId::ScopeRy},
    {"scope.rz", ShapeAttrId::ScopeRz},        {"split.index", ShapeAttrId::SplitIndex},
    {"split.total", ShapeAttrId::SplitTotal},  {"comp.index", ShapeAttrId::CompIndex},
    {"comp.total", ShapeAttrId::CompTotal},    {"geometry.area", ShapeAttrId::GeometryArea},
    {"seedian", ShapeAttrId::Seedian},         {"initialShape.name", ShapeAttrId::InitialShapeName},
    {"material.color.r", ShapeAttrId::ColorR}, {"material.color.g", ShapeAttrId::ColorG},
    {"material.color.b", ShapeAttrId::ColorB}, {"material.opacity", ShapeAttrId::ColorA},
};

}  // namespace

const OpSignature *FindOp(std::string_view name) {
    static const std::vector<const OpSignature *> ops = RegisterOps();
    for (const OpSignature *op : ops) {
        if (op->name == name) return op;
    }
    return nullptr;
}

const BuiltinSignature *FindBuiltin(std::string_view name) {
    for (const BuiltinSignature &b : kBuiltins) {
        if (b.name == name) return &b;
    }
    return nullptr;
}

std::optional<ShapeAttrId> FindShapeAttr(std::string_view name) {
    for (const ShapeAttrName &a : kShapeAttrs) {
        if (a.name == name) return a.id;
    }
    return std::nullopt;
}

bool IsUnsupportedOp(std::string_view name) {
    for (std::string_view u : kUnsupported) {
        if (u == name) return true;
    }
    return false;
}

std::string ArityText(int minArgs, int maxArgs) {
    auto n = [](int k) { return std::to_string(k) + (k == 1 ? " argument" : " arguments"); };
    if (minArgs == maxArgs) return n(minArgs);
    if (maxArgs == minArgs + 1) return std::to_string(minArgs) + " or " + n(maxArgs);
    return std::to_string(minArgs) + " to " + n(maxArgs);
}

}  // namespace coniectura::eval
