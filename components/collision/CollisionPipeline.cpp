/// CollisionPipeline and its parts: see CollisionPipeline.h.

#include "components/collision/CollisionPipeline.h"

#include <iostream>
#include <optional>
#include <set>

#include "framework/core/Node.h"
#include "framework/core/ObjectFactory.h"
#include "framework/core/Text.h"
#include "framework/mechanics/SystemBuilder.h"
#include "framework/solvers/OdeSolver.h"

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

PairResponse CollisionResponse::parseResponse(const std::string& name, const std::string& params,
                                              const std::string& where) {
    PairResponse r;
    if (name == "PenalityContactForceField")
        r.kind = PairResponse::Kind::Penalty;
    else if (name == "FrictionContactConstraint")
        r.kind = PairResponse::Kind::Lagrangian;
    else
        throw ComponentError(where + ": unknown response '" + name +
                             "'; the responses are PenalityContactForceField and FrictionContactConstraint");
    // 'name=value&name=value', SOFA's syntax; only mu has a meaning here.
    // SOFA's FrictionContact defaults to mu = 0.8; the penalty to none.
    r.mu = r.kind == PairResponse::Kind::Lagrangian ? 0.8 : 0.0;
    std::string rest = params;
    while (!rest.empty()) {
        const std::size_t end = rest.find('&');
        const std::string item = rest.substr(0, end);
        rest = end == std::string::npos ? "" : rest.substr(end + 1);
        const std::size_t eq = item.find('=');
        const std::string key(text::trim(item.substr(0, eq)));
        if (key != "mu" || eq == std::string::npos)
            throw ComponentError(where + ": '" + item + "' is not understood; " + name +
                                 " takes mu=<friction coefficient>");
        const std::optional<double> mu = text::parseDouble(text::trim(item.substr(eq + 1)));
        if (!mu || *mu < 0)
            throw ComponentError(where + ": mu must be a number >= 0, not '" + item.substr(eq + 1) + "'");
        r.mu = *mu;
    }
    return r;
}

void CollisionResponse::init(InitContext&) {
    default_ = parseResponse(d_response.value(), d_responseParams.value(), "responseParams");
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

/// SOFA's RayTraceDetection: see DeepContacts.h. Its pairs add to the
/// proximity pairs of the same models, whose pairs at a deep vertex they
/// replace (under the penalty response, for the step: SurfaceContact.h).
class RayTraceNarrowPhase final : public NarrowPhase {
public:
    bool rayTrace() const override { return true; }
};

} // namespace

void CollisionPipeline::init(InitContext& ctx) {
    requirePart<BroadPhase>(ctx, *this, "broad phase", "<BruteForceBroadPhase/>");
    const NarrowPhase& narrow = requirePart<NarrowPhase>(ctx, *this, "narrow phase", "<BVHNarrowPhase/>");
    const CollisionResponse& response = requirePart<CollisionResponse>(
        ctx, *this, "collision response", "<CollisionResponse response=\"PenalityContactForceField\"/>");
    const IntersectionMethod& intersection = requirePart<IntersectionMethod>(
        ctx, *this, "intersection method", "<MinProximityIntersection alarmDistance=\"...\" contactDistance=\"...\"/>");
    ContactDistances distances = intersection.distances();
    distances.rayTrace = narrow.rayTrace();
    setParts(response, distances, ctx);
}

void CollisionPipelineBase::setParts(const CollisionResponse& response, const ContactDistances& distances,
                                     InitContext& ctx) {
    response_ = &response;
    distances_ = distances;
    if (d_depth.isSet())
        ctx.diagnostics().notice(location(), path(),
                                 "depth has no effect: the primitive trees always go down to single primitives");
    models_.clear();
    planned_ = false;
    responses_.clear();
    groupOf_.clear();
    contacts_.clear();
    lagrangianContacts_.clear();
}

void CollisionPipelineBase::join(const CollisionModel& model) {
    models_.push_back(&model);
}

