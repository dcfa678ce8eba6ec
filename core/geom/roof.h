#pragma once

// Roofs on a footprint polygon: the geometry of CGA's roofHip, roofGable, roofShed and
// roofPyramid, as pure functions from world-space polygons to world-space polygons.
//
// Conventions shared by every roof:
// - The footprint is a planar simple polygon in world coordinates (metres), counter-clockwise
//   seen from its normal (the right-hand rule; Newell's normal). The roof rises along that
//   normal, so a lot or an extruded top face (normal up) gets a roof above it. Consecutive
//   duplicate vertices are ignored; straight (collinear) vertices are merged where a roof
//   needs corners (hip, gable) and kept otherwise (shed, pyramid).
// - `angle` is the pitch in degrees, 0 < angle < 90: the angle between a sloped face and the
//   footprint plane (equivalently between the face's normal and the footprint's normal).
// - Overhangs are CGA's: a distance in metres measured on the roof plane, perpendicular to
//   the eave edge. The eave then lies overhang × cos(angle) outside the footprint edge (in
//   the plane) and overhang × sin(angle) below the footprint plane, so every sloped face
//   still passes through its footprint edge.
// - Faces are planar polygons wound counter-clockwise seen from outside the roof solid.
//   Sloped faces are tagged "roof.top", vertical faces (gable ends, shed sides) "roof.side",
//   and the last face is always the footprint itself (its distinct vertices), reversed to
//   face down, tagged "roof.bottom" (CGA's original face). Footprint vertices that appear in the
//   roof are copied bit for bit from the input.
// - Failure (a degenerate, self-intersecting or non-planar footprint, an angle outside
//   (0, 90), a negative or non-finite overhang, an overhang that makes the eave outline
//   fold over, a footprint the roof type does not handle) returns no faces and a message in
//   `error`; no input crashes or throws.

#include <glm/glm.hpp>
#include <optional>
#include <string>
#include <vector>

namespace coniectura::geom {

// The most vertices (holes included) a polygon given to a straight skeleton
// may have: roofHip, offset and setback. CGAL's skeleton costs about the
// square of them (a 2,000-vertex star took minutes); more is an error naming
// the count, never an operation without end.
inline constexpr size_t kMaxSkeletonVertices = 1000;

// The error for a polygon of `n` vertices, or "" when n is within the cap.
inline std::string SkeletonSizeError(size_t n) {
    if (n <= kMaxSkeletonVertices) return "";
    return "the polygon has " + std::to_string(n) + " vertices, more than the " +
           std::to_string(kMaxSkeletonVertices) +
           " a straight skeleton takes (its cost grows with their square)";
}

struct RoofResult {
    std::vector<std::vector<glm::dvec3>> faces;  // world coordinates, see above
    std::vector<std::string> tags;               // one per face
    std::string error;                           // "" on success (then faces is not empty)

    bool Ok() const { return error.empty(); }
};

// roofHip(angle[, overhang]): one sloped face per footprint edge, from the straight skeleton
// of the footprint (CGAL, in the footprint's own 2D frame): a skeleton vertex reached at
// offset time t is lifted by t × tan(angle). Works for any simple footprint, convex or not
// (L, T, U, courtyards without holes); a rectangle gives two trapezoids and two triangles.
// With an overhang the skeleton is that of the footprint offset outward by
// overhang × cos(angle) (every edge moved parallel, corners mitred), and every vertex is
// lifted by (t − overhang × cos(angle)) × tan(angle): the eave drops below the footprint
// plane and the faces above the footprint are those of the roof without overhang.
// Faces: footprint edge i gives face i (after merging straight vertices), starting with the
// edge's eave; then the bottom.
RoofResult RoofHip(const std::vector<glm::dvec3> &footprint, double angle, double overhang = 0);

// roofGable(angle[, overhangX[, overhangY]]): for a convex footprint of four corners (after
// merging straight vertices): the pair of opposite edges with the larger total length are
// the eaves, each rising at `angle`; the ridge is where the two planes meet (horizontal and
// along the longer axis for a rectangle or any footprint whose eave edges are parallel,
// rising toward the narrow end for a trapezoid, as CGA's default uneven gable does); the
// two other edges get vertical triangular gable ends. A square takes edges 0 and 2 as
// eaves. overhangX extends the eaves (perpendicular to the ridge), overhangY the gable
// ends (along the ridge); nullopt means overhangY = overhangX, as in CGA. Faces: the eave
// faces over the footprint's first and second eave edge (in footprint order), the two
// gable ends, the bottom. Other footprints (concave quads, triangles, five or more
// corners) are rejected with an error naming roofHip as the alternative.
RoofResult RoofGable(const std::vector<glm::dvec3> &footprint, double angle, double overhangX = 0,
                     std::optional<double> overhangY = std::nullopt);

// roofShed(angle[, edgeIndex]): one sloped plane through footprint edge `edgeIndex` (edge i
// runs from vertex i to vertex i + 1 of the footprint as given), rising at `angle` away from
// it; every other edge gets a vertical side face from the footprint up to that plane (none
// where the plane meets the footprint). Any simple footprint works as long as no vertex
// lies behind the edge's line (the plane would pass below the footprint); an edgeIndex out
// of range, a zero-length edge or a vertex behind the line is an error. Faces: the top,
// the sides in edge order after edgeIndex, the bottom.
RoofResult RoofShed(const std::vector<glm::dvec3> &footprint, double angle, int edgeIndex = 0);

// roofPyramid(angle): one triangle per footprint edge meeting at an apex above the
// footprint's area centroid, at the height that gives the face over the edge nearest the
// centroid the pitch `angle` (faces over farther edges are flatter; on a regular polygon all
// are equal). The centroid must lie strictly inside every edge's half-plane (the footprint
// star-shaped about it, e.g. convex), else the faces would fold over: an error. Faces: one
// per edge in footprint order, the bottom.
RoofResult RoofPyramid(const std::vector<glm::dvec3> &footprint, double angle);

// --- Straight skeleton (the one CGAL translation unit, core/geom/roof_skeleton.cpp) ------

// One face of the interior straight skeleton: the region swept by one contour edge as the
// polygon shrinks.
struct SkeletonFace {
    int edge = -1;                   // contour edge polygon[edge] -> polygon[edge + 1]
    std::vector<glm::dvec2> points;  // counter-clockwise, starting with that edge's endpoints
    std::vector<double> times;       // offset time of each point: 0 on the contour
    std::vector<int> contour;        // the polygon index of each point, -1 for skeleton nodes
};

struct StraightSkeleton {
    std::vector<SkeletonFace> faces;  // one per contour edge, in edge order
    std::string error;                // "" on success
};

// The interior straight skeleton of a simple counter-clockwise 2D polygon without repeated
// or straight vertices (CGAL's create_interior_straight_skeleton_2 with the
// Exact_predicates_inexact_constructions_kernel). A polygon that is not simple, a CGAL
// failure or an exception give an error and no faces.
StraightSkeleton InteriorStraightSkeleton(const std::vector<glm::dvec2> &polygon);

}  // namespace coniectura::geom
