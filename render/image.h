#pragma once

#include <cstdint>
#include <glm/glm.hpp>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "render/color.h"

namespace coniectura::render {

// An 8-bit sRGB image, rows top to bottom, channels interleaved (3 = RGB).
struct Image8 {
    int width = 0, height = 0, channels = 3;
    std::vector<uint8_t> pixels;

    Image8() = default;
    Image8(int w, int h, int c = 3) : width(w), height(h), channels(c), pixels(size_t(w) * h * c) {}
    uint8_t *At(int x, int y) { return &pixels[(size_t(y) * width + x) * channels]; }
    const uint8_t *At(int x, int y) const { return &pixels[(size_t(y) * width + x) * channels]; }
    void Fill(const glm::vec3 &srgb);  // every pixel, sRGB in [0,1]
};

// A render's linear output and its arbitrary output variables (AOVs), rows
// top to bottom. The AOVs come from one ray through each pixel's centre.
struct Framebuffer {
    int width = 0, height = 0;
    std::vector<float> color;   // linear RGB radiance, 3 per pixel
    std::vector<float> depth;   // metres along the centre ray to the first hit; +inf: none
    std::vector<float> normal;  // world-space unit normal facing the camera, 3 per pixel; 0: none
    std::vector<uint32_t> labelId;    // Scene label id of the first hit; 0: sky or ground
    std::vector<uint32_t> elementId;  // Scene element id (leaf index + 1); 0: sky or ground
    std::vector<std::string> labels;  // label id k names labels[k - 1] (copied from the Scene)

    glm::vec3 Color(int x, int y) const {
        const float *c = &color[(size_t(y) * width + x) * 3];
        return {c[0], c[1], c[2]};
    }
};

// A multichannel float image for EXR, channels interleaved.
struct FloatImage {
    int width = 0, height = 0;
    std::vector<std::string> channels;
    std::vector<float> data;  // width × height × channels.size()
    // String attributes written into the header, in this order.
    std::vector<std::pair<std::string, std::string>> attributes;
};

// Tone-maps the colour to 8-bit sRGB.
Image8 ToneMapImage(const Framebuffer &fb, const ToneMapping &mapping = {});

// The EXR layout of a framebuffer: channels R, G, B (linear), depth, normal.x,
// normal.y, normal.z, labelId, elementId (ids as exact float integers), and an
// attribute "coniectura:labels" = "1=Wall;2=Window;…".
FloatImage FramebufferChannels(const Framebuffer &fb);

// Encoders and writers. Writers are atomic (a temporary file beside the target,
// then a rename: no partial file is ever left behind) and return an empty
// string on success or a message naming the file. No software name, time stamp
// or host is written, so equal images give byte-identical files.
struct PngOptions {
    // zlib level 0–9. 1 with the SUB filter is ~4× faster than the default 6 at
    // a few percent larger files: the setting for thumbnails and sheets.
    int compressionLevel = 1;
    bool subFilter = true;
};
[[nodiscard]] std::string EncodePng(const Image8 &image, std::vector<uint8_t> &out,
                                    const PngOptions &options = {});
[[nodiscard]] std::string WritePng(const std::string &path, const Image8 &image,
                                   const PngOptions &options = {});
[[nodiscard]] std::string WriteJpeg(const std::string &path, const Image8 &image, int quality = 90);
// JPEG bytes of an RGB image (the report's embedded previews); quality 1–100.
[[nodiscard]] std::string EncodeJpeg(const Image8 &image, std::vector<uint8_t> &out,
                                     int quality = 90);

// The image scaled down to at most `maxWidth` × `maxHeight` pixels, keeping
// its aspect ratio; each output pixel averages the source pixels it covers
// (area filter, in sRGB values). Images within the bounds are returned as they are.
Image8 Downscaled(const Image8 &image, int maxWidth, int maxHeight);

struct ExrOptions {
    std::string compression = "zip";  // any OpenEXR compression OIIO knows: none, zip, piz, …
    bool half = false;                // 16-bit float channels instead of 32-bit
};
[[nodiscard]] std::string WriteExr(const std::string &path, const FloatImage &image,
                                   const ExrOptions &options = {});

// Reads any image OIIO reads into 8-bit (tests and tools); nothing on failure,
// with the reason in `*error` when given.
[[nodiscard]] std::optional<Image8> ReadImage8(const std::string &path,
                                               std::string *error = nullptr);
// Reads an image as floats with its channel names (tests and tools).
[[nodiscard]] std::optional<FloatImage> ReadFloatImage(const std::string &path,
                                                       std::string *error = nullptr);

}  // namespace coniectura::render