namespace {

/// Whether SOFA has an intersector for the two models' primitives that can
/// find contacts: a tetrahedron model meets only point models with
/// normals, under DiscreteIntersection.
bool canIntersect(const CollisionModel& a, const CollisionModel& b, const ContactDistances& distances) {
    const bool ta = a.kind() == CollisionModel::Kind::Tetrahedron;
    const bool tb = b.kind() == CollisionModel::Kind::Tetrahedron;
    if (!ta && !tb)
        return true;
    const CollisionModel& other = ta ? b : a;
    return distances.discrete && !(ta && tb) && other.kind() == CollisionModel::Kind::Point && other.hasNormals();
}

} // namespace

PairResponse CollisionPipelineBase::responseOf(const CollisionModel& a, const CollisionModel& b) const {
    const auto it = responses_.find(std::minmax(&a, &b));
    return it == responses_.end() ? PairResponse{.kind = PairResponse::Kind::None} : it->second;
}

void CollisionPipelineBase::plan() {
    planned_ = true;
    response_->checkModels(models_, *this);
    for (std::size_t i = 0; i < models_.size(); ++i)
        for (std::size_t j = i; j < models_.size(); ++j) {
            const CollisionModel& a = *models_[i];
            const CollisionModel& b = *models_[j];
            const bool oneState = &a.state() == &b.state();
            if ((a.isStatic() && b.isStatic()) || (oneState && !(a.selfCollision() && b.selfCollision())) ||
                (!oneState && a.sharesGroupWith(b)) || (i == j && !a.selfCollision()))
                continue;
            if (!canIntersect(a, b, distances_))
                continue; // the model's notice says so
            const PairResponse r = response_->responseFor(a, b);
            if (r.kind != PairResponse::Kind::None)
                responses_[std::minmax(&a, &b)] = r;
        }
    // Union-find over the moving models: two in penalty contact share a group.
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
            if (responseOf(*moving[i], *moving[j]).kind == PairResponse::Kind::Penalty)
                parent[root(j)] = root(i);
    for (std::size_t i = 0; i < moving.size(); ++i)
        groupOf_[moving[i]] = root(i);
}

void CollisionPipelineBase::requireDynamicSolverForTetrahedra(const CollisionModel& model) const {
    bool tetrahedra = false, deep = false;
    for (const CollisionModel* other : models_)
        if (responseOf(model, *other).kind == PairResponse::Kind::Penalty) {
            tetrahedra = tetrahedra || model.kind() == CollisionModel::Kind::Tetrahedron ||
                         other->kind() == CollisionModel::Kind::Tetrahedron;
            deep = deep || (distances_.rayTrace && model.rayTraced() && other->rayTraced());
        }
    if (!tetrahedra && !deep)
        return;
    // Points in tetrahedra and ray-traced deep vertices are found at each
    // step start, which only the implicit dynamic solvers have.
    for (const auto& c : model.solverNode()->components())
        if (dynamic_cast<const OdeSolver*>(c.get()) != nullptr) {
            if (c->tag() == "EulerImplicitSolver" || c->tag() == "BDFOdeSolver")
                return;
            throw SceneError(model.location(), model.path(),
                             std::string(tetrahedra ? "the penalty response between points and tetrahedra"
                                                    : "the penalty response to RayTraceNarrowPhase's deep vertices") +
                                 " finds its contacts at each step start of EulerImplicitSolver or BDFOdeSolver; " +
                                 c->path() + " (" + c->tag() +
                                 ") has no step start: use one of those, or FrictionContactConstraint");
        }
}

void CollisionPipelineBase::compileModel(const CollisionModel& model, SystemBuilder& builder) {
    if (!planned_) {
        plan();
        buildLagrangian(builder);
    }
    if (model.isStatic())
        return;
    bool responds = false;
    for (const CollisionModel* other : models_)
        responds = responds || responseOf(model, *other).kind != PairResponse::Kind::None;
    if (!responds)
        return;
    if (model.solverNode() == nullptr)
        throw SceneError(model.location(), model.path(),
                         "no ODE solver animates " + model.state().path() +
                             "; an obstacle's model needs moving=\"false\" (or simulated=\"false\")");
    requireDynamicSolverForTetrahedra(model);
    buildPenalty(model, builder);
}

