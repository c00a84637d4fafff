#include "framework/io/RunSummary.h"

#include <algorithm>
#include <cmath>
#include <optional>

#include <nlohmann/json.hpp>

#include "framework/core/Text.h"
#include "framework/io/ResultReporter.h"
#include "framework/mechanics/MechanicalState.h"

namespace flexgraph {

namespace {

using Json = nlohmann::ordered_json;

void collectStates(const Node& node, Json& out) {
    for (const auto& c : node.components()) {
        const auto* state = dynamic_cast<const MechanicalState*>(c.get());
        if (state == nullptr)
            continue;
        const int per = coordSize(state->kind());
        std::vector<double> q(static_cast<std::size_t>(state->coordCount()));
        state->writePositions(q.data());
        Json points = Json::array();
        if (const auto bad = std::find_if_not(q.begin(), q.end(), [](double x) { return std::isfinite(x); });
            bad != q.end())
            throw SceneError(state->location(), state->path(),
                             "position " + std::to_string((bad - q.begin()) / per) + " is " + text::formatDouble(*bad) +
                                 ", not a finite number: the run failed");
        for (int i = 0; i < state->size(); ++i)
            points.push_back(std::vector<double>(q.begin() + per * i, q.begin() + per * (i + 1)));
        out[state->path()] = std::move(points);
    }
    for (const auto& child : node.children())
        collectStates(*child, out);
}

/// The JSON path ("/peakForce/left") of the first number in `j` that is not
/// finite, and that number; nothing when all are finite. (JSON has no inf or
/// nan: nlohmann would write them as null.)
std::optional<std::pair<std::string, double>> firstNonFinite(const Json& j, const std::string& at = "") {
    if (j.is_number_float() && !std::isfinite(j.get<double>()))
        return std::pair{at.empty() ? std::string("/") : at, j.get<double>()};
    if (j.is_object()) {
        for (const auto& [key, value] : j.items())
            if (auto bad = firstNonFinite(value, at + "/" + key))
                return bad;
    } else if (j.is_array()) {
        for (std::size_t i = 0; i < j.size(); ++i)
            if (auto bad = firstNonFinite(j[i], at + "/" + std::to_string(i)))
                return bad;
    }
    return std::nullopt;
}

/// A result that is not a finite number fails the run, naming who made it.
void requireFinite(const Json& j, const Base& owner, const std::string& what) {
    if (const auto bad = firstNonFinite(j))
        throw SceneError(owner.location(), owner.path(),
                         what + " " + bad->first + " is " + text::formatDouble(bad->second) +
                             ", not a finite number: the run failed (look for an overflowing parameter)");
}

/// The reporters' results by path, and the conjunction of their verdicts.
void collectResults(const Node& node, Json& results, std::optional<bool>& success) {
    for (const auto& c : node.components()) {
        const auto* reporter = dynamic_cast<const ResultReporter*>(c.get());
        if (reporter == nullptr)
            continue;
        results[c->path()] = reporter->result();
        requireFinite(results[c->path()], *c, "the result");
        if (const std::optional<bool> verdict = reporter->success())
            success = success.value_or(true) && *verdict;
    }
    for (const auto& child : node.children())
        collectResults(*child, results, success);
}

Json states(const Simulation& sim) {
    Json out = Json::object();
    collectStates(sim.root(), out);
    return out;
}

/// Pretty JSON, but one line per point: "states" stays readable for large meshes.
std::string compactStates(const Json& states, const std::string& indent) {
    std::string out = "{";
    bool firstState = true;
    for (const auto& [path, points] : states.items()) {
        out += (firstState ? "\n" : ",\n") + indent + "  " + Json(path).dump() + ": [";
        firstState = false;
        for (std::size_t i = 0; i < points.size(); ++i)
            out += (i ? ",\n" : "\n") + indent + "    " + points[i].dump();
        out += "\n" + indent + "  ]";
    }
    return out + "\n" + indent + "}";
}

} // namespace

std::string statesJson(const Simulation& simulation) {
    return compactStates(states(simulation), "") + "\n";
}

std::string runSummaryJson(const Simulation& sim, const RunInfo& info) {
    const RunStatistics& s = sim.statistics();
    Json j;
    j["flexgraph"] = FLEXGRAPH_VERSION;
    j["scene"] = info.scene;
    j["steps"] = s.steps;
    j["simulatedTime"] = sim.time();
    j["dt"] = sim.dt();
    j["wallTime"] = info.wallSeconds;
    j["newtonIterations"] = {{"total", s.newtonIterations}, {"maxPerStep", s.maxNewtonIterations}};
    j["linearSolves"] = s.linearSolves;
    j["subSteps"] = s.subSteps;
    j["loadIncrements"] = s.loadIncrements;
    double potential = 0, kinetic = 0;
    Configuration q;
    DofVector v;
    for (const auto& system : sim.compiled().systems) {
        system->gather(q, v);
        potential += system->potentialEnergy(q);
        kinetic += system->kineticEnergy(q, v);
    }
    j["finalEnergy"] = {{"potential", potential}, {"kinetic", kinetic}, {"total", potential + kinetic}};
    requireFinite(j["finalEnergy"], sim.root(), "the final energy");
    Json results = Json::object();
    std::optional<bool> success;
    collectResults(sim.root(), results, success);
    if (success)
        j["success"] = *success;
    if (!results.empty())
        j["results"] = std::move(results);
    std::string text = j.dump(2);
    text.erase(text.find_last_of('}')); // reopen the object: "states" follows, one point per line
    while (!text.empty() && (text.back() == '\n' || text.back() == ' '))
        text.pop_back();
    return text + ",\n  \"states\": " + compactStates(states(sim), "  ") + "\n}\n";
}

} // namespace flexgraph
