// Scope transforms and extrusion: t, s, r, center, alignScopeToAxes, extrude.
#include <algorithm>
#include <cmath>

#include "core/eval/run.h"
#include "core/geom/polygon.h"

namespace coniectura::eval::detail {

void Reframe(Shape &s, const glm::dmat3 &axes) {
    Geometry g = geom::FacesInFrame(axes, geom::WorldFaces(s.scope, s.geometry), s.scope);
    if (g.kind != Geometry::Kind::Empty) s.geometry = std::move(g);
}

namespace {

glm::dmat3 RotationXYZ(double ax, double ay, double az) {
    auto rot = [](int axis, double deg) {
        double c = std::cos(deg * kDegrees), s = std::sin(deg * kDegrees);
        glm::dmat3 m(1.0);
        int i = (axis + 1) % 3, j = (axis + 2) % 3;
        m[i][i] = c;
        m[i][j] = s;
        m[j][i] = -s;
        m[j][j] = c;
        return m;
    };
    return rot(0, ax) * rot(1, ay) * rot(2, az);
}

// ---------------------------------------------------------------------------
// extrude([face.normal|world.up,] d)

struct ExtrudeArgs final : OpArgs {
    bool worldUp = false;
};

std::shared_ptr<const OpArgs> CompileExtrude(const OpCall &call, OpCompiler &, CItem &) {
    auto args = std::make_shared<ExtrudeArgs>();
    args->worldUp = call.params[0].keyword == 1;
    return args;
}

void RunExtrude(const CItem &item, Shape &cur, OpEnv &env) {
    double d = env.Num(item.args[0], cur, "extrude distance");
    if (ArgsOf<ExtrudeArgs>(item).worldUp && cur.geometry.kind != Geometry::Kind::Empty) {
        // world.up: only where the face already points up (a lot).
        auto faces = geom::WorldFaces(cur.scope, cur.geometry);
        glm::dvec3 n = faces.empty() ? glm::dvec3(0) : geom::UnitNormal(faces[0]);
        if (faces.size() != 1 || n.y < 1 - 1e-9) {
            Fail(item.loc, "extrude(world.up, d) is evaluated only for horizontal faces");
        }
    }
    Scope s;
    Geometry g;
    if (!geom::Extrude(cur.scope, cur.geometry, d, s, g)) {
        Fail(item.loc, "extrude() needs a planar face (a lot, a footprint or a comp face)");
    }
    cur.scope = s;
    cur.geometry = std::move(g);
}

// ---------------------------------------------------------------------------
// t(x, y, z), s(x, y, z)

void RunT(const CItem &item, Shape &cur, OpEnv &env) {
    glm::dvec3 t(env.Num(item.args[0], cur, "t()"), env.Num(item.args[1], cur, "t()"),
                 env.Num(item.args[2], cur, "t()"));
    const Scope before = cur.scope;
    cur.scope.origin += cur.scope.axes * t;
    FollowScope(cur, before);
}

void RunS(const CItem &item, Shape &cur, OpEnv &env) {
    glm::dvec3 s(env.Num(item.args[0], cur, "s()"), env.Num(item.args[1], cur, "s()"),
                 env.Num(item.args[2], cur, "s()"));
    for (int a = 0; a < 3; ++a) {
        if (!std::isfinite(s[a])) Fail(item.loc, "s(): size is not a finite number");
    }
    const Scope before = cur.scope;
    cur.scope.size = s;
    FollowScope(cur, before);
}

// ---------------------------------------------------------------------------
// r([scopeOrigin|scopeCenter,] x, y, z)

struct RArgs final : OpArgs {
    bool aboutCenter = false;
};

std::shared_ptr<const OpArgs> CompileR(const OpCall &call, OpCompiler &, CItem &) {
    auto args = std::make_shared<RArgs>();
    args->aboutCenter = call.params[0].keyword == 1;
    return args;
}

void RunR(const CItem &item, Shape &cur, OpEnv &env) {
    glm::dmat3 rot =
        RotationXYZ(env.Num(item.args[0], cur, "r()"), env.Num(item.args[1], cur, "r()"),
                    env.Num(item.args[2], cur, "r()"));
    glm::dvec3 center = cur.scope.WorldFromScope(cur.scope.size * 0.5);
    const Scope before = cur.scope;
    cur.scope.axes = cur.scope.axes * rot;
    if (ArgsOf<RArgs>(item).aboutCenter) {
        cur.scope.origin = center - cur.scope.axes * (cur.scope.size * 0.5);
    }
    FollowScope(cur, before);
}

// ---------------------------------------------------------------------------
// center(x|y|z|xy|xz|yz|xyz)

struct CenterArgs final : OpArgs {
    int axes = 0;  // bit a: centre along scope axis a
};

std::shared_ptr<const OpArgs> CompileCenter(const OpCall &call, OpCompiler &, CItem &) {
    static constexpr int kMasks[] = {1, 2, 4, 3, 5, 6, 7};
    auto args = std::make_shared<CenterArgs>();
    args->axes = kMasks[call.params[0].keyword];
    return args;
}

void RunCenter(const CItem &item, Shape &cur, OpEnv &) {
    const int axes = ArgsOf<CenterArgs>(item).axes;
    glm::dvec3 mine = cur.scope.WorldFromScope(cur.scope.size * 0.5);
    const Scope &p = cur.parentScope;
    glm::dvec3 theirs = p.WorldFromScope(p.size * 0.5);
    glm::dvec3 delta = glm::transpose(cur.scope.axes) * (theirs - mine);
    const Scope before = cur.scope;
    for (int a = 0; a < 3; ++a) {
        if (axes & (1 << a)) cur.scope.origin += cur.scope.axes[a] * delta[a];
    }
    FollowScope(cur, before);
}

// ---------------------------------------------------------------------------
// alignScopeToAxes([x|y|z])

struct AlignScopeToAxesArgs final : OpArgs {
    int axis = -1;  // -1: all axes
};

std::shared_ptr<const OpArgs> CompileAlignScopeToAxes(const OpCall &call, OpCompiler &, CItem &) {
    auto args = std::make_shared<AlignScopeToAxesArgs>();
    args->axis = call.params[0].keyword;
    return args;
}

void RunAlignScopeToAxes(const CItem &item, Shape &cur, OpEnv &) {
    const int axis = ArgsOf<AlignScopeToAxesArgs>(item).axis;
    glm::dmat3 axes(1.0);
    if (axis == 1) {
        // Only y to world up; x keeps its horizontal direction.
        glm::dvec3 x = cur.scope.axes[0];
        x.y = 0;
        if (glm::length(x) < 1e-9) x = glm::dvec3(cur.scope.axes[2].x, 0, cur.scope.axes[2].z);
        x = glm::length(x) < 1e-9 ? glm::dvec3(1, 0, 0) : glm::normalize(x);
        glm::dvec3 y(0, 1, 0);
        axes = glm::dmat3(x, y, glm::cross(x, y));
    } else if (axis == 0 || axis == 2) {
        Fail(item.loc,
             "alignScopeToAxes(x|z) is not evaluated yet; use alignScopeToAxes() "
             "or alignScopeToAxes(y)");
    }
    Reframe(cur, axes);
}

// ---------------------------------------------------------------------------
// rotateScope(xAngle, yAngle, zAngle)

// As CityEngine's CGA reference defines it: the scope's axes turn about
// themselves in x, y, z order, as r() turns them; the geometry is not
// rotated — it stays where it is in the world — and the scope's origin and
// size become the geometry's bounding box in the turned axes.
void RunRotateScope(const CItem &item, Shape &cur, OpEnv &env) {
    glm::dmat3 rot = RotationXYZ(env.Num(item.args[0], cur, "rotateScope()"),
                                 env.Num(item.args[1], cur, "rotateScope()"),
                                 env.Num(item.args[2], cur, "rotateScope()"));
    Reframe(cur, cur.scope.axes * rot);
}

constexpr std::string_view kDirections[] = {"face.normal", "world.up"};
constexpr ParamSpec kExtrudeParams[] = {
    {ParamKind::Keyword, true, "an extrusion direction", kDirections},
    {ParamKind::Expr},
};
constexpr ParamSpec kSizeParams[] = {{ParamKind::Size}, {ParamKind::Size}, {ParamKind::Size}};
constexpr std::string_view kPivots[] = {"scopeOrigin", "scopeCenter"};
constexpr ParamSpec kRParams[] = {
    {ParamKind::Keyword, true, "a rotation pivot", kPivots},
    {ParamKind::Expr},
    {ParamKind::Expr},
    {ParamKind::Expr},
};
constexpr std::string_view kAxisSets[] = {"x", "y", "z", "xy", "xz", "yz", "xyz"};
constexpr ParamSpec kCenterParams[] = {{ParamKind::Keyword, false, "axes", kAxisSets}};
constexpr std::string_view kAxes[] = {"x", "y", "z"};
constexpr ParamSpec kAlignParams[] = {{ParamKind::Keyword, true, "an axis", kAxes}};
constexpr ParamSpec kAngleParams[] = {{ParamKind::Expr}, {ParamKind::Expr}, {ParamKind::Expr}};

}  // namespace

}  // namespace coniectura::eval::detail

