// WorkerPool and forEachElementInOrder: every part runs once, exceptions
// reach the caller, a busy pool or a call from a worker runs inline, and the
// ordered loop consumes every element once, in order, for any thread count.

#include <atomic>
#include <cstring>
#include <numeric>
#include <stdexcept>
#include <thread>
#include <vector>

#include <gtest/gtest.h>

#include "framework/core/WorkerPool.h"
#include "framework/mechanics/OrderedElementLoop.h"

namespace flexgraph {
namespace {

/// The shared pool with `threads` threads for one test, back to 1 after.
struct PoolThreads {
    explicit PoolThreads(unsigned threads) { WorkerPool::shared().setThreadCount(threads); }
    ~PoolThreads() { WorkerPool::shared().setThreadCount(1); }
};

TEST(WorkerPool, RunsEveryPartOnce) {
    for (unsigned threads : {1u, 2u, 3u, 5u}) {
        WorkerPool pool;
        pool.setThreadCount(threads);
        EXPECT_EQ(pool.threadCount(), threads);
        for (std::size_t parts : {0u, 1u, 7u, 1000u}) {
            std::vector<std::atomic<int>> calls(parts);
            auto task = [&](std::size_t j) {
                calls[j].fetch_add(1);
            };
            pool.run(parts, task);
            for (std::size_t j = 0; j < parts; ++j)
                ASSERT_EQ(calls[j].load(), 1) << "threads " << threads << " part " << j;
        }
    }
}

TEST(WorkerPool, UsesItsThreads) {
    WorkerPool pool;
    pool.setThreadCount(2);
    // Parts that wait for each other finish only if two threads run them.
    std::atomic<int> arrived{0};
    auto task = [&](std::size_t) {
        arrived.fetch_add(1);
        while (arrived.load() < 2)
            std::this_thread::yield();
    };
    pool.run(2, task);
    EXPECT_EQ(arrived.load(), 2);
}

TEST(WorkerPool, RethrowsATasksException) {
    WorkerPool pool;
    pool.setThreadCount(3);
    auto task = [](std::size_t j) {
        if (j == 17)
            throw std::runtime_error("part 17 failed");
    };
    EXPECT_THROW(pool.run(64, task), std::runtime_error);
    // The pool is usable afterwards.
    std::atomic<int> count{0};
    auto counting = [&](std::size_t) {
        count.fetch_add(1);
    };
    pool.run(64, counting);
    EXPECT_EQ(count.load(), 64);
}

TEST(WorkerPool, NestedAndConcurrentJobsRunInline) {
    WorkerPool pool;
    pool.setThreadCount(2);
    std::atomic<int> inner{0};
    // A job started from inside a part (the pool is busy) runs inline.
    auto outer = [&](std::size_t) {
        auto nested = [&](std::size_t) {
            inner.fetch_add(1);
        };
        pool.run(10, nested);
    };
    pool.run(4, outer);
    EXPECT_EQ(inner.load(), 40);
    // Two threads starting jobs at once: both complete.
    std::atomic<int> total{0};
    auto add = [&](std::size_t) {
        total.fetch_add(1);
    };
    std::thread other([&] {
        for (int k = 0; k < 50; ++k)
            pool.run(20, add);
    });
    for (int k = 0; k < 50; ++k)
        pool.run(20, add);
    other.join();
    EXPECT_EQ(total.load(), 2000);
}

TEST(OrderedElementLoop, ConsumesEveryElementInOrder) {
    for (unsigned threads : {1u, 2u, 4u}) {
        PoolThreads pool(threads);
        for (std::size_t count : {0u, 5u, 32u, 33u, 511u, 512u, 513u, 2000u}) {
            std::vector<std::size_t> seen;
            seen.reserve(count);
            forEachElementInOrder<double>(
                count, [](std::size_t e, double& r) { r = 0.5 * static_cast<double>(e); },
                [&](std::size_t e, double r) {
                    ASSERT_EQ(r, 0.5 * static_cast<double>(e));
                    seen.push_back(e);
                });
            std::vector<std::size_t> expected(count);
            std::iota(expected.begin(), expected.end(), std::size_t{0});
            EXPECT_EQ(seen, expected) << "threads " << threads << " count " << count;
        }
    }
}

TEST(OrderedElementLoop, SumsAreBitIdenticalForAnyThreadCount) {
    // Terms of very different sizes: any change of summation order shows.
    const auto term = [](std::size_t e) {
        return (e % 7 == 0 ? 1e16 : 1.0) / static_cast<double>(e + 1);
    };
    std::vector<double> sums;
    for (unsigned threads : {1u, 2u, 3u, 4u}) {
        PoolThreads pool(threads);
        double sum = 0;
        forEachElementInOrder<double>(
            10000, [&](std::size_t e, double& r) { r = term(e); }, [&](std::size_t, double r) { sum += r; });
        sums.push_back(sum);
    }
    double plain = 0;
    for (std::size_t e = 0; e < 10000; ++e)
        plain += term(e);
    for (double s : sums)
        EXPECT_EQ(std::memcmp(&s, &plain, sizeof s), 0);
}

} // namespace
} // namespace flexgraph
