#include "sampler/chunk_files.h"

#include <cstdio>
#include <fstream>
#include <string_view>
#include <unordered_set>

#include "core/base/file_util.h"

namespace coniectura::sampler {

namespace {

std::string ChunkPath(const std::string &dir, int64_t index, const char *extension) {
    char name[40];
    std::snprintf(name, sizeof name, "chunk-%08lld.%s", static_cast<long long>(index), extension);
    return dir + "/" + name;
}

}  // namespace

ChunkFileSink::ChunkFileSink(std::string dir, int64_t chunkSamples,
                             std::vector<std::string> columns)
    : dir_(std::move(dir)), chunkSamples_(chunkSamples), columns_(std::move(columns)) {}

std::string ChunkFileSink::Path(int64_t index, const char *extension) const {
    return ChunkPath(dir_, index, extension);
}

bool ChunkFileSink::Resume(SampleChunk &chunk) {
    std::optional<std::string> json = base::ReadFile(Path(chunk.index, "json"));
    if (!json) return false;
    std::optional<std::string> csv = base::ReadFile(Path(chunk.index, "csv"));
    if (!csv || !base::ReadFile(Path(chunk.index, "forms"))) return false;
    Aggregate aggregate = chunk.aggregate;
    std::string error;
    if (!aggregate.FromJson(*json, error)) return false;
    base::DiagnosticSink sink;
    std::optional<std::vector<SampleRow>> rows =
        ParseSampleRows(*csv, Path(chunk.index, "csv"), columns_, sink);
    if (!rows) return false;
    chunk.aggregate = std::move(aggregate);
    chunk.rows = std::move(*rows);
    return true;
}

std::string ChunkFileSink::Take(const SampleChunk &chunk, bool resumed) {
    ++taken_;
    for (const SampleRow &r : chunk.rows) {
        if (r.status == SampleStatus::Ok) accepted_.emplace_back(r.index, r.seed);
    }
    if (resumed) {
        ++resumed_;
        return "";
    }
    std::string rows, forms;
    for (const SampleRow &r : chunk.rows) AppendSampleRow(r, rows);
    FormLedger().Take(chunk, &forms);  // every form of the chunk: no earlier chunk is known
    // The aggregate last: a chunk counts as done only once it exists.
    std::string err = base::WriteFileAtomic(Path(chunk.index, "csv"), rows);
    if (err.empty()) err = base::WriteFileAtomic(Path(chunk.index, "forms"), forms);
    if (err.empty())
        err = base::WriteFileAtomic(Path(chunk.index, "json"), chunk.aggregate.ToJson());
    return err;
}

std::string ChunkedSamplesCsv(const std::string &dir, int64_t count,
                              const std::vector<std::string> &columns) {
    std::string out = SamplesHeader(columns);
    for (int64_t k = 0; k < count; ++k)
        out += base::ReadFile(ChunkPath(dir, k, "csv")).value_or("");
    return out;
}

}  // namespace coniectura::sampler

namespace coniectura::sampler {

std::string WriteChunkedForms(const std::string &dir, int64_t count, const std::string &path) {
    std::string tmp = path + ".tmp";
    std::ofstream out(tmp, std::ios::binary);
    out << CsvHeader(FormsSchema());
    // A form's rows are consecutive in a chunk's file and begin with its id.
    std::unordered_set<std::string> written;
    for (int64_t k = 0; k < count; ++k) {
        std::string text = base::ReadFile(ChunkPath(dir, k, "forms")).value_or("");
        std::string_view block;
        bool keep = false;
        for (size_t at = 0; at < text.size();) {
            size_t end = text.find('\n', at);
            end = end == std::string::npos ? text.size() : end + 1;
            std::string_view line(text.data() + at, end - at);
            std::string_view id = line.substr(0, line.find(','));
            if (id != block) {
                block = id;
                keep = written.insert(std::string(id)).second;
            }
            if (keep) out << line;
            at = end;
        }
    }
    out.close();
    if (!out || std::rename(tmp.c_str(), path.c_str()) != 0) {
        std::remove(tmp.c_str());
        return "cannot write " + path;
    }
    return "";
}

}  // namespace coniectura::sampler
