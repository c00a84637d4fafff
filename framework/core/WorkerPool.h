#pragma once
/// WorkerPool: the threads that evaluate elements inside a time step.
///
/// A job is `parts` independent calls task(j); the pool's threads and the
/// caller claim parts from a shared counter until none is left. Which thread
/// runs which part varies from run to run, so a task may only write what
/// belongs to its part (a slot per element): sums are the caller's, made
/// afterwards in a fixed order (OrderedElementLoop.h). That is what makes
/// results bit-identical for any thread count.
///
/// The threads start once (setThreadCount) and wait on a condition variable
/// between jobs: a job allocates nothing, so a time step stays free of
/// allocation. One job runs at a time; a caller that finds the pool busy
/// (another thread's job, e.g. the planner's per-sample threads) or that is
/// itself one of the pool's threads runs its parts alone, inline — the same
/// numbers, only slower. A task that throws on a worker has its exception
/// rethrown by the caller once every part has ended.

#include <atomic>
#include <condition_variable>
#include <cstddef>
#include <exception>
#include <mutex>
#include <thread>
#include <vector>

namespace flexgraph {

class WorkerPool {
public:
    /// The process's pool. It starts with one thread (the caller: no worker).
    static WorkerPool& shared();

    WorkerPool() = default;
    WorkerPool(const WorkerPool&) = delete;
    WorkerPool& operator=(const WorkerPool&) = delete;
    ~WorkerPool();

    /// Threads that take part in a job, the caller included (>= 1). Joins the
    /// current workers and starts count - 1 new ones; call it between runs,
    /// never while a job runs. Throws ComponentError if a thread cannot start
    /// (the pool is then left with the caller alone).
    void setThreadCount(unsigned count);
    unsigned threadCount() const { return static_cast<unsigned>(workers_.size()) + 1; }
    /// Whether a job started from this thread now would run inline: a single
    /// thread, a call from a worker, or another caller's job running. (It
    /// may change the next moment; a Job checks again.)
    bool wouldRunInline() const;

    /// A job started by the caller: its parts are claimed by the workers at
    /// once, and by the caller in `finish`. Between start and finish the
    /// caller may do other work (consume the previous block's results).
    class Job;

    /// Calls task(j) for every j in [0, parts) and returns when all are done.
    template <class Task>
    void run(std::size_t parts, Task& task);

private:
    using PartFunction = void (*)(void* task, std::size_t part);
    struct Work {
        PartFunction function = nullptr;
        void* task = nullptr;
        std::size_t parts = 0;
        std::atomic<std::size_t> next{0}; ///< the next part to claim
    };

    /// False when the caller must run inline: a single thread, a call from a
    /// worker, or another job running.
    bool tryAcquire();
    void release();
    void post(PartFunction function, void* task, std::size_t parts);
    /// Claims parts until none is left, then waits for the workers' last ones;
    /// returns the first exception a part threw, if any.
    std::exception_ptr helpAndWait();
    void workerLoop();
    void runParts();
    void stopWorkers();

    std::vector<std::thread> workers_;
    std::atomic_flag busy_; ///< set while a caller's job runs (a flag: the caller may test it again, nested)
    std::mutex mutex_;
    std::condition_variable wake_;
    std::condition_variable finished_;
    Work work_;
    std::size_t generation_ = 0; ///< counts posted jobs (guarded by mutex_)
    std::size_t active_ = 0;     ///< workers inside runParts (guarded by mutex_)
    std::exception_ptr failure_; ///< the first exception of this job's parts (guarded by mutex_)
    bool stopping_ = false;
};

/// A job posted to the pool, finished (helped and waited for) by the caller.
/// If the pool cannot take the job (see tryAcquire), finish runs every part.
class WorkerPool::Job {
public:
    template <class Task>
    Job(WorkerPool& pool, std::size_t parts, Task& task)
        : pool_(pool)
        , function_(&call<Task>)
        , task_(&task)
        , parts_(parts)
        , pooled_(parts > 0 && pool.tryAcquire()) {
        if (pooled_)
            pool_.post(function_, task_, parts_);
    }
    Job(const Job&) = delete;
    Job& operator=(const Job&) = delete;
    /// Waits for the parts still running (a job is never abandoned half done).
    ~Job() { finish(); }

    void finish() {
        if (finished_)
            return;
        finished_ = true;
        if (!pooled_) {
            for (std::size_t j = 0; j < parts_; ++j)
                function_(task_, j);
            return;
        }
        const std::exception_ptr failure = pool_.helpAndWait();
        pool_.release();
        if (failure)
            std::rethrow_exception(failure);
    }

private:
    template <class Task>
    static void call(void* task, std::size_t part) {
        (*static_cast<Task*>(task))(part);
    }

    WorkerPool& pool_;
    PartFunction function_;
    void* task_;
    std::size_t parts_;
    bool pooled_;
    bool finished_ = false;
};

template <class Task>
void WorkerPool::run(std::size_t parts, Task& task) {
    Job job(*this, parts, task);
    job.finish();
}

} // namespace flexgraph
