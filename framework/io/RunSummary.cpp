#include "framework/io/RunSummary.h"

#include <nlohmann/json.hpp>

#include "framework/io/SummaryReporter.h"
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
        for (int i = 0; i < state->size(); ++i)
            points.push_back(std::vector<double>(q.begin() + per * i, q.begin() + per * (i + 1)));
        out[state->path()] = std::move(points);
    }
    for (const auto& child : node.children())
        collectStates(*child, out);
}

/// Every SummaryReporter's values, keyed by its path, in graph order.
void collectReports(const Node& node, Json& out) {
    for (const auto& c : node.components())
        if (const auto* reporter = dynamic_cast<const SummaryReporter*>(c.get())) {
            Json values = Json::object();
            for (const auto& [name, value] : reporter->summaryValues())
                values[name] = value;
            out[c->path()] = std::move(values);
        }
    for (const auto& child : node.children())
        collectReports(*child, out);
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
    Json reports = Json::object();
    collectReports(sim.root(), reports);
    if (!reports.empty())
        j["reports"] = std::move(reports);
    std::string text = j.dump(2);
    text.erase(text.find_last_of('}')); // reopen the object: "states" follows, one point per line
    while (!text.empty() && (text.back() == '\n' || text.back() == ' '))
        text.pop_back();
    return text + ",\n  \"states\": " + compactStates(states(sim), "  ") + "\n}\n";
}

} // namespace flexgraph
