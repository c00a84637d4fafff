#pragma once
/// BLAS on one thread, for numbers that do not depend on the thread count.
///
/// OpenBLAS splits the blocked factorisations CHOLMOD's supernodal solver
/// calls (dpotrf and its updates) over its threads, and the split changes
/// the order of the sums: on the clamped bar of tools/bench/bench_clamped_bar
/// (30k tetrahedra) the states after three steps differed in the last bits
/// between OPENBLAS_NUM_THREADS=1 and 2. flexgraph's own threads
/// (WorkerPool.h) keep results identical for any thread count, and the
/// default OpenBLAS thread count is the machine's core count: so the solvers
/// that call BLAS pin it to one thread first.
///
/// CHOLMOD's own OpenMP loops (the supernodal scatter) do not change the
/// numbers, but they ask for 4 threads whatever OMP_NUM_THREADS says; on a
/// 2-core machine waking them cost 40% of the CPU time of a step of the
/// 3k-tetrahedron bar (2.75 s against 1.71 s for 100 steps, identical
/// states). They are made to run on the calling thread too.

namespace flexgraph {

/// Sets OpenBLAS (if it is the BLAS loaded: found by its symbol) to run on
/// the calling thread only, and OpenMP's parallel regions to run inactive,
/// once per process. Other BLAS libraries are left as they are (the
/// reference BLAS is single-threaded).
void useSingleThreadedBlas();

/// The threads the loaded OpenBLAS uses, or 0 when the BLAS is not OpenBLAS.
int blasThreadCount();

} // namespace flexgraph
