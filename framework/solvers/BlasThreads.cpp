#include "framework/solvers/BlasThreads.h"

#include <dlfcn.h>
#include <mutex>

namespace flexgraph {

namespace {
using SetThreads = void (*)(int);
using GetThreads = int (*)();
} // namespace

void useSingleThreadedBlas() {
    static std::once_flag once;
    std::call_once(once, [] {
        // Looked up rather than declared: the BLAS is chosen at run time
        // (Debian's alternatives), and only OpenBLAS has this symbol.
        if (const auto set = reinterpret_cast<SetThreads>(dlsym(RTLD_DEFAULT, "openblas_set_num_threads")))
            set(1);
        // CHOLMOD's supernodal scatter asks OpenMP for 4 threads outright
        // (num_threads(4), which OMP_NUM_THREADS does not cap); on 2 cores
        // their waking and spinning cost 40% of a step's CPU time on the
        // clamped bar. Zero active levels makes every parallel region run on
        // the thread that meets it (a process-wide setting in GCC 12's libgomp).
        if (const auto set = reinterpret_cast<SetThreads>(dlsym(RTLD_DEFAULT, "omp_set_max_active_levels")))
            set(0);
    });
}

int blasThreadCount() {
    const auto get = reinterpret_cast<GetThreads>(dlsym(RTLD_DEFAULT, "openblas_get_num_threads"));
    return get != nullptr ? get() : 0;
}

} // namespace flexgraph
