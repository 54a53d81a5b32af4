#include "cli/self_process.h"

#include <fcntl.h>
#include <signal.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <array>
#include <atomic>
#include <cerrno>
#include <csignal>
#include <cstdio>
#include <cstring>
#include <fstream>
#include <iostream>

#include <fmt/format.h>

extern char** environ;

namespace exoguard::cli {

namespace {

// Our own argv[0], the first NUL-terminated string of /proc/self/cmdline.
std::string ownArgv0() {
    std::ifstream in("/proc/self/cmdline", std::ios::binary);
    std::string first;
    std::getline(in, first, '\0');
    return first.empty() ? std::string("exoguard") : first;
}

std::string quoted(const std::vector<std::string>& args) {
    std::string s = "exoguard";
    for (const std::string& a : args)
        s += a.find_first_of(" \"'") == std::string::npos ? " " + a : " '" + a + "'";
    return s;
}

// Stopping a pipeline (Ctrl-C, kill) stops its running steps and lets it remove its temporary
// directories: the signal is passed on to the children, whose exit then fails the step, and no
// further step starts. Slots, not a locked container, since a signal handler may not lock.
constexpr std::size_t kMaxChildren = 16;
std::array<std::atomic<pid_t>, kMaxChildren> g_children{};
volatile std::sig_atomic_t g_stopSignal = 0;

void passOn(int sig) {
    g_stopSignal = sig;
    for (auto& c : g_children)
        if (const pid_t pid = c.load(); pid > 0) kill(pid, sig);
}

void catchStopSignals() {
    static std::atomic<bool> done{false};
    if (done.exchange(true)) return;
    for (const int sig : {SIGINT, SIGTERM, SIGHUP}) {
        struct sigaction old {};
        sigaction(sig, nullptr, &old);
        if (old.sa_handler != SIG_DFL) continue;  // e.g. nohup's ignored SIGHUP stays ignored
        struct sigaction sa {};
        sa.sa_handler = passOn;
        sigemptyset(&sa.sa_mask);
        sigaction(sig, &sa, nullptr);
    }
}

std::atomic<pid_t>& freeSlot() {
    for (auto& c : g_children) {
        pid_t none = 0;
        if (c.compare_exchange_strong(none, -1)) return c;
    }
    throw std::runtime_error(fmt::format("more than {} child processes at once", kMaxChildren));
}

}  // namespace

int runSelf(const std::vector<std::string>& args, const std::filesystem::path& stdoutFile, bool mergeStderr) {
    static const std::string argv0 = ownArgv0();
    std::vector<std::string> strings{argv0};
    strings.insert(strings.end(), args.begin(), args.end());
    std::vector<char*> argv;
    for (std::string& s : strings) argv.push_back(s.data());
    argv.push_back(nullptr);
    // What we printed so far comes before what the child prints to our stderr.
    std::cout.flush();
    std::fflush(stdout);
    catchStopSignals();
    if (g_stopSignal) return 128 + g_stopSignal;
    std::atomic<pid_t>& slot = freeSlot();
    posix_spawn_file_actions_t actions;
    posix_spawn_file_actions_init(&actions);
    posix_spawn_file_actions_addopen(&actions, 1, stdoutFile.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
    if (mergeStderr) posix_spawn_file_actions_adddup2(&actions, 1, 2);
    pid_t pid = 0;
    const int err = posix_spawn(&pid, "/proc/self/exe", &actions, nullptr, argv.data(), environ);
    posix_spawn_file_actions_destroy(&actions);
    if (err != 0) {
        slot = 0;
        throw std::runtime_error(fmt::format("cannot run {} (output to {}): {}", quoted(args), stdoutFile.string(),
                                             std::strerror(err)));
    }
    slot = pid;
    // A stop signal that came between the spawn and now has not reached the child yet.
    if (g_stopSignal) kill(pid, g_stopSignal);
    int status = 0;
    while (waitpid(pid, &status, 0) < 0)
        if (errno != EINTR) {
            slot = 0;
            throw std::runtime_error(fmt::format("waiting for {}: {}", quoted(args), std::strerror(errno)));
        }
    slot = 0;
    if (WIFEXITED(status)) return WEXITSTATUS(status);
    if (WIFSIGNALED(status)) return 128 + WTERMSIG(status);
    return 1;
}

int runSelfStep(const std::vector<std::string>& args, const std::filesystem::path& stdoutFile, bool mergeStderr,
                int maxOk) {
    const int rc = runSelf(args, stdoutFile, mergeStderr);
    if (rc > maxOk)
        throw StepFailed(fmt::format("`{}` exited {} (expected {})", quoted(args), rc,
                                     maxOk == 0 ? std::string("0") : fmt::format("0..{}", maxOk)),
                         rc);
    return rc;
}

void reportStepFailed(const std::string& who, const StepFailed& e) {
    std::cerr << "exoguard " << who << ": error: " << e.what() << "\n";
}

}  // namespace exoguard::cli
