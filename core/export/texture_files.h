#pragma once

// The texture images an OBJ or X3D export names beside itself: each file found on disk
// (geom::TextureMap::path) gets one name relative to the exported file, "textures/<file
// name>" (numbered "textures/<n>_<file name>" when another file had that name first), and
// is copied there with the export.

#include <string>
#include <utility>
#include <vector>

#include "core/base/file_util.h"

namespace coniectura::exporter {

class TextureFiles {
  public:
    // The name `path` is written under, given on first use.
    std::string NameFor(const std::string &path);
    // (file on disk, name relative to the export), in first-use order.
    const std::vector<std::pair<std::string, std::string>> &Files() const { return files_; }

  private:
    std::vector<std::pair<std::string, std::string>> files_;
};

// Adds a copy of every file of `files` as `dir`/<its name> to `out` (making the folders),
// so the images appear together with the export or not at all. Returns an error message,
// "" on success.
[[nodiscard]] std::string CopyTextures(
    const std::vector<std::pair<std::string, std::string>> &files, const std::string &dir,
    base::AtomicFiles &out);

}  // namespace coniectura::exporter
