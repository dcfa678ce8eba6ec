// The interior straight skeleton, the only translation unit that includes CGAL: CGAL's
// headers cost ~17 s and ~1 GB to compile, so they stay behind roof.h's plain types.

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/create_straight_skeleton_2.h>

#include <cmath>
#include <exception>
#include <map>
#include <utility>

#include "core/geom/polygon.h"
#include "core/geom/roof.h"

namespace coniectura::geom {

namespace {

// Epick: the skeleton's predicates are exact, its constructions (node positions, times) are
// doubles; Epeck is ~60x slower and roofs need no exact nodes.
using Kernel = CGAL::Exact_predicates_inexact_constructions_kernel;
using Skeleton = CGAL::Straight_skeleton_2<Kernel>;

// Walks one skeleton face, starting at its contour halfedge, into `face`. False when the
// face does not have exactly one contour edge or names an unknown contour vertex.
bool ReadFace(Skeleton::Face_const_handle f, const std::map<std::pair<double, double>, int> &index,
              size_t n, SkeletonFace &face) {
    Skeleton::Halfedge_const_handle start = f->halfedge(), h = start, contourEdge;
    int contourEdges = 0;
    size_t guard = 0;
    do {
        if (!h->is_bisector()) {
            contourEdge = h;
            ++contourEdges;
        }
        h = h->next();
        if (++guard > 100000) return false;  // a broken loop: never spin
    } while (h != start);
    if (contourEdges != 1) return false;

    auto contourIndex = [&](Skeleton::Vertex_const_handle v) {
        if (!v->is_contour()) return -1;
        auto it = index.find({v->point().x(), v->point().y()});
        return it == index.end() ? -2 : it->second;
    };
    // The face lies left of its halfedges, so its contour halfedge runs along the
    // counter-clockwise contour: from vertex i to vertex i + 1.
    int from = contourIndex(contourEdge->opposite()->vertex());
    int to = contourIndex(contourEdge->vertex());
    if (from < 0 || to < 0 || static_cast<size_t>(to) != (static_cast<size_t>(from) + 1) % n)
        return false;
    face.edge = from;
    face.points.push_back({contourEdge->opposite()->vertex()->point().x(),
                           contourEdge->opposite()->vertex()->point().y()});
    face.times.push_back(0.0);
    face.contour.push_back(from);
    h = contourEdge;
    do {
        Skeleton::Vertex_const_handle v = h->vertex();
        int c = contourIndex(v);
        if (c == -2) return false;
        if (h->next() != contourEdge) {  // the edge's start was written first
            face.points.push_back({v->point().x(), v->point().y()});
            face.times.push_back(c >= 0 ? 0.0 : v->time());
            face.contour.push_back(c);
        }
        h = h->next();
    } while (h != contourEdge);
    for (size_t i = 0; i < face.points.size(); ++i)
        if (!std::isfinite(face.points[i].x) || !std::isfinite(face.points[i].y) ||
            !std::isfinite(face.times[i]))
            return false;
    return true;
}

}  // namespace

StraightSkeleton InteriorStraightSkeleton(const std::vector<glm::dvec2> &polygon) {
    StraightSkeleton out;
    if (std::string e = SkeletonSizeError(polygon.size()); !e.empty()) {
        out.error = "straight skeleton: " + e;
        return out;
    }
    if (CheckSimplePolygon2D(polygon) != PolygonStatus::Ok) {
        out.error = "straight skeleton: the polygon is not simple";
        return out;
    }
    if (!IsCounterClockwise2D(polygon)) {
        out.error = "straight skeleton: the polygon is not counter-clockwise";
        return out;
    }
    const size_t n = polygon.size();
    std::vector<Kernel::Point_2> points;
    std::map<std::pair<double, double>, int> index;
    points.reserve(n);
    for (size_t i = 0; i < n; ++i) {
        points.emplace_back(polygon[i].x, polygon[i].y);
        if (!index.emplace(std::pair(polygon[i].x, polygon[i].y), static_cast<int>(i)).second) {
            out.error = "straight skeleton: repeated vertex";
            return out;
        }
    }
    try {
        boost::shared_ptr<Skeleton> skeleton =
            CGAL::create_interior_straight_skeleton_2(points.begin(), points.end(), Kernel());
        if (!skeleton) {
            out.error = "straight skeleton: CGAL could not build it";
            return out;
        }
        std::vector<SkeletonFace> faces(n);
        std::vector<bool> seen(n, false);
        size_t count = 0;
        for (auto f = skeleton->faces_begin(); f != skeleton->faces_end(); ++f) {
            SkeletonFace face;
            if (!ReadFace(f, index, n, face) || seen[face.edge]) {
                out.error = "straight skeleton: CGAL returned an inconsistent face";
                return out;
            }
            seen[face.edge] = true;
            faces[face.edge] = std::move(face);
            ++count;
        }
        if (count != n) {
            out.error = "straight skeleton: CGAL returned " + std::to_string(count) +
                        " faces for " + std::to_string(n) + " edges";
            return out;
        }
        out.faces = std::move(faces);
    } catch (const std::exception &e) {
        out.error = std::string("straight skeleton: CGAL failed: ") + e.what();
    } catch (...) {
        out.error = "straight skeleton: CGAL failed";
    }
    return out;
}

}  // namespace coniectura::geom
