#include "components/controller/TrajectoryReplay.h"

#include <stdexcept>
#include <string>
#include <vector>

#include "components/controller/HandController.h"
#include "components/trajectory/TrajectoryFile.h"
#include "framework/core/Text.h"
#include "framework/simulation/Simulation.h"

namespace flexgraph {

namespace {

std::vector<HandController*> handControllers(Simulation& sim) {
    std::vector<HandController*> hands;
    for (const auto& system : sim.compiled().systems)
        for (const ForceField* f : system->forceFields)
            if (auto* h = dynamic_cast<HandController*>(const_cast<ForceField*>(f)))
                hands.push_back(h);
    return hands;
}

HandController& matchingHand(const std::vector<HandController*>& hands, const Keyframes& k, const std::string& file) {
    std::string names;
    for (HandController* h : hands) {
        if (h->label() == k.hand || h->trajectory().name() == k.hand)
            return *h;
        names += (names.empty() ? "" : ", ") + h->label();
    }
    throw std::runtime_error(file + ": no hand '" + k.hand +
                             "' in the scene (its hands: " + (names.empty() ? std::string("none") : names) + ")");
}

} // namespace

void replaceHandTrajectories(Simulation& sim, const std::string& file, const std::vector<Keyframes>& plan) {
    const std::vector<HandController*> hands = handControllers(sim);
    for (const Keyframes& k : plan) {
        HandController& hand = matchingHand(hands, k, file);
        Trajectory& path = hand.trajectory();
        if (k.kind != path.kind())
            throw std::runtime_error(file + ": hand '" + k.hand + "' is " + kindName(k.kind) + " but " + path.path() +
                                     " is " + kindName(path.kind()));
        const Vec3 sceneStart = path.evaluate(sim.time()).pose.center;
        const double offset =
            (KeyframeCurve(k, path.curve().interpolation()).evaluate(sim.time()).pose.center - sceneStart).norm();
        if (offset > 1e-9)
            throw std::runtime_error(file + ": hand '" + k.hand + "' starts " + text::formatDouble(offset) +
                                     " m away from the scene's start pose of " + path.path() +
                                     " (a plan for another scene?)");
        path.replaceKeyframes(k);
    }
}

} // namespace flexgraph
