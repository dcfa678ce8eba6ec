#pragma once

// Shared by the reports tests: a real sample output folder made by running
// the sampler library on a small rule file, and a tiny PNG writer for image
// fixtures (so the tests need nothing of the render layer).

#include <gtest/gtest.h>
#include <unistd.h>

#include <algorithm>
#include <array>
#include <cstdlib>
#include <filesystem>
#include <string>
#include <vector>

#include "core/base/file_util.h"
#include "core/eval/compile.h"
#include "core/lang/parser.h"
#include "sampler/csv.h"
#include "sampler/sampler.h"
#include "sampler/tables.h"
#include "tests/sampler/programs.h"

namespace coniectura::reports::testing {

namespace fs = std::filesystem;

// A fresh folder under the temporary directory, removed by the destructor.
struct TempDir {
    fs::path path;
    explicit TempDir(const std::string &name) {
        path = fs::temp_directory_path() /
               ("coniectura_reports_" + name + "_" + std::to_string(::getpid()));
        fs::remove_all(path);
        fs::create_directories(path);
    }
    ~TempDir() {
        if (!std::getenv("CONIECTURA_KEEP_TEST_OUTPUT")) fs::remove_all(path);
    }
    std::string operator/(const std::string &name) const { return (path / name).string(); }
};

// Every feature a report shows: a continuous attr, discrete attrs (one value
// needs escaping), stochastic rules with a source comment, a reported value,
// failing samples (division by zero in 10 % of them) and evidence.
inline const char *kRichRules = R"(// A small study with everything the report shows.
@Source("Vitruvius VI.3: atrium depth")
attr depth = rand(4, 9)
@Source("excavation report 1978, trench B")
attr storeys = 50%: 1 30%: 2 else: 3
attr roof = 50%: "gable" else: "hip <&\">"

@StartRule
Lot --> report("height", storeys * 3.5) Body

Body --> 10%: Bad else: split(x){ ~1 : Bay }*

Bay --> 40%: Window. // from "arch. source"
        30%: Door.
        else: Niche.
Bad --> s(1 / (depth - depth), 1, 1) X.
)";

inline eval::Program CompileRules(const std::string &source, const std::string &file = "rich.cga") {
    base::DiagnosticSink sink;
    std::optional<lang::Module> m = lang::Parse(source, file, sink);
    EXPECT_TRUE(m) << sink.ToString();
    std::optional<eval::Program> p = eval::CompileModule(*m, sink);
    EXPECT_TRUE(p) << sink.ToString();
    return std::move(*p);
}

using sampler::testing::Mass;

// Samples `program` and writes every table of a sample output folder into
// `dir`, as `coniectura sample` does. `require` is evidence text or "".
inline void WriteStudy(const std::string &dir, const eval::Program &program, int64_t n,
                       uint64_t seed, const std::string &require = "",
                       eval::InitialShape shape = Mass(12, 8, 10),
                       const std::string &rules = "rich.cga") {
    std::vector<eval::InitialShape> shapes = {shape};
    sampler::SampleOptions o;
    o.n = n;
    o.seed = seed;
    o.threads = 2;
    std::vector<std::string> evidence;
    if (!require.empty()) {
        base::DiagnosticSink sink;
        std::optional<sampler::Evidence> ev =
            sampler::Evidence::Parse(require, "--require", program, {shape.name}, sink);
        ASSERT_TRUE(ev) << sink.ToString();
        o.evidence.push_back(std::move(*ev));
        evidence.push_back(require);
    }
    std::string samples = sampler::SamplesHeader(sampler::SampleColumns(program, shapes));
    sampler::SampleRun run = sampler::RunSamples(
        program, shapes, o,
        [&](const sampler::SampleRow &r) { sampler::AppendSampleRow(r, samples); });
    ASSERT_EQ(base::WriteFileAtomic(dir + "/samples.csv", samples), "");
    sampler::StudyInfo info;
    info.rules = rules;
    info.command = "coniectura sample " + rules + " --mass 12x8x10 --n " + std::to_string(n);
    info.evidence = evidence;
    info.shapeNames = {shape.name};
    info.seed = seed;
    info.n = n;
    ASSERT_EQ(sampler::WriteTables(dir, program, run, info), "");
}

