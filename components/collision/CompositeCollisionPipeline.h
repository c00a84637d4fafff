#pragma once
/// CompositeCollisionPipeline and SubCollisionPipeline: SOFA's collision
/// pipeline split into independent groups of models
/// (Sofa.Component.Collision.Detection.Algorithm).
///
/// A SubCollisionPipeline is a CollisionPipeline (CollisionPipeline.h)
/// whose parts are given by links instead of being found in its context:
///   collisionModels       the models it handles (SOFA: at least one)
///   intersectionMethod    their contact and alarm distances (m)
///   broadPhaseDetection   BruteForceBroadPhase
///   narrowPhaseDetection  BVHNarrowPhase
///   contactManager        CollisionResponse or RuleBasedContactManager
/// It detects and responds only among its own models: models of different
/// sub-pipelines never touch each other, whatever their distance.
///
/// A CompositeCollisionPipeline runs the sub-pipelines it lists
/// (subCollisionPipelines). It is the scene's pipeline: a collision model
/// in its node or below takes part through the sub-pipeline that lists it,
/// and a model no sub-pipeline lists takes part in no contact (SOFA warns;
/// flexgraph gives a notice). A SubCollisionPipeline that no composite
/// lists, a model listed by two sub-pipelines (or twice by one) and a model
/// outside the composite's node are located errors.

#include <map>

#include "components/collision/CollisionPipeline.h"
#include "framework/core/MultiLink.h"

namespace flexgraph {

class CompositeCollisionPipeline;

class SubCollisionPipeline final : public CollisionPipelineBase {
public:
    MultiLink<CollisionModel> l_collisionModels{this, "collisionModels",
                                                "the collision models this pipeline handles; they meet only "
                                                "each other",
                                                "CollisionModel"};
    Link<IntersectionMethod> l_intersectionMethod{
        this, "intersectionMethod", "the intersection method: contact and alarm distances of these models",
        "intersection method (MinProximityIntersection, ...)"};
    Link<BroadPhase> l_broadPhase{this, "broadPhaseDetection", "the broad phase (BruteForceBroadPhase)", "broad phase"};
    Link<NarrowPhase> l_narrowPhase{this, "narrowPhaseDetection", "the narrow phase (BVHNarrowPhase)", "narrow phase"};
    Link<CollisionResponse> l_contactManager{this, "contactManager",
                                             "the response between these models (CollisionResponse, "
                                             "RuleBasedContactManager)",
                                             "contact manager (CollisionResponse)"};

    void init(InitContext& ctx) override;
    /// Refuses a sub-pipeline that no CompositeCollisionPipeline lists.
    void compileInto(SystemBuilder& builder) override;

    const std::vector<CollisionModel*>& listedModels() const { return l_collisionModels.targets(); }
    /// Called by the composite that lists this sub-pipeline; a second composite is an error.
    void claimBy(const CompositeCollisionPipeline& composite);

private:
    const CompositeCollisionPipeline* composite_ = nullptr;
};

class CompositeCollisionPipeline final : public Component {
public:
    Data<bool> d_parallelDetection{this, "parallelDetection", false,
                                   "SOFA: run the sub-pipelines' detection in parallel. Accepted: flexgraph "
                                   "detects each sub-pipeline's contacts within its own force fields and "
                                   "constraints, in sequence, and the results do not depend on this field"};
    MultiLink<SubCollisionPipeline> l_subCollisionPipelines{
        this, "subCollisionPipelines", "the sub-pipelines, each with its own models and parts", "SubCollisionPipeline"};

    void init(InitContext& ctx) override;
    /// The sub-pipeline that lists `model`; nullptr for none.
    SubCollisionPipeline* pipelineOf(const CollisionModel& model) const;

private:
    std::map<const CollisionModel*, SubCollisionPipeline*> pipelineOf_;
};

} // namespace flexgraph
