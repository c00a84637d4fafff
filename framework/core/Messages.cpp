#include "framework/core/Messages.h"

#include <cstdio>
#include <mutex>

namespace flexgraph::messages {

namespace {

struct State {
    std::mutex mutex;
    Sink sink = [](const Diagnostic& d) {
        std::fprintf(stderr, "%s\n", d.format().c_str());
    };
    Severity minimum = Severity::Notice;
};

State& state() {
    static State s;
    return s;
}

} // namespace

Sink setSink(Sink sink) {
    std::lock_guard lock(state().mutex);
    std::swap(state().sink, sink);
    return sink;
}

void setMinimumSeverity(Severity s) {
    std::lock_guard lock(state().mutex);
    state().minimum = s;
}

void emit(const Diagnostic& d) {
    std::lock_guard lock(state().mutex);
    if (static_cast<int>(d.severity) >= static_cast<int>(state().minimum) && state().sink)
        state().sink(d);
}

} // namespace flexgraph::messages
