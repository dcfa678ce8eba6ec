// Texture coordinates: setupProjection, projectUV, scaleUV, translateUV,
// rotateUV, normalizeUV, tileUV, deleteUV (CityEngine's CGA reference), and
// FollowScope for the transforms (uv_state.h).
#include <algorithm>
#include <cmath>
#include <limits>

#include "core/eval/run.h"
#include "core/eval/uv_state.h"

namespace coniectura::eval::detail {

void FollowScope(Shape &s, const Scope &before) {
    if (!s.uv) return;
    const Scope &now = s.scope;
    // The geometry's old world position of a new one: p0 = c + M p.
    glm::dvec3 factor;
    for (int a = 0; a < 3; ++a) {
        double s0 = before.size[a], s1 = now.size[a];
        factor[a] = s1 != 0 ? s0 / s1 : (s0 == 0 ? 1.0 : 0.0);
    }
    glm::dmat3 scale(1.0);
    for (int a = 0; a < 3; ++a) scale[a][a] = factor[a];
    const glm::dmat3 m = before.axes * scale * glm::transpose(now.axes);
    const glm::dvec3 c = before.origin - m * now.origin;
    auto uv = std::make_shared<UVState>(*s.uv);
    for (std::optional<UVAffine> &b : uv->baked) {
        if (!b) continue;
        UVAffine n;
        n.u = glm::transpose(m) * b->u;
        n.v = glm::transpose(m) * b->v;
        n.u0 = glm::dot(b->u, c) + b->u0;
        n.v0 = glm::dot(b->v, c) + b->v0;
        *b = n;
    }
    s.uv = std::move(uv);
}

namespace {

// A texture length as written: absolute, relative ('r: r times the extent)
// or floating (~w: the extent divided into a whole number of tiles near w).
struct Length {
    enum class Mode : uint8_t { Absolute, Relative, Floating } mode = Mode::Absolute;
    size_t arg = 0;  // index into CItem::args
};

Length CompileLength(const lang::Expr &e, OpCompiler &c, CItem &out) {
    Length l;
    const lang::Expr *value = &e;
    if (e.kind == lang::Expr::Kind::Unary && e.unaryOp == lang::UnaryOp::Relative) {
        l.mode = Length::Mode::Relative, value = e.lhs.get();
    } else if (e.kind == lang::Expr::Kind::Unary && e.unaryOp == lang::UnaryOp::Floating) {
        l.mode = Length::Mode::Floating, value = e.lhs.get();
    }
    l.arg = out.args.size();
    out.args.push_back(c.Expression(*value));
    return l;
}

// The length in metres (uv units for tileUV) over `extent`.
double ResolveLength(const Length &l, double value, double extent) {
    switch (l.mode) {
    case Length::Mode::Absolute: return value;
    case Length::Mode::Relative: return value * extent;
    case Length::Mode::Floating: break;
    }
    if (value == 0 || extent <= 0) return value;
    double n = std::max(1.0, std::rint(extent / std::abs(value)));
    return std::copysign(extent / n, value);
}

int UVSet(const CItem &item, Shape &cur, OpEnv &env) {
    double v = env.Num(item.args[0], cur, "uvSet");
    if (!(v >= 0 && v < kUVSets && v == std::floor(v))) {
        Fail(item.args[0].loc, std::string(item.op->name) +
                                   "(): uvSet is an integer in [0, 9], found " + ToString(v));
    }
    return static_cast<int>(v);
}

// A writable copy of the shape's uv state.
UVState &Writable(Shape &s) {
    auto uv = s.uv ? std::make_shared<UVState>(*s.uv) : std::make_shared<UVState>();
    UVState &ref = *uv;
    s.uv = std::move(uv);
    return ref;
}

// The baked uv set `set` to change, or null when the shape has none (CGA:
// uv operations act on projected coordinates only).
UVAffine *Baked(Shape &s, int set) {
    if (!s.uv || !s.uv->baked[set]) return nullptr;
    return &*Writable(s).baked[set];
}

// The bounds of the uv set over the shape's vertices: min and max of u and v.
struct UVBounds {
    glm::dvec2 lo{std::numeric_limits<double>::infinity()};
    glm::dvec2 hi{-std::numeric_limits<double>::infinity()};
    bool Empty() const { return !(lo.x <= hi.x); }
};

UVBounds BoundsOf(const Shape &s, const UVAffine &map) {
    UVBounds b;
    for (const auto &face : geom::WorldFaces(s.scope, s.geometry)) {
        for (const glm::dvec3 &p : face) {
            glm::dvec2 uv = map.At(p);
            b.lo = glm::min(b.lo, uv), b.hi = glm::max(b.hi, uv);
        }
    }
    return b;
}

// ---------------------------------------------------------------------------
// setupProjection(uvSet, axes, width, height [, uOffset, vOffset [, uwFactor]])

struct ProjectionArgs final : OpArgs {
    int axes = 0;  // index into kProjectionAxes
    Length width, height;
};

constexpr std::string_view kProjectionAxes[] = {"scope.xy", "scope.xz", "scope.yx", "scope.yz",
                                                "scope.zx", "scope.zy", "world.xy", "world.xz",
                                                "world.yx", "world.yz", "world.zx", "world.zy"};

std::shared_ptr<const OpArgs> CompileSetupProjection(const OpCall &call, OpCompiler &c,
                                                     CItem &out) {
    auto args = std::make_shared<ProjectionArgs>();
    args->axes = call.params[1].keyword;
    if (call.item.args.size() == 5) {
        c.Error(call.item.loc,
                "setupProjection() takes 4, 6 or 7 arguments: (uvSet, axes, width, height "
                "[, uOffset, vOffset [, uwFactor]])");
    }
    args->width = CompileLength(*call.params[2].expr, c, out);
    args->height = CompileLength(*call.params[3].expr, c, out);
    return args;
}

// The extent of the shape's geometry along the world direction `e`.
double ExtentAlong(const Shape &s, const glm::dvec3 &e) {
    double lo = std::numeric_limits<double>::infinity(), hi = -lo;
    for (const auto &face : geom::WorldFaces(s.scope, s.geometry)) {
        for (const glm::dvec3 &p : face) {
            lo = std::min(lo, glm::dot(p, e)), hi = std::max(hi, glm::dot(p, e));
        }
    }
    return hi > lo ? hi - lo : 0;
}

void RunSetupProjection(const CItem &item, Shape &cur, OpEnv &env) {
    const ProjectionArgs &args = ArgsOf<ProjectionArgs>(item);
    const int set = UVSet(item, cur, env);
    const bool scope = args.axes < 6;
    static constexpr int kAxis[6][2] = {{0, 1}, {0, 2}, {1, 0}, {1, 2}, {2, 0}, {2, 1}};
    const int a = kAxis[args.axes % 6][0], b = kAxis[args.axes % 6][1], w = 3 - a - b;
    const glm::dmat3 frame = scope ? cur.scope.axes : glm::dmat3(1.0);
    const glm::dvec3 origin = scope ? cur.scope.origin : glm::dvec3(0.0);
    auto extent = [&](int axis) {
        return scope ? cur.scope.size[axis] : ExtentAlong(cur, frame[axis]);
    };
    const double width = ResolveLength(
        args.width, env.Num(item.args[args.width.arg], cur, "setupProjection width"), extent(a));
    const double height = ResolveLength(
        args.height, env.Num(item.args[args.height.arg], cur, "setupProjection height"), extent(b));
    if (width == 0 || height == 0 || !std::isfinite(width) || !std::isfinite(height)) {
        Fail(item.loc,
             "setupProjection(): the texture width and height must be finite and "
             "not 0");
    }
    const size_t optional = item.args.size() - 3;  // offsets and uwFactor given
    double uOffset = optional >= 2 ? env.Num(item.args[1], cur, "setupProjection offset") : 0;
    double vOffset = optional >= 2 ? env.Num(item.args[2], cur, "setupProjection offset") : 0;
    double uw = optional >= 3 ? env.Num(item.args[3], cur, "setupProjection uwFactor") : 0;
    // u = (x + uw·z + uOffset) / width and v = (y + vOffset) / height in the
    // chosen frame (its origin, its axes a, b and w).
    UVAffine p;
    p.u = (frame[a] + uw * frame[w]) / width;
    p.v = frame[b] / height;
    p.u0 = (uOffset - glm::dot(frame[a] + uw * frame[w], origin)) / width;
    p.v0 = (vOffset - glm::dot(frame[b], origin)) / height;
    Writable(cur).projection[set] = p;
}

// ---------------------------------------------------------------------------
// projectUV(uvSet), deleteUV(uvSet)

void RunProjectUV(const CItem &item, Shape &cur, OpEnv &env) {
    const int set = UVSet(item, cur, env);
    if (!cur.uv || !cur.uv->projection[set]) return;  // nothing set up: no coordinates
    UVState &uv = Writable(cur);
    uv.baked[set] = uv.projection[set];
}

void RunDeleteUV(const CItem &item, Shape &cur, OpEnv &env) {
    const int set = UVSet(item, cur, env);
    if (cur.uv && cur.uv->baked[set]) Writable(cur).baked[set].reset();
}

// ---------------------------------------------------------------------------
// scaleUV(uvSet, uFactor, vFactor), translateUV(uvSet, uOffset, vOffset),
// rotateUV(uvSet, degrees)

void RunScaleUV(const CItem &item, Shape &cur, OpEnv &env) {
    const int set = UVSet(item, cur, env);
    double fu = env.Num(item.args[1], cur, "scaleUV"), fv = env.Num(item.args[2], cur, "scaleUV");
    if (UVAffine *m = Baked(cur, set)) {
        m->u *= fu, m->u0 *= fu;
        m->v *= fv, m->v0 *= fv;
    }
}

void RunTranslateUV(const CItem &item, Shape &cur, OpEnv &env) {
    const int set = UVSet(item, cur, env);
    double du = env.Num(item.args[1], cur, "translateUV");
    double dv = env.Num(item.args[2], cur, "translateUV");
    if (UVAffine *m = Baked(cur, set)) m->u0 += du, m->v0 += dv;
}

// About uv (0, 0), counter-clockwise in uv space, as the reference turns it.
void RunRotateUV(const CItem &item, Shape &cur, OpEnv &env) {
    const int set = UVSet(item, cur, env);
    double angle = env.Num(item.args[1], cur, "rotateUV") * kDegrees;
    UVAffine *m = Baked(cur, set);
    if (!m) return;
    const double c = std::cos(angle), s = std::sin(angle);
    UVAffine r;
    r.u = c * m->u - s * m->v, r.u0 = c * m->u0 - s * m->v0;
    r.v = s * m->u + c * m->v, r.v0 = s * m->u0 + c * m->v0;
    *m = r;
}

// ---------------------------------------------------------------------------
// normalizeUV(uvSet, uv|uvUniform|u|v, separatePerFace|collectiveAllFaces)

struct NormalizeArgs final : OpArgs {
    int mode = 0;  // uv, uvUniform, u, v
    bool perFace = false;
};

std::shared_ptr<const OpArgs> CompileNormalizeUV(const OpCall &call, OpCompiler &, CItem &) {
    auto args = std::make_shared<NormalizeArgs>();
    args->mode = call.params[1].keyword;
    args->perFace = call.params[2].keyword == 0;
    return args;
}

size_t FaceCount(const Shape &s) {
    switch (s.geometry.kind) {
    case Geometry::Kind::Empty: return 0;
    case Geometry::Kind::Rect: return 1;
    case Geometry::Kind::Box: return 6;
    case Geometry::Kind::Faces: break;
    }
    return s.geometry.faces->faces.size();
}

// u ← (u − lo) · k
void Rebase(double lo, double k, glm::dvec3 &gradient, double &offset) {
    gradient *= k;
    offset = (offset - lo) * k;
}

void RunNormalizeUV(const CItem &item, Shape &cur, OpEnv &env) {
    const NormalizeArgs &args = ArgsOf<NormalizeArgs>(item);
    const int set = UVSet(item, cur, env);
    if (!cur.uv || !cur.uv->baked[set]) return;
    if (args.perFace && FaceCount(cur) > 1) {
        Fail(item.loc,
             "normalizeUV(…, separatePerFace) on a shape of several faces is not supported yet; "
             "split it with comp(f) first, or use collectiveAllFaces");
    }
    UVAffine &m = *Writable(cur).baked[set];
    UVBounds b = BoundsOf(cur, m);
    if (b.Empty()) return;
    const glm::dvec2 extent = b.hi - b.lo;
    auto inverse = [](double e) { return e > 0 ? 1 / e : 1.0; };
    double ku = inverse(extent.x), kv = inverse(extent.y);
    if (args.mode == 1) ku = kv = inverse(std::max(extent.x, extent.y));
    if (args.mode != 3) Rebase(b.lo.x, ku, m.u, m.u0);
    if (args.mode != 2) Rebase(b.lo.y, kv, m.v, m.v0);
}

// ---------------------------------------------------------------------------
// tileUV(uvSet, width, height): uv units read as metres; 0 leaves an axis.

struct TileArgs final : OpArgs {
    Length width, height;
};

std::shared_ptr<const OpArgs> CompileTileUV(const OpCall &call, OpCompiler &c, CItem &out) {
    auto args = std::make_shared<TileArgs>();
    args->width = CompileLength(*call.params[1].expr, c, out);
    args->height = CompileLength(*call.params[2].expr, c, out);
    return args;
}

void RunTileUV(const CItem &item, Shape &cur, OpEnv &env) {
    const TileArgs &args = ArgsOf<TileArgs>(item);
    const int set = UVSet(item, cur, env);
    double w = env.Num(item.args[args.width.arg], cur, "tileUV width");
    double h = env.Num(item.args[args.height.arg], cur, "tileUV height");
    if (!std::isfinite(w) || !std::isfinite(h)) Fail(item.loc, "tileUV(): sizes must be finite");
    if (!cur.uv || !cur.uv->baked[set]) return;
    UVAffine &m = *Writable(cur).baked[set];
    UVBounds b = BoundsOf(cur, m);
    if (b.Empty()) return;
    w = ResolveLength(args.width, w, b.hi.x - b.lo.x);
    h = ResolveLength(args.height, h, b.hi.y - b.lo.y);
    if (w != 0) m.u /= w, m.u0 /= w;
    if (h != 0) m.v /= h, m.v0 /= h;
}

constexpr ParamSpec kProjectionParams[] = {
    {ParamKind::Expr},       {ParamKind::Keyword, false, "projection axes", kProjectionAxes},
    {ParamKind::Raw},        {ParamKind::Raw},
    {ParamKind::Expr, true}, {ParamKind::Expr, true},
    {ParamKind::Expr, true},
};
constexpr ParamSpec kOneParam[] = {{ParamKind::Expr}};
constexpr ParamSpec kTwoParams[] = {{ParamKind::Expr}, {ParamKind::Expr}};
constexpr ParamSpec kThreeParams[] = {{ParamKind::Expr}, {ParamKind::Expr}, {ParamKind::Expr}};
constexpr std::string_view kNormalizeModes[] = {"uv", "uvUniform", "u", "v"};
constexpr std::string_view kNormalizeTypes[] = {"separatePerFace", "collectiveAllFaces"};
constexpr ParamSpec kNormalizeParams[] = {
    {ParamKind::Expr},
    {ParamKind::Keyword, false, "a normalize mode", kNormalizeModes},
    {ParamKind::Keyword, false, "a normalize type", kNormalizeTypes},
};
constexpr ParamSpec kTileParams[] = {{ParamKind::Expr}, {ParamKind::Raw}, {ParamKind::Raw}};

}  // namespace

}  // namespace coniectura::eval::detail

