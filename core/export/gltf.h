#pragma once

// glTF 2.0 binary (.glb) export of a derived model.
//
// Layout: one root node per initial shape (named by it), whose children are its leaves in
// derivation order, one node per leaf named by the leaf key. A leaf with triangles has its
// own mesh of one triangle primitive whose POSITION, NORMAL and index accessors cover only
// the leaf's vertices (indices rebased to them; UNSIGNED_SHORT when the leaf has at most
// 65535 vertices, else UNSIGNED_INT). All accessors share one binary buffer, in three buffer
// views (positions, normals, indices). A leaf without triangles keeps its node, without a
// mesh. Leaf nodes carry `extras`: key, label, ruleLoc, asset (when set), initialShape (the
// name) and attrs (the initial shape's attr values by name, in declaration order); root
// nodes carry initialShape and seed (a decimal string: 64 bits do not fit a JSON number).
//
// Materials: one per distinct leaf colour in first-use order, pbrMetallicRoughness with the
// sRGB colour converted to a linear baseColorFactor, metallic 0, roughness 1, and alpha mode
// BLEND when alpha < 1. Coordinates are written as they are: the project's y-up metres are
// glTF's. The same model always gives the same bytes.

#include <string>

#include "core/base/file_util.h"
#include "core/geom/mesh.h"

namespace coniectura::exporter {

// The .glb file of `model`, as bytes. The geometry is read through GetLeafGeometry
// (core/export/leaf_geometry.h), so an inconsistent model still gives a valid file.
// Returns an empty string only when the file would pass glTF's 4 GiB limit.
std::string WriteGlb(const geom::Model &model);

// Writes WriteGlb(model) to `path` atomically. Returns an error message ("" on success):
// when the model fails CheckModel (nothing is written), is too large, or the file cannot
// be written.
[[nodiscard]] std::string ExportGlb(const geom::Model &model, const std::string &path);
// The same, added to `files` (written with the command's other outputs).
[[nodiscard]] std::string ExportGlb(const geom::Model &model, const std::string &path,
                                    base::AtomicFiles &files);

}  // namespace coniectura::exporter
