#pragma once

// Modules: parts of the project linked into shared objects of their own and
// loaded on first use (dlopen), so that a process maps heavy dependencies
// (OpenImageIO, MPI) only when it needs them.

#include <string>

namespace coniectura::base {

// Loads the module `fileName` and returns what its C entry point
// `entryPoint` (a function taking nothing and returning a pointer) returns.
// Looks beside the running executable first (a copied or installed tree),
// then at `buildPath` (where this build put it). On failure, nullptr and, in
// *error, every place it looked and what the loader said there. The module
// is never unloaded.
const void *LoadModule(const std::string &fileName, const std::string &buildPath,
                       const char *entryPoint, std::string *error);

}  // namespace coniectura::base