namespace coniectura::eval {

using namespace detail;  // the steps above

extern const OpSignature kSetupProjectionOp{
    "setupProjection",
    4,
    7,
    BlockKind::None,
    kProjectionParams,
    "setupProjection(uvSet, axes, width, height [, uOffset, vOffset [, uwFactor]])",
    MeasureRole::Replay,
    CompileSetupProjection,
    RunSetupProjection};
extern const OpSignature kProjectUVOp{"projectUV",         1,         1,
                                      BlockKind::None,     kOneParam, "projectUV(uvSet)",
                                      MeasureRole::Replay, nullptr,   RunProjectUV};
extern const OpSignature kDeleteUVOp{"deleteUV",          1,         1,
                                     BlockKind::None,     kOneParam, "deleteUV(uvSet)",
                                     MeasureRole::Replay, nullptr,   RunDeleteUV};
extern const OpSignature kScaleUVOp{"scaleUV",
                                    3,
                                    3,
                                    BlockKind::None,
                                    kThreeParams,
                                    "scaleUV(uvSet, uFactor, vFactor)",
                                    MeasureRole::Replay,
                                    nullptr,
                                    RunScaleUV};
extern const OpSignature kTranslateUVOp{"translateUV",
                                        3,
                                        3,
                                        BlockKind::None,
                                        kThreeParams,
                                        "translateUV(uvSet, uOffset, vOffset)",
                                        MeasureRole::Replay,
                                        nullptr,
                                        RunTranslateUV};
extern const OpSignature kRotateUVOp{"rotateUV",          2,          2,
                                     BlockKind::None,     kTwoParams, "rotateUV(uvSet, degrees)",
                                     MeasureRole::Replay, nullptr,    RunRotateUV};
extern const OpSignature kNormalizeUVOp{
    "normalizeUV",
    3,
    3,
    BlockKind::None,
    kNormalizeParams,
    "normalizeUV(uvSet, uv|uvUniform|u|v, separatePerFace|collectiveAllFaces)",
    MeasureRole::Replay,
    CompileNormalizeUV,
    RunNormalizeUV};
extern const OpSignature kTileUVOp{"tileUV",
                                   3,
                                   3,
                                   BlockKind::None,
                                   kTileParams,
                                   "tileUV(uvSet, width, height)",
                                   MeasureRole::Replay,
                                   CompileTileUV,
                                   RunTileUV};

}  // namespace coniectura::eval
