#pragma once

// Internal to render: the image codec module. OpenImageIO (PNG, JPEG and EXR
// encoding, image reading, text rendering) lives in a separately linked module,
// libconiectura_codec.so, loaded on first use, so that commands that read or
// write no image (check, fmt, stats, derive, sample) never map OpenImageIO and
// the ~260 shared libraries Debian's build of it pulls in (bench/README.md,
// "Start-up"). Nothing outside render includes this header: image.h and
// text.h are the public interface.

#include <cstdint>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "render/image.h"
#include "render/text.h"

namespace coniectura::render::codec {

// Bumped whenever Api changes; the loader refuses a module of another version.
inline constexpr uint32_t kAbiVersion = 1;

// The module's functions. Encoders fill `out` and return an empty string, or a
// message naming `nameForErrors`.
struct Api {
    uint32_t abiVersion = kAbiVersion;
    std::string (*encodePng)(const Image8 &, const PngOptions &, std::vector<uint8_t> &out);
    std::string (*encodeJpeg)(const Image8 &, int quality, const std::string &nameForErrors,
                              std::vector<uint8_t> &out);
    std::string (*encodeExr)(const FloatImage &, const ExrOptions &,
                             const std::string &nameForErrors, std::vector<uint8_t> &out);
    std::optional<Image8> (*readImage8)(const std::string &path, std::string *error);
    std::optional<FloatImage> (*readFloatImage)(const std::string &path, std::string *error);
    std::string (*drawText)(Image8 &, int x, int y, std::string_view, const TextStyle &, TextAlign);
    glm::ivec2 (*textSize)(std::string_view, const TextStyle &);
};

// The name of the module's one exported symbol: `const Api *coniectura_codec_api()`.
inline constexpr const char *kEntryPoint = "coniectura_codec_api";

// The loaded module, loaded on the first call (thread-safe); nullptr when it
// cannot be loaded, with the reason (where it looked, what the loader said)
// in *error.
const Api *Load(std::string *error);

// True once the module has been loaded into this process (for tests).
bool Loaded();

}  // namespace coniectura::render::codec
