// The house layout of paper 000 inside the rule language, besides pack
// (ops_pack.cpp): size and room (what a part asks of its container), connect,
// window, and alongEdges (copies along a shape's edges: columns).
#include <algorithm>
#include <cmath>

#include "core/eval/house.h"
#include "core/eval/run.h"

namespace coniectura::eval::detail {

namespace {

constexpr double kEps = 1e-9;

// A size a part asks for, in the measure pass.
double AskedSize(const CItem &item, size_t i, Shape &cur, MeasureEnv &env, const char *what) {
    double v = env.pass.eval().Num(item.args[i], cur, env.frame, what);
    if (!(v >= 0) || !std::isfinite(v)) {
        Fail(item.args[i].loc, std::string(what) + ": a size is a finite number >= 0");
    }
    return v;
}

// ---------------------------------------------------------------------------
// size(sx, sy, sz): a request to the enclosing pack, read by its measure pass

void RunSize(const CItem &item, Shape &cur, OpEnv &env) {
    for (const CExpr &a : item.args) env.Num(a, cur, "size()");
}

Measured MeasureSize(const CItem &item, Shape &cur, MeasureEnv &env) {
    Measured out;
    out.size =
        glm::dvec3(AskedSize(item, 0, cur, env, "size()"), AskedSize(item, 1, cur, env, "size()"),
                   AskedSize(item, 2, cur, env, "size()"));
    out.elastic = glm::equal(out.size, glm::dvec3(0.0));
    return out;
}

// ---------------------------------------------------------------------------
// room(sx, sz, height [, kind [, minClear]])

struct RoomArgs final : OpArgs {
    geom::RoomKind kind = geom::RoomKind::Any;
};

std::shared_ptr<const OpArgs> CompileRoom(const OpCall &call, OpCompiler &, CItem &) {
    auto args = std::make_shared<RoomArgs>();
    if (call.params[3].keyword >= 0)
        args->kind = static_cast<geom::RoomKind>(call.params[3].keyword);
    return args;
}

void RunRoom(const CItem &item, Shape &cur, OpEnv &env) {
    double h = env.Num(item.args[2], cur, "room() height");
    double minClear = -1;
    if (item.args.size() > 3) {
        minClear = env.Num(item.args[3], cur, "room() minimum clear size");
        if (!(minClear >= 0) || !std::isfinite(minClear)) {
            Fail(item.args[3].loc, "room(): the minimum clear size is a finite number >= 0");
        }
    }
    for (int i = 0; i < 2; ++i) {
        double v = env.Num(item.args[i], cur, "room() size");
        if (!(v >= 0) || !std::isfinite(v)) {
            Fail(item.args[i].loc, "room(): a size is a finite number >= 0");
        }
    }
    if (!(h > 0) || !std::isfinite(h)) Fail(item.args[2].loc, "room(): the height must be > 0");
    Derivation &tree = env.tree;
    if (!tree.house) {
        Fail(item.loc,
             "room(): not inside a house; rooms are laid out by pack(…) on a "
             "horizontal shape (a lot or a footprint)");
    }
    House &house = *tree.house;
    const geom::PlanFrame &frame = house.plan.frame;
    if (glm::dot(cur.scope.axes[0], frame.axes[0]) < 1 - 1e-9 ||
        glm::dot(cur.scope.axes[2], frame.axes[2]) < 1 - 1e-9) {
        Fail(item.loc, "room(): the shape is turned against the house; rooms keep its axes");
    }
    glm::dvec3 d = cur.scope.origin - frame.origin;
    geom::PlanRoom room;
    room.key = ElementKey(tree.prog, tree.nodes, env.ctx.node);
    room.label = tree.prog.symbols[tree.nodes[env.ctx.node].symbol].name;
    room.min = glm::dvec2(glm::dot(d, frame.axes[0]), glm::dot(d, frame.axes[2]));
    room.max = room.min + glm::dvec2(cur.scope.size.x, cur.scope.size.z);
    room.height = h;
    room.kind = ArgsOf<RoomArgs>(item).kind;
    room.minClear = minClear;
    cur.room = static_cast<int32_t>(house.plan.rooms.size());
    house.plan.rooms.push_back(std::move(room));
    house.roomNodes.push_back(env.ctx.node);
    house.roomColors.push_back(cur.color);
}

Measured MeasureRoom(const CItem &item, Shape &cur, MeasureEnv &env) {
    Measured out;
    out.size = glm::dvec3(AskedSize(item, 0, cur, env, "room()"), 0,
                          AskedSize(item, 1, cur, env, "room()"));
    out.elastic = glm::equal(out.size, glm::dvec3(0.0));
    out.rooms = true;
    return out;
}

// ---------------------------------------------------------------------------
// connect(A, B|street [, door|passage|curtain|wide] [, width, height])

struct ConnectArgs final : OpArgs {
    int32_t a = -1, b = -1;  // shape symbols; b = -1: the street
    geom::OpeningKind kind = geom::OpeningKind::Door;
};

std::shared_ptr<const OpArgs> CompileConnect(const OpCall &call, OpCompiler &c, CItem &) {
    auto args = std::make_shared<ConnectArgs>();
    for (int i = 0; i < 2; ++i) {
        if (!call.params[i].expr) return args;  // not a name: reported
        const lang::Expr &e = *call.params[i].expr;
        int32_t sym = e.text == "street" && i == 1 ? -1 : c.Symbol(e.text);
        (i == 0 ? args->a : args->b) = sym;
        if (sym >= 0 && !c.HasRule(e.text)) {
            c.Warning(e.loc, "connect(): no rule '" + e.text +
                                 "' in this file: a connection names rooms "
                                 "or containers by their rules");
        }
    }
    if (call.item.args.size() == 4) {
        c.Error(call.item.loc, "connect(): give both the opening's width and height");
        return args;
    }
    if (call.params[2].keyword >= 0) {
        args->kind = static_cast<geom::OpeningKind>(call.params[2].keyword);
    }
    if (args->kind == geom::OpeningKind::Wide && call.item.args.size() > 3) {
        c.Error(call.item.args[3]->loc,
                "connect(): a wide opening spans the shared wall; only door, passage and "
                "curtain take a width and height");
    }
    return args;
}

void RunConnect(const CItem &item, Shape &cur, OpEnv &env) {
    const ConnectArgs &args = ArgsOf<ConnectArgs>(item);
    Connection k;
    k.a = args.a;
    k.b = args.b;
    k.kind = args.kind;
    // A wide opening that finds its wall taken falls back to a passage's size.
    if (k.kind == geom::OpeningKind::Passage || k.kind == geom::OpeningKind::Wide) {
        k.width = 1.2, k.height = 2.4;
    }
    if (item.args.size() == 2) {
        k.width = env.Num(item.args[0], cur, "connect() width");
        k.height = env.Num(item.args[1], cur, "connect() height");
        if (!(k.width > 0) || !(k.height > 0) || !std::isfinite(k.width) ||
            !std::isfinite(k.height)) {
            Fail(item.loc, "connect(): the opening's width and height must be > 0");
        }
    }
    k.loc = item.loc;
    k.node = env.ctx.node;
    auto list = std::make_shared<Connections>();
    if (cur.connects) *list = *cur.connects;
    list->push_back(k);
    cur.connects = std::move(list);
    if (env.tree.house) env.tree.house->connections.push_back(k);
}

// ---------------------------------------------------------------------------
// window(front|right|back|left, width, height, sill [, "asset.obj"])

struct WindowArgs final : OpArgs {
    int side = 0;        // front, right, back, left
    int32_t asset = -1;  // index into Program::assets, or a pane
};

std::shared_ptr<const OpArgs> CompileWindow(const OpCall &call, OpCompiler &, CItem &) {
    auto args = std::make_shared<WindowArgs>();
    args->side = call.params[0].keyword;
    args->asset = call.params[4].asset;
    return args;
}

void RunWindow(const CItem &item, Shape &cur, OpEnv &env) {
    const WindowArgs &args = ArgsOf<WindowArgs>(item);
    geom::PlanWindow w;
    w.side = args.side;
    w.width = env.Num(item.args[0], cur, "window() width");
    w.height = env.Num(item.args[1], cur, "window() height");
    w.sill = env.Num(item.args[2], cur, "window() sill");
    if (!(w.width > 0) || !(w.height > 0) || !(w.sill >= 0) || !std::isfinite(w.width) ||
        !std::isfinite(w.height) || !std::isfinite(w.sill)) {
        Fail(item.loc, "window(): width and height must be > 0, the sill >= 0");
    }
    House *house = env.tree.house.get();
    if (!house || cur.room < 0) Fail(item.loc, "window(): only in a room (after room())");
    w.room = cur.room;
    house->plan.windows.push_back(w);
    house->windowAssets.push_back(args.asset);
    house->windowLocs.push_back(item.loc);
}

// ---------------------------------------------------------------------------
// alongEdges(spacing, inset, diameter){ A }

struct AlongEdgesArgs final : OpArgs {
    int32_t body = -1;  // the part: one shape in bodies[body]
};

std::shared_ptr<const OpArgs> CompileAlongEdges(const OpCall &call, OpCompiler &c, CItem &item) {
    auto args = std::make_shared<AlongEdgesArgs>();
    const lang::PartGroup &g = *call.item.block;
    if (g.repeat) c.Error(g.loc, "pack parts cannot repeat ('*'): write a filler, ~Name");
    if (g.parts.size() != 1) c.Error(g.loc, "alongEdges(){ … } takes exactly one part");
    for (const lang::Part &p : g.parts) {
        CSuccessor body;
        if (!CompileOneShape(p, c, "alongEdges", body)) continue;
        if (p.prefix != lang::SizePrefix::Absolute) {
            c.Error(p.loc, "alongEdges(){ } parts cannot be fillers");
        }
        if (args->body < 0) args->body = static_cast<int32_t>(item.bodies.size());
        item.bodies.push_back(std::move(body));
    }
    return args;
}

// The copies' centres, from the scope's origin along x, then along z, back
// along x and z: clockwise seen from above (y up); corners once. An inset
// that leaves a line walks it once (from the origin), a point is one copy.
std::vector<glm::dvec2> EdgePoints(const CItem &item, double w, double h, double spacing) {
    const glm::dvec2 corners[4] = {{0, 0}, {w, 0}, {w, h}, {0, h}};
    const int edges = w <= kEps && h <= kEps ? 0 : w <= kEps || h <= kEps ? 1 : 4;
    std::vector<glm::dvec2> points;
    if (edges == 0) points.push_back({0, 0});
    for (int e = 0; e < edges; ++e) {
        glm::dvec2 from = corners[e], to = edges == 1 ? glm::dvec2(w, h) : corners[(e + 1) % 4];
        double len = glm::length(to - from);
        if (len / spacing > 1e6) Fail(item.loc, "alongEdges(): more than a million copies an edge");
        int n = std::max(1, static_cast<int>(std::lround(len / spacing)));
        for (int k = 0; k < n; ++k) {
            glm::dvec2 p = from + (to - from) * (static_cast<double>(k) / n);
            if (points.empty() || glm::length(p - points.back()) > kEps) points.push_back(p);
        }
        if (edges == 1) points.push_back(to);
    }
    while (points.size() > 1 && glm::length(points.back() - points.front()) <= kEps) {
        points.pop_back();
    }
    return points;
}

void RunAlongEdges(const CItem &item, Shape &cur, OpEnv &env) {
    double spacing = env.Num(item.args[0], cur, "alongEdges() spacing");
    double inset = env.Num(item.args[1], cur, "alongEdges() inset");
    double d = env.Num(item.args[2], cur, "alongEdges() diameter");
    if (!(spacing > 0) || !(inset >= 0) || !(d > 0) || !std::isfinite(spacing + inset + d)) {
        Fail(item.loc, "alongEdges(): spacing and diameter must be > 0, the inset >= 0");
    }
    const int flat = FlatAxis(cur);
    const int p0 = flat == 0 ? 1 : 0, p1 = flat == 2 ? 1 : 2;
    const double w = cur.scope.size[p0] - 2 * inset, h = cur.scope.size[p1] - 2 * inset;
    if (w < -kEps || h < -kEps) return;  // the inset leaves no edge
    std::vector<glm::dvec2> points = EdgePoints(item, w, h, spacing);

    Derivation &tree = env.tree;
    const CItem &shape = item.bodies[ArgsOf<AlongEdgesArgs>(item).body].items[0];
    std::vector<Value> args;
    for (const CExpr &e : shape.args) args.push_back(env.Eval(e, cur));
    const int32_t total = static_cast<int32_t>(points.size());
    for (int32_t k = 0; k < total; ++k) {
        tree.CountShape(shape.loc);
        int32_t node = tree.NewNode(env.ctx.node, shape.name, env.ctx.NextOrdinal(shape.name));
        Shape copy = cur;
        copy.parentScope = cur.scope;
        copy.scope.origin += cur.scope.axes[p0] * (inset + points[k].x - d / 2) +
                             cur.scope.axes[p1] * (inset + points[k].y - d / 2);
        copy.scope.size[p0] = d;
        copy.scope.size[p1] = d;
        copy.geometry = Geometry::MakeRect(flat);
        copy.splitIndex = k;
        copy.splitTotal = total;
        copy.rng = ShapeStream(tree.eval.shapeSeed(), tree.nodes[node].hash);
        if (shape.kind == CItem::Kind::Leaf) {
            tree.EmitLeaf(copy, node, shape.loc);
        } else {
            tree.ApplyRule(tree.prog.rules[shape.rule], copy, node, args);
        }
    }
}

constexpr ParamSpec kThreeExprs[] = {{ParamKind::Expr}, {ParamKind::Expr}, {ParamKind::Expr}};
constexpr std::string_view kRoomKinds[] = {"room",        "reception", "private", "service",
                                           "circulation", "court",     "shop"};
constexpr ParamSpec kRoomParams[] = {
    {ParamKind::Expr},       {ParamKind::Expr},
    {ParamKind::Expr},       {ParamKind::Keyword, true, "a room kind", kRoomKinds},
    {ParamKind::Expr, true},
};
constexpr std::string_view kOpenings[] = {"door", "passage", "curtain", "wide"};
constexpr ParamSpec kConnectParams[] = {
    {ParamKind::Name, false, "a shape name or 'street'"},
    {ParamKind::Name, false, "a shape name or 'street'"},
    {ParamKind::Keyword, true, "an opening kind", kOpenings},
    {ParamKind::Expr, true},
    {ParamKind::Expr, true},
};
constexpr std::string_view kSides[] = {"front", "right", "back", "left"};
constexpr ParamSpec kWindowParams[] = {
    {ParamKind::Keyword, false, "a side of the room", kSides},
    {ParamKind::Expr},
    {ParamKind::Expr},
    {ParamKind::Expr},
    {ParamKind::Asset, true},
};

}  // namespace

}  // namespace coniectura::eval::detail

