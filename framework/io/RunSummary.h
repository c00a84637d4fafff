#pragma once
/// The JSON summary of a run (summary.json): what was run, what it cost, and
/// every state's final positions keyed by the state's path. States are
/// written with shortest round-trip numbers, so that the same scene and build
/// give byte-identical "states". Components that are ResultReporters
/// (ResultReporter.h) add their results under "results", keyed by path, and
/// may set the run's "success".

#include <string>

#include "framework/simulation/Simulation.h"

namespace flexgraph {

struct RunInfo {
    std::string scene;
    double wallSeconds = 0;
};

/// The summary as JSON text.
std::string runSummaryJson(const Simulation& simulation, const RunInfo& info);

/// Every MechanicalObject's final positions as a JSON object keyed by path:
/// a Vec3 as [x, y, z], a Rigid3 as [x, y, z, qx, qy, qz, qw].
std::string statesJson(const Simulation& simulation);

} // namespace flexgraph
