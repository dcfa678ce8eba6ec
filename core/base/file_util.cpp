#include "core/base/file_util.h"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>
#include <cerrno>
#include <cstdio>
#include <cstring>

namespace coniectura::base {

std::string ByteLimitText(uint64_t bytes) {
    if (bytes >= (uint64_t{1} << 20) && bytes % (uint64_t{1} << 20) == 0)
        return std::to_string(bytes >> 20) + " MiB";
    if (bytes >= 1024 && bytes % 1024 == 0) return std::to_string(bytes >> 10) + " KiB";
    return std::to_string(bytes) + " bytes";
}

namespace {

// Why the open file `fd` is no input file ("" when it is one).
std::string StatProblem(const struct stat &st, uint64_t maxBytes) {
    if (S_ISDIR(st.st_mode)) return "is a directory";
    if (!S_ISREG(st.st_mode)) return "is not a regular file (a device, a pipe or a socket)";
    if (static_cast<uint64_t>(st.st_size) > maxBytes)
        return "is larger than the " + ByteLimitText(maxBytes) + " limit on input files";
    return {};
}

}  // namespace

std::string InputFileProblem(const std::string &path, uint64_t maxBytes) {
    struct stat st;
    if (::stat(path.c_str(), &st) != 0) return std::strerror(errno);
    return StatProblem(st, maxBytes);
}

std::optional<std::string> ReadFile(const std::string &path, std::string *reason,
                                    uint64_t maxBytes) {
    std::string why;
    std::optional<std::string> out;
    // O_NONBLOCK: opening a FIFO must not wait for a writer; the type is
    // checked on the open descriptor, so nothing can swap the file between.
    int fd = ::open(path.c_str(), O_RDONLY | O_CLOEXEC | O_NONBLOCK);
    struct stat st;
    if (fd < 0) {
        why = std::strerror(errno);
    } else if (::fstat(fd, &st) != 0) {
        why = std::strerror(errno);
    } else if (why = StatProblem(st, maxBytes); why.empty()) {
        std::string text;
        text.reserve(static_cast<size_t>(st.st_size));
        char buf[65536];
        for (;;) {
            ssize_t n = ::read(fd, buf, sizeof buf);
            if (n < 0 && errno == EINTR) continue;
            if (n < 0) {
                why = std::strerror(errno);
                break;
            }
            if (n == 0) {
                out = std::move(text);
                break;
            }
            text.append(buf, static_cast<size_t>(n));
            if (text.size() > maxBytes) {  // it grew while being read
                why = "is larger than the " + ByteLimitText(maxBytes) + " limit on input files";
                break;
            }
        }
    }
    if (fd >= 0) ::close(fd);
    if (reason) *reason = why;
    return out;
}

namespace {

// Writes `data` to the temporary `tmp` for `path`; an error message or "".
std::string WriteTemporary(const std::string &path, const std::string &tmp, std::string_view data) {
    FILE *f = std::fopen(tmp.c_str(), "wb");
    if (!f) return "cannot write '" + path + "': " + std::strerror(errno);
    bool ok = std::fwrite(data.data(), 1, data.size(), f) == data.size();
    ok = (std::fflush(f) == 0) && ok;
    ok = (std::fclose(f) == 0) && ok;
    if (!ok) {
        std::string err = std::strerror(errno);
        std::remove(tmp.c_str());
        return "cannot write '" + path + "': " + err;
    }
    return {};
}

std::string TemporaryFor(const std::string &path) {
    return path + ".tmp." + std::to_string(::getpid());
}

}  // namespace

std::string WriteFileAtomic(const std::string &path, std::string_view data) {
    AtomicFiles files;
    std::string err = files.Add(path, data);
    return err.empty() ? files.Commit() : err;
}

AtomicFiles::~AtomicFiles() {
    for (const auto &[path, tmp] : pending_) std::remove(tmp.c_str());
}

std::string AtomicFiles::Add(const std::string &path, std::string_view data) {
    std::string tmp = TemporaryFor(path);
    std::string err = WriteTemporary(path, tmp, data);
    if (err.empty()) {
        pending_.emplace_back(path, tmp);
    } else {
        failed_ = true;
    }
    return err;
}

std::string AtomicFiles::Commit() {
    if (failed_) return "an output was not written";
    for (size_t i = 0; i < pending_.size(); ++i) {
        const auto &[path, tmp] = pending_[i];
        if (std::rename(tmp.c_str(), path.c_str()) != 0) {
            std::string err = "cannot write '" + path + "': " + std::strerror(errno);
            pending_.erase(pending_.begin(), pending_.begin() + static_cast<ptrdiff_t>(i));
            return err;  // the rest are removed with this object
        }
    }
    pending_.clear();
    return {};
}

}  // namespace coniectura::base
