// Whole-process start-up: each iteration runs the `coniectura` command once
// and reads its CPU time and peak resident memory from wait4's rusage, so what
// is measured is everything the process pays (dynamic loading included), not
// a loop inside it. Figures: bench/README.md, "Start-up".
#include <benchmark/benchmark.h>
#include <fcntl.h>
#include <spawn.h>
#include <sys/resource.h>
#include <sys/wait.h>

#include <string>
#include <vector>

extern char **environ;

namespace {

struct Run {
    double cpuSeconds = 0;
    double maxRssMb = 0;
    bool ok = false;
};

Run RunCommand(const std::vector<std::string> &args) {
    std::vector<char *> argv;
    for (const std::string &a : args) argv.push_back(const_cast<char *>(a.c_str()));
    argv.push_back(nullptr);
    posix_spawn_file_actions_t actions;
    posix_spawn_file_actions_init(&actions);
    posix_spawn_file_actions_addopen(&actions, 1, "/dev/null", O_WRONLY, 0);
    posix_spawn_file_actions_addopen(&actions, 2, "/dev/null", O_WRONLY, 0);
    pid_t pid = 0;
    Run run;
    if (posix_spawn(&pid, argv[0], &actions, nullptr, argv.data(), environ) == 0) {
        int status = 0;
        rusage usage{};
        if (wait4(pid, &status, 0, &usage) == pid) {
            run.cpuSeconds = double(usage.ru_utime.tv_sec + usage.ru_stime.tv_sec) +
                             1e-6 * double(usage.ru_utime.tv_usec + usage.ru_stime.tv_usec);
            run.maxRssMb = double(usage.ru_maxrss) / 1024.0;  // ru_maxrss is in KiB
            run.ok = WIFEXITED(status) && WEXITSTATUS(status) == 0;
        }
    }
    posix_spawn_file_actions_destroy(&actions);
    return run;
}

void Command(benchmark::State &state, std::vector<std::string> args) {
    args.insert(args.begin(), CONIECTURA_BIN);
    double cpu = 0, rss = 0;
    for (auto _ : state) {
        Run run = RunCommand(args);
        if (!run.ok) {
            state.SkipWithError("the command failed");
            return;
        }
        cpu += run.cpuSeconds;
        rss = std::max(rss, run.maxRssMb);
    }
    state.counters["cpu_ms"] = benchmark::Counter(1e3 * cpu / double(state.iterations()));
    state.counters["peak_MB"] = rss;
}

const std::string kRules = std::string(CONIECTURA_SOURCE_DIR) + "/rules/paper/listing3.cga";

BENCHMARK_CAPTURE(Command, version, {"--version"})->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(Command, check, {"check", kRules})->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(Command, fmt_check, {"fmt", "--check", kRules})->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(Command, stats_gof,
                  {"stats", "gof", "--counts", "590,215,195", "--p", ".6,.2,.2"})
    ->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(Command, derive_glb, {"derive", kRules, "-o", "/tmp/coniectura_startup.glb"})
    ->Unit(benchmark::kMillisecond);
// A command that writes an image pays for loading the codec module.
BENCHMARK_CAPTURE(Command, render_one_thumbnail,
                  {"render", kRules, "--n", "1", "--size", "32", "--spp", "1", "-o",
                   "/tmp/coniectura_startup_render"})
    ->Unit(benchmark::kMillisecond);

}  // namespace

BENCHMARK_MAIN();
