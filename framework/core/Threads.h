#pragma once
/// Work spread over threads without taking the process down: a thread the
/// system refuses to start (its limit on threads or memory) becomes a
/// ComponentError, and an exception thrown by a task reaches the caller,
/// both after every thread that did start has been joined. (A std::thread
/// destroyed unjoined, or an exception leaving a thread's function, calls
/// std::terminate.)

#include <cstddef>
#include <exception>
#include <string>
#include <string_view>
#include <thread>
#include <vector>

#include "framework/core/Error.h"

namespace flexgraph {

/// The error for a thread that could not be started, e.g. "could not start
/// thread 3 of 4 for the samples of /root/planner: Resource temporarily unavailable".
ComponentError threadStartError(std::size_t thread, std::size_t count, std::string_view purpose,
                                const std::exception& e);

/// Calls task(j) for j in [0, count): j = 0 on the calling thread, each other
/// j on a thread of its own. Returns when all have finished. Throws
/// threadStartError when a thread cannot start (the tasks already started are
/// finished and joined first, task 0 is not run), else rethrows the first
/// exception of a task in the order of j.
template <class Task>
void runOnThreads(std::size_t count, Task&& task, std::string_view purpose) {
    if (count <= 1) {
        if (count == 1)
            task(std::size_t{0});
        return;
    }
    std::vector<std::exception_ptr> failures(count);
    std::vector<std::thread> workers;
    workers.reserve(count - 1);
    const auto guarded = [&](std::size_t j) {
        try {
            task(j);
        } catch (...) {
            failures[j] = std::current_exception();
        }
    };
    const auto joinAll = [&] {
        for (std::thread& w : workers)
            w.join();
    };
    for (std::size_t j = 1; j < count; ++j) {
        try {
            workers.emplace_back(guarded, j);
        } catch (const std::exception& e) { // std::system_error, or std::bad_alloc for the thread's state
            joinAll();
            throw threadStartError(j, count, purpose, e);
        }
    }
    guarded(0);
    joinAll();
    for (const std::exception_ptr& f : failures)
        if (f)
            std::rethrow_exception(f);
}

} // namespace flexgraph
