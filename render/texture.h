#pragma once

// Textures for the path tracer: colour maps as mip-mapped images of linear
// RGB, read once per file through the image codec module (render/codec.h, so
// OpenImageIO stays out of the process until an image is needed) and shared
// by every scene and thread that names them.

#include <map>
#include <memory>
#include <mutex>
#include <string>
#include <vector>

#include <glm/glm.hpp>

#include "render/image.h"

namespace coniectura::render {

// A mip pyramid of linear RGB (level 0 the image, each next level half the
// size, box-filtered), addressed with CGA's uv: u to the right, v up from the
// image's bottom row, repeating outside [0, 1). Immutable once built: lookups
// are pure functions, so renders stay identical for any thread count.
class Texture {
  public:
    // The texture of an 8-bit sRGB image (1 to 4 channels; grey is spread to
    // RGB, alpha is ignored). Null for an empty image.
    static std::shared_ptr<const Texture> FromImage(const Image8 &srgb);

    // The bilinear colour at `uv` on the level whose texels are about
    // `footprint` level-0 texels wide (1 or less: level 0).
    glm::vec3 Lookup(const glm::vec2 &uv, float footprint) const;

    int Width() const { return levels_[0].width; }
    int Height() const { return levels_[0].height; }
    size_t Levels() const { return levels_.size(); }

  private:
    struct Level {
        int width = 0, height = 0;
        std::vector<glm::vec3> texels;  // rows top to bottom
    };
    std::vector<Level> levels_;
};

// Textures by file, each read once (thread-safe).
class TextureLibrary {
  public:
    // The texture of the image file at `path`, or null with *error set when
    // it cannot be read (the answer is kept: the file is not read again).
    std::shared_ptr<const Texture> Get(const std::string &path, std::string *error = nullptr);

  private:
    struct Entry {
        std::shared_ptr<const Texture> texture;
        std::string error;
    };
    std::mutex mu_;
    std::map<std::string, Entry> entries_;
};

}  // namespace coniectura::render
