#pragma once
/// forEachElementInOrder: a force field's loop over its elements, evaluated
/// on the WorkerPool's threads and summed on the caller's, in element order.
///
/// evaluate(e, result) computes element e's contribution (its energy, nodal
/// forces, stiffness block) from e alone: it runs on any thread, in any
/// order, and writes only `result`. consume(e, result) does every sum (into
/// the energy, the force vector, the matrix accumulator) and runs on the
/// calling thread for e = 0, 1, 2, ... So the sums happen in exactly the
/// order of the plain loop
///
///     for (e = 0; e < count; ++e) { evaluate(e, r); consume(e, r); }
///
/// and the results are bit-identical to it for any thread count.
///
/// Elements go in blocks; while the caller consumes block k, the workers
/// evaluate block k + 1, and the caller joins them once it is done. The two
/// block buffers belong to the calling thread (several threads may run
/// loops at once: the planner's samples) and grow once, on the first call,
/// so later calls allocate nothing.

#include <algorithm>
#include <cstddef>
#include <vector>

#include "framework/core/WorkerPool.h"

namespace flexgraph {

namespace element_loop {
/// Elements per block and per part. A part of 32 corotated tetrahedra is
/// ~0.1 ms of work: far above the cost of claiming it.
inline constexpr std::size_t blockSize = 512;
inline constexpr std::size_t partSize = 32;

/// Evaluates the elements [begin, end) into buffer[0, end - begin), one part
/// of partSize elements per call.
template <class Result, class Evaluate>
struct BlockTask {
    const Evaluate* evaluate;
    std::size_t begin;
    std::size_t end;
    Result* buffer;

    std::size_t parts() const { return (end - begin + partSize - 1) / partSize; }
    void operator()(std::size_t part) const {
        const std::size_t first = begin + part * partSize;
        const std::size_t last = std::min(end, first + partSize);
        for (std::size_t e = first; e < last; ++e)
            (*evaluate)(e, buffer[e - begin]);
    }
};
} // namespace element_loop

template <class Result, class Evaluate, class Consume>
void forEachElementInOrder(std::size_t count, const Evaluate& evaluate, const Consume& consume) {
    using namespace element_loop;
    WorkerPool& pool = WorkerPool::shared();
    // The plain loop when no other thread can help: then no buffer is needed
    // (a planner's sample thread that finds the pool busy allocates none).
    if (count <= partSize || pool.wouldRunInline()) {
        Result result;
        for (std::size_t e = 0; e < count; ++e) {
            evaluate(e, result);
            consume(e, result);
        }
        return;
    }
    thread_local std::vector<Result> buffers[2];
    for (std::vector<Result>& b : buffers)
        if (b.size() < blockSize)
            b.resize(blockSize);

    const auto block = [&](std::size_t k) {
        const std::size_t begin = std::min(count, k * blockSize);
        return BlockTask<Result, Evaluate>{&evaluate, begin, std::min(count, begin + blockSize), buffers[k % 2].data()};
    };
    BlockTask<Result, Evaluate> current = block(0);
    pool.run(current.parts(), current);
    for (std::size_t k = 0; current.begin < current.end; ++k) {
        // Block k + 1 is evaluated while block k is consumed (no parts after the last).
        BlockTask<Result, Evaluate> next = block(k + 1);
        WorkerPool::Job job(pool, next.parts(), next);
        for (std::size_t e = current.begin; e < current.end; ++e)
            consume(e, current.buffer[e - current.begin]);
        job.finish();
        current = next;
    }
}

} // namespace flexgraph
