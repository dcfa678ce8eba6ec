#pragma once

// X3D 3.3 export (XML encoding, Interchange profile) of a derived model, with the format's
// own economies: repeated assets are written once and cloned with DEF/USE, and materials
// are shared the same way.
//
// Layout: a <head> naming the generator; a <Scene> with a Background, a NavigationInfo, a
// Viewpoint framing the model, then one <Transform DEF="S<i>_<name>"> per initial shape
// (identity transform, a MetadataSet "coniectura" with its name, seed and attrs) holding one
// <Shape> per leaf in derivation order. Leaves of no known initial shape follow at the top
// of the scene. A leaf Shape carries a MetadataSet "coniectura" (MetadataString key, label,
// ruleLoc, and asset when set), an Appearance with a Material (diffuseColor the leaf's sRGB
// colour as the rules write it, transparency 1 − alpha when alpha < 1; DEF'd "M<k>_<hex>"
// at its first use and USE'd after), and an IndexedFaceSet (solid="false": facades and
// roofs are single faces) of the leaf's triangles with its own Coordinate and Normal
// (per vertex). A leaf without triangles is a Shape with its metadata only.
//
// Cloning: leaves with the same non-empty asset and colour whose geometry is the same up to
// their scopes' placement are written as
//   <Transform translation rotation scale> <MetadataSet …/> <Shape DEF|USE="A<k>_<asset>">
// The first such leaf's world vertices are taken back into its scope's normalised frame
// (u = size⁻¹ · axesᵀ · (p − origin), a zero-size axis keeping its metres) and written once,
// inside the first Transform, as the DEF'd Shape; each later leaf whose own vertices are
// reproduced by origin + axes · (size ∘ u) within 1e-6 × max(1, its largest coordinate)
// (float positions need the relative part), with the same triangles and normals, becomes a
// USE. Leaves that match no earlier one start a prototype of their own (up to 8 per asset
// and colour); a prototype used only once, a scope that is not a rotation with positive
// sizes, or geometry that does not match is written in full instead. The leaf's metadata
// sits on its Transform, and the DEF'd Shape carries the asset's path.
//
// Text: every attribute value is XML-escaped (& < > and the delimiting quote; tabs and line
// breaks as character references; other control characters and invalid UTF-8 become U+FFFD);
// MFString values also escape " and \ for X3D. Numbers are the shortest text that reads back
// to the same float (positions, normals) or double (transforms). The same model always gives
// the same bytes.

#include <string>
#include <utility>
#include <vector>

#include "core/base/file_util.h"
#include "core/geom/mesh.h"

namespace coniectura::exporter {

// The X3D document of `model`. Geometry is read through GetLeafGeometry
// (core/export/leaf_geometry.h), so an inconsistent model still gives a valid document.
// A leaf with uv set 0 and a colour map found on disk gets its own Appearance with an
// ImageTexture (url "textures/<file>", DEF'd at the image's first use and USE'd after), a
// TextureTransform for the map's placement, and a TextureCoordinate in its face set;
// `textures`, when given, receives the images to place beside the file (TextureFiles).
std::string WriteX3d(const geom::Model &model,
                     std::vector<std::pair<std::string, std::string>> *textures = nullptr);

// Writes WriteX3d(model) to `path` atomically, with its textures copied beside it. Returns an error
// message ("" on success): when the model fails CheckModel (nothing is written) or the file cannot
// be written.
[[nodiscard]] std::string ExportX3d(const geom::Model &model, const std::string &path);
// The same, added to `files` (written with the command's other outputs).
[[nodiscard]] std::string ExportX3d(const geom::Model &model, const std::string &path,
                                    base::AtomicFiles &files);

}  // namespace coniectura::exporter
