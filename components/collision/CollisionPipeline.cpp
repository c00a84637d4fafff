/// CollisionPipeline and its parts: see CollisionPipeline.h.

#include "components/collision/CollisionPipeline.h"

#include <iostream>
#include <optional>

#include "framework/core/Node.h"
#include "framework/core/ObjectFactory.h"
#include "framework/core/Text.h"
#include "framework/mechanics/SystemBuilder.h"

namespace flexgraph {

void ProximityIntersection::init(InitContext& ctx) {
    if (d_filters.isSet() || d_angleCone.isSet())
        ctx.diagnostics().notice(location(), path(),
                                 "useLMDFilters and angleCone have no effect: Lagrangian contact leaves a point "
                                 "nearest to a triangle's edge or vertex to the nearer neighbouring triangle "
                                 "instead, and the penalty response sums every pair in its band");
    if (d_alarmDistance.value() < d_contactDistance.value())
        throw ComponentError("alarmDistance (" + text::formatDouble(d_alarmDistance.value()) +
                             " m) is below contactDistance (" + text::formatDouble(d_contactDistance.value()) +
                             " m): pairs would push apart before they are detected");
}

void CollisionResponse::init(InitContext&) {
    lagrangian_ = d_response.value() == "FrictionContactConstraint";
    // 'name=value&name=value', SOFA's syntax; only mu has a meaning here.
    // SOFA's FrictionContact defaults to mu = 0.8; the penalty to none.
    mu_ = lagrangian_ ? 0.8 : 0.0;
    std::string params = d_responseParams.value();
    while (!params.empty()) {
        const std::size_t end = params.find('&');
        const std::string item = params.substr(0, end);
        params = end == std::string::npos ? "" : params.substr(end + 1);
        const std::size_t eq = item.find('=');
        const std::string name(text::trim(item.substr(0, eq)));
        if (name != "mu" || eq == std::string::npos)
            throw ComponentError("responseParams: '" + item + "' is not understood; " + d_response.value() +
                                 " takes mu=<friction coefficient>");
        const std::optional<double> mu = text::parseDouble(text::trim(item.substr(eq + 1)));
        if (!mu || *mu < 0)
            throw ComponentError("responseParams: mu must be a number >= 0, not '" + item.substr(eq + 1) + "'");
        mu_ = *mu;
    }
}

void CollisionGroupManager::init(InitContext& ctx) {
    ctx.diagnostics().notice(location(), path(),
                             "flexgraph's collision pipeline always solves bodies in contact as one system; "
                             "this tag changes nothing");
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
    response_ = &requirePart<CollisionResponse>(ctx, *this, "collision response",
                                                "<CollisionResponse response=\"PenalityContactForceField\"/>");
    distances_ =
        requirePart<IntersectionMethod>(ctx, *this, "intersection method",
                                        "<MinProximityIntersection alarmDistance=\"...\" contactDistance=\"...\"/>")
            .distances();
    if (d_depth.isSet())
        ctx.diagnostics().notice(location(), path(),
                                 "depth has no effect: the primitive trees always go down to single primitives");
    models_.clear();
    groupOf_.clear();
    contacts_.clear();
    lagrangianContact_.reset();
}

void CollisionPipeline::join(const CollisionModel& model) {
    models_.push_back(&model);
}

bool CollisionPipeline::mayCollide(const CollisionModel& a, const CollisionModel& b) {
    if (&a.state() == &b.state())
        return a.selfCollision() && b.selfCollision();
    return !a.sharesGroupWith(b);
}

void CollisionPipeline::formGroups() {
    // Union-find over the moving models: two that may collide share a group.
    std::vector<const CollisionModel*> moving;
    for (const CollisionModel* m : models_)
        if (!m->isStatic())
            moving.push_back(m);
    std::vector<std::size_t> parent(moving.size());
    for (std::size_t i = 0; i < parent.size(); ++i)
        parent[i] = i;
    const auto root = [&](std::size_t i) {
        while (parent[i] != i)
            i = parent[i] = parent[parent[i]];
        return i;
    };
    for (std::size_t i = 0; i < moving.size(); ++i)
        for (std::size_t j = i + 1; j < moving.size(); ++j)
            if (mayCollide(*moving[i], *moving[j]))
                parent[root(j)] = root(i);
    for (std::size_t i = 0; i < moving.size(); ++i)
        groupOf_[moving[i]] = root(i);
}

void CollisionPipeline::compileModel(const CollisionModel& model, SystemBuilder& builder) {
    if (response_->lagrangian()) {
        // One constraint over every model, solved after the free motions:
        // the bodies' systems stay apart.
        if (lagrangianContact_ == nullptr) {
            lagrangianContact_ = std::make_unique<LagrangianContact>(*this, models_, distances_, response_->friction());
            builder.addLagrangianConstraint(*lagrangianContact_);
        }
        if (!model.isStatic() && model.solverNode() == nullptr)
            throw SceneError(model.location(), model.path(),
                             "no ODE solver animates " + model.state().path() +
                                 "; an obstacle's model needs moving=\"false\" (or simulated=\"false\")");
        return;
    }
    if (model.isStatic())
        return;
    if (model.solverNode() == nullptr)
        throw SceneError(model.location(), model.path(),
                         "no ODE solver animates " + model.state().path() +
                             "; an obstacle's model needs moving=\"false\" (or simulated=\"false\")");
    if (groupOf_.empty())
        formGroups();
    const std::size_t group = groupOf_.at(&model);
    if (contacts_.count(group) != 0)
        return;
    std::vector<const CollisionModel*> moving, fixed;
    bool severalSolvers = false;
    for (const CollisionModel* m : models_) {
        if (m->isStatic()) {
            fixed.push_back(m);
        } else if (groupOf_.at(m) == group) {
            moving.push_back(m);
            severalSolvers = severalSolvers || m->solverNode() != model.solverNode();
        }
    }
    const auto hessian =
        d_contactHessian.value() == "exact" ? SurfaceContact::Hessian::Exact : SurfaceContact::Hessian::Projected;
    auto contact = std::make_unique<SurfaceContact>(*this, moving, fixed, distances_, hessian);
    if (d_verbose.value())
        std::cout << path() << ": contact of " << moving.size() << " moving and " << fixed.size() << " static models\n";
    contact->setFriction(response_->friction(), response_->d_frictionVelocityEps.value());
    builder.addOwnedForceField(*contact);
    if (d_continuousCollision.value())
        builder.addStepLimiter(*contact);
    builder.addStepDependent(*contact);
    // Bodies of several solvers in one contact are solved as one system.
    if (severalSolvers)
        builder.mergeSystemsOf(contact->states(), *this);
    contacts_.emplace(group, std::move(contact));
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
    if (lagrangianContact_ != nullptr)
        return {{"contacts", lagrangianContact_->contactCount()}};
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
const bool registeredDiscrete = registerComponent<DiscreteIntersection>(
    {.tag = "DiscreteIntersection",
     .description = "Contact detection by overlap of the primitives' radii and proximities"});
const bool registeredGroupManager = registerComponent<CollisionGroupManager>(
    {.tag = "DefaultCollisionGroupManager",
     .description = "Contact between bodies of different ODE solvers solves them as one system",
     .aliases = {"CollisionGroupManager"}});
const bool registeredResponse = registerComponent<CollisionResponse>(
    {.tag = "CollisionResponse",
     .description = "The response to contact: the penalty (log-penalty) contact potential",
     .aliases = {"DefaultContactManager"}});

} // namespace
} // namespace flexgraph
