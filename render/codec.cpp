#include "render/codec.h"

#include <dlfcn.h>

#include <atomic>
#include <filesystem>
#include <mutex>
#include <system_error>

namespace coniectura::render::codec {

namespace {

struct Module {
    const Api *api = nullptr;
    std::string error;
};

// Where the module may be: beside the running executable (a copied or
// installed tree), then where this build put it.
std::vector<std::string> Candidates() {
    std::vector<std::string> out;
    std::error_code ec;
    std::filesystem::path exe = std::filesystem::read_symlink("/proc/self/exe", ec);
    if (!ec) out.push_back((exe.parent_path() / CONIECTURA_CODEC_FILE).string());
    out.push_back(CONIECTURA_CODEC_MODULE);
    return out;
}

Module Open() {
    Module m;
    std::string tried;
    for (const std::string &path : Candidates()) {
        if (!std::filesystem::exists(path)) {
            tried += "\n  " + path + ": no such file";
            continue;
        }
        void *handle = dlopen(path.c_str(), RTLD_NOW | RTLD_LOCAL);
        if (!handle) {
            tried += "\n  " + path + ": " + dlerror();
            continue;
        }
        auto entry = reinterpret_cast<const Api *(*)()>(dlsym(handle, kEntryPoint));
        const Api *api = entry ? entry() : nullptr;
        if (!api || api->abiVersion != kAbiVersion) {
            tried += "\n  " + path + ": not a codec module of this build";
            dlclose(handle);
            continue;
        }
        m.api = api;  // never unloaded: its functions are used until exit
        return m;
    }
    m.error = "the image codec module (OpenImageIO) cannot be loaded; looked at:" + tried;
    return m;
}

std::once_flag gOnce;
Module gModule;
std::atomic<bool> gLoaded{false};

}  // namespace

const Api *Load(std::string *error) {
    std::call_once(gOnce, [] {
        gModule = Open();
        gLoaded = gModule.api != nullptr;
    });
    if (!gModule.api && error) *error = gModule.error;
    return gModule.api;
}

bool Loaded() {
    return gLoaded;  // not through Load(): asking must not load it
}

}  // namespace coniectura::render::codec
