#pragma once
/// Counts heap allocations while a simulation steps: MuJoCo's discipline that
/// a warmed-up time step allocates nothing. Linking this (by calling it)
/// replaces the global operator new of the test program with a counting one
/// (not under ThreadSanitizer, whose runtime owns operator new: there
/// countsAllocations() is false).

#include "framework/simulation/Simulation.h"

namespace flexgraph::test {

/// False in a ThreadSanitizer build: tests then skip their allocation check.
bool countsAllocations();

/// Runs `warmup` steps (patterns, factorisations, work vectors), then counts
/// the operator new calls made during the next `steps` steps.
long allocationsDuringSteps(Simulation& sim, int steps, int warmup = 5);

} // namespace flexgraph::test
