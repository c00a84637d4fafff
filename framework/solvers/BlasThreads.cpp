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
    });
}

int blasThreadCount() {
    const auto get = reinterpret_cast<GetThreads>(dlsym(RTLD_DEFAULT, "openblas_get_num_threads"));
    return get != nullptr ? get() : 0;
}

} // namespace flexgraph
