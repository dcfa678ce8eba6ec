#include "core/export/texture_files.h"

#include <filesystem>
#include <optional>
#include <system_error>

namespace coniectura::exporter {

std::string TextureFiles::NameFor(const std::string &path) {
    for (const auto &[source, name] : files_)
        if (source == path) return name;
    const std::string base = std::filesystem::path(path).filename().string();
    std::string name = "textures/" + base;
    for (int n = 1;; ++n) {
        bool taken = false;
        for (const auto &file : files_) taken = taken || file.second == name;
        if (!taken) break;
        name = "textures/" + std::to_string(n) + "_" + base;
    }
    files_.emplace_back(path, name);
    return name;
}

std::string CopyTextures(const std::vector<std::pair<std::string, std::string>> &files,
                         const std::string &dir, base::AtomicFiles &out) {
    namespace fs = std::filesystem;
    for (const auto &[source, name] : files) {
        const fs::path to = fs::path(dir) / name;
        std::error_code ec;
        fs::create_directories(to.parent_path(), ec);
        if (ec) return "cannot make '" + to.parent_path().string() + "': " + ec.message();
        std::string reason;
        std::optional<std::string> bytes = base::ReadFile(source, &reason);
        if (!bytes) return "cannot copy texture '" + source + "': " + reason;
        if (std::string error = out.Add(to.string(), *bytes); !error.empty()) return error;
    }
    return {};
}

}  // namespace coniectura::exporter
