#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

namespace coniectura::base {

// The most bytes any input file may hold (rules, imports, studies,
// footprints, assets and the files they name, evidence, tables): 256 MiB.
// docs/cli.md lists it among the limits.
inline constexpr uint64_t kMaxInputFileBytes = uint64_t{256} << 20;

// The whole file as bytes, or nothing when it cannot be read. Only a regular
// file of at most `maxBytes` is read: a directory, a device (/dev/zero), a
// pipe or a larger file gives nothing, with the reason in `reason` when
// given ("is a directory", "is not a regular file", "is larger than the
// 256 MiB limit on input files", or the operating system's reason).
[[nodiscard]] std::optional<std::string> ReadFile(const std::string &path,
                                                  std::string *reason = nullptr,
                                                  uint64_t maxBytes = kMaxInputFileBytes);

// Why `path` cannot be read as an input file ("" when it is a regular file
// within the size limit); the same checks as ReadFile, without reading.
[[nodiscard]] std::string InputFileProblem(const std::string &path,
                                           uint64_t maxBytes = kMaxInputFileBytes);

// "256 MiB": a byte count as the size limits are written in messages.
[[nodiscard]] std::string ByteLimitText(uint64_t bytes);

// Writes `data` to `path` atomically: a temporary file beside it, then a
// rename, so readers never see a half-written file. Returns an error message,
// or an empty string on success.
[[nodiscard]] std::string WriteFileAtomic(const std::string &path, std::string_view data);

// The outputs of one command, written together or not at all: Add writes
// each file to a temporary beside its path at once; Commit renames them all
// into place, only when every Add succeeded; whatever is not committed (an
// error, an exception, an early return) is removed by the destructor, so a
// failed command leaves none of its outputs, and never half of them.
class AtomicFiles {
  public:
    AtomicFiles() = default;
    AtomicFiles(const AtomicFiles &) = delete;
    AtomicFiles &operator=(const AtomicFiles &) = delete;
    ~AtomicFiles();

    // Writes `data` for `path`; an error message, or "" on success.
    [[nodiscard]] std::string Add(const std::string &path, std::string_view data);
    // Puts every added file in place; an error message, or "" on success.
    [[nodiscard]] std::string Commit();

  private:
    std::vector<std::pair<std::string, std::string>> pending_;  // (path, temporary)
    bool failed_ = false;
};

}  // namespace coniectura::base
