#pragma once
/// Where notices and warnings go while a scene loads and runs. The default
/// sink prints to standard error; tests and tools may replace it.

#include <functional>

#include "framework/core/Error.h"

namespace flexgraph::messages {

using Sink = std::function<void(const Diagnostic&)>;

/// Installs a sink and returns the previous one.
Sink setSink(Sink sink);
void emit(const Diagnostic& d);

/// Notices are dropped below this severity (e.g. Warning for a quiet run).
void setMinimumSeverity(Severity s);

} // namespace flexgraph::messages
