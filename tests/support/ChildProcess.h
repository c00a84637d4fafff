#pragma once
/// Runs a check in a forked child, so that a test can lower the child's
/// resource limits (memory, to make allocations or thread starts fail) or
/// survive a check that would hang: the parent kills a child that runs past
/// its time. Header-only: the test programs that need it include it.

#include <chrono>
#include <cstdio>
#include <functional>
#include <signal.h>
#include <string>
#include <sys/resource.h>
#include <sys/wait.h>
#include <thread>
#include <unistd.h>

namespace flexgraph::test {

/// The sanitizers reserve terabytes of address space: an address-space limit cannot be set under them.
#if defined(__SANITIZE_ADDRESS__) || defined(__SANITIZE_THREAD__)
inline constexpr bool addressSpaceLimitWorks = false;
#elif defined(__has_feature)
#if __has_feature(address_sanitizer) || __has_feature(thread_sanitizer) || __has_feature(memory_sanitizer)
inline constexpr bool addressSpaceLimitWorks = false;
#else
inline constexpr bool addressSpaceLimitWorks = true;
#endif
#else
inline constexpr bool addressSpaceLimitWorks = true;
#endif

/// How a child ended.
struct ChildResult {
    bool timedOut = false;
    bool exited = false; ///< exited normally (not by a signal)
    int exitCode = -1;
    int signal = 0;
};

/// Runs `check` in a child; it passes when it returns true (exit 0), fails when
/// it returns false (exit 1). The child is killed after `seconds`.
inline ChildResult runInChild(const std::function<bool()>& check, double seconds = 30) {
    std::fflush(nullptr);
    const pid_t pid = ::fork();
    if (pid == 0) {
        bool ok = false;
        try {
            ok = check();
        } catch (...) {
            std::fprintf(stderr, "runInChild: the check threw\n");
        }
        std::fflush(nullptr);
        ::_exit(ok ? 0 : 1);
    }
    ChildResult r;
    if (pid < 0)
        return r;
    const auto deadline = std::chrono::steady_clock::now() + std::chrono::duration<double>(seconds);
    int status = 0;
    while (::waitpid(pid, &status, WNOHANG) == 0) {
        if (std::chrono::steady_clock::now() > deadline) {
            ::kill(pid, SIGKILL);
            ::waitpid(pid, &status, 0);
            r.timedOut = true;
            return r;
        }
        std::this_thread::sleep_for(std::chrono::milliseconds(10));
    }
    r.exited = WIFEXITED(status);
    r.exitCode = r.exited ? WEXITSTATUS(status) : -1;
    r.signal = WIFSIGNALED(status) ? WTERMSIG(status) : 0;
    return r;
}

/// The address space this process uses now (bytes), from /proc/self/statm.
inline std::size_t addressSpaceInUse() {
    std::FILE* f = std::fopen("/proc/self/statm", "r");
    unsigned long pages = 0;
    if (f != nullptr) {
        if (std::fscanf(f, "%lu", &pages) != 1)
            pages = 0;
        std::fclose(f);
    }
    return pages * static_cast<std::size_t>(::sysconf(_SC_PAGESIZE));
}

/// Limits this process (a child) to `extra` bytes of address space more than it uses now.
inline bool limitAddressSpace(std::size_t extra) {
    const rlimit limit{addressSpaceInUse() + extra, addressSpaceInUse() + extra};
    return ::setrlimit(RLIMIT_AS, &limit) == 0;
}

} // namespace flexgraph::test
