// Colour, attributes and output: color, set, report, print, texture,
// resetMaterial; setNormals, softenNormals and label, accepted and ignored.
// The uv operations live in ops_uv.cpp.
#include <filesystem>

#include "core/eval/assets.h"
#include "core/eval/material_keys.h"
#include "core/eval/run.h"

namespace coniectura::eval::detail {

namespace {

bool ParseHexColor(const std::string &s, glm::vec4 &out) {
    if (s.size() != 7 && s.size() != 9) return false;
    if (s[0] != '#') return false;
    auto hex = [](char c) -> int {
        if (c >= '0' && c <= '9') return c - '0';
        if (c >= 'a' && c <= 'f') return c - 'a' + 10;
        if (c >= 'A' && c <= 'F') return c - 'A' + 10;
        return -1;
    };
    float ch[4] = {1, 1, 1, 1};
    for (size_t i = 0; i + 1 < s.size(); i += 2) {
        int hi = hex(s[i + 1]), lo = hex(s[i + 2]);
        if (hi < 0 || lo < 0) return false;
        ch[i / 2] = static_cast<float>(hi * 16 + lo) / 255.0f;
    }
    out = glm::vec4(ch[0], ch[1], ch[2], ch[3]);
    return true;
}

// A texture file just set on channel `channel`: found on disk as assets are
// (the rule file's folder, then the asset roots), or a warning, as CGA warns
// of a missing texture and goes on.
void ResolveTexture(Shape &cur, int channel, const FileLoc &loc, OpEnv &env) {
    auto m = std::make_shared<geom::Material>(*cur.material);
    geom::TextureMap &map = m->maps[channel];
    map.path.clear();
    if (!map.file.empty()) {
        std::string error;
        bool missing = false;
        std::string dir = std::filesystem::path(loc.file).parent_path().string();
        map.path = env.tree.prog.library->Resolve(map.file, dir, error, missing);
        if (map.path.empty()) WarnOnce(env.eval.warnings, loc, "texture: " + error);
    }
    cur.material = std::move(m);
}

void SetMaterialKey(Shape &cur, int key, const Value &v, const FileLoc &loc, OpEnv &env) {
    SetMaterialValue(cur, key, v, loc);
    if (int channel = TextureChannelOfKey(key); channel >= 0)
        ResolveTexture(cur, channel, loc, env);
}

// ---------------------------------------------------------------------------
// color("#rrggbb[aa]") or color(r, g, b [, a])

void RunColor(const CItem &item, Shape &cur, OpEnv &env) {
    if (item.args.size() == 1) {
        Value v = env.Eval(item.args[0], cur);
        const std::string *s = std::get_if<std::string>(&v);
        if (!s || !ParseHexColor(*s, cur.color)) {
            Fail(item.loc,
                 "color(): expected \"#rrggbb\" or \"#rrggbbaa\", found '" + ToString(v) + "'");
        }
        return;
    }
    if (item.args.size() == 2) Fail(item.loc, "color() takes \"#rrggbb\" or r, g, b [, a]");
    glm::vec4 c(1.0f);
    for (size_t i = 0; i < item.args.size(); ++i) {
        double v = env.Num(item.args[i], cur, "color component");
        if (!(v >= 0 && v <= 1)) Fail(item.args[i].loc, "color(): components lie in [0, 1]");
        c[static_cast<int>(i)] = static_cast<float>(v);
    }
    cur.color = c;
}

// ---------------------------------------------------------------------------
// set(attr, value), set(material.color.r|g|b|material.opacity, value)

struct SetArgs final : OpArgs {
    int32_t slot = -1;      // the attr, or
    int32_t channel = -1;   // 0 to 3: r, g, b, opacity, or
    int32_t material = -1;  // another material key (material_keys.h)
};

std::shared_ptr<const OpArgs> CompileSet(const OpCall &call, OpCompiler &c, CItem &) {
    static constexpr std::string_view kChannels[] = {"material.color.r", "material.color.g",
                                                     "material.color.b", "material.opacity"};
    const lang::Expr &a = *call.params[0].expr;
    std::string target = a.kind == lang::Expr::Kind::Name ? a.text : std::string();
    auto args = std::make_shared<SetArgs>();
    for (int k = 0; k < 4; ++k) {
        if (target == kChannels[k]) args->channel = k;
    }
    if (args->channel >= 0) return args;
    args->material = FindMaterialKey(target);
    if (args->material >= 0) return args;
    std::optional<int32_t> slot = c.AttrSlot(target);
    if (!slot) {
        c.Error(a.loc,
                "set(): expected an attr or a material attribute (material.color.r, "
                "material.shininess, material.colormap.su, …), found '" +
                    (target.empty() ? std::string("an expression") : target) + "'");
        return args;
    }
    if (c.program().attrs[*slot].isConst) {
        c.Error(a.loc, "set(): '" + target + "' is a const");
        return args;
    }
    args->slot = *slot;
    return args;
}

void RunSet(const CItem &item, Shape &cur, OpEnv &env) {
    const SetArgs &args = ArgsOf<SetArgs>(item);
    if (args.channel >= 0) {
        double v = env.Num(item.args[0], cur, "set()");
        if (!(v >= 0 && v <= 1)) Fail(item.loc, "set(): colour values lie in [0, 1]");
        cur.color[args.channel] = static_cast<float>(v);
        return;
    }
    if (args.material >= 0)
        return SetMaterialKey(cur, args.material, env.Eval(item.args[0], cur), item.loc, env);
    Value v = env.Eval(item.args[0], cur);
    const Value &old = env.eval.AttrValue(args.slot, cur);
    if (old.index() != v.index()) {
        Fail(item.loc, "set(): attr '" + env.tree.prog.attrs[args.slot].name + "' is a " +
                           TypeName(old) + ", not a " + TypeName(v));
    }
    auto sets = std::make_shared<AttrSets>();
    if (cur.sets) *sets = *cur.sets;
    bool replaced = false;
    for (auto &[k, val] : *sets) {
        if (k == args.slot) val = v, replaced = true;
    }
    if (!replaced) sets->emplace_back(args.slot, std::move(v));
    cur.sets = std::move(sets);
}

// ---------------------------------------------------------------------------
// report("key", value), print(value)

std::shared_ptr<const OpArgs> CompileReport(const OpCall &call, OpCompiler &c, CItem &) {
    const lang::Expr &k = *call.params[0].expr;
    if (k.kind == lang::Expr::Kind::String) c.ReportKey(k.text);
    return nullptr;
}

void RunReport(const CItem &item, Shape &cur, OpEnv &env) {
    Value key = env.Eval(item.args[0], cur);
    if (!std::holds_alternative<std::string>(key)) {
        Fail(item.loc, "report(): the key must be a string");
    }
    Value v = env.Eval(item.args[1], cur);
    if (const double *d = std::get_if<double>(&v)) AsFinite(*d, item.args[1].loc, "report()");
    env.tree.res.reports.push_back({std::get<std::string>(key), v, env.tree.initialIndex});
}

void RunPrint(const CItem &item, Shape &cur, OpEnv &env) {
    env.tree.res.printed.push_back(item.loc.ToString() + ": " +
                                   ToString(env.Eval(item.args[0], cur)));
}

// ---------------------------------------------------------------------------
// texture("file"): set(material.colormap, "file"); resetMaterial(): the defaults.

void RunTexture(const CItem &item, Shape &cur, OpEnv &env) {
    SetMaterialKey(cur, FindMaterialKey("material.colormap"), env.Eval(item.args[0], cur), item.loc,
                   env);
}

void RunResetMaterial(const CItem &, Shape &cur, OpEnv &) {
    cur.color = glm::vec4(1.0f);
    cur.material = nullptr;
}

// ---------------------------------------------------------------------------
// Normals and labels: accepted with a warning, nothing run.

std::shared_ptr<const OpArgs> CompileIgnored(const OpCall &call, OpCompiler &c, CItem &) {
    c.Warning(call.item.loc, std::string(call.sig.name) +
                                 "() is ignored: Coniectura renders "
                                 "colours, not textures");
    return nullptr;
}

constexpr int kMany = 1 << 20;
constexpr ParamSpec kColorParams[] = {
    {ParamKind::Expr}, {ParamKind::Expr, true}, {ParamKind::Expr, true}, {ParamKind::Expr, true}};
constexpr ParamSpec kSetParams[] = {{ParamKind::Raw}, {ParamKind::Expr}};
constexpr ParamSpec kReportParams[] = {{ParamKind::Expr}, {ParamKind::Expr}};
constexpr ParamSpec kPrintParams[] = {{ParamKind::Expr}};

constexpr OpSignature Ignored(std::string_view name, int minArgs, int maxArgs,
                              std::string_view usage) {
    return {name, minArgs, maxArgs, BlockKind::None, {}, usage, MeasureRole::Skip, CompileIgnored};
}

}  // namespace

}  // namespace coniectura::eval::detail