namespace coniectura::eval {

using namespace detail;  // the steps above

extern const OpSignature kExtrudeOp{"extrude",
                                    1,
                                    2,
                                    BlockKind::None,
                                    kExtrudeParams,
                                    "extrude([world.up|face.normal,] d)",
                                    MeasureRole::Ends,
                                    CompileExtrude,
                                    RunExtrude};
extern const OpSignature kTOp{
    "t", 3, 3, BlockKind::None, kSizeParams, "t(x, y, z)", MeasureRole::Replay, nullptr, RunT};
extern const OpSignature kSOp{
    "s", 3, 3, BlockKind::None, kSizeParams, "s(x, y, z)", MeasureRole::Replay, nullptr, RunS};
extern const OpSignature kROp{"r",
                              3,
                              4,
                              BlockKind::None,
                              kRParams,
                              "r([scopeOrigin|scopeCenter,] x, y, z)",
                              MeasureRole::Replay,
                              CompileR,
                              RunR};
extern const OpSignature kCenterOp{"center",
                                   1,
                                   1,
                                   BlockKind::None,
                                   kCenterParams,
                                   "center(x|y|z|xy|xz|yz|xyz)",
                                   MeasureRole::Replay,
                                   CompileCenter,
                                   RunCenter};
extern const OpSignature kAlignScopeToAxesOp{"alignScopeToAxes",
                                             0,
                                             1,
                                             BlockKind::None,
                                             kAlignParams,
                                             "alignScopeToAxes([x|y|z])",
                                             MeasureRole::Replay,
                                             CompileAlignScopeToAxes,
                                             RunAlignScopeToAxes};

extern const OpSignature kRotateScopeOp{"rotateScope",
                                        3,
                                        3,
                                        BlockKind::None,
                                        kAngleParams,
                                        "rotateScope(xAngle, yAngle, zAngle)",
                                        MeasureRole::Replay,
                                        nullptr,
                                        RunRotateScope};

}  // namespace coniectura::eval
