/// flexgraph render SCENE [--state summary.json] [--output DIR]: one
/// snapshot frame per camera, at the scene's initial state or at the states
/// a run's summary.json recorded (its "states": one list of coordinates per
/// point or frame, keyed by the state's path). The frame is numbered by the
/// summary's step count (0 without one).

#include <cmath>
#include <cstdint>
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
#include "framework/simulation/RunLength.h"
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

/// A failure at a place of the summary, e.g. `out/summary.json: states["/root/ring/state"][3][1]: ...`.
[[noreturn]] void failAt(const std::string& file, const std::string& where, const std::string& what) {
    throw std::runtime_error(file + ": " + where + ": " + what);
}

std::string typeOf(const Json& j) {
    return j.is_number_float() ? "the number " + j.dump() : std::string(j.type_name());
}

/// One state's entries: `state->size()` arrays of `per` finite numbers each.
std::vector<double> readPoints(const std::string& file, const std::string& where, const Json& points,
                               const MechanicalState& state) {
    const std::size_t count = static_cast<std::size_t>(state.size()), per = coordSize(state.kind());
    if (!points.is_array())
        failAt(file, where, "expected an array of points, found " + typeOf(points));
    if (points.size() != count)
        failAt(file, where,
               "has " + std::to_string(points.size()) + " entries, the scene's state has " + std::to_string(count));
    std::vector<double> q;
    q.reserve(count * per);
    for (std::size_t i = 0; i < count; ++i) {
        const Json& p = points[i];
        const std::string at = where + "[" + std::to_string(i) + "]";
        if (!p.is_array() || p.size() != per)
            failAt(file, at,
                   "expected an array of " + std::to_string(per) + " numbers, found " +
                       (p.is_array() ? "an array of " + std::to_string(p.size()) : typeOf(p)));
        for (std::size_t k = 0; k < per; ++k) {
            if (!p[k].is_number() || !std::isfinite(p[k].get<double>()))
                failAt(file, at + "[" + std::to_string(k) + "]", "expected a finite number, found " + typeOf(p[k]));
            q.push_back(p[k].get<double>());
        }
    }
    return q;
}

/// The summary's "steps", the frame number: a whole number >= 0 (0 when absent).
long readSteps(const std::string& file, const Json& summary) {
    if (!summary.contains("steps"))
        return 0;
    const Json& steps = summary["steps"];
    if (!steps.is_number_integer() || steps.get<std::int64_t>() < 0 ||
        (steps.is_number_unsigned() && steps.get<std::uint64_t>() > std::uint64_t(maxRunSteps)))
        failAt(file, "steps",
               "expected a whole number of steps from 0 to " + std::to_string(maxRunSteps) + ", found " +
                   typeOf(steps));
    return steps.get<long>();
}

/// Sets every state the summary lists; returns the summary's step count.
long applyStates(Simulation& sim, const std::string& file) {
    const Json summary = readJson(file);
    if (!summary.is_object())
        failAt(file, "the top level", "expected a JSON object (a run's summary.json), found " + typeOf(summary));
    if (!summary.contains("states") || !summary["states"].is_object())
        throw std::runtime_error(file + ": no \"states\" object (write it with flexgraph run)");
    const long steps = readSteps(file, summary);
    for (const auto& [path, points] : summary["states"].items()) {
        const std::string where = "states[" + Json(path).dump() + "]";
        std::string why;
        auto* state = dynamic_cast<MechanicalState*>(paths::findObject(sim.root(), path, why));
        if (state == nullptr)
            failAt(file, where, "not a mechanical state of the scene" + (why.empty() ? "" : ": " + why));
        const std::vector<double> q = readPoints(file, where, points, *state);
        state->readPositions(q.data());
    }
    return steps;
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
