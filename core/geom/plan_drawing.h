#pragma once

// What every drawing of a floor plan (core/geom/floor_plan.h) shares, whatever it draws
// into: the SVG of core/export/plan_svg.h and the image of render/plan_image.h. The extent
// the drawing must hold, the solid pieces of each wall between its openings, the length of
// a scale bar, and the colours. Plan coordinates and lengths are metres.

#include <glm/glm.hpp>
#include <limits>
#include <string>
#include <vector>

#include "core/geom/floor_plan.h"

namespace coniectura::geom {

// The colours of a plan drawing, sRGB in [0,1].
struct PlanPalette {
    glm::vec3 background{1.0f, 1.0f, 1.0f};
    glm::vec3 roomFill{0.953f, 0.933f, 0.894f};
    glm::vec3 roomOutline{0.72f, 0.69f, 0.63f};  // drawn only when the plan has no walls
    glm::vec3 wall{0.17f, 0.17f, 0.17f};
    glm::vec3 unmet{0.84f, 0.15f, 0.16f};  // connections not met
    glm::vec3 ink{0.1f, 0.1f, 0.1f};       // text, marks, scale bar, arrows
};

// An axis-aligned box in plan coordinates. Default-constructed it is empty (min = +inf,
// max = −inf), and adding a point to it gives that point.
struct PlanBox {
    glm::dvec2 min{std::numeric_limits<double>::infinity()};
    glm::dvec2 max{-std::numeric_limits<double>::infinity()};

    void Add(glm::dvec2 p) { min = glm::min(min, p), max = glm::max(max, p); }
    bool Empty() const { return !(min.x <= max.x && min.y <= max.y); }
};

// The thickness a wall is drawn with: its own, or the plan's wallThickness when it has
// none (walls built by hand before thickness was set).
double DrawnWallThickness(const FloorPlan &plan, const WallSegment &w);

// What a drawing of `plan` must hold: every room's rectangle and, around both end points
// of every wall, a square of half its drawn thickness (so the walls' full thickness, and
// the ends' extensions, are inside). Empty for a plan without rooms or walls.
PlanBox PlanDrawingBounds(const FloorPlan &plan);

// A stretch of solid wall along a segment, in metres from its start a (negative before a,
// beyond the segment's length after b).
struct WallSpan {
    double from = 0, to = 0;
    // The opening (index into the segment's openings) the span runs up to; -1 for the last
    // span, which runs to the end at b.
    int endsAt = -1;
};

// The solid pieces of `w` between its openings, in order along it: from −extendA to
// length + extendB, less each opening clamped to [0, length]. A piece shorter than 1e-9 m
// is left out (openings that touch, or one at an end). Openings are taken in their order
// (sorted and apart, as BuildWalls leaves them); one overlapping what came before only
// shortens the next piece. Empty for a segment of no length.
std::vector<WallSpan> WallPieces(const WallSegment &w);

// A scale bar's length: the round length (1, 2 or 5 × 10^k metres) nearest in ratio to
// `targetMetres`, and its decimal text written from the digits, so it is exact ("0.2",
// "5", "10"; never "0.2000000004"). Ties go to the smaller length. {0, ""} for a target
// that is not positive; targets below 1e-6 m all get 0.0000001 m.
struct ScaleBar {
    double metres = 0;
    std::string text;
};
ScaleBar ScaleBarLength(double targetMetres);

}  // namespace coniectura::geom
