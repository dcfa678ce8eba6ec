// Images of the report: embedded as data URIs, or linked relative to the
// report's folder.

#include <algorithm>
#include <cctype>
#include <filesystem>

#include "core/base/file_util.h"
#include "reports/html.h"
#include "reports/report_internal.h"

namespace coniectura::reports::detail {

namespace {

namespace fs = std::filesystem;

std::string MimeType(const std::string &path) {
    std::string ext = fs::path(path).extension().string();
    std::transform(ext.begin(), ext.end(), ext.begin(),
                   [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
    if (ext == ".png") return "image/png";
    if (ext == ".jpg" || ext == ".jpeg") return "image/jpeg";
    if (ext == ".webp") return "image/webp";
    if (ext == ".gif") return "image/gif";
    if (ext == ".svg") return "image/svg+xml";
    return "";
}

// Width and height from a PNG's IHDR chunk, so the page reserves the image's
// space before it decodes; 0 when the file is not a PNG.
std::pair<uint32_t, uint32_t> PngSize(const std::string &bytes) {
    static const char kSignature[] = "\x89PNG\r\n\x1a\n";
    if (bytes.size() < 24 || bytes.compare(0, 8, kSignature, 8) != 0 ||
        bytes.compare(12, 4, "IHDR") != 0) {
        return {0, 0};
    }
    auto be32 = [&](size_t at) {
        uint32_t v = 0;
        for (size_t i = 0; i < 4; ++i) v = v << 8 | static_cast<unsigned char>(bytes[at + i]);
        return v;
    };
    return {be32(16), be32(20)};
}

// The file's path relative to the report's folder, as a URL path.
std::string RelativeUrl(const std::string &path, const ReportInput &input) {
    std::error_code ec;
    fs::path file = fs::absolute(path, ec);
    fs::path dir = fs::absolute(input.reportDir.empty() ? "." : input.reportDir, ec);
    fs::path rel = file.lexically_normal().lexically_relative(dir.lexically_normal());
    return UrlPath((rel.empty() ? file : rel).generic_string());
}

}  // namespace

std::string Figure(const ReportImage &image, const ReportInput &input, const std::string &cls) {
    std::string alt = image.alt.empty() ? image.caption : image.alt;
    std::string caption = Escape(image.caption);
    const bool embed = input.imageMode == ImageMode::Embed;
    const bool preview = embed && image.preview && !image.preview->bytes.empty();
    std::string mime = MimeType(image.path);
    std::optional<std::string> bytes;
    if (!preview) bytes = base::ReadFile(image.path);
    if (!preview && (!bytes || mime.empty())) {
        return "<figure class=\"" + Escape(cls) + "\"><p class=\"missing\" role=\"note\">" +
               (mime.empty() ? "Not an image format the report shows: " : "Image not available: ") +
               "<code>" + Escape(image.path) + "</code></p>" +
               (caption.empty() ? "" : "<figcaption>" + caption + "</figcaption>") + "</figure>";
    }
    std::string src, size, img;
    if (preview) {
        const ImagePreview &p = *image.preview;
        src = "data:" + p.mime + ";base64," + Base64(p.bytes);
        if (p.width > 0 && p.height > 0)
            size = " width=\"" + std::to_string(p.width) + "\" height=\"" +
                   std::to_string(p.height) + "\"";
    } else {
        src = embed ? "data:" + mime + ";base64," + Base64(*bytes) : RelativeUrl(image.path, input);
        auto [w, h] = PngSize(*bytes);
        if (w > 0 && h > 0)
            size = " width=\"" + std::to_string(w) + "\" height=\"" + std::to_string(h) + "\"";
    }
    img = "<img src=\"" + Escape(src) + "\" alt=\"" + Escape(alt) + "\"" + size + ">";
    if (preview) {
        // The embedded copy is smaller: the picture opens the full-size file.
        std::string href = Escape(RelativeUrl(image.path, input));
        img = "<a class=\"full\" href=\"" + href + "\">" + img + "</a>";
        caption += std::string(caption.empty() ? "" : " ") + "<a class=\"full-size\" href=\"" +
                   href + "\">full size</a>";
    }
    return "<figure class=\"" + Escape(cls) + "\">" + img +
           (caption.empty() ? "" : "<figcaption>" + caption + "</figcaption>") + "</figure>";
}

}  // namespace coniectura::reports::detail
