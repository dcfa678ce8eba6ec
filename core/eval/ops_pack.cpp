// pack(x|y|z [, align] [, order]){ A | B(…) | ~F }: a container sized by its
// parts (paper 000). It runs in two passes: the measure pass (ops_measure.cpp)
// finds the size each part asks for; then geom::LayoutPack sizes the parts,
// the order is drawn (pack_order.h) and the parts are placed top-down and
// derived. The outermost pack on a horizontal shape opens a house (house.h).
#include <algorithm>
#include <cmath>

#include "core/eval/house.h"
#include "core/eval/pack_order.h"
#include "core/eval/run.h"
#include "core/geom/pack_layout.h"

namespace coniectura::eval::detail {

namespace {

constexpr const char *kAxisNames[] = {"x", "y", "z"};

std::string Metres(double v) {
    char buf[32];
    std::snprintf(buf, sizeof buf, "%.2f m", v);
    return buf;
}

// A part of a pack: one shape (a rule call or a leaf) in bodies[body].
struct PackPartDecl {
    int32_t body = -1;
    bool filler = false;  // `~Name`: repeated to fill the space left
};

struct PackArgs final : OpArgs {
    int axis = 0;
    geom::PackAlign align = geom::PackAlign::Stretch;
    bool ordered = false;  // else shuffle
    std::vector<PackPartDecl> parts;
};

}  // namespace

bool CompileOneShape(const lang::Part &p, OpCompiler &c, const char *op, CSuccessor &body) {
    if (p.body) c.Successor(*p.body, body);
    bool one = body.items.size() == 1 &&
               (body.items[0].kind == CItem::Kind::Rule || body.items[0].kind == CItem::Kind::Leaf);
    if (!one) {
        c.Error(p.loc,
                "a part of " + std::string(op) + "(){ } is one shape name (with its arguments)");
    }
    return one;
}

namespace {

std::shared_ptr<const OpArgs> CompilePack(const OpCall &call, OpCompiler &c, CItem &item) {
    auto args = std::make_shared<PackArgs>();
    args->axis = call.params[0].keyword;
    if (call.params[1].keyword >= 0)
        args->align = static_cast<geom::PackAlign>(call.params[1].keyword);
    args->ordered = call.params[2].keyword == 1;
    const lang::PartGroup &g = *call.item.block;
    // Each part is exactly one shape, so its size can be measured before it is placed.
    if (g.repeat) c.Error(g.loc, "pack parts cannot repeat ('*'): write a filler, ~Name");
    for (const lang::Part &p : g.parts) {
        CSuccessor body;
        if (!CompileOneShape(p, c, "pack", body)) continue;
        args->parts.push_back(
            {static_cast<int32_t>(item.bodies.size()), p.prefix == lang::SizePrefix::Floating});
        item.bodies.push_back(std::move(body));
    }
    for (const char *key :
         {"house.rooms", "house.unmetConnections", "house.unreachableRooms",
          "house.undersizedRooms", "house.elongatedRooms", "house.receptionThroughService",
          "house.overLot", "house.implausible"}) {
        c.ReportKey(key);
    }
    return args;
}

// A declared part, measured.
struct PackPart {
    const CItem *shape = nullptr;  // the part's rule call or leaf
    int32_t node = -1;
    std::vector<Value> args;
    Measured measured;
};

// A placed part: a declared part or a filler's copy, with its slot.
struct PlacedPart {
    const PackPart *part = nullptr;
    int32_t node = -1;
    double length = 0, cross = 0, offset = 0;  // along, across, offset across
};

// One pack being laid out: its axes, its size, its parts.
struct PackRun {
    int a = 0, c = 2, flat = 1;  // along, across, and the axis its shape is flat on
    double start = 0;            // where the first part starts along the axis
    std::vector<PackPart> declared;
    std::vector<PlacedPart> parts;          // in placement order before ordering
    EndDemands demands;                     // ends the parts holding these symbols must take
    std::vector<const Connection *> pairs;  // connections between two of the parts
};

bool Holds(const PlacedPart &p, int32_t symbol) {
    const Measured &m = p.part->measured;
    return p.part->shape->name == symbol ||
           std::find(m.symbols.begin(), m.symbols.end(), symbol) != m.symbols.end();
}

int PartHolding(const std::vector<PlacedPart> &parts, int32_t symbol) {
    for (size_t i = 0; i < parts.size(); ++i) {
        if (Holds(parts[i], symbol)) return static_cast<int>(i);
    }
    return -1;
}

void OpenHouse(const CItem &item, Shape &cur, OpEnv &env) {
    Derivation &tree = env.tree;
    tree.house = std::make_unique<House>();
    tree.house->node = env.ctx.node;
    tree.house->plan.frame.origin = cur.scope.origin;
    tree.house->plan.frame.axes = cur.scope.axes;
    auto t = tree.prog.attrByName.find("wallThickness");
    if (t != tree.prog.attrByName.end()) {
        double v = AsNumber(env.eval.AttrValue(t->second, cur), item.loc, "attr wallThickness");
        if (!(v >= 0 && v <= 5)) {
            Fail(tree.prog.attrs[t->second].loc,
                 "wallThickness: walls are 0 to 5 m thick, found " + ToString(Value(v)));
        }
        tree.house->plan.wallThickness = v;
    }
}

// Every part measured, in declaration order (which also fixes their keys).
void MeasureParts(const CItem &item, const PackArgs &args, Shape &cur, OpEnv &env, PackRun &run) {
    MeasurePass pass(env.tree);
    for (const PackPartDecl &p : args.parts) {
        PackPart part;
        part.shape = &item.bodies[p.body].items[0];
        part.node =
            env.tree.NewNode(env.ctx.node, part.shape->name, env.ctx.NextOrdinal(part.shape->name));
        for (const CExpr &e : part.shape->args) part.args.push_back(env.Eval(e, cur));
        part.measured = pass.Part(*part.shape, cur, env.tree.nodes[part.node].hash, part.args);
        run.declared.push_back(std::move(part));
    }
}

// The parts' lengths and widths (geom::LayoutPack); the container takes its
// size; filler copies get their nodes, keyed after every declared part.
void LayOut(const CItem &item, const PackArgs &args, Shape &cur, OpEnv &env, PackRun &run,
            const FileLoc &loc, bool opensHouse) {
    std::vector<geom::PackRequest> requests;
    for (size_t i = 0; i < run.declared.size(); ++i) {
        const Measured &m = run.declared[i].measured;
        requests.push_back({m.size[run.a], m.size[run.c], m.elastic[run.a], m.elastic[run.c],
                            args.parts[i].filler});
    }
    geom::PackLayout lay = geom::LayoutPack(requests, cur.scope.size[run.a], cur.scope.size[run.c],
                                            cur.packed, args.align);
    const glm::dvec3 given = cur.scope.size;
    if (!cur.packed) {
        cur.scope.size[run.a] = lay.length;
        cur.scope.size[run.c] = lay.cross;
    }
    Derivation &tree = env.tree;
    bool rooms = std::any_of(run.declared.begin(), run.declared.end(),
                             [](const PackPart &p) { return p.measured.rooms; });
    if (opensHouse && rooms) {
        // A house smaller than its lot stands at the lot's front (the street),
        // centred across it.
        glm::dvec3 spare = glm::max(given - cur.scope.size, glm::dvec3(0.0));
        // The lot is the initial shape, whatever a rule did to the scope before
        // (`s(24, 0, 39.4)` on a 15 × 20 lot still does not fit it).
        const Scope &lot = tree.initialScope;
        if (tree.house) {
            tree.house->lot = glm::dvec2(lot.size.x, lot.size.z);
            tree.house->size = glm::dvec2(cur.scope.size.x, cur.scope.size.z);
        }
        cur.scope.origin += cur.scope.axes[2] * spare.z + cur.scope.axes[0] * (spare.x / 2);
    }
    if (tree.house && run.flat == 1 && cur.room < 0) {  // a container of rooms, not in a room
        const geom::PlanFrame &frame = tree.house->plan.frame;
        glm::dvec3 d = cur.scope.origin - frame.origin;
        geom::PlanContainer box;
        box.key = ElementKey(tree.prog, tree.nodes, env.ctx.node);
        box.min = glm::dvec2(glm::dot(d, frame.axes[0]), glm::dot(d, frame.axes[2]));
        box.max = box.min + glm::dvec2(cur.scope.size.x, cur.scope.size.z);
        tree.house->plan.containers.push_back(std::move(box));
    }
    if (lay.shrunkAlong) {
        tree.Violation(loc, std::string("pack: the parts ask for ") + Metres(lay.asked) +
                                " along " + kAxisNames[run.a] + ", the container has " +
                                Metres(lay.length) + ": they are shrunk to fit");
    }
    if (!lay.Ok()) Fail(item.loc, "pack: more than 100,000 fillers needed");
    run.start = lay.start;
    for (const geom::PackSlot &slot : lay.slots) {
        const PackPart &p = run.declared[slot.part];
        PlacedPart placed{&p, p.node, slot.length, slot.cross, slot.crossOffset};
        if (slot.copy > 0) {
            placed.node =
                tree.NewNode(env.ctx.node, p.shape->name, env.ctx.NextOrdinal(p.shape->name));
        }
        run.parts.push_back(placed);
    }
    for (const geom::PackSlot &slot : lay.slots) {
        if (!slot.shrunkAcross) continue;
        tree.Violation(loc, "pack: a part asks for " + Metres(requests[slot.part].across) +
                                " across, the container has " + Metres(lay.cross) +
                                ": it is shrunk to fit");
    }
}

// The order: connections between parts make them neighbours; demands from
// above (and the street, for a house) put a part at one end.
std::vector<int> OrderPack(const CItem &item, const PackArgs &args, Shape &cur, OpEnv &env,
                           bool opensHouse, PackRun &run) {
    const Program &prog = env.tree.prog;
    if (cur.demands) run.demands = *cur.demands;
    if (opensHouse && cur.connects) {
        for (const Connection &k : *cur.connects) {
            if (k.b < 0) run.demands.push_back({k.a, 2, true});  // the street: in front, z = max
        }
    }
    PackOrderRequest req;
    req.parts = static_cast<int>(run.parts.size());
    req.shuffle = !args.ordered;
    if (cur.connects) {
        for (const Connection &k : *cur.connects) {
            if (k.b < 0) continue;
            int i = PartHolding(run.parts, k.a), j = PartHolding(run.parts, k.b);
            if (i < 0 || j < 0 || i == j) continue;
            req.adjacent.emplace_back(i, j);
            run.pairs.push_back(&k);
        }
    }
    for (const EndDemand &d : run.demands) {
        if (d.axis != run.a) continue;
        int i = PartHolding(run.parts, d.symbol);
        if (i < 0) continue;
        int &end = d.high ? req.last : req.first;
        if (end < 0) {
            end = i;
        } else if (end != i) {
            env.tree.Violation(item.loc, "pack: '" + prog.symbols[d.symbol].name +
                                             "' cannot be at the " + (d.high ? "end" : "start") +
                                             " too");
        }
    }
    PackOrder order = OrderParts(req, cur.rng);
    for (int k : order.droppedPairs) {
        const Connection &pc = *run.pairs[k];
        env.tree.Violation(pc.loc,
                           "connect(" + prog.symbols[pc.a].name + ", " + prog.symbols[pc.b].name +
                               "): no order of the parts of the pack at " + item.loc.ToString() +
                               " puts them side by side with its other connections");
    }
    if (order.firstDropped || order.lastDropped) {
        env.tree.Violation(item.loc,
                           "pack: a connection beyond the container cannot be met at its " +
                               std::string(order.firstDropped ? "start" : "end"));
    }
    return order.order;
}

// Each part gets its slot as its scope and what it must put at its ends —
// the demands from above it holds, its connections to the neighbours on
// either side — and is derived, in order.
void PlaceParts(const Shape &cur, const PackRun &run, const std::vector<int> &order, OpEnv &env) {
    Derivation &tree = env.tree;
    const int a = run.a;
    double pos = run.start;
    const int32_t total = static_cast<int32_t>(order.size());
    for (int32_t k = 0; k < total; ++k) {
        const PlacedPart &p = run.parts[order[k]];
        const CItem &shape = *p.part->shape;
        tree.CountShape(shape.loc);
        Shape part = cur;
        part.parentScope = cur.scope;
        part.packed = true;
        part.scope.origin =
            cur.scope.origin + cur.scope.axes[a] * pos + cur.scope.axes[run.c] * p.offset;
        part.scope.size[a] = p.length;
        part.scope.size[run.c] = p.cross;
        part.geometry = cur.geometry.kind == Geometry::Kind::Box ? Geometry::MakeBox()
                                                                 : Geometry::MakeRect(run.flat);
        part.splitIndex = k;
        part.splitTotal = total;
        part.rng = ShapeStream(tree.eval.shapeSeed(), tree.nodes[p.node].hash);
        auto demands = std::make_shared<EndDemands>();
        for (const EndDemand &d : run.demands) {
            if (Holds(p, d.symbol)) demands->push_back(d);
        }
        for (int side = 0; side < 2; ++side) {
            int32_t n = side == 0 ? k - 1 : k + 1;
            if (n < 0 || n >= total) continue;
            const PlacedPart &q = run.parts[order[n]];
            for (const Connection *pc : run.pairs) {
                if (Holds(p, pc->a) && Holds(q, pc->b)) demands->push_back({pc->a, a, side == 1});
                if (Holds(p, pc->b) && Holds(q, pc->a)) demands->push_back({pc->b, a, side == 1});
            }
        }
        part.demands = std::move(demands);
        pos += p.length;
        if (shape.kind == CItem::Kind::Leaf) {
            tree.EmitLeaf(part, p.node, shape.loc);
        } else {
            tree.ApplyRule(tree.prog.rules[shape.rule], part, p.node, p.part->args);
        }
    }
}

void RunPack(const CItem &item, Shape &cur, OpEnv &env) {
    const PackArgs &args = ArgsOf<PackArgs>(item);
    PackRun run;
    run.a = args.axis;
    run.flat = FlatAxis(cur);
    run.c = 3 - run.a - run.flat;
    if (run.a == run.flat) {
        Fail(item.loc, std::string("pack(") + kAxisNames[run.a] + "): the shape is flat along " +
                           kAxisNames[run.a] + "; pack along one of its other axes");
    }
    // The outermost pack on a horizontal shape lays out a house.
    const bool opensHouse = !env.tree.house && run.flat == 1;
    if (opensHouse) OpenHouse(item, cur, env);
    if (env.tree.house && cur.connects) env.tree.house->AddConnections(*cur.connects);
    MeasureParts(item, args, cur, env, run);
    LayOut(item, args, cur, env, run, item.loc, opensHouse);
    std::vector<int> order = OrderPack(item, args, cur, env, opensHouse, run);
    PlaceParts(cur, run, order, env);
    if (opensHouse) {
        std::unique_ptr<House> house = std::move(env.tree.house);
        house->Finish(env.tree, item.loc);
    }
}

// The measure pass: a pack states the size of its parts (sum along, the
// widest across), elastic along when any part is (it takes the extra room),
// across only when every part is (stretching it stretches them all).
Measured MeasurePack(const CItem &item, Shape &cur, MeasureEnv &env) {
    const PackArgs &args = ArgsOf<PackArgs>(item);
    const int a = args.axis, flat = FlatAxis(cur), c = 3 - a - flat;
    Measured out;
    out.elastic = glm::bvec3(true);
    std::vector<geom::PackRequest> requests;
    for (const PackPartDecl &p : args.parts) {
        const CItem &it = item.bodies[p.body].items[0];
        uint64_t hash = env.ctx.ChildHash(env.pass.prog(), it.name);
        out.symbols.push_back(it.name);
        std::vector<Value> values;
        for (const CExpr &e : it.args) values.push_back(env.Eval(e, cur));
        Measured m = env.pass.Part(it, cur, hash, std::move(values));
        out.symbols.insert(out.symbols.end(), m.symbols.begin(), m.symbols.end());
        out.rooms = out.rooms || m.rooms;
        if (a == flat) continue;  // RunPack fails on it
        requests.push_back({m.size[a], m.size[c], m.elastic[a], m.elastic[c], p.filler});
    }
    if (a != flat) {
        geom::PackExtent e = geom::MeasurePackExtent(requests);
        out.size[a] = e.along;
        out.size[c] = e.across;
        out.elastic[a] = e.elasticAlong;
        out.elastic[c] = e.elasticAcross;
    }
    return out;
}

constexpr std::string_view kAxes[] = {"x", "y", "z"};
constexpr std::string_view kAlignments[] = {"stretch", "start", "center", "end"};
constexpr std::string_view kOrders[] = {"shuffle", "ordered"};
constexpr ParamSpec kPackParams[] = {
    {ParamKind::Keyword, false, "a pack axis", kAxes},
    {ParamKind::Option, true, "an alignment or an order (shuffle, ordered)", kAlignments},
    {ParamKind::Option, true, "an order", kOrders},
};

}  // namespace

}  // namespace coniectura::eval::detail

namespace coniectura::eval {

using namespace detail;  // the steps above

extern const OpSignature kPackOp{
    "pack",
    1,
    3,
    BlockKind::Pack,
    kPackParams,
    "pack(x|y|z [, stretch|start|center|end] [, shuffle|ordered]){ A | B | ~Filler }",
    MeasureRole::States,
    CompilePack,
    RunPack,
    MeasurePack};

}  // namespace coniectura::eval
