#include "framework/core/WorkerPool.h"

#include <utility>

#include "framework/core/Threads.h"

namespace flexgraph {

namespace {
/// Set on the pool's own threads: a job they start runs inline.
thread_local bool onPoolThread = false;
} // namespace

WorkerPool& WorkerPool::shared() {
    static WorkerPool pool;
    return pool;
}

WorkerPool::~WorkerPool() {
    stopWorkers();
}

void WorkerPool::setThreadCount(unsigned count) {
    stopWorkers();
    const unsigned workers = count > 1 ? count - 1 : 0;
    workers_.reserve(workers);
    for (unsigned j = 0; j < workers; ++j) {
        try {
            workers_.emplace_back([this] { workerLoop(); });
        } catch (const std::exception& e) { // std::system_error, or std::bad_alloc
            stopWorkers();
            throw threadStartError(j + 1, count, "the element evaluation", e);
        }
    }
}

void WorkerPool::stopWorkers() {
    {
        std::lock_guard lock(mutex_);
        stopping_ = true;
    }
    wake_.notify_all();
    for (std::thread& w : workers_)
        w.join();
    workers_.clear();
    std::lock_guard lock(mutex_);
    stopping_ = false;
}

bool WorkerPool::wouldRunInline() const {
    return workers_.empty() || onPoolThread || busy_.test(std::memory_order_relaxed);
}

bool WorkerPool::tryAcquire() {
    return !workers_.empty() && !onPoolThread && !busy_.test_and_set(std::memory_order_acquire);
}

void WorkerPool::release() {
    busy_.clear(std::memory_order_release);
}

void WorkerPool::post(PartFunction function, void* task, std::size_t parts) {
    {
        std::unique_lock lock(mutex_);
        // A worker that woke too late for the last job may still be leaving
        // runParts: let it go before the job's fields change.
        finished_.wait(lock, [&] { return active_ == 0; });
        work_.function = function;
        work_.task = task;
        work_.parts = parts;
        work_.next.store(0, std::memory_order_relaxed);
        failure_ = nullptr;
        ++generation_;
    }
    wake_.notify_all();
}

void WorkerPool::runParts() {
    for (std::size_t j; (j = work_.next.fetch_add(1, std::memory_order_relaxed)) < work_.parts;) {
        try {
            work_.function(work_.task, j);
        } catch (...) {
            std::lock_guard lock(mutex_);
            if (!failure_)
                failure_ = std::current_exception();
        }
    }
}

std::exception_ptr WorkerPool::helpAndWait() {
    runParts();
    // Every part is claimed; wait for the workers still running one. Their
    // writes are visible once they have left (active_ is guarded by mutex_).
    std::unique_lock lock(mutex_);
    finished_.wait(lock, [&] { return active_ == 0; });
    return std::exchange(failure_, nullptr);
}

void WorkerPool::workerLoop() {
    onPoolThread = true;
    std::size_t seen = 0;
    std::unique_lock lock(mutex_);
    for (;;) {
        wake_.wait(lock, [&] { return stopping_ || generation_ != seen; });
        if (stopping_)
            return;
        seen = generation_;
        ++active_;
        lock.unlock();
        runParts();
        lock.lock();
        --active_;
        finished_.notify_all();
    }
}

} // namespace flexgraph
