// The file and asset functions: their table, their compile step (a member of
// the compiler, for its diagnostics and choice sites) and their evaluation.
#include "core/eval/builtins_files.h"

#include <algorithm>
#include <cmath>
#include <fstream>

#include "core/eval/assets.h"
#include "core/eval/compiler.h"
#include "core/eval/run.h"

namespace coniectura::eval {

namespace {

constexpr FileFunctionSignature kFileFunctions[] = {
    {"fileRandom", FileFunctionId::FileRandom, 1, 1, "fileRandom(searchQuery)"},
    {"fileSearch", FileFunctionId::FileSearch, 1, 1, "fileSearch(searchQuery)"},
    {"filesSearch", FileFunctionId::FilesSearch, 1, 1, "filesSearch(searchQuery)"},
    {"fileName", FileFunctionId::FileName, 1, 1, "fileName(filePath)"},
    {"fileBasename", FileFunctionId::FileBasename, 1, 1, "fileBasename(filePath)"},
    {"fileDirectory", FileFunctionId::FileDirectory, 1, 1, "fileDirectory(filePath)"},
    {"fileExtension", FileFunctionId::FileExtension, 1, 1, "fileExtension(filePath)"},
    {"fileExists", FileFunctionId::FileExists, 1, 1, "fileExists(filePath)"},
    {"assetInfo", FileFunctionId::AssetInfo, 2, 2, "assetInfo(filePath, sx|sy|sz|tx|ty|tz)", 1},
    {"imageInfo", FileFunctionId::ImageInfo, 2, 2, "imageInfo(filePath, sx|sy)", 1},
    {"assetBestSize", FileFunctionId::AssetBestSize, 4, 4,
     "assetBestSize(searchQuery, xSize, ySize, zSize)"},
    {"assetBestRatio", FileFunctionId::AssetBestRatio, 2, 2,
     "assetBestRatio(searchQuery, xyz|xy|xz|yz)", 1},
    {"imageBestRatio", FileFunctionId::ImageBestRatio, 2, 2,
     "imageBestRatio(searchQuery, xy|xz|yz)", 1},
};

// The selector keywords a function's selector argument takes.
std::vector<std::string_view> Selectors(FileFunctionId id) {
    switch (id) {
    case FileFunctionId::AssetInfo: return {"sx", "sy", "sz", "tx", "ty", "tz"};
    case FileFunctionId::ImageInfo: return {"sx", "sy"};
    case FileFunctionId::AssetBestRatio: return {"xyz", "xy", "xz", "yz"};
    case FileFunctionId::ImageBestRatio: return {"xy", "xz", "yz"};
    default: return {};
    }
}

}  // namespace

const FileFunctionSignature *FindFileFunction(std::string_view name) {
    for (const FileFunctionSignature &f : kFileFunctions) {
        if (f.name == name) return &f;
    }
    return nullptr;
}

namespace compile_detail {

CExpr Compiler::CompileFileFunction(const FileFunctionSignature &f, const Expr &e, int32_t u,
                                    const Scope &scope) {
    CExpr out;
    out.loc = e.loc;
    out.op = ExprOp::FileFunction;
    out.sub = static_cast<uint16_t>(f.id);
    out.literal = units_[u].dir.string();
    int arity = static_cast<int>(e.args.size());
    if (arity < f.minArgs || arity > f.maxArgs) {
        sink_.Error(e.loc, std::string(f.name) + "() takes " + ArityText(f.minArgs, f.maxArgs) +
                               " (" + std::string(f.usage) + "), found " + std::to_string(arity));
        return out;
    }
    if (scope.sample) {
        sink_.Error(e.loc, std::string(f.name) +
                               "() reads files: it has no meaning in a "
                               "condition on a derived sample");
        return out;
    }
    if (f.id == FileFunctionId::FilesSearch) {
        sink_.Error(e.loc,
                    "filesSearch() is not supported yet (CGA reference: it returns an array, "
                    "and arrays do not evaluate yet); fileSearch() returns the same files as a "
                    "string list");
        return out;
    }
    for (int i = 0; i < arity; ++i) {
        const Expr &a = *e.args[i];
        if (i != f.selector) {
            out.kids.push_back(CompileExpr(a, u, scope));
            continue;
        }
        // A selector: a bare keyword (CGA) or its name as a string.
        std::vector<std::string_view> keys = Selectors(f.id);
        std::string k = a.kind == Expr::Kind::Name || a.kind == Expr::Kind::String ? a.text : "";
        if (std::find(keys.begin(), keys.end(), k) == keys.end()) {
            std::string list;
            for (std::string_view s : keys) list += (list.empty() ? "" : ", ") + std::string(s);
            sink_.Error(a.loc, std::string(f.name) + "(): expected a selector (" + list + ")");
        }
        CExpr lit;
        lit.loc = a.loc;
        lit.literal = k;
        out.kids.push_back(std::move(lit));
    }
    // fileRandom of a literal query: a choice site with one branch per file,
    // so the frequencies of the files drawn reach the tables.
    const Expr &q = *e.args[0];
    if (f.id == FileFunctionId::FileRandom && q.kind == Expr::Kind::String) {
        const std::vector<std::string> &files = Library().Search(q.text, units_[u].dir.string());
        if (files.empty()) {
            sink_.Warning(q.loc, "fileRandom(): no file matches '" + q.text +
                                     "' in the rule file's folder or the asset roots");
        } else {
            std::vector<double> p(files.size(), 1.0 / static_cast<double>(files.size()));
            out.site = AddSite(e.loc, false, std::move(p), files, scope.owner);
        }
    }
    return out;
}

}  // namespace compile_detail

namespace detail {

namespace {

std::string FileName(const std::string &p) {
    size_t slash = p.find_last_of("/\\");
    return slash == std::string::npos ? p : p.substr(slash + 1);
}

std::string FileExtension(const std::string &p) {
    std::string name = FileName(p);
    size_t dot = name.rfind('.');
    return dot == std::string::npos || dot == 0 ? std::string() : name.substr(dot);
}

// The pixel size of a PNG or JPEG image, read from its header; false when
// the file is neither.
bool ImageSize(const std::string &path, double &w, double &h) {
    std::ifstream in(path, std::ios::binary);
    std::vector<unsigned char> b(64 * 1024);
    in.read(reinterpret_cast<char *>(b.data()), static_cast<std::streamsize>(b.size()));
    b.resize(static_cast<size_t>(in.gcount()));
    auto be = [&](size_t i, int n) {
        uint32_t v = 0;
        for (int k = 0; k < n; ++k) v = (v << 8) | b[i + k];
        return static_cast<double>(v);
    };
    static constexpr unsigned char kPng[] = {0x89, 'P', 'N', 'G', '\r', '\n', 0x1a, '\n'};
    if (b.size() >= 24 && std::equal(kPng, kPng + 8, b.begin())) {
        w = be(16, 4), h = be(20, 4);
        return true;
    }
    if (b.size() < 4 || b[0] != 0xFF || b[1] != 0xD8) return false;
    // JPEG: the frame header (SOF0 to SOF15 but DHT, JPG and DAC) holds the size.
    for (size_t i = 2; i + 9 < b.size();) {
        if (b[i] != 0xFF) return false;
        unsigned char m = b[i + 1];
        if (m >= 0xC0 && m <= 0xCF && m != 0xC4 && m != 0xC8 && m != 0xCC) {
            h = be(i + 5, 2), w = be(i + 7, 2);
            return true;
        }
        i += 2 + static_cast<size_t>(be(i + 2, 2));
    }
    return false;
}

int AxisOf(const std::string &selector) {
    return selector[1] == 'x' ? 0 : selector[1] == 'y' ? 1 : 2;
}

// The scope's axes a ratio selector names ("xy": 0 and 1).
std::vector<int> RatioAxes(const std::string &selector) {
    std::vector<int> axes;
    for (char c : selector) axes.push_back(c - 'x');
    return axes;
}

// How far the proportions of `size` are from those of `target` on `axes`:
// the sum of |log| differences of each pair's ratio; pairs with a zero size
// are left out.
double RatioDistance(const glm::dvec3 &size, const glm::dvec3 &target,
                     const std::vector<int> &axes) {
    double d = 0;
    for (size_t i = 0; i < axes.size(); ++i) {
        for (size_t j = i + 1; j < axes.size(); ++j) {
            int a = axes[i], b = axes[j];
            if (size[a] <= 0 || size[b] <= 0 || target[a] <= 0 || target[b] <= 0) continue;
            d += std::abs(std::log(size[a] / size[b]) - std::log(target[a] / target[b]));
        }
    }
    return d;
}

}  // namespace

Value Evaluator::FileFunction(const CExpr &e, Shape &s, const Frame &f) {
    const AssetLibrary &lib = *prog_.library;
    const std::string &folder = std::get<std::string>(e.literal);
    auto str = [&](size_t i) {
        Value v = Eval(e.kids[i], s, f);
        if (const std::string *p = std::get_if<std::string>(&v)) return *p;
        Fail(e.kids[i].loc, std::string("expected a string, found a ") + TypeName(v));
    };
    auto asset = [&](const std::string &path) -> const Asset * {
        AssetLibrary::Lookup l = lib.Get(path, folder);
        if (l.asset) return l.asset.get();
        if (!l.missing) Fail(e.loc, l.error);
        WarnOnce(warnings, e.loc, l.error);
        return nullptr;
    };
    // The best of the files matching a query by a distance (ties: the first).
    auto best = [&](const std::string &query, auto &&distance) -> Value {
        std::string found;
        double bestD = INFINITY;
        for (const std::string &file : lib.Search(query, folder)) {
            double d = distance(file);
            if (d < bestD) bestD = d, found = file;
        }
        return found;
    };
    switch (static_cast<FileFunctionId>(e.sub)) {
    case FileFunctionId::FileRandom: {
        const std::vector<std::string> &files = lib.Search(str(0), folder);
        if (files.empty()) return std::string();
        size_t i =
            std::min(files.size() - 1,
                     static_cast<size_t>(s.rng.Uniform() * static_cast<double>(files.size())));
        if (choices_ && e.site >= 0) choices_->push_back({e.site, static_cast<int32_t>(i)});
        return files[i];
    }
    case FileFunctionId::FileSearch: {
        std::string list;
        for (const std::string &file : lib.Search(str(0), folder)) list += file + ";";
        return list;
    }
    case FileFunctionId::FileName: return FileName(str(0));
    case FileFunctionId::FileBasename: {
        std::string name = FileName(str(0));
        return name.substr(0, name.size() - FileExtension(name).size());
    }
    case FileFunctionId::FileDirectory: {
        std::string p = str(0);
        return p.substr(0, p.size() - FileName(p).size());
    }
    case FileFunctionId::FileExtension: return FileExtension(str(0));
    case FileFunctionId::FileExists: {
        std::string p = str(0), error;
        bool missing = false;
        if (p.rfind("builtin:", 0) == 0) return BuiltinAsset(p) != nullptr;
        return !lib.Resolve(p, folder, error, missing).empty();
    }
    case FileFunctionId::AssetInfo: {
        const Asset *a = asset(str(0));
        const std::string &sel = std::get<std::string>(e.kids[1].literal);
        if (!a) return 0.0;
        return sel[0] == 's' ? a->size[AxisOf(sel)] : a->origin[AxisOf(sel)];
    }
    case FileFunctionId::ImageInfo: {
        std::string p = str(0), error;
        bool missing = false;
        std::string resolved = lib.Resolve(p, folder, error, missing);
        if (resolved.empty()) {
            if (!missing) Fail(e.loc, error);
            WarnOnce(warnings, e.loc, error);
            return 0.0;
        }
        double w = 0, h = 0;
        if (!ImageSize(resolved, w, h))
            Fail(e.loc, "imageInfo(): '" + p + "' is not a PNG or JPEG image");
        return std::get<std::string>(e.kids[1].literal) == "sx" ? w : h;
    }
    case FileFunctionId::AssetBestSize: {
        glm::dvec3 target(Num(e.kids[1], s, f, "assetBestSize() xSize"),
                          Num(e.kids[2], s, f, "assetBestSize() ySize"),
                          Num(e.kids[3], s, f, "assetBestSize() zSize"));
        return best(str(0), [&](const std::string &file) -> double {
            const Asset *a = asset(file);
            if (!a) return INFINITY;
            glm::dvec3 d = a->size - target;
            return glm::dot(d, d);
        });
    }
    case FileFunctionId::AssetBestRatio: {
        std::vector<int> axes = RatioAxes(std::get<std::string>(e.kids[1].literal));
        return best(str(0), [&](const std::string &file) -> double {
            const Asset *a = asset(file);
            return a ? RatioDistance(a->size, s.scope.size, axes) : INFINITY;
        });
    }
    case FileFunctionId::ImageBestRatio: {
        std::vector<int> axes = RatioAxes(std::get<std::string>(e.kids[1].literal));
        return best(str(0), [&](const std::string &file) -> double {
            std::string error;
            bool missing = false;
            std::string resolved = lib.Resolve(file, folder, error, missing);
            double w = 0, h = 0;
            if (resolved.empty() || !ImageSize(resolved, w, h)) return INFINITY;
            glm::dvec3 size(0.0);
            size[axes[0]] = w, size[axes[1]] = h;
            return RatioDistance(size, s.scope.size, axes);
        });
    }
    case FileFunctionId::FilesSearch: break;
    }
    Fail(e.loc, "internal error: unknown file function");
}

}  // namespace detail

}  // namespace coniectura::eval
