#pragma once

// Internal to core/eval: a shape's texture coordinates (CGA's uv sets 0..9).
//
// setupProjection stores a planar projection per uv set, fixed in the world
// where it was set up; projectUV bakes it into the shape's geometry. Every
// uv set Coniectura computes is an affine function of position (planar
// projections, then scaleUV/translateUV/rotateUV/normalizeUV/tileUV, which
// are affine in uv space), so a baked set is held as that function of the
// world position. Operations that keep the geometry where it is in the world
// (split, comp, offset, roofs, alignScopeToAxes…) need do nothing; those that
// move the geometry with its scope (t, s, r, center) carry the baked sets
// along (FollowScope), so the texture stays on the geometry as CGA's
// per-vertex coordinates do.

#include <array>
#include <optional>

#include <glm/glm.hpp>

#include "core/geom/scope.h"

namespace coniectura::eval::detail {

struct Shape;

inline constexpr int kUVSets = 10;

// (u, v) = (dot(u, p) + u0, dot(v, p) + v0) of a world position p.
struct UVAffine {
    glm::dvec3 u{0.0}, v{0.0};
    double u0 = 0, v0 = 0;

    glm::dvec2 At(const glm::dvec3 &p) const { return {glm::dot(u, p) + u0, glm::dot(v, p) + v0}; }
};

struct UVState {
    std::array<std::optional<UVAffine>, kUVSets> projection;  // setupProjection
    std::array<std::optional<UVAffine>, kUVSets> baked;       // projectUV and after
};

// After an operation moved the shape's scope from `before` to its current
// scope with the geometry following it (its scope-normalised coordinates
// unchanged): re-expresses the baked uv sets so each vertex keeps its uvs.
void FollowScope(Shape &s, const geom::Scope &before);

}  // namespace coniectura::eval::detail
