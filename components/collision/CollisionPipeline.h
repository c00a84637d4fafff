#pragma once
/// CollisionPipeline: SOFA's collision pipeline, the component that the
/// collision models (CollisionModel.h) of its node and its descendants join.
///
/// It reads, in its own node or an ancestor:
///   a broad phase    BruteForceBroadPhase: models whose overall boxes are
///                    apart are not compared
///   a narrow phase   BVHNarrowPhase: the primitives' boxes in btDbvt trees;
///                    RayTraceNarrowPhase adds the vertices of
///                    TriangleOctreeCollisionModels deep inside another
///                    (DeepContacts.h)
///   an intersection  MinProximityIntersection, NewProximityIntersection or
///                    LocalMinDistance: alarmDistance and contactDistance (m)
///   a response       CollisionResponse (DefaultContactManager):
///                    PenalityContactForceField or FrictionContactConstraint,
///                    or RuleBasedContactManager: one of them, or none, per
///                    pair of models
/// and builds one SurfaceContact force field (SurfaceContact.h) per group
/// of moving models in penalty contact (and per friction coefficient),
/// holding those models and every static one, and one LagrangianContact
/// (LagrangianContact.h) per friction coefficient of the Lagrangian pairs. The penalty response is flexgraph's
/// log-penalty: SOFA's penalty k (d_c - d) at first touch, growing as a barrier so that surfaces never pass through
/// each other (docs/contact.md).
///
/// The moving models that may collide, directly or through others, form a
/// group with one contact force field. When a group's models belong to
/// several ODE solvers, their systems are solved as one, by the first
/// solver, with a notice: contact couples them, and one implicit solve of
/// both is what keeps it stable (SOFA's collision group managers merge them
/// too; without one, SOFA still applies the contact to both bodies, each
/// solver integrating its own).

#include <map>
#include <memory>
#include <vector>

#include "components/collision/CollisionModel.h"
#include "components/collision/LagrangianContact.h"
#include "components/collision/SurfaceContact.h"
#include "framework/core/Data.h"
#include "framework/io/ResultReporter.h"

namespace flexgraph {

/// An intersection method: how near primitives must be to be in contact.
class IntersectionMethod : public Component {
public:
    virtual ContactDistances distances() const = 0;
};

/// SOFA's proximity methods (MinProximityIntersection, NewProximityIntersection,
/// LocalMinDistance): contact within a distance band.
class ProximityIntersection final : public IntersectionMethod {
public:
    Data<double> d_alarmDistance{this, "alarmDistance", 1.0,
                                 "pairs nearer than this are proximities, reported (m); >= contactDistance",
                                 rules::positive<double>()};
    Data<double> d_contactDistance{this, "contactDistance", 0.5,
                                   "pairs nearer than this push apart; contact keeps them at about this gap (m)",
                                   rules::positive<double>()};
    Data<bool> d_filters{this, "useLMDFilters", false,
                         "LocalMinDistance's cone filters (noted, no effect): flexgraph's Lagrangian contact leaves "
                         "a point nearest to a triangle's edge or vertex to the nearer neighbouring triangle"};
    Data<double> d_angleCone{this, "angleCone", 0.0,
                             "LocalMinDistance's filtering cone extension (rad); no effect here (noted): see "
                             "useLMDFilters",
                             rules::nonNegative<double>()};
    void init(InitContext& ctx) override;
    ContactDistances distances() const override {
        return {.alarm = d_alarmDistance.value(), .contact = d_contactDistance.value()};
    }
};

/// SOFA's DiscreteIntersection: contact is the overlap of the primitives'
/// thicknesses (sphere radii, proximities), with no distance band.
class DiscreteIntersection final : public IntersectionMethod {
public:
    ContactDistances distances() const override { return {.discrete = true}; }
};

/// The response of one pair of collision models: the force the pipeline
/// creates between them.
struct PairResponse {
    enum class Kind {
        None,      ///< no contact (SOFA's "nullptr" response of a rule)
        Penalty,   ///< PenalityContactForceField: the log-penalty contact potential
        Lagrangian ///< FrictionContactConstraint: contact by Lagrange multipliers
    };
    Kind kind = Kind::Penalty;
    double mu = 0; ///< Coulomb's friction coefficient
    bool operator==(const PairResponse&) const = default;
};

/// The response to contact: which force the pipeline creates, for every
/// pair of models (RuleBasedContactManager chooses per pair).
class CollisionResponse : public Component {
public:
    Data<std::string> d_response{this, "response", "PenalityContactForceField",
                                 "PenalityContactForceField: the penalty (log-penalty) contact potential; "
                                 "FrictionContactConstraint: SOFA's Lagrangian contact with Coulomb friction "
                                 "(needs FreeMotionAnimationLoop)",
                                 rules::oneOf({"PenalityContactForceField", "FrictionContactConstraint"})};
    Data<std::string> d_responseParams{this, "responseParams", "",
                                       "the response's parameters, 'name=value&...': mu=0.3 gives Coulomb friction "
                                       "(IPC's lagged friction, dynamics only; a flexgraph extension for "
                                       "PenalityContactForceField)"};
    Data<double> d_frictionVelocityEps{this, "frictionVelocityEps", 1e-3,
                                       "sliding speed (m/s) below which friction is smoothed into a stiff spring "
                                       "(flexgraph)",
                                       rules::positive<double>()};
    void init(InitContext& ctx) override;
    /// The response between models a and b (here the manager's own, for every pair).
    virtual PairResponse responseFor(const CollisionModel& a, const CollisionModel& b) const {
        (void)a, (void)b;
        return default_;
    }
    /// Checks the manager against the models of a pipeline that uses it
    /// (RuleBasedContactManager: every model its rules name is one of them).
    /// Throws SceneError.
    virtual void checkModels(const std::vector<const CollisionModel*>& models, const Component& pipeline) const {
        (void)models, (void)pipeline;
    }

protected:
    /// A response named as SOFA's scenes name it, with its parameters
    /// 'name=value&...' (only mu has a meaning; without it: 0, and SOFA's
    /// 0.8 for FrictionContactConstraint). Throws ComponentError naming `where`.
    static PairResponse parseResponse(const std::string& name, const std::string& params, const std::string& where);
    /// The manager's own response and parameters.
    const PairResponse& defaultResponse() const { return default_; }

private:
    PairResponse default_;
};

/// SOFA's collision group manager, which merges the solvers of bodies in
/// contact. flexgraph's pipeline always does (see CollisionPipeline); the
/// tag is accepted, with a notice saying so.
class CollisionGroupManager final : public Component {
public:
    void init(InitContext& ctx) override;
};

/// The two detection phases name the algorithms the pipeline runs.
class BroadPhase final : public Component {};
class NarrowPhase : public Component {
public:
    /// RayTraceNarrowPhase: deep penetrations of triangle-octree models are contacts too.
    virtual bool rayTrace() const { return false; }
};

/// What the collision pipelines share: their models, the contact force
/// fields and constraints built for them, and the response per model pair.
/// CollisionPipeline finds its parts in its context; SubCollisionPipeline
/// (CompositeCollisionPipeline.h) is given them by links.
class CollisionPipelineBase : public Component, public ResultReporter {
public:
    Data<int> d_depth{this, "depth", 6,
                      "SOFA's bounding-tree depth; no effect here (noted): flexgraph's trees go down to single "
                      "primitives",
                      rules::atLeast<int>(1)};
    Data<bool> d_verbose{this, "verbose", false, "print each contact force field's pairs when it is built"};
    Data<bool> d_continuousCollision{this, "continuousCollision", true,
                                     "bound every Newton step and start guess by continuous collision detection "
                                     "(false: faster, but a long step can carry a surface through another)"};
    Data<std::string> d_contactHessian{this, "contactHessian", "projected",
                                       "the contact's Newton matrix: projected (each pair's Hessian made positive "
                                       "semi-definite, IPC's choice: fewer iterations) or exact",
                                       rules::oneOf({"projected", "exact"})};

