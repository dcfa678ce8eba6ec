#include "render/image.h"

#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>

#include <algorithm>
#include <cmath>
#include <limits>

#include "core/base/file_util.h"
#include "render/codec.h"

namespace coniectura::render {

void Image8::Fill(const glm::vec3 &srgb) {
    uint8_t c[3] = {QuantizeUnit(srgb.r), QuantizeUnit(srgb.g), QuantizeUnit(srgb.b)};
    for (size_t i = 0; i < pixels.size(); ++i) {
        pixels[i] = channels >= 3 ? (i % channels < 3 ? c[i % channels] : 255) : c[0];
    }
}

Image8 ToneMapImage(const Framebuffer &fb, const ToneMapping &mapping) {
    Image8 out(fb.width, fb.height, 3);
    // Rows in parallel (three pow() a pixel add up); each pixel is independent.
    tbb::parallel_for(tbb::blocked_range<int>(0, fb.height, 16), [&](const auto &rows) {
        for (int y = rows.begin(); y != rows.end(); ++y) {
            for (size_t i = size_t(y) * fb.width; i < size_t(y + 1) * fb.width; ++i) {
                glm::vec3 c =
                    ToneMap({fb.color[3 * i], fb.color[3 * i + 1], fb.color[3 * i + 2]}, mapping);
                out.pixels[3 * i] = QuantizeUnit(c.r);
                out.pixels[3 * i + 1] = QuantizeUnit(c.g);
                out.pixels[3 * i + 2] = QuantizeUnit(c.b);
            }
        }
    });
    return out;
}

FloatImage FramebufferChannels(const Framebuffer &fb) {
    FloatImage img;
    img.width = fb.width;
    img.height = fb.height;
    img.channels = {"R",        "G",        "B",       "depth",    "normal.x",
                    "normal.y", "normal.z", "labelId", "elementId"};
    size_t n = size_t(fb.width) * fb.height, nc = img.channels.size();
    img.data.assign(n * nc, 0.0f);
    bool aov = fb.depth.size() == n;
    for (size_t i = 0; i < n; ++i) {
        float *p = &img.data[i * nc];
        p[0] = fb.color[3 * i], p[1] = fb.color[3 * i + 1], p[2] = fb.color[3 * i + 2];
        if (!aov) {
            p[3] = std::numeric_limits<float>::infinity();
            continue;
        }
        p[3] = fb.depth[i];
        p[4] = fb.normal[3 * i], p[5] = fb.normal[3 * i + 1], p[6] = fb.normal[3 * i + 2];
        p[7] = static_cast<float>(fb.labelId[i]);
        p[8] = static_cast<float>(fb.elementId[i]);
    }
    std::string labels;
    for (size_t k = 0; k < fb.labels.size(); ++k) {
        if (k) labels += ';';
        labels += std::to_string(k + 1) + "=" + fb.labels[k];
    }
    img.attributes.emplace_back("coniectura:labels", labels);
    return img;
}

namespace {

std::string WriteBytes(const std::string &path, const std::vector<uint8_t> &bytes) {
    return base::WriteFileAtomic(
        path, std::string_view(reinterpret_cast<const char *>(bytes.data()), bytes.size()));
}

}  // namespace

std::string EncodePng(const Image8 &image, std::vector<uint8_t> &out, const PngOptions &options) {
    std::string err;
    const codec::Api *api = codec::Load(&err);
    if (!api) return "cannot encode a PNG image: " + err;
    return api->encodePng(image, options, out);
}

std::string WritePng(const std::string &path, const Image8 &image, const PngOptions &options) {
    std::vector<uint8_t> bytes;
    std::string err = EncodePng(image, bytes, options);
    if (!err.empty()) return "cannot write '" + path + "': " + err;
    return WriteBytes(path, bytes);
}

std::string WriteJpeg(const std::string &path, const Image8 &image, int quality) {
    std::string err;
    const codec::Api *api = codec::Load(&err);
    if (!api) return "cannot write '" + path + "': " + err;
    std::vector<uint8_t> bytes;
    err = api->encodeJpeg(image, quality, path, bytes);
    if (!err.empty()) return err;
    return WriteBytes(path, bytes);
}

std::string EncodeJpeg(const Image8 &image, std::vector<uint8_t> &out, int quality) {
    std::string err;
    const codec::Api *api = codec::Load(&err);
    if (!api) return "cannot encode a JPEG: " + err;
    return api->encodeJpeg(image, quality, "image.jpg", out);
}

Image8 Downscaled(const Image8 &image, int maxWidth, int maxHeight) {
    double scale = std::min({1.0, double(maxWidth) / std::max(image.width, 1),
                             double(maxHeight) / std::max(image.height, 1)});
    if (scale >= 1.0) return image;
    int w = std::max(1, int(std::lround(image.width * scale)));
    int h = std::max(1, int(std::lround(image.height * scale)));
    Image8 out(w, h, image.channels);
    const double sx = double(image.width) / w, sy = double(image.height) / h;
    const int c = std::min(image.channels, 4);
    for (int y = 0; y < h; ++y) {
        double y0 = y * sy, y1 = (y + 1) * sy;
        for (int x = 0; x < w; ++x) {
            double x0 = x * sx, x1 = (x + 1) * sx;
            double sum[4] = {0, 0, 0, 0};
            double area = 0;
            for (int j = int(y0); j < std::min(image.height, int(std::ceil(y1))); ++j) {
                double wy = std::min(y1, j + 1.0) - std::max(y0, double(j));
                for (int i = int(x0); i < std::min(image.width, int(std::ceil(x1))); ++i) {
                    double wgt = wy * (std::min(x1, i + 1.0) - std::max(x0, double(i)));
                    const uint8_t *p = image.At(i, j);
                    for (int k = 0; k < c; ++k) sum[k] += wgt * p[k];
                    area += wgt;
                }
            }
            uint8_t *o = out.At(x, y);
            for (int k = 0; k < c; ++k)
                o[k] = static_cast<uint8_t>(std::clamp(std::lround(sum[k] / area), 0L, 255L));
        }
    }
    return out;
}

std::string WriteExr(const std::string &path, const FloatImage &image, const ExrOptions &options) {
    int nc = static_cast<int>(image.channels.size());
    if (nc == 0 || image.data.size() != size_t(image.width) * image.height * nc) {
        return "cannot write '" + path + "': channel data does not match the image size";
    }
    std::string err;
    const codec::Api *api = codec::Load(&err);
    if (!api) return "cannot write '" + path + "': " + err;
    std::vector<uint8_t> bytes;
    err = api->encodeExr(image, options, path, bytes);
    if (!err.empty()) return err;
    return WriteBytes(path, bytes);
}

std::optional<Image8> ReadImage8(const std::string &path, std::string *error) {
    std::string err;
    const codec::Api *api = codec::Load(&err);
    if (!api) {
        if (error) *error = "cannot read '" + path + "': " + err;
        return std::nullopt;
    }
    return api->readImage8(path, error);
}

std::optional<FloatImage> ReadFloatImage(const std::string &path, std::string *error) {
    std::string err;
    const codec::Api *api = codec::Load(&err);
    if (!api) {
        if (error) *error = "cannot read '" + path + "': " + err;
        return std::nullopt;
    }
    return api->readFloatImage(path, error);
}

}  // namespace coniectura::render
