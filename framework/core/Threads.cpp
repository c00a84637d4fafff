#include "framework/core/Threads.h"

namespace flexgraph {

ComponentError threadStartError(std::size_t thread, std::size_t count, std::string_view purpose,
                                const std::exception& e) {
    return ComponentError("could not start thread " + std::to_string(thread + 1) + " of " + std::to_string(count) +
                          " for " + std::string(purpose) + ": " + e.what() +
                          " (the system's limit on threads or memory; use fewer threads)");
}

} // namespace flexgraph
