#pragma once

// Geometry assets and the files rules may name: where they are looked for
// (the rule file's folder, then the asset roots), what is refused (anything
// outside them), and the readers (Wavefront OBJ with its MTL, glTF 2.0 .glb
// and .gltf, the built-in assets).

#include <map>
#include <memory>
#include <mutex>
#include <string>
#include <vector>

#include "core/eval/program.h"

namespace coniectura::eval {

// Resolves a path written in a rule file: first against the rule file's
// folder, then against each asset root. A path that leaves all of them (`..`,
// absolute paths elsewhere, symlinks out) is refused. Returns the canonical
// path, or an empty string with `error` set; `missing` tells a file that is
// simply not there (a warning in CGA) from a refused path (an error).
[[nodiscard]] std::string ResolveAssetPath(const std::string &written, const std::string &ruleDir,
                                           const std::vector<std::string> &roots,
                                           std::string &error, bool *missing = nullptr);

// Loads the asset file at `path` by its extension (.obj, .glb, .gltf) as
// planar polygons normalised to its bounding box. Returns nothing with `error`
// set ("file: …", with the line where the reader says) when the file is
// unreadable, malformed or has no faces.
// `name` is the path as written in the rules, recorded in exports so that
// they do not depend on where the project is checked out. The files the
// asset names (MTL, glTF buffers and images) must lie in `roots` (the rule
// file's folder and the asset roots) and be regular files within
// base::kMaxInputFileBytes, as the asset itself, or the asset is refused.
[[nodiscard]] std::shared_ptr<const Asset> LoadAssetFile(const std::string &path,
                                                         const std::string &name,
                                                         const std::vector<std::string> &roots,
                                                         std::string &error);

// The built-in asset `name` ("builtin:cube", "builtin:cube:notex"), or
// nothing when there is none of that name.
[[nodiscard]] std::shared_ptr<const Asset> BuiltinAsset(const std::string &name);

// Whether a wildcard pattern (`*` any run of characters, `/` included; `?`
// one character) matches all of `text`.
bool WildcardMatch(const std::string &pattern, const std::string &text);

// The assets and files a program reads while it runs (computed i() paths,
// the file functions). Shared by every thread deriving the program: the
// caches lock, so each file is read once and every lookup gives the same
// answer whatever the order of the samples.
class AssetLibrary {
  public:
    // `roots`: the asset roots beyond a rule file's folder; `objectDatabase`:
    // a folder whose `assets/` subfolder is searched too (Coniectura's own).
    AssetLibrary(std::vector<std::string> roots, std::string objectDatabase);

    struct Lookup {
        std::shared_ptr<const Asset> asset;  // null: see `missing` and `error`
        bool missing = false;                // not found (CGA warns and goes on)
        std::string error;                   // why there is no asset
    };
    // The asset a rule file in `ruleDir` names `written`, loaded once.
    Lookup Get(const std::string &written, const std::string &ruleDir) const;

    // The file `written` resolves to (canonical), or empty with `error` and
    // `missing` set as ResolveAssetPath does.
    std::string Resolve(const std::string &written, const std::string &ruleDir, std::string &error,
                        bool &missing) const;

    // fileSearch: the files matching `query` (whitespace-separated wildcard
    // patterns, all of which must match), as paths i() resolves from
    // `ruleDir`: relative to the rule file's folder, an asset root, or the
    // object database. Sorted, without duplicates.
    const std::vector<std::string> &Search(const std::string &query,
                                           const std::string &ruleDir) const;

  private:
    const std::vector<std::string> &Listing(const std::string &base,
                                            const std::string &prefix) const;

    std::vector<std::string> roots_;
    std::string objectDatabase_;
    mutable std::mutex mu_;
    mutable std::map<std::string, Lookup> assets_;                      // ruleDir \n written
    mutable std::map<std::string, std::vector<std::string>> listings_;  // folder: files
    mutable std::map<std::string, std::vector<std::string>> searches_;  // ruleDir \n query
};

}  // namespace coniectura::eval
