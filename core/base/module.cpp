#include "core/base/module.h"

#include <dlfcn.h>

#include <filesystem>
#include <system_error>
#include <vector>

namespace coniectura::base {

const void *LoadModule(const std::string &fileName, const std::string &buildPath,
                       const char *entryPoint, std::string *error) {
    std::vector<std::string> candidates;
    std::error_code ec;
    std::filesystem::path exe = std::filesystem::read_symlink("/proc/self/exe", ec);
    if (!ec) candidates.push_back((exe.parent_path() / fileName).string());
    if (candidates.empty() || candidates[0] != buildPath) candidates.push_back(buildPath);
    std::string tried;
    for (const std::string &path : candidates) {
        if (!std::filesystem::exists(path, ec)) {
            tried += "\n  " + path + ": no such file";
            continue;
        }
        void *handle = dlopen(path.c_str(), RTLD_NOW | RTLD_LOCAL);
        if (!handle) {
            tried += "\n  " + path + ": " + dlerror();
            continue;
        }
        auto entry = reinterpret_cast<const void *(*)()>(dlsym(handle, entryPoint));
        if (!entry) {
            tried += "\n  " + path + ": no " + entryPoint + "()";
            dlclose(handle);
            continue;
        }
        return entry();
    }
    if (error) *error = "looked at:" + tried;
    return nullptr;
}

}  // namespace coniectura::base
