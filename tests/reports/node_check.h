#pragma once

// The headless-Chromium checks of the report tests: which browser, what is
// missing to run a check (with how to install it), and running one of the
// tools/node/*-check.mjs scripts for its exit status and JSON summary.

#include <sys/wait.h>

#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <nlohmann/json.hpp>
#include <string>

#include "core/base/file_util.h"

namespace coniectura::reports::testing {

// Debian's chromium, or $CHROMIUM.
inline std::string Chromium() {
    const char *env = std::getenv("CHROMIUM");
    return env && *env ? env : "/usr/bin/chromium";
}

// Why a browser check cannot run here (node, Chromium or playwright-core
// missing), or "" when it can.
inline std::string MissingNodeTool() {
    namespace fs = std::filesystem;
    if (std::system("command -v node >/dev/null 2>&1") != 0) {
        return "node not found: install Node.js (scripts/install-deps.sh), then run "
               "scripts/node-tools.sh";
    }
    if (!fs::exists(Chromium())) {
        return "Chromium not found at " + Chromium() +
               ": install Debian's chromium (apt-get install -y chromium, or "
               "scripts/install-deps.sh) or set CHROMIUM";
    }
    if (!fs::exists(fs::path(CONIECTURA_SOURCE_DIR) / "tools/node/node_modules/playwright-core")) {
        return "playwright-core is not installed in tools/node: run scripts/node-tools.sh";
    }
    return "";
}

struct NodeCheck {
    int status = -1;
    nlohmann::json result;
    std::string output;  // stdout and stderr, for failure messages
};

// Runs `node tools/node/<script> '<report>' <args> --chromium …`, its stderr
// kept in `stderrPath`; the JSON summary it prints is parsed into `result`.
inline NodeCheck RunNodeCheck(const std::string &script, const std::string &report,
                              const std::string &args, const std::string &stderrPath) {
    namespace fs = std::filesystem;
    std::string path = (fs::path(CONIECTURA_SOURCE_DIR) / "tools/node" / script).string();
    std::string cmd = "node '" + path + "' '" + report + "' " + args + " --chromium '" +
                      Chromium() + "' 2>'" + stderrPath + "'";
    NodeCheck c;
    FILE *pipe = ::popen(cmd.c_str(), "r");
    if (!pipe) return c;
    char buf[4096];
    for (size_t n; (n = std::fread(buf, 1, sizeof buf, pipe)) > 0;) c.output.append(buf, n);
    int status = ::pclose(pipe);
    c.status = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
    c.output += base::ReadFile(stderrPath).value_or("");
    c.result = nlohmann::json::parse(c.output.substr(0, c.output.rfind('}') + 1), nullptr, false);
    return c;
}

}  // namespace coniectura::reports::testing