namespace coniectura::eval {

using namespace detail;  // the steps above

extern const OpSignature kColorOp{"color",
                                  1,
                                  4,
                                  BlockKind::None,
                                  kColorParams,
                                  "color(\"#rrggbb\") or color(r, g, b [, a])",
                                  MeasureRole::Replay,
                                  nullptr,
                                  RunColor};
extern const OpSignature kSetOp{
    "set",      2,     2, BlockKind::None, kSetParams, "set(attr, value)", MeasureRole::Replay,
    CompileSet, RunSet};
extern const OpSignature kReportOp{"report",
                                   2,
                                   2,
                                   BlockKind::None,
                                   kReportParams,
                                   "report(\"key\", value)",
                                   MeasureRole::Draws,
                                   CompileReport,
                                   RunReport};
extern const OpSignature kPrintOp{
    "print", 1,       1, BlockKind::None, kPrintParams, "print(value)", MeasureRole::Draws,
    nullptr, RunPrint};

extern const OpSignature kTextureOp{
    "texture",           1,       1,         BlockKind::None, kPrintParams, "texture(\"file\")",
    MeasureRole::Replay, nullptr, RunTexture};
extern const OpSignature kSetNormalsOp = Ignored("setNormals", 0, kMany, "setNormals(…)");
extern const OpSignature kSoftenNormalsOp = Ignored("softenNormals", 0, kMany, "softenNormals(…)");
extern const OpSignature kResetMaterialOp{"resetMaterial",     0,       0,
                                          BlockKind::None,     {},      "resetMaterial()",
                                          MeasureRole::Replay, nullptr, RunResetMaterial};
extern const OpSignature kLabelOp = Ignored("label", 1, 1, "label(\"name\")");

}  // namespace coniectura::eval
