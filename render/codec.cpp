#include "render/codec.h"

#include <atomic>
#include <mutex>

#include "core/base/module.h"

namespace coniectura::render::codec {

namespace {

std::once_flag gOnce;
const Api *gApi = nullptr;
std::string gError;
std::atomic<bool> gLoaded{false};

}  // namespace

const Api *Load(std::string *error) {
    std::call_once(gOnce, [] {
        auto api = static_cast<const Api *>(
            base::LoadModule(CONIECTURA_CODEC_FILE, CONIECTURA_CODEC_MODULE, kEntryPoint, &gError));
        if (api && api->abiVersion != kAbiVersion) {
            api = nullptr;
            gError = "libconiectura_codec.so is not the module of this build";
        }
        gApi = api;
        gLoaded = api != nullptr;
    });
    if (!gApi && error) {
        *error = "the image codec module (OpenImageIO) cannot be loaded; " + gError;
    }
    return gApi;
}

bool Loaded() {
    return gLoaded;
}  // not through Load(): asking must not load it

}  // namespace coniectura::render::codec