namespace coniectura::eval {

using namespace detail;  // the steps above

extern const OpSignature kSizeOp{"size",
                                 3,
                                 3,
                                 BlockKind::None,
                                 kThreeExprs,
                                 "size(sx, sy, sz)",
                                 MeasureRole::States,
                                 nullptr,
                                 RunSize,
                                 MeasureSize};
extern const OpSignature kRoomOp{"room",
                                 3,
                                 5,
                                 BlockKind::None,
                                 kRoomParams,
                                 "room(sx, sz, height [, kind [, minClear]])",
                                 MeasureRole::States,
                                 CompileRoom,
                                 RunRoom,
                                 MeasureRoom};
extern const OpSignature kConnectOp{
    "connect",
    2,
    5,
    BlockKind::None,
    kConnectParams,
    "connect(A, B|street [, door|passage|curtain|wide] [, width, height])",
    MeasureRole::Draws,
    CompileConnect,
    RunConnect};
extern const OpSignature kWindowOp{
    "window",
    4,
    5,
    BlockKind::None,
    kWindowParams,
    "window(front|right|back|left, width, height, sill [, \"asset.obj\"])",
    MeasureRole::Draws,
    CompileWindow,
    RunWindow};
extern const OpSignature kAlongEdgesOp{"alongEdges",
                                       3,
                                       3,
                                       BlockKind::Pack,
                                       kThreeExprs,
                                       "alongEdges(spacing, inset, diameter){ Part }",
                                       MeasureRole::Ends,
                                       CompileAlongEdges,
                                       RunAlongEdges};

}  // namespace coniectura::eval
