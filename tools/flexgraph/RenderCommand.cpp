/// flexgraph render SCENE [--state summary.json] [--output DIR]: one
/// snapshot frame per camera, at the scene's initial state or at the states
/// a run's summary.json recorded (its "states": one list of coordinates per
/// point or frame, keyed by the state's path). The frame is numbered by the
/// summary's step count (0 without one).

#include <cstdio>
#include <fstream>
#include <sstream>

#include <nlohmann/json.hpp>

#include "framework/core/Messages.h"
#include "framework/core/PathResolver.h"
#include "framework/io/AtomicFile.h"
#include "framework/io/SceneLoader.h"
#include "framework/mechanics/MechanicalState.h"
#include "framework/render/SnapshotRecorder.h"
#include "framework/simulation/Simulation.h"

#include "Commands.h"

namespace flexgraph::cli {

namespace {

using Json = nlohmann::json;

Json readJson(const std::string& file) {
    std::ifstream in(file);
    if (!in)
        throw std::runtime_error(file + ": cannot be read");
    try {
        return Json::parse(in);
    } catch (const Json::exception& e) {
        throw std::runtime_error(file + ": not valid JSON: " + e.what());
    }
}

/// Sets every state the summary lists; returns the summary's step count.
long applyStates(Simulation& sim, const std::string& file) {
    const Json summary = readJson(file);
    if (!summary.contains("states") || !summary["states"].is_object())
        throw std::runtime_error(file + ": no \"states\" object (write it with flexgraph run)");
    for (const auto& [path, points] : summary["states"].items()) {
        std::string why;
        auto* state = dynamic_cast<MechanicalState*>(paths::findObject(sim.root(), path, why));
        if (state == nullptr)
            throw std::runtime_error(file + ": state '" + path + "' is not a mechanical state of the scene" +
                                     (why.empty() ? "" : ": " + why));
        const int per = coordSize(state->kind());
        if (!points.is_array() || static_cast<int>(points.size()) != state->size())
            throw std::runtime_error(file + ": state '" + path + "' has " + std::to_string(points.size()) +
                                     " entries, the scene's has " + std::to_string(state->size()));
        std::vector<double> q;
        for (const Json& p : points) {
            if (!p.is_array() || static_cast<int>(p.size()) != per)
                throw std::runtime_error(file + ": state '" + path + "': each entry needs " + std::to_string(per) +
                                         " numbers");
            for (const Json& x : p)
                q.push_back(x.get<double>());
        }
        state->readPositions(q.data());
    }
    return summary.value("steps", 0L);
}

} // namespace

int render(const RenderOptions& options) {
    if (options.quiet)
        messages::setMinimumSeverity(Severity::Warning);
    try {
        ensureWritableDirectory(options.output); // before any work
        Diagnostics notices;
        auto root = loadScene(options.scene, notices);
        for (const Diagnostic& d : notices.all())
            messages::emit(d);
        Simulation sim(std::move(root));
        sim.init();
        const long frame = options.state.empty() ? 0 : applyStates(sim, options.state);
        sim.refreshOutputs(); // element outputs (colour maps) of the states just set
        SnapshotRecorder recorder(sim, options.output, {}, options.supersample);
        recorder.record(frame);
        if (!options.quiet)
            for (const std::string& f : recorder.written())
                std::fprintf(stderr, "wrote %s\n", f.c_str());
        return 0;
    } catch (const SceneError& e) {
        for (const Diagnostic& d : e.diagnostics())
            std::fprintf(stderr, "%s\n", d.format().c_str());
    } catch (const std::exception& e) {
        std::fprintf(stderr, "flexgraph: error: %s\n", e.what());
    }
    return 1;
}

} // namespace flexgraph::cli
