// The editor's start: from launching `fdpedit DEMO` until its first frame with the demo face is on screen
// (FDP_EXIT_AFTER_FIRST_FRAME makes it print "first frame" then and quit; src/app/main.cpp), against launching
// `fdptool info DEMO`, which reads the same model without a window, measured in the same run (both after one
// untimed start). Needs a display: scripts/bench runs it under xvfb-run. Settings and recovery files go to a
// fresh folder, so a recovery prompt from the artist's own sessions never waits for an answer.

#include <benchmark/benchmark.h>

#include <fcntl.h>
#include <poll.h>
#include <signal.h>
#include <spawn.h>
#include <sys/stat.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <cstdlib>
#include <string>
#include <vector>

extern char** environ;

namespace {

#if !defined(FDP_EDITOR) || !defined(FDP_TOOL) || !defined(FDP_DEMO_FACE)
#error "FDP_EDITOR, FDP_TOOL and FDP_DEMO_FACE must name the programs and the demo model"
#endif

using Clock = std::chrono::steady_clock;

// The environment of the children: this one, with a fresh settings folder and the exit hook.
std::vector<std::string> childEnvironment()
{
    static const std::string home = [] {
        char name[] = "/tmp/fdp-startup-XXXXXX";
        const char* made = ::mkdtemp(name);
        const std::string folder(made ? made : "/tmp");
        ::mkdir((folder + "/runtime").c_str(), 0700);
        return folder;
    }();
    std::vector<std::string> env;
    for (char** e = environ; *e; ++e) {
        const std::string_view v(*e);
        if (!v.starts_with("HOME=") && !v.starts_with("XDG_CONFIG_HOME=") && !v.starts_with("XDG_DATA_HOME=") &&
            !v.starts_with("XDG_CACHE_HOME=") && !v.starts_with("XDG_RUNTIME_DIR="))
            env.emplace_back(v);
    }
    env.push_back("HOME=" + home);
    env.push_back("XDG_CONFIG_HOME=" + home + "/config");
    env.push_back("XDG_DATA_HOME=" + home + "/data");
    env.push_back("XDG_CACHE_HOME=" + home + "/cache");
    env.push_back("XDG_RUNTIME_DIR=" + home + "/runtime");
    env.push_back("FDP_EXIT_AFTER_FIRST_FRAME=1");
    return env;
}

// Runs `program args...` and returns the seconds until it printed `marker` on its standard output (or, with an empty
// marker, until it exited); a negative value when it failed or took longer than 30 s (it is then killed).
double timeUntil(std::vector<std::string> args, const std::string& marker)
{
    int out[2];
    if (::pipe(out) != 0)
        return -1.0;
    posix_spawn_file_actions_t actions;
    posix_spawn_file_actions_init(&actions);
    posix_spawn_file_actions_adddup2(&actions, out[1], STDOUT_FILENO);
    posix_spawn_file_actions_addclose(&actions, out[0]);
    posix_spawn_file_actions_addclose(&actions, out[1]);
    std::vector<std::string> env = childEnvironment();
    std::vector<char*> envp;
    for (std::string& e : env)
        envp.push_back(e.data());
    envp.push_back(nullptr);
    std::vector<char*> argv;
    for (std::string& a : args)
        argv.push_back(a.data());
    argv.push_back(nullptr);

    const Clock::time_point start = Clock::now();
    pid_t pid = 0;
    const int spawned = ::posix_spawn(&pid, argv[0], &actions, nullptr, argv.data(), envp.data());
    posix_spawn_file_actions_destroy(&actions);
    ::close(out[1]);
    if (spawned != 0) {
        ::close(out[0]);
        return -1.0;
    }
    std::string seen;
    double seconds = -1.0;
    for (;;) {
        pollfd p{out[0], POLLIN, 0};
        const auto left = std::chrono::seconds(30) - (Clock::now() - start);
        if (left <= Clock::duration::zero() ||
            ::poll(&p, 1, int(std::chrono::duration_cast<std::chrono::milliseconds>(left).count())) <= 0)
            break;
        char buffer[4096];
        const ssize_t n = ::read(out[0], buffer, sizeof buffer);
        if (n <= 0) {
            if (marker.empty())
                seconds = std::chrono::duration<double>(Clock::now() - start).count();
            break;
        }
        seen.append(buffer, std::size_t(n));
        if (!marker.empty() && seen.find(marker) != std::string::npos) {
            seconds = std::chrono::duration<double>(Clock::now() - start).count();
            break;
        }
    }
    ::close(out[0]);
    if (seconds < 0.0)
        ::kill(pid, SIGKILL);
    int status = 0;
    ::waitpid(pid, &status, 0);
    if (!WIFEXITED(status) || WEXITSTATUS(status) != 0)
        return -1.0;
    return seconds;
}

// One start before the timed ones, reported as `cold_ms`: it fills Mesa's shader cache (a fresh folder here) and
// the page cache, as any earlier start of the editor on the artist's machine has. The timed starts are warm.
void run(benchmark::State& state, const std::vector<std::string>& args, const std::string& marker)
{
    const double cold = timeUntil(args, marker);
    if (cold < 0.0) {
        state.SkipWithError((args.front() + " failed or took more than 30 s").c_str());
        return;
    }
    state.counters["cold_ms"] = cold * 1e3;
    for (auto _ : state) {
        const double seconds = timeUntil(args, marker);
        if (seconds < 0.0) {
            state.SkipWithError((args.front() + " failed or took more than 30 s").c_str());
            return;
        }
        state.SetIterationTime(seconds);
    }
}

void BM_EditorFirstFrame(benchmark::State& state)
{
    if (!std::getenv("DISPLAY") && !std::getenv("WAYLAND_DISPLAY")) {
        state.SkipWithError("needs a display (run under xvfb-run -a)");
        return;
    }
    run(state, {FDP_EDITOR, FDP_DEMO_FACE}, "first frame");
}

void BM_FdptoolInfo(benchmark::State& state) { run(state, {FDP_TOOL, "info", FDP_DEMO_FACE}, ""); }

}  // namespace

BENCHMARK(BM_FdptoolInfo)->Unit(benchmark::kMillisecond)->UseManualTime()->Iterations(5);
BENCHMARK(BM_EditorFirstFrame)->Unit(benchmark::kMillisecond)->UseManualTime()->Iterations(5);

BENCHMARK_MAIN();
