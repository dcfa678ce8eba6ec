// `study run --shard I/N` and `study merge`: a study spread over the tasks of
// a job array (or MPI ranks) and put together again. Chunk k of a study is the
// same bytes whoever samples it, so merging is gathering chunk files and
// resuming: the resumed run takes every chunk it finds, samples any it needs
// that no shard made, and writes what a single run writes.

#include <algorithm>
#include <charconv>
#include <cstdlib>
#include <filesystem>
#include <iostream>
#include <memory>
#include <optional>
#include <thread>

#include "core/base/file_util.h"
#include "studies/ranks.h"
#include "studies/study_runner.h"

namespace coniectura::studies {

namespace fs = std::filesystem;

namespace {

constexpr int kExitUsage = 64, kExitData = 65, kExitIo = 74;

// A shard folder's chunk files, checked against the first folder's inputs.
struct ShardFolder {
    std::string chunks, fingerprint, study;
};

std::optional<ShardFolder> ReadShardFolder(const std::string &dir) {
    ShardFolder f{dir + "/.chunks", "", ""};
    std::optional<std::string> fp = base::ReadFile(f.chunks + "/fingerprint");
    std::optional<std::string> study = base::ReadFile(f.chunks + "/study");
    if (!fp || !study || study->empty()) {
        std::cerr << "coniectura study merge: " << dir
                  << " holds no shard (expected the chunk files of `coniectura study run "
                     "--shard I/N -o "
                  << dir << "` in " << f.chunks << ")\n";
        return std::nullopt;
    }
    f.fingerprint = *fp;
    // The study as the shard was given it, when that names the same file from
    // here (so the tables name it alike), else its absolute path.
    size_t eol = study->find('\n');
    std::string given = study->substr(0, eol);
    std::string absolute = eol == std::string::npos ? given : study->substr(eol + 1);
    if (!absolute.empty() && absolute.back() == '\n') absolute.pop_back();
    std::error_code ec;
    f.study = absolute.empty() || fs::equivalent(given, absolute, ec) ? given : absolute;
    return f;
}

// Copies the chunk files of `from` missing in `to`; a chunk present in both
// must be the same bytes (it is, for shards of the same inputs).
bool Gather(const ShardFolder &from, const std::string &to) {
    std::error_code ec;
    for (const fs::directory_entry &e : fs::directory_iterator(from.chunks, ec)) {
        std::string name = e.path().filename().string();
        if (name.rfind("chunk-", 0) != 0 || name.find(".tmp") != std::string::npos) continue;
        fs::path target = fs::path(to) / name;
        std::optional<std::string> bytes = base::ReadFile(e.path().string());
        if (!bytes) {
            std::cerr << "coniectura study merge: cannot read " << e.path().string() << '\n';
            return false;
        }
        if (fs::exists(target)) {
            if (base::ReadFile(target.string()) != bytes) {
                std::cerr << "coniectura study merge: " << e.path().string() << " differs from "
                          << target.string() << ": the shards do not come from one study\n";
                return false;
            }
            continue;
        }
        std::string err = base::WriteFileAtomic(target.string(), *bytes);
        if (!err.empty()) {
            std::cerr << "coniectura study merge: " << err << '\n';
            return false;
        }
    }
    if (ec) {
        std::cerr << "coniectura study merge: cannot list " << from.chunks << ": " << ec.message()
                  << '\n';
        return false;
    }
    return true;
}

}  // namespace

std::optional<std::pair<int, int>> ParseShard(const std::string &text) {
    size_t slash = text.find('/');
    if (slash == std::string::npos) return std::nullopt;
    int i = -1, n = 0;
    const char *b = text.data(), *m = b + slash, *e = b + text.size();
    auto [p1, ec1] = std::from_chars(b, m, i);
    auto [p2, ec2] = std::from_chars(m + 1, e, n);
    if (ec1 != std::errc() || p1 != m || ec2 != std::errc() || p2 != e) return std::nullopt;
    if (n < 1 || n > 1'000'000 || i < 0 || i >= n) return std::nullopt;
    return std::pair{i, n};
}

int MergeShards(const std::vector<std::string> &dirs, RunOptions options) {
    std::vector<ShardFolder> shards;
    for (const std::string &dir : dirs) {
        std::optional<ShardFolder> f = ReadShardFolder(dir);
        if (!f) return kExitData;
        if (!shards.empty() &&
            (f->fingerprint != shards[0].fingerprint || f->study != shards[0].study)) {
            std::cerr << "coniectura study merge: " << dir << " holds shards of other inputs than "
                      << dirs[0] << " (" << f->study << " against " << shards[0].study << ")\n";
            return kExitData;
        }
        shards.push_back(std::move(*f));
    }
    if (options.output.empty()) options.output = dirs[0];
    std::string to = options.output + "/.chunks";
    // An output folder holding chunks of other inputs is not merged into.
    std::optional<std::string> held = base::ReadFile(to + "/fingerprint");
    if (held && *held != shards[0].fingerprint) {
        std::cerr << "coniectura study merge: " << options.output
                  << " holds chunks of other inputs than the shards; merge into another folder\n";
        return kExitData;
    }
    std::error_code ec;
    fs::create_directories(to, ec);
    if (ec) {
        std::cerr << "coniectura study merge: cannot create " << to << ": " << ec.message() << '\n';
        return kExitIo;
    }
    for (const ShardFolder &f : shards) {
        if (fs::equivalent(f.chunks, to, ec)) continue;
        if (!Gather(f, to)) return kExitIo;
    }
    std::string err = base::WriteFileAtomic(to + "/fingerprint", shards[0].fingerprint);
    if (!err.empty()) {
        std::cerr << "coniectura study merge: " << err << '\n';
        return kExitIo;
    }
    options.resume = true;
    options.shardIndex = options.shardCount = 0;
    return RunStudy(shards[0].study, options);
}

int RunStudyOnRanks(const std::string &studyPath, RunOptions options, int argc, char **argv) {
    std::string error;
    std::unique_ptr<Ranks> ranks = JoinRanks(argc, argv, &error);
    if (!ranks) {
        std::cerr << "coniectura study: started on several MPI ranks, but " << error << '\n';
        return kExitUsage;
    }
    const int rank = ranks->Rank(), size = ranks->Size();
    if (options.shardCount > 0) {
        if (rank == 0) std::cerr << "coniectura study: --shard and mpirun exclude each other\n";
        return kExitUsage;
    }
    // Ranks sharing a machine share its cores.
    if (options.threads < 0) {
        const char *local = std::getenv("OMPI_COMM_WORLD_LOCAL_SIZE");
        int perMachine = local ? std::max(1, std::atoi(local)) : 1;
        options.threads =
            std::max(1, static_cast<int>(std::thread::hardware_concurrency()) / perMachine);
    }
    // Rank 0 alone empties (or, resuming, checks) the output before any rank writes.
    int code = ranks->MaxOf(rank == 0 ? OpenStudyOutput(studyPath, options) : 0);
    if (code != 0) return code;
    RunOptions shard = options;
    shard.shardIndex = rank;
    shard.shardCount = size;
    shard.quiet = options.quiet || rank > 0;
    shard.json = false;
    code = ranks->MaxOf(RunStudy(studyPath, shard));
    if (code != 0 || rank > 0) return code;
    options.resume = true;
    options.threads = -1;  // the other ranks are done: all of this machine's cores
    return RunStudy(studyPath, options);
}

}  // namespace coniectura::studies