// An RGB PNG, uncompressed (stored deflate blocks): a smooth colour gradient
// with a dark frame, so a browser decodes it and a screenshot shows it.
inline std::string MakePng(uint32_t width, uint32_t height) {
    auto crcTable = [] {
        std::array<uint32_t, 256> t{};
        for (uint32_t n = 0; n < 256; ++n) {
            uint32_t c = n;
            for (int k = 0; k < 8; ++k) c = (c & 1) ? 0xEDB88320u ^ (c >> 1) : c >> 1;
            t[n] = c;
        }
        return t;
    }();
    auto be32 = [](std::string &s, uint32_t v) {
        for (int i = 3; i >= 0; --i) s += static_cast<char>((v >> (8 * i)) & 0xFF);
    };
    auto chunk = [&](std::string &out, const char *type, const std::string &data) {
        be32(out, static_cast<uint32_t>(data.size()));
        std::string body = std::string(type, 4) + data;
        uint32_t c = 0xFFFFFFFFu;
        for (unsigned char b : body) c = crcTable[(c ^ b) & 0xFF] ^ (c >> 8);
        out += body;
        be32(out, c ^ 0xFFFFFFFFu);
    };
    std::string raw;
    for (uint32_t y = 0; y < height; ++y) {
        raw += '\0';  // filter: none
        for (uint32_t x = 0; x < width; ++x) {
            bool frame = x < 4 || y < 4 || x + 4 >= width || y + 4 >= height;
            raw += static_cast<char>(frame ? 30 : 40 + 200 * x / width);
            raw += static_cast<char>(frame ? 35 : 90 + 120 * y / height);
            raw += static_cast<char>(frame ? 45 : 200 - 150 * x / width);
        }
    }
    std::string z = "\x78\x01";
    for (size_t at = 0; at < raw.size() || at == 0; at += 65535) {
        size_t len = std::min<size_t>(65535, raw.size() - at);
        z += static_cast<char>(at + len >= raw.size() ? 1 : 0);
        z += static_cast<char>(len & 0xFF), z += static_cast<char>(len >> 8);
        z += static_cast<char>(~len & 0xFF), z += static_cast<char>((~len >> 8) & 0xFF);
        z += raw.substr(at, len);
        if (raw.empty()) break;
    }
    uint32_t a = 1, b = 0;
    for (unsigned char c : raw) a = (a + c) % 65521, b = (b + a) % 65521;
    be32(z, b << 16 | a);
    std::string png = "\x89PNG\r\n\x1a\n";
    std::string ihdr;
    be32(ihdr, width);
    be32(ihdr, height);
    ihdr += std::string("\x08\x02\x00\x00\x00", 5);  // 8-bit RGB, no interlace
    chunk(png, "IHDR", ihdr);
    chunk(png, "IDAT", z);
    chunk(png, "IEND", "");
    return png;
}

// How often `needle` occurs in `haystack`.
inline size_t Count(const std::string &haystack, const std::string &needle) {
    size_t n = 0;
    for (size_t at = haystack.find(needle); at != std::string::npos;
         at = haystack.find(needle, at + needle.size())) {
        ++n;
    }
    return n;
}

// The text between `from` (its first occurrence) and the next `to` after it.
inline std::string Between(const std::string &s, const std::string &from, const std::string &to) {
    size_t a = s.find(from);
    if (a == std::string::npos) return "";
    size_t b = s.find(to, a + from.size());
    return s.substr(a, b == std::string::npos ? std::string::npos : b - a);
}

}  // namespace coniectura::reports::testing
