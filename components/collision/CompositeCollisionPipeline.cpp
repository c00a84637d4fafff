/// CompositeCollisionPipeline and SubCollisionPipeline: see CompositeCollisionPipeline.h.

#include "components/collision/CompositeCollisionPipeline.h"

#include <algorithm>

#include "framework/core/Node.h"
#include "framework/core/ObjectFactory.h"

namespace flexgraph {

namespace {

/// The linked part, required (SOFA leaves the sub-pipeline invalid without it).
template <class T>
T& linkedPart(InitContext& ctx, const Link<T>& link, std::string_view example) {
    if (link.get() == nullptr)
        throw ComponentError("needs " + link.name() + "=\"@...\": " + std::string(example));
    ctx.require(*link.get());
    return *link.get();
}

bool isAtOrBelow(const Node* node, const Node* ancestor) {
    for (; node != nullptr; node = node->parent())
        if (node == ancestor)
            return true;
    return false;
}

} // namespace

void SubCollisionPipeline::init(InitContext& ctx) {
    linkedPart(ctx, l_broadPhase, "the broad phase, e.g. a BruteForceBroadPhase");
    const NarrowPhase& narrow = linkedPart(ctx, l_narrowPhase, "the narrow phase, e.g. a BVHNarrowPhase");
    const IntersectionMethod& intersection =
        linkedPart(ctx, l_intersectionMethod, "the intersection method, e.g. a MinProximityIntersection");
    const CollisionResponse& response =
        linkedPart(ctx, l_contactManager, "the contact manager, e.g. a CollisionResponse");
    const std::vector<CollisionModel*>& models = l_collisionModels.targets();
    if (models.empty())
        throw ComponentError("needs collisionModels=\"@model1 @model2 ...\": the models it handles");
    for (std::size_t i = 0; i < models.size(); ++i)
        if (std::find(models.begin(), models.begin() + static_cast<std::ptrdiff_t>(i), models[i]) !=
            models.begin() + static_cast<std::ptrdiff_t>(i))
            throw ComponentError("collisionModels lists " + models[i]->path() + " twice");
    ContactDistances distances = intersection.distances();
    distances.rayTrace = narrow.rayTrace();
    setParts(response, distances, ctx);
    composite_ = nullptr;
}

void SubCollisionPipeline::claimBy(const CompositeCollisionPipeline& composite) {
    if (composite_ != nullptr && composite_ != &composite)
        throw ComponentError(path() + " is listed by two composite pipelines, " + composite_->path() + " and " +
                             composite.path() + "; a sub-pipeline belongs to one");
    composite_ = &composite;
}

void SubCollisionPipeline::compileInto(SystemBuilder&) {
    if (composite_ == nullptr)
        throw SceneError(location(), path(),
                         "no CompositeCollisionPipeline lists this SubCollisionPipeline in its "
                         "subCollisionPipelines: SOFA runs a sub-pipeline only through a composite one");
}

void CompositeCollisionPipeline::init(InitContext& ctx) {
    // The sub-pipelines first (their model links are bound by their init);
    // the models, which join them, require this composite.
    pipelineOf_.clear();
    const std::vector<SubCollisionPipeline*>& subs = l_subCollisionPipelines.targets();
    if (subs.empty())
        throw ComponentError("needs subCollisionPipelines=\"@sub1 @sub2 ...\"");
    for (std::size_t i = 0; i < subs.size(); ++i) {
        SubCollisionPipeline& sub = *subs[i];
        if (std::find(subs.begin(), subs.begin() + static_cast<std::ptrdiff_t>(i), &sub) !=
            subs.begin() + static_cast<std::ptrdiff_t>(i))
            throw ComponentError("subCollisionPipelines lists " + sub.path() + " twice");
        ctx.require(sub);
        sub.claimBy(*this);
    }
    for (SubCollisionPipeline* sub : subs)
        for (const CollisionModel* model : sub->listedModels()) {
            if (!isAtOrBelow(model->node(), node()))
                throw ComponentError(sub->path() + " lists " + model->path() + ", which is not in node " +
                                     node()->path() +
                                     " or below it: a model takes part in the collision "
                                     "pipeline of its node or an ancestor");
            const auto [at, added] = pipelineOf_.emplace(model, sub);
            if (!added)
                throw ComponentError(model->path() + " is listed by two sub-pipelines, " + at->second->path() +
                                     " and " + sub->path() + "; a model belongs to one");
        }
}

SubCollisionPipeline* CompositeCollisionPipeline::pipelineOf(const CollisionModel& model) const {
    const auto it = pipelineOf_.find(&model);
    return it == pipelineOf_.end() ? nullptr : it->second;
}

namespace {

const bool registeredSub = registerComponent<SubCollisionPipeline>(
    {.tag = "SubCollisionPipeline",
     .description = "A collision pipeline of its linked models and parts, run by a CompositeCollisionPipeline"});
const bool registeredComposite = registerComponent<CompositeCollisionPipeline>(
    {.tag = "CompositeCollisionPipeline",
     .description = "The scene's collision pipeline as independent sub-pipelines: models of different ones "
                    "never touch"});

} // namespace
} // namespace flexgraph
