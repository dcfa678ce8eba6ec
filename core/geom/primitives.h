#pragma once

// The unit primitives of CGA (primitiveCube/Quad/Disk/Cylinder/Sphere/Cone and
// the built-in assets): planar faces in scope-normalised coordinates filling
// [0,1]^3 (a flat primitive: [0,1] on its two axes, 0 on `flatAxis`), faces
// wound counter-clockwise seen from outside.

#include "core/geom/geometry.h"

namespace coniectura::geom {

// A disk of `sides` vertices perpendicular to `flatAxis` (0, 1 or 2).
FaceSet UnitDisk(int sides, int flatAxis);
// A closed cylinder along y: `sides` quads, a top and a bottom face.
FaceSet UnitCylinder(int sides);
// A closed cone along y: base at y = 0, apex at y = 1, `sides` triangles.
FaceSet UnitCone(int sides);
// A sphere of `sides` segments around y and `divisions` bands from pole to
// pole (quads; triangles at the poles).
FaceSet UnitSphere(int sides, int divisions);

}  // namespace coniectura::geom
