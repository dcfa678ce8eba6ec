// The image codec module (render/codec.h): everything of render that needs
// OpenImageIO. Built as libconiectura_codec.so and loaded on first use.

#include <OpenImageIO/filesystem.h>
#include <OpenImageIO/imagebuf.h>
#include <OpenImageIO/imagebufalgo.h>
#include <OpenImageIO/imageio.h>

#include <algorithm>

#include "render/codec.h"

namespace coniectura::render::codec {

namespace {

// Encodes through an in-memory proxy; every format used here supports one.
std::string Encode(const std::string &format, const OIIO::ImageSpec &spec, const void *data,
                   std::vector<uint8_t> &out, const std::string &nameForErrors) {
    out.clear();
    OIIO::Filesystem::IOVecOutput proxy(out);
    auto writer = OIIO::ImageOutput::create(format);
    if (!writer) return "cannot write '" + nameForErrors + "': no " + format + " writer";
    if (!writer->supports("ioproxy")) {
        return "cannot write '" + nameForErrors + "': the " + format + " writer takes no proxy";
    }
    writer->set_ioproxy(&proxy);
    if (!writer->open(nameForErrors, spec) || !writer->write_image(spec.format, data) ||
        !writer->close()) {
        return "cannot write '" + nameForErrors + "': " + writer->geterror();
    }
    return {};
}

OIIO::ImageSpec Spec8(const Image8 &image) {
    return OIIO::ImageSpec(image.width, image.height, image.channels, OIIO::TypeDesc::UINT8);
}

std::string EncodePng(const Image8 &image, const PngOptions &options, std::vector<uint8_t> &out) {
    OIIO::ImageSpec spec = Spec8(image);
    spec.attribute("png:compressionLevel", std::clamp(options.compressionLevel, 0, 9));
    // libpng's PNG_FILTER_SUB; 0 lets libpng choose (adaptive, slower).
    spec.attribute("png:filter", options.subFilter ? 0x10 : 0);
    return Encode("png", spec, image.pixels.data(), out, "image.png");
}

std::string EncodeJpeg(const Image8 &image, int quality, const std::string &nameForErrors,
                       std::vector<uint8_t> &out) {
    OIIO::ImageSpec spec = Spec8(image);
    spec.attribute("CompressionQuality", std::clamp(quality, 1, 100));
    return Encode("jpeg", spec, image.pixels.data(), out, nameForErrors);
}

std::string EncodeExr(const FloatImage &image, const ExrOptions &options,
                      const std::string &nameForErrors, std::vector<uint8_t> &out) {
    int nc = static_cast<int>(image.channels.size());
    OIIO::ImageSpec spec(image.width, image.height, nc,
                         options.half ? OIIO::TypeDesc::HALF : OIIO::TypeDesc::FLOAT);
    spec.channelnames = image.channels;
    spec.alpha_channel = -1;
    spec.z_channel = -1;
    spec.attribute("compression", options.compression);
    // OIIO's OpenEXR writer stamps the current time as capDate unless DateTime
    // is set: an empty one keeps the bytes reproducible (capDate stays empty).
    spec.attribute("DateTime", "");
    for (const auto &[name, value] : image.attributes) spec.attribute(name, value);
    out.clear();
    OIIO::Filesystem::IOVecOutput proxy(out);
    auto writer = OIIO::ImageOutput::create("openexr");
    if (!writer) return "cannot write '" + nameForErrors + "': no OpenEXR writer";
    writer->set_ioproxy(&proxy);
    if (!writer->open(nameForErrors, spec) ||
        !writer->write_image(OIIO::TypeDesc::FLOAT, image.data.data()) || !writer->close()) {
        return "cannot write '" + nameForErrors + "': " + writer->geterror();
    }
    return {};
}

std::optional<Image8> ReadImage8(const std::string &path, std::string *error) {
    auto in = OIIO::ImageInput::open(path);
    if (!in) {
        if (error) *error = "cannot read '" + path + "': " + OIIO::geterror();
        return std::nullopt;
    }
    const OIIO::ImageSpec &spec = in->spec();
    Image8 img(spec.width, spec.height, spec.nchannels);
    if (!in->read_image(0, 0, 0, spec.nchannels, OIIO::TypeDesc::UINT8, img.pixels.data())) {
        if (error) *error = "cannot read '" + path + "': " + in->geterror();
        return std::nullopt;
    }
    return img;
}

std::optional<FloatImage> ReadFloatImage(const std::string &path, std::string *error) {
    auto in = OIIO::ImageInput::open(path);
    if (!in) {
        if (error) *error = "cannot read '" + path + "': " + OIIO::geterror();
        return std::nullopt;
    }
    const OIIO::ImageSpec &spec = in->spec();
    FloatImage img;
    img.width = spec.width;
    img.height = spec.height;
    img.channels = spec.channelnames;
    img.data.resize(size_t(spec.width) * spec.height * spec.nchannels);
    if (!in->read_image(0, 0, 0, spec.nchannels, OIIO::TypeDesc::FLOAT, img.data.data())) {
        if (error) *error = "cannot read '" + path + "': " + in->geterror();
        return std::nullopt;
    }
    for (const OIIO::ParamValue &p : spec.extra_attribs) {
        if (p.type() == OIIO::TypeDesc::STRING) {
            img.attributes.emplace_back(p.name().string(), p.get_string());
        }
    }
    return img;
}

std::string DrawText(Image8 &image, int x, int y, std::string_view text, const TextStyle &style,
                     TextAlign align) {
    OIIO::ImageSpec spec = Spec8(image);
    OIIO::ImageBuf buf(spec, image.pixels.data());  // wraps our pixels: drawn in place
    float color[4] = {style.color.r, style.color.g, style.color.b, 1.0f};
    OIIO::ImageBufAlgo::TextAlignX ax =
        align == TextAlign::Left     ? OIIO::ImageBufAlgo::TextAlignX::Left
        : align == TextAlign::Center ? OIIO::ImageBufAlgo::TextAlignX::Center
                                     : OIIO::ImageBufAlgo::TextAlignX::Right;
    bool ok = OIIO::ImageBufAlgo::render_text(
        buf, x, y, OIIO::string_view(text.data(), text.size()), style.size, style.font,
        OIIO::cspan<float>(color, image.channels), ax, OIIO::ImageBufAlgo::TextAlignY::Top, 0,
        OIIO::ROI(), 1);
    if (!ok) return "cannot draw text with font '" + style.font + "': " + buf.geterror();
    return {};
}

glm::ivec2 TextSize(std::string_view text, const TextStyle &style) {
    OIIO::ROI roi = OIIO::ImageBufAlgo::text_size(OIIO::string_view(text.data(), text.size()),
                                                  style.size, style.font);
    if (!roi.defined()) return {-1, -1};
    return {roi.width(), roi.height()};
}

const Api kApi{kAbiVersion, EncodePng,      EncodeJpeg, EncodeExr,
               ReadImage8,  ReadFloatImage, DrawText,   TextSize};

}  // namespace

}  // namespace coniectura::render::codec

extern "C" __attribute__((visibility("default"))) const coniectura::render::codec::Api *
coniectura_codec_api() {
    return &coniectura::render::codec::kApi;
}