void CollisionPipelineBase::buildLagrangian(SystemBuilder& builder) {
    // One constraint per friction coefficient over the Lagrangian pairs,
    // solved after the free motions: the bodies' systems stay apart.
    std::set<double> mus;
    for (const auto& [pair, r] : responses_)
        if (r.kind == PairResponse::Kind::Lagrangian)
            mus.insert(r.mu);
    for (double mu : mus) {
        const PairResponse wanted{.kind = PairResponse::Kind::Lagrangian, .mu = mu};
        auto contact = std::make_unique<LagrangianContact>(
            *this, models_, distances_, mu,
            [this, wanted](const CollisionModel& a, const CollisionModel& b) { return responseOf(a, b) == wanted; });
        builder.addLagrangianConstraint(*contact);
        lagrangianContacts_.push_back(std::move(contact));
    }
}

void CollisionPipelineBase::buildPenalty(const CollisionModel& model, SystemBuilder& builder) {
    const std::size_t group = groupOf_.at(&model);
    if (contacts_.count(group) != 0)
        return;
    std::vector<const CollisionModel*> moving, fixed;
    bool severalSolvers = false;
    std::set<double> mus;
    for (const CollisionModel* m : models_) {
        if (m->isStatic()) {
            fixed.push_back(m);
        } else if (groupOf_.at(m) == group) {
            moving.push_back(m);
            severalSolvers = severalSolvers || m->solverNode() != model.solverNode();
        }
    }
    for (const CollisionModel* m : moving)
        for (const CollisionModel* other : models_)
            if (const PairResponse r = responseOf(*m, *other); r.kind == PairResponse::Kind::Penalty)
                mus.insert(r.mu);
    std::vector<std::unique_ptr<SurfaceContact>>& contacts = contacts_[group];
    const auto hessian =
        d_contactHessian.value() == "exact" ? SurfaceContact::Hessian::Exact : SurfaceContact::Hessian::Projected;
    for (double mu : mus) {
        const PairResponse wanted{.kind = PairResponse::Kind::Penalty, .mu = mu};
        auto contact = std::make_unique<SurfaceContact>(
            *this, moving, fixed, distances_, hessian,
            [this, wanted](const CollisionModel& a, const CollisionModel& b) { return responseOf(a, b) == wanted; });
        if (d_verbose.value())
            std::cout << path() << ": contact of " << moving.size() << " moving and " << fixed.size()
                      << " static models, mu = " << mu << "\n";
        contact->setFriction(mu, response_->d_frictionVelocityEps.value());
        builder.addOwnedForceField(*contact);
        if (d_continuousCollision.value())
            builder.addStepLimiter(*contact);
        builder.addStepDependent(*contact);
        // Bodies of several solvers in one contact are solved as one system.
        if (severalSolvers)
            builder.mergeSystemsOf(contact->states(), *this);
        contacts.push_back(std::move(contact));
    }
}

nlohmann::ordered_json CollisionPipelineBase::result() const {
    SurfaceContactReport total;
    bool penalty = false;
    for (const auto& [group, contacts] : contacts_)
        for (const auto& contact : contacts) {
            penalty = true;
            const SurfaceContactReport r = contact->current();
            if (r.activePairs > 0)
                total.smallestGap = total.activePairs == 0 ? r.smallestGap : std::min(total.smallestGap, r.smallestGap);
            total.activePairs += r.activePairs;
            total.proximityPairs += r.proximityPairs;
        }
    nlohmann::ordered_json out = nlohmann::ordered_json::object();
    if (penalty || lagrangianContacts_.empty()) {
        out["activePairs"] = total.activePairs;
        out["proximityPairs"] = total.proximityPairs;
        out["smallestGap"] = total.smallestGap;
    }
    if (!lagrangianContacts_.empty()) {
        std::size_t count = 0;
        for (const auto& contact : lagrangianContacts_)
            count += contact->contactCount();
        out["contacts"] = count;
    }
    return out;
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
const bool registeredRayTrace = registerComponent<RayTraceNarrowPhase>(
    {.tag = "RayTraceNarrowPhase",
     .description = "Narrow phase: btDbvt trees, plus the vertices of triangle-octree models deep inside another",
     .aliases = {"RayTraceDetection"}});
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
