/// CollisionPipeline and its parts: see CollisionPipeline.h.

#include "components/collision/CollisionPipeline.h"

#include <iostream>

#include "framework/core/Node.h"
#include "framework/core/ObjectFactory.h"
#include "framework/core/Text.h"
#include "framework/mechanics/SystemBuilder.h"

namespace flexgraph {

void ProximityIntersection::init(InitContext&) {
    if (d_alarmDistance.value() < d_contactDistance.value())
        throw ComponentError("alarmDistance (" + text::formatDouble(d_alarmDistance.value()) +
                             " m) is below contactDistance (" + text::formatDouble(d_contactDistance.value()) +
                             " m): pairs would push apart before they are detected");
}

void CollisionResponse::init(InitContext&) {
    if (d_response.value() == "FrictionContactConstraint")
        throw ComponentError("response FrictionContactConstraint needs SOFA's Lagrangian contact "
                             "(FreeMotionAnimationLoop and a constraint solver), which flexgraph does not have yet; "
                             "use PenalityContactForceField");
    if (!d_responseParams.value().empty())
        throw ComponentError("responseParams '" + d_responseParams.value() +
                             "' has no meaning for PenalityContactForceField: the pair stiffness comes from the "
                             "models' contactStiffness");
}

namespace {

/// The component of type T in the pipeline's node or an ancestor, required.
template <class T>
T& requirePart(InitContext& ctx, const Component& pipeline, std::string_view what, std::string_view example) {
    T* part = findInContext<T>(*pipeline.node(), what);
    if (part == nullptr)
        throw ComponentError("no " + std::string(what) + " in node " + pipeline.node()->path() +
                             " or its ancestors; add one (" + std::string(example) + ")");
    ctx.require(*part);
    return *part;
}

} // namespace

void CollisionPipeline::init(InitContext& ctx) {
    requirePart<BroadPhase>(ctx, *this, "broad phase", "<BruteForceBroadPhase/>");
    requirePart<NarrowPhase>(ctx, *this, "narrow phase", "<BVHNarrowPhase/>");
    requirePart<CollisionResponse>(ctx, *this, "collision response",
                                   "<CollisionResponse response=\"PenalityContactForceField\"/>");
    const auto& intersection = requirePart<ProximityIntersection>(
        ctx, *this, "intersection method", "<MinProximityIntersection alarmDistance=\"...\" contactDistance=\"...\"/>");
    distances_.alarm = intersection.d_alarmDistance.value();
    distances_.contact = intersection.d_contactDistance.value();
    if (d_depth.isSet())
        ctx.diagnostics().notice(location(), path(),
                                 "depth has no effect: the primitive trees always go down to single primitives");
    models_.clear();
    contacts_.clear();
}

void CollisionPipeline::join(const CollisionModel& model) {
    models_.push_back(&model);
}

void CollisionPipeline::checkOneSolverPerContact(const CollisionModel& model) const {
    for (const CollisionModel* other : models_)
        if (!other->isStatic() && other->solverNode() != model.solverNode() && !other->sharesGroupWith(model))
            throw ComponentError("contact between " + model.path() + " and " + other->path() +
                                 " would couple two ODE solvers (" + model.solverNode()->path() + ", " +
                                 other->solverNode()->path() +
                                 "); flexgraph does not merge solvers yet: put both bodies under one solver, or "
                                 "give the models a common group");
}

void CollisionPipeline::compileModel(const CollisionModel& model, SystemBuilder& builder) {
    if (model.isStatic())
        return;
    if (model.solverNode() == nullptr)
        throw SceneError(model.location(), model.path(),
                         "no ODE solver animates " + model.state().path() +
                             "; an obstacle's model needs moving=\"false\" (or simulated=\"false\")");
    if (contacts_.count(model.solverNode()) != 0)
        return;
    checkOneSolverPerContact(model);
    std::vector<const CollisionModel*> moving, fixed;
    for (const CollisionModel* m : models_) {
        if (m->isStatic())
            fixed.push_back(m);
        else if (m->solverNode() == model.solverNode())
            moving.push_back(m);
    }
    auto contact = std::make_unique<SurfaceContact>(*this, moving, fixed, distances_);
    if (d_verbose.value())
        std::cout << path() << ": contact of " << moving.size() << " moving and " << fixed.size()
                  << " static models under " << model.solverNode()->path() << "\n";
    builder.addOwnedForceField(*contact);
    builder.addStepLimiter(*contact);
    contacts_.emplace(model.solverNode(), std::move(contact));
}

nlohmann::ordered_json CollisionPipeline::result() const {
    SurfaceContactReport total;
    for (const auto& [node, contact] : contacts_) {
        const SurfaceContactReport r = contact->current();
        if (r.activePairs > 0)
            total.smallestGap = total.activePairs == 0 ? r.smallestGap : std::min(total.smallestGap, r.smallestGap);
        total.activePairs += r.activePairs;
        total.proximityPairs += r.proximityPairs;
    }
    return {{"activePairs", total.activePairs},
            {"proximityPairs", total.proximityPairs},
            {"smallestGap", total.smallestGap}};
}

namespace {

const bool registeredPipeline = registerComponent<CollisionPipeline>(
    {.tag = "CollisionPipeline",
     .description = "SOFA's collision pipeline: contact between the collision models below it",
     .aliases = {"DefaultPipeline"}});
const bool registeredBroadPhase = registerComponent<BroadPhase>(
    {.tag = "BruteForceBroadPhase",
     .description = "Broad phase: compares the collision models' overall boxes, pair by pair",
     .aliases = {"ParallelBruteForceBroadPhase"}});
const bool registeredNarrowPhase =
    registerComponent<NarrowPhase>({.tag = "BVHNarrowPhase",
                                    .description = "Narrow phase: the primitives' boxes in Bullet's btDbvt trees",
                                    .aliases = {"ParallelBVHNarrowPhase"}});
const bool registeredIntersection = registerComponent<ProximityIntersection>(
    {.tag = "MinProximityIntersection",
     .description = "Proximity detection: alarm and contact distances of the contact potential",
     .aliases = {"NewProximityIntersection", "LocalMinDistance"}});
const bool registeredResponse = registerComponent<CollisionResponse>(
    {.tag = "CollisionResponse",
     .description = "The response to contact: the penalty (log-penalty) contact potential",
     .aliases = {"DefaultContactManager"}});

} // namespace
} // namespace flexgraph
