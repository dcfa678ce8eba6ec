#pragma once

// Running the `coniectura` command from end-to-end tests, in a scratch folder
// of each test's own.
#include <sys/wait.h>
#include <unistd.h>

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <string>

#include <gtest/gtest.h>

namespace coniectura::testing {

struct Result {
    int code = -1;
    std::string output;  // stdout and stderr
};

// Runs a shell command line, its stderr joined to its stdout.
inline Result Shell(const std::string &commandLine) {
    std::string cmd = commandLine + " 2>&1";
    Result r;
    FILE *p = popen(cmd.c_str(), "r");
    char buf[4096];
    while (size_t n = fread(buf, 1, sizeof buf, p)) r.output.append(buf, n);
    int status = pclose(p);
    r.code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
    return r;
}

inline Result Coniectura(const std::string &args) {
    return Shell(std::string(CONIECTURA_BIN) + " " + args);
}

// A fixture with a fresh folder per test, removed afterwards.
class ScratchDir : public ::testing::Test {
  protected:
    void SetUp() override {
        dir_ = std::filesystem::temp_directory_path() /
               ("coniectura_" + std::to_string(::getpid()) + "_" +
                ::testing::UnitTest::GetInstance()->current_test_info()->name());
        std::filesystem::remove_all(dir_);
        std::filesystem::create_directories(dir_);
    }
    void TearDown() override { std::filesystem::remove_all(dir_); }
    std::string Path(const std::string &name) const { return (dir_ / name).string(); }
    std::string Write(const std::string &name, const std::string &text) const {
        std::ofstream(Path(name)) << text;
        return Path(name);
    }
    std::filesystem::path dir_;
};

}  // namespace coniectura::testing
