#pragma once
/// `flexgraph run SCENE --trajectory plan.json` and the Python module's
/// replay: the hands follow a planned trajectory instead of the scene's
/// keyframes. Each hand of the plan is matched to the HandController whose
/// label (or whose Trajectory's name) is the hand's name; the controllers
/// are those of the compiled systems, so nothing walks the graph. Every hand
/// must match one controller of its template, and its first pose must be
/// the scene's start pose: a plan for another scene is an error, not a jump.

#include <string>
#include <vector>

#include "components/trajectory/Keyframes.h"

namespace flexgraph {

class Simulation;

/// Replaces the matched hands' keyframes in the initialised `sim`; `source`
/// names the plan in messages. Throws std::runtime_error on a mismatch.
void replaceHandTrajectories(Simulation& sim, const std::string& source, const std::vector<Keyframes>& plan);

} // namespace flexgraph
