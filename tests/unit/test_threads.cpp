// runOnThreads (framework/core/Threads.h), the one place where flexgraph
// starts threads (the TrajectoryOptimizer's samples, parallel ODE solving):
// a thread the system refuses to start is a ComponentError after the started
// ones have joined, and a task's exception reaches the caller; neither ends
// the process in std::terminate.

#include <atomic>
#include <stdexcept>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "framework/core/Threads.h"

#include "support/ChildProcess.h"

namespace flexgraph {
namespace {

TEST(Threads, EveryTaskRunsOnce) {
    for (std::size_t count : {0u, 1u, 2u, 7u}) {
        std::vector<std::atomic<int>> runs(count);
        runOnThreads(
            count, [&](std::size_t j) { ++runs[j]; }, "the test");
        for (std::size_t j = 0; j < count; ++j)
            EXPECT_EQ(runs[j].load(), 1) << j << " of " << count;
    }
}

TEST(Threads, AnExceptionOfATaskReachesTheCaller) {
    std::atomic<int> finished{0};
    try {
        runOnThreads(
            4,
            [&](std::size_t j) {
                if (j == 2)
                    throw std::runtime_error("task 2 failed");
                ++finished;
            },
            "the test");
        FAIL() << "no exception";
    } catch (const std::runtime_error& e) {
        EXPECT_STREQ(e.what(), "task 2 failed");
    }
    EXPECT_EQ(finished.load(), 3); // the others ran to the end and joined
}

// With the address space limited to a few thread stacks more than in use, the
// system refuses the later threads (pthread_create fails with EAGAIN, as
// with a limit on threads): the child reports it and exits normally.
TEST(Threads, AThreadThatCannotStartIsAnError) {
    if (!test::addressSpaceLimitWorks)
        GTEST_SKIP() << "the sanitizers' shadow memory does not allow an address-space limit";
    const test::ChildResult r = test::runInChild([] {
        if (!test::limitAddressSpace(std::size_t{24} << 20)) // three 8 MiB stacks at most
            return false;
        std::atomic<int> ran{0};
        try {
            runOnThreads(
                64, [&](std::size_t) { ++ran; }, "the test's tasks");
        } catch (const ComponentError& e) {
            const std::string what = e.what();
            std::fprintf(stderr, "%s\n", what.c_str());
            return what.find("could not start thread ") != std::string::npos &&
                   what.find(" of 64 for the test's tasks: ") != std::string::npos && ran.load() < 64;
        }
        std::fprintf(stderr, "all 64 threads started\n");
        return false;
    });
    EXPECT_FALSE(r.timedOut);
    EXPECT_TRUE(r.exited) << "killed by signal " << r.signal << " (std::terminate aborts)";
    EXPECT_EQ(r.exitCode, 0);
}

} // namespace
} // namespace flexgraph
