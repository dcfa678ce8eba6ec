#pragma once

// The file and asset functions of CGA (fileRandom, fileSearch, fileName,
// assetInfo, imageInfo, assetBestSize, …): a table of their own beside the
// built-in functions of op_table.cpp, compiled to ExprOp::FileFunction and
// evaluated by the derivation only (they read files: never in conditions on
// derived samples). Every path they read resolves as i()'s do, inside the
// rule file's folder and the asset roots (AssetLibrary).

#include <cstdint>
#include <string_view>

namespace coniectura::eval {

enum class FileFunctionId : uint16_t {
    FileRandom,      // fileRandom(query): one matching file, drawn from the shape's stream
    FileSearch,      // fileSearch(query): the matching files, each followed by ';'
    FilesSearch,     // filesSearch(query): an array: not evaluated yet
    FileName,        // fileName(path): "dir/a.b.obj" -> "a.b.obj"
    FileBasename,    // fileBasename(path): -> "a.b"
    FileDirectory,   // fileDirectory(path): -> "dir/"
    FileExtension,   // fileExtension(path): -> ".obj"
    FileExists,      // fileExists(path): inside the roots and there
    AssetInfo,       // assetInfo(path, sx|sy|sz|tx|ty|tz)
    ImageInfo,       // imageInfo(path, sx|sy): pixels (PNG, JPEG)
    AssetBestSize,   // assetBestSize(query, sx, sy, sz)
    AssetBestRatio,  // assetBestRatio(query, xyz|xy|xz|yz)
    ImageBestRatio,  // imageBestRatio(query, xy|xz|yz)
};

struct FileFunctionSignature {
    std::string_view name;
    FileFunctionId id;
    int minArgs, maxArgs;
    std::string_view usage;
    int selector = -1;  // the argument that is a selector keyword (sx, xy…), if any
};

[[nodiscard]] const FileFunctionSignature *FindFileFunction(std::string_view name);

}  // namespace coniectura::eval
