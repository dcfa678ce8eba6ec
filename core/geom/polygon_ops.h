#pragma once

// Polygon operations of CGA on one planar face, in the face's own 2D frame: offset, setback
// and innerRectangle. They run on CGAL (straight skeletons with exact predicates, 2D
// Booleans with exact constructions) inside polygon_ops.cpp only; this header has plain
// types. Distances are metres.
//
// Coniectura's faces carry no holes (FaceSet), so every result comes as hole-free loops: a
// region with holes is cut into pieces along vertical lines through its holes, each piece a
// simple counter-clockwise loop, and the pieces together cover the region exactly.

#include <string>
#include <vector>

#include <glm/glm.hpp>

namespace coniectura::geom {

using Loop2 = std::vector<glm::dvec2>;

// A planar region: its outer boundary counter-clockwise, its holes clockwise, all simple and
// disjoint. Edges are numbered outer first (edge i runs from outer[i] to outer[i + 1]), then
// each hole's in turn.
struct PolygonWithHoles2 {
    Loop2 outer;
    std::vector<Loop2> holes;
};

size_t EdgeCount(const PolygonWithHoles2 &p);

// offset(distance): negative distances shrink the region (its straight-skeleton offset, so
// corners stay mitred), positive ones grow it. `inside` is the offset region, `border` the
// rest: for a negative distance the part of the region outside the offset, one piece per
// edge (the edge's straight-skeleton face up to the distance, a trapezoid or triangle on a
// convex region), counter-clockwise; for a positive one the grown region minus the
// original, clockwise, so that inside + border = the original region, as CGA has it. A
// distance beyond the region's inradius leaves `inside` empty and the whole region border.
// Zero: inside is the region, border empty. `error` is set (and the lists empty) when the
// input is not a simple region or CGAL fails.
struct OffsetResult {
    std::vector<Loop2> inside, border;
    std::string error;
};
OffsetResult OffsetPolygon(const PolygonWithHoles2 &p, double distance);

// setback(distances): every edge with a distance > 0 is moved inwards by it, the others stay
// (a weighted straight-skeleton offset where unselected edges do not move). strips[e] holds
// the pieces set back from edge e (empty for edges not set back): the band between the edge
// and the moved edge, cut from its neighbours' bands along the skeleton's bisectors, and
// running along unmoved neighbours to the region's boundary. `remainder` is the rest.
// `distances` has EdgeCount(p) entries. When the setback edges' distances differ, the
// bands of two of them meet where their moved edges' distances to a point are equal after
// subtracting their own distances (the remainder is exact either way).
struct SetbackResult {
    std::vector<std::vector<Loop2>> strips;
    std::vector<Loop2> remainder;
    std::string error;
};
SetbackResult SetbackPolygon(const PolygonWithHoles2 &p, const std::vector<double> &distances);

// innerRectangle: the largest rectangle inside the region with sides along the x and y
// axes (`alongEdges` false) or with a side along one of the edges at least a quarter as
// long as the longest edge of their loop (true), and the rest of the region as hole-free
// pieces. Exact on rectilinear regions (the rectangle's sides lie at vertex coordinates);
// otherwise the sides are searched among the vertex coordinates and a 1/48 grid of the
// extent. `rectangle` is empty (and the remainder the region) when no rectangle has area.
struct InnerRectangleResult {
    Loop2 rectangle;
    std::vector<Loop2> remainder;
    std::string error;
};
InnerRectangleResult InnerRectangle(const PolygonWithHoles2 &p, bool alongEdges);

// The union of counter-clockwise loops, as hole-free counter-clockwise loops.
std::vector<Loop2> UnionOfLoops(const std::vector<Loop2> &loops);

// The region as hole-free counter-clockwise loops (itself when it has no holes).
std::vector<Loop2> HoleFreePieces(const PolygonWithHoles2 &p);

// Removes consecutive duplicate vertices and straight (collinear) vertices, within 1e-9 ×
// the loop's extent. `kept` (if given) receives, for each remaining vertex, the index of the
// input vertex it is; the edge that starts there stands for the input edges up to the next
// kept vertex.
Loop2 CleanLoop(const Loop2 &loop, std::vector<size_t> *kept = nullptr);

}  // namespace coniectura::geom