    /// A collision model of this pipeline (called from the model's init).
    void join(const CollisionModel& model);
    /// Files the contact of `model` in its solver's system: the Lagrangian
    /// contacts on the first model, the penalty force field of the model's
    /// group on the group's first model.
    void compileModel(const CollisionModel& model, SystemBuilder& builder);

    /// summary.json "results": the contact at the run's end, over all solvers.
    nlohmann::ordered_json result() const override;

    const ContactDistances& distances() const { return distances_; }

protected:
    /// Takes the parts found or linked by the derived pipeline's init, and
    /// forgets any earlier models and contacts (a second init).
    void setParts(const CollisionResponse& response, const ContactDistances& distances, InitContext& ctx);

private:
    /// SOFA's rule first (models of one state collide only under
    /// selfCollision, others unless they share a group, two static ones
    /// never), then the contact manager's response for the pair.
    PairResponse responseOf(const CollisionModel& a, const CollisionModel& b) const;
    /// The responses of every model pair, then the moving models that may
    /// collide by penalty, directly or through others, grouped.
    void plan();
    /// A moving model in penalty contact with tetrahedra (or a tetrahedron
    /// model in penalty contact, or a ray-traced model in penalty contact
    /// under RayTraceNarrowPhase) needs a solver with step starts, where
    /// SurfaceContact finds them; else a located error.
    void requireDynamicSolverForTetrahedra(const CollisionModel& model) const;
    void buildLagrangian(SystemBuilder& builder);
    void buildPenalty(const CollisionModel& model, SystemBuilder& builder);

    ContactDistances distances_;
    const CollisionResponse* response_ = nullptr;
    std::vector<const CollisionModel*> models_;
    bool planned_ = false;
    std::map<std::pair<const CollisionModel*, const CollisionModel*>, PairResponse> responses_; ///< (a, b), a <= b
    std::map<const CollisionModel*, std::size_t> groupOf_;
    std::map<std::size_t, std::vector<std::unique_ptr<SurfaceContact>>> contacts_; ///< by group, one per mu
    std::vector<std::unique_ptr<LagrangianContact>> lagrangianContacts_;           ///< one per mu
};

class CollisionPipeline final : public CollisionPipelineBase {
public:
    void init(InitContext& ctx) override;
};

} // namespace flexgraph
