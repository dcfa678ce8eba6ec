// The geometry functions of the CGA reference (geometry.area(selector),
// geometry.angle, isPlanar, nVertices, volume…), measured on the shape's
// faces in world coordinates. Vertices closer than 1e-7 m count as one, so
// the faces of a box share its 8 corners and 12 edges.

#include <algorithm>
#include <cmath>
#include <map>
#include <tuple>
#include <vector>

#include "core/eval/run.h"

namespace coniectura::eval::detail {

namespace {

using glm::dvec3;
using Polygon = std::vector<dvec3>;

constexpr double kWeld = 1e-7;  // metres: vertices this close are one

// The faces' vertices welded into ids, and each undirected edge with the
// number of faces that use it.
struct Topology {
    std::vector<std::vector<int>> faces;
    std::map<std::tuple<int64_t, int64_t, int64_t>, int> ids;
    std::map<std::pair<int, int>, int> edges;
    std::vector<dvec3> points;

    explicit Topology(const std::vector<Polygon> &world) {
        for (const Polygon &f : world) {
            std::vector<int> face;
            for (const dvec3 &p : f) {
                auto key = std::make_tuple(std::llround(p.x / kWeld), std::llround(p.y / kWeld),
                                           std::llround(p.z / kWeld));
                auto [it, added] = ids.emplace(key, static_cast<int>(points.size()));
                if (added) points.push_back(p);
                if (face.empty() || face.back() != it->second) face.push_back(it->second);
            }
            while (face.size() > 1 && face.front() == face.back()) face.pop_back();
            for (size_t i = 0; i < face.size() && face.size() > 1; ++i) {
                int a = face[i], b = face[(i + 1) % face.size()];
                ++edges[{std::min(a, b), std::max(a, b)}];
            }
            faces.push_back(std::move(face));
        }
    }
};

// Newell's normal: its length is twice the polygon's area.
dvec3 AreaNormal(const Polygon &f) {
    dvec3 n(0.0);
    for (size_t i = 0; i < f.size(); ++i) {
        const dvec3 &a = f[i], &b = f[(i + 1) % f.size()];
        n += dvec3((a.y - b.y) * (a.z + b.z), (a.z - b.z) * (a.x + b.x), (a.x - b.x) * (a.y + b.y));
    }
    return n;
}

double AngleBetween(const dvec3 &a, const dvec3 &b) {
    return std::atan2(glm::length(glm::cross(a, b)), glm::dot(a, b)) / kDegrees;
}

bool Selected(int32_t selector, geom::FaceSide side) {
    using geom::FaceSide;
    switch (selector) {
    case 2: return side == FaceSide::Front;
    case 3: return side == FaceSide::Back;
    case 4: return side == FaceSide::Left;
    case 5: return side == FaceSide::Right;
    case 6: return side == FaceSide::Top;
    case 7: return side == FaceSide::Bottom;
    case 8:
    case 9: return side != FaceSide::Top && side != FaceSide::Bottom;  // side, vertical
    case 10: return side == FaceSide::Top || side == FaceSide::Bottom;
    default: return true;  // all, surface
    }
}

// geometry.angle: the steepest face's slope against the ground plane, the
// azimuth (clockwise from north, -z) of its downhill direction, or the zenith.
double Angle(int32_t selector, const std::vector<Polygon> &world) {
    double slope = 0, azimuth = 0, best = -1;
    for (const Polygon &f : world) {
        dvec3 n = AreaNormal(f);
        if (glm::length(n) < 1e-12) continue;
        n = glm::normalize(n);
        double s = std::acos(std::clamp(std::abs(n.y), 0.0, 1.0)) / kDegrees;
        if (s <= best) continue;
        best = slope = s;
        dvec3 down = n.y >= 0 ? dvec3(n.x, 0, n.z) : -dvec3(n.x, 0, n.z);
        azimuth = glm::length(down) < 1e-12 ? 0 : std::atan2(down.x, -down.z) / kDegrees;
        if (azimuth < 0) azimuth += 360;
    }
    if (selector == 1) return azimuth;
    return selector == 2 ? 90 - slope : slope;
}

bool IsPlanar(const std::vector<Polygon> &world, double tolerance) {
    dvec3 ref(0.0);
    const dvec3 *origin = nullptr;
    for (const Polygon &f : world) {
        dvec3 n = AreaNormal(f);
        if (glm::length(n) < 1e-12) continue;
        n = glm::normalize(n);
        if (!origin) ref = n, origin = &f[0];
        if (AngleBetween(ref, n) > tolerance + 1e-9) return false;
        for (const dvec3 &p : f) {
            if (std::abs(glm::dot(p - *origin, ref)) > 1e-6) return false;
        }
    }
    return true;
}

// One face with four corners, each a right angle within `tolerance` degrees.
bool IsRectangular(const Topology &t, double tolerance) {
    if (t.faces.size() != 1 || t.faces[0].size() != 4) return false;
    const std::vector<int> &f = t.faces[0];
    for (size_t i = 0; i < 4; ++i) {
        dvec3 a = t.points[f[(i + 3) % 4]] - t.points[f[i]];
        dvec3 b = t.points[f[(i + 1) % 4]] - t.points[f[i]];
        if (std::abs(AngleBetween(a, b) - 90) > tolerance + 1e-9) return false;
    }
    return true;
}

bool IsConcave(const std::vector<Polygon> &world) {
    for (const Polygon &f : world) {
        dvec3 n = AreaNormal(f);
        for (size_t i = 0; i < f.size() && glm::length(n) > 1e-12; ++i) {
            const dvec3 &a = f[i], &b = f[(i + 1) % f.size()], &c = f[(i + 2) % f.size()];
            if (glm::dot(glm::cross(b - a, c - b), n) < -1e-12) return true;
        }
    }
    return false;
}

double Volume(const Topology &t, const std::vector<Polygon> &world) {
    for (const auto &[edge, uses] : t.edges) {
        if (uses != 2) return 0;  // not closed: no volume
    }
    double v = 0;
    for (const Polygon &f : world) {
        for (size_t i = 1; i + 1 < f.size(); ++i) v += glm::dot(f[0], glm::cross(f[i], f[i + 1]));
    }
    return std::abs(v) / 6;
}

}  // namespace

Value GeometryFunction(const CExpr &e, const std::vector<double> &args, const Shape &s) {
    auto id = static_cast<ShapeAttrId>(e.sub);
    double tolerance = args.empty() ? 0 : args[0];
    if (id == ShapeAttrId::GeometryAreaOf) {
        double area = 0;
        for (const geom::Component &c : geom::ComponentFaces(s.scope, s.geometry)) {
            if (Selected(e.index, c.side)) area += geom::Area(c.scope, c.geometry);
        }
        return area;
    }
    std::vector<Polygon> world = geom::WorldFaces(s.scope, s.geometry);
    Topology t(world);
    switch (id) {
    case ShapeAttrId::GeometryAngle: return Angle(e.index, world);
    case ShapeAttrId::GeometryIsRectangular: return IsRectangular(t, tolerance);
    case ShapeAttrId::GeometryIsPlanar: return IsPlanar(world, tolerance);
    case ShapeAttrId::GeometryIsConcave: return IsConcave(world);
    case ShapeAttrId::GeometryIsClosedSurface:
        return !t.faces.empty() && std::all_of(t.edges.begin(), t.edges.end(),
                                               [](const auto &kv) { return kv.second == 2; });
    case ShapeAttrId::GeometryNVertices: return static_cast<double>(t.points.size());
    case ShapeAttrId::GeometryNEdges: return static_cast<double>(t.edges.size());
    case ShapeAttrId::GeometryNFaces: return static_cast<double>(t.faces.size());
    case ShapeAttrId::GeometryNHoles: return 0.0;  // faces here have no holes
    case ShapeAttrId::GeometryHeight: {
        if (t.points.empty()) return 0.0;
        auto [lo, hi] =
            std::minmax_element(t.points.begin(), t.points.end(),
                                [](const dvec3 &a, const dvec3 &b) { return a.y < b.y; });
        return hi->y - lo->y;
    }
    case ShapeAttrId::GeometryVolume: return Volume(t, world);
    case ShapeAttrId::GeometryBoundaryLength: {
        double length = 0;
        for (const auto &[edge, uses] : t.edges) {
            if (uses == 1) length += glm::distance(t.points[edge.first], t.points[edge.second]);
        }
        return length;
    }
    default: break;
    }
    Fail(e.loc, "internal error: unknown geometry function");
}

}  // namespace coniectura::eval::detail
